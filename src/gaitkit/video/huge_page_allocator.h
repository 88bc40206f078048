#pragma once

// An OpenCV allocator for frame-sized buffers: backed by transparent huge pages (2 MiB), and
// reused once released instead of given back to the system.
// Why: every buffer the decoder fills for the first time page-faults once per 4 KiB page, and
// on this kind of (virtual) machine a fault costs several microseconds. On the 10 s 720p
// bench clip (perf stat) the 145 frames held while the colour gates are learned
// (track_video.cc) took 95 000 faults, about 0.5 CPU-s of `track`'s 6.4; in `run`, frames in
// flight to the overlay's frame cache outran the reader's own recycling and every fresh
// buffer was faulted and zeroed again. With huge pages a 720p frame is two faults, and a
// reused buffer none. Where the kernel gives no huge pages (THP set to `never`, or none free)
// a buffer is ordinary memory: the same result, only the faults remain.

#include <opencv2/core.hpp>

namespace gaitkit {

// A process-wide allocator (it outlives every Mat that uses it). Set it on an empty Mat before
// create() (or before a read that creates it): `m.allocator = HugePageAllocator();`. Buffers
// under 2 MiB are ordinary aligned memory, not pooled. At most kPooledBytes of released
// buffers are kept for reuse; beyond that they are freed.
cv::MatAllocator* HugePageAllocator();
inline constexpr std::size_t kPooledBytes = std::size_t{256} << 20;

}  // namespace gaitkit
