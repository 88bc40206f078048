#pragma once

// An OpenCV allocator for frame-sized buffers: carved back to back out of slabs of
// transparent huge pages (2 MiB), and reused once released instead of given back to the
// system.
// Why: every buffer the decoder fills for the first time page-faults once per 4 KiB page,
// and on this kind of (virtual, ballooned) machine a first touch costs up to ~1.7 ms per MiB
// when the host backs the page afresh (much less right after another process used the
// memory). On the 10 s 720p bench clip (perf) the 145 frames held while the colour gates are
// learned (track_video.cc) took 95 000 faults, about 0.5 CPU-s of `track`'s 6.4; with a buffer
// of whole huge pages per frame, the zeroing of the 4 MiB each was 0.84 CPU-s; packed, 2.64
// MiB each. A reused buffer costs nothing. Where the kernel gives no huge pages (THP set to
// `never`, or none free) the slabs are ordinary memory: the same result, only the faults
// remain.

#include <opencv2/core.hpp>

namespace gaitkit {

// A process-wide allocator (it outlives every Mat that uses it). Set it on an empty Mat before
// create() (or before a read that creates it): `m.allocator = HugePageAllocator();`. Buffers
// under 256 KiB are ordinary memory, not pooled; larger ones are 64-byte aligned. Every released
// buffer is handed out again (the slabs are never freed); while more than kPooledBytes of
// released buffers wait, the pages of the ones beyond go back to the system.
cv::MatAllocator* HugePageAllocator();
// Above the colour-learning stretch's 192 MiB (track_video.cc), so its frames, once tracked,
// stay resident for the overlay's frame cache to fill.
inline constexpr std::size_t kPooledBytes = std::size_t{512} << 20;

}  // namespace gaitkit
