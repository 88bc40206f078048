#include "gaitkit/video/huge_page_allocator.h"

#include <sys/mman.h>

#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

namespace gaitkit {
namespace {

constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// cv::StdMatAllocator's contract (dense, continuous data; steps filled in when not given),
// with buffers of whole huge pages (a 4 KiB tail, 0.7 MiB of a 720p frame, would fault page
// by page) taken from the pool of released ones when one of that size is there.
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
  static std::size_t Rounded(std::size_t bytes) {
    return bytes < kHugePageBytes ? bytes
                                  : (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  }

  void* Take(std::size_t total) const {
    const std::size_t bytes = Rounded(total);
    if (bytes >= kHugePageBytes) {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto it = pool_.begin(); it != pool_.end(); ++it) {
        if (it->first != bytes) continue;
        void* data = it->second;
        pool_bytes_ -= bytes;
        pool_.erase(it);
        return data;
      }
    }
    void* data = nullptr;
    if (posix_memalign(&data, bytes >= kHugePageBytes ? kHugePageBytes : 64, bytes) != 0)
      throw std::bad_alloc();
    // Advice only: a refusal (no THP in this kernel) leaves ordinary pages.
    if (bytes >= kHugePageBytes) madvise(data, bytes, MADV_HUGEPAGE);
    return data;
  }

  void Give(void* data, std::size_t total) const {
    const std::size_t bytes = Rounded(total);
    if (bytes >= kHugePageBytes) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pool_bytes_ + bytes <= kPooledBytes) {
        pool_.emplace_back(bytes, data);
        pool_bytes_ += bytes;
        return;
      }
    }
    std::free(data);
  }

  mutable std::mutex mutex_;
  mutable std::vector<std::pair<std::size_t, void*>> pool_;  // (bytes, buffer), released
  mutable std::size_t pool_bytes_ = 0;
};

}  // namespace

cv::MatAllocator* HugePageAllocator() {
  // Never destroyed: a Mat released during static destruction still finds it (and its pool
  // stays reachable, so LeakSanitizer does not count it).
  static HugePageMatAllocator* allocator = new HugePageMatAllocator();
  return allocator;
}

}  // namespace gaitkit
