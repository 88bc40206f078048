#include "gaitkit/video/huge_page_allocator.h"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gaitkit {
namespace {

constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
// Buffers from this size up are carved from slabs; smaller ones are ordinary memory. A 640x480
// frame kept as decoded (0.46 MB, compact_frame.h) or as BGR (0.92 MB) is slabbed: as ordinary
// memory each such buffer was a fresh mapping faulted in 4 KiB pages (bundled dove_slow:
// `track`'s system time 0.19-0.47 s, slabbed 0.14-0.18 s).
constexpr std::size_t kSlabbedBytes = std::size_t{256} << 10;
constexpr std::size_t kSlabBytes = std::size_t{64} << 20;  // 32 huge pages
constexpr std::size_t kAlignBytes = 64;

std::size_t RoundUp(std::size_t bytes, std::size_t to) { return (bytes + to - 1) / to * to; }

// cv::StdMatAllocator's contract (dense, continuous data; steps filled in when not given).
// Large buffers are carved back to back out of slabs of huge pages, each slab 2 MiB-aligned
// and advised MADV_HUGEPAGE: a buffer of its own rounded up to whole huge pages (as this
// allocator first did) left a 720p frame's 2.64 MiB in 4 MiB, and every byte of a fresh huge
// page is zeroed when the page is first written; on a ballooned VM whose host has taken the
// memory back (a process started some 20 s after the last one) that first touch costs ~1.7 ms
// per MiB (perf on bench/speed.sh's 720p clip: the 135 frames held for colour learning took
// 0.84 CPU-s of `track`'s 6.5 in clear_page; packed they touch 356 MiB rather than 540; right
// after another run it is ~0.1 ms per MiB). Released buffers are reused for the next request
// of that size or somewhat less.
class HugePageMatAllocator : public cv::MatAllocator {
 public:
  cv::UMatData* allocate(int dims, const int* sizes, int type, void* data0, size_t* step,
                         cv::AccessFlag, cv::UMatUsageFlags) const override {
    std::size_t total = CV_ELEM_SIZE(type);
    for (int i = dims - 1; i >= 0; --i) {
      if (step) {
        if (data0 && step[i] != cv::Mat::AUTO_STEP) {
          CV_Assert(total <= step[i]);
          total = step[i];
        } else {
          step[i] = total;
        }
      }
      total *= static_cast<std::size_t>(sizes[i]);
    }
    void* data = data0 ? data0 : Take(total);
    cv::UMatData* u = new cv::UMatData(this);
    u->data = u->origdata = static_cast<uchar*>(data);
    u->size = total;
    if (data0) u->flags |= cv::UMatData::USER_ALLOCATED;
    return u;
  }

  bool allocate(cv::UMatData* u, cv::AccessFlag, cv::UMatUsageFlags) const override {
    return u != nullptr;
  }

  void deallocate(cv::UMatData* u) const override {
    if (!u) return;
    CV_Assert(u->urefcount == 0 && u->refcount == 0);
    if (!(u->flags & cv::UMatData::USER_ALLOCATED)) Give(u->origdata, u->size);
    delete u;
  }

 private:
  struct Slab {
    unsigned char* data;
    std::size_t bytes, used;
  };

  void* Take(std::size_t total) const {
    const std::size_t bytes = RoundUp(total, kAlignBytes);
    if (bytes < kSlabbedBytes) {
      void* data = nullptr;
      if (posix_memalign(&data, kAlignBytes, bytes) != 0) throw std::bad_alloc();
      return data;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    // A released buffer: the smallest that holds `bytes` with at most a quarter to spare
    // (the overlay's frame cache fills buffers the size of a kept 4:2:0 frame, frame_cache.cc;
    // one that took a BGR frame's, twice its size, left that frame's next one to fresh memory:
    // 180 MB more of it in `run` on the 10 s 720p bench clip), one still resident before one
    // whose pages were given back.
    auto found = pool_.end();
    for (auto it = pool_.begin(); it != pool_.end(); ++it) {
      if (it->bytes < bytes || 4 * it->bytes > 5 * bytes) continue;
      if (found == pool_.end() || std::make_pair(!it->resident, it->bytes) <
                                      std::make_pair(!found->resident, found->bytes))
        found = it;
    }
    if (found != pool_.end()) {
      void* data = found->data;
      if (found->resident) pool_bytes_ -= found->bytes;
      lent_[data] = found->bytes;
      pool_.erase(found);
      return data;
    }
    // The newest slab's space left is used before a new slab is begun (an older slab's tail,
    // smaller than the buffer that began the next one, stays unused: under one buffer each).
    if (slabs_.empty() || slabs_.back().bytes - slabs_.back().used < bytes) {
      const std::size_t slab_bytes = std::max(kSlabBytes, RoundUp(bytes, kHugePageBytes));
      void* data = nullptr;
      if (posix_memalign(&data, kHugePageBytes, slab_bytes) != 0) throw std::bad_alloc();
      // Advice only: a refusal (no THP in this kernel) leaves ordinary pages.
      madvise(data, slab_bytes, MADV_HUGEPAGE);
      slabs_.push_back({static_cast<unsigned char*>(data), slab_bytes, 0});
    }
    Slab& slab = slabs_.back();
    void* data = slab.data + slab.used;
    slab.used += bytes;
    lent_[data] = bytes;
    return data;
  }

  void Give(void* data, std::size_t total) const {
    if (RoundUp(total, kAlignBytes) < kSlabbedBytes) return std::free(data);
    std::lock_guard<std::mutex> lock(mutex_);
    const auto lent = lent_.find(data);
    CV_Assert(lent != lent_.end());
    const std::size_t bytes = lent->second;  // the buffer's own size, maybe more than asked
    lent_.erase(lent);
    // Beyond the bound, a released buffer's whole pages go back to the system (its address
    // stays in the pool, to be faulted in afresh when handed out again).
    const bool resident = pool_bytes_ + bytes <= kPooledBytes;
    if (resident) {
      pool_bytes_ += bytes;
    } else {
      const auto begin = reinterpret_cast<std::uintptr_t>(data);
      const std::uintptr_t first = RoundUp(begin, 4096), last = (begin + bytes) / 4096 * 4096;
      if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_DONTNEED);
    }
    pool_.push_back({bytes, data, resident});
  }

  mutable std::mutex mutex_;
  mutable std::vector<Slab> slabs_;  // never given back: buffers are handed out again
  struct Released {
    std::size_t bytes;
    void* data;
    bool resident;  // false: its pages were given back
  };
  mutable std::vector<Released> pool_;
  mutable std::unordered_map<void*, std::size_t> lent_;  // buffer -> its bytes, in use
  mutable std::size_t pool_bytes_ = 0;  // of the resident released buffers
};

}  // namespace

cv::MatAllocator* HugePageAllocator() {
  // Never destroyed: a Mat released during static destruction still finds it (and its slabs
  // stay reachable, so LeakSanitizer does not count them).
  static HugePageMatAllocator* allocator = new HugePageMatAllocator();
  return allocator;
}

}  // namespace gaitkit
