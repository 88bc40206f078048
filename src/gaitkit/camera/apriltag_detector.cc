#include "gaitkit/camera/apriltag_detector.h"

#include <cmath>
#include <cstdlib>

#include "gaitkit/util/error.h"

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag16h5.h>
#include <apriltag/tag25h9.h>
#include <apriltag/tag36h11.h>
}

namespace gaitkit {
namespace {

struct Family {
  const char* name;
  apriltag_family_t* (*create)();
  void (*destroy)(apriltag_family_t*);
};

constexpr Family kFamilies[] = {
    {"tag36h11", tag36h11_create, tag36h11_destroy},
    {"tag25h9", tag25h9_create, tag25h9_destroy},
    {"tag16h5", tag16h5_create, tag16h5_destroy},
};

const Family& FindFamily(const std::string& name) {
  for (const Family& family : kFamilies) {
    if (name == family.name) return family;
  }
  throw Error("AprilTag family '" + name + "' is not supported; expected tag36h11, tag25h9 or " +
              "tag16h5");
}

struct FamilyDeleter {
  void (*destroy)(apriltag_family_t*);
  void operator()(apriltag_family_t* family) const { destroy(family); }
};
using FamilyPtr = std::unique_ptr<apriltag_family_t, FamilyDeleter>;

FamilyPtr MakeFamily(const std::string& name) {
  const Family& family = FindFamily(name);
  return FamilyPtr(family.create(), FamilyDeleter{family.destroy});
}

}  // namespace

void AprilTagOptions::Check() const {
  gaitkit::Check(quad_decimate >= 1.0 || quad_decimate == kAutoDecimate,
                 "apriltag quad_decimate must be >= 1 (or auto)");
  gaitkit::Check(quad_sigma >= 0.0, "apriltag quad_sigma must be >= 0");
  gaitkit::Check(threads >= 1, "apriltag threads must be >= 1");
  gaitkit::Check(max_hamming >= 0 && max_hamming <= 3, "apriltag max_hamming must be in 0..3");
}

bool IsSupportedAprilTagFamily(const std::string& family) {
  for (const Family& f : kFamilies) {
    if (family == f.name) return true;
  }
  return false;
}

int AprilTagFamilySize(const std::string& family) {
  return static_cast<int>(MakeFamily(family)->ncodes);
}

AprilTagBits AprilTagCells(const std::string& family_name, int id) {
  FamilyPtr family = MakeFamily(family_name);
  Check(id >= 0 && id < static_cast<int>(family->ncodes),
        family_name + " has no tag id " + std::to_string(id));
  image_u8_t* image = apriltag_to_image(family.get(), id);
  AprilTagBits bits;
  bits.total_width = family->total_width;
  bits.width_at_border = family->width_at_border;
  bits.black.resize(static_cast<std::size_t>(image->width * image->height));
  for (int y = 0; y < image->height; ++y) {
    for (int x = 0; x < image->width; ++x) {
      bits.black[static_cast<std::size_t>(y * image->width + x)] =
          image->buf[y * image->stride + x] < 128;
    }
  }
  // Debian's libapriltag does not export image_u8_destroy; it is these two frees.
  std::free(image->buf);
  std::free(image);
  return bits;
}

struct AprilTagDetector::Impl {
  FamilyPtr family;
  apriltag_detector_t* detector = nullptr;
  int max_hamming = 1;
};

AprilTagDetector::AprilTagDetector(const std::string& family, const AprilTagOptions& options)
    : impl_(std::make_unique<Impl>()) {
  options.Check();
  gaitkit::Check(options.quad_decimate >= 1.0,
                 "apriltag detector: quad_decimate 'auto' must be resolved to a factor >= 1 first");
  impl_->family = MakeFamily(family);
  impl_->max_hamming = options.max_hamming;
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family.get(), options.max_hamming);
  impl_->detector->quad_decimate = static_cast<float>(options.quad_decimate);
  impl_->detector->quad_sigma = static_cast<float>(options.quad_sigma);
  impl_->detector->refine_edges = options.refine_edges;
  impl_->detector->nthreads = options.threads;
}

AprilTagDetector::~AprilTagDetector() {
  if (impl_ && impl_->detector) apriltag_detector_destroy(impl_->detector);
}

std::vector<AprilTagDetection> AprilTagDetector::Detect(const cv::Mat& gray) const {
  Check(gray.type() == CV_8UC1, "AprilTag detection needs an 8-bit grey image");
  cv::Mat continuous = gray.isContinuous() ? gray : gray.clone();
  image_u8_t image{continuous.cols, continuous.rows, static_cast<int32_t>(continuous.step[0]),
                   continuous.data};
  zarray_t* found = apriltag_detector_detect(impl_->detector, &image);
  std::vector<AprilTagDetection> detections;
  for (int i = 0; i < zarray_size(found); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found, i, &det);
    if (det->hamming > impl_->max_hamming) continue;
    AprilTagDetection out;
    out.id = det->id;
    out.hamming = det->hamming;
    out.decision_margin = det->decision_margin;
    // libapriltag puts pixel (0, 0)'s top-left corner at the origin; OpenCV its centre.
    for (int k = 0; k < 4; ++k) out.corners_px[k] = {det->p[k][0] - 0.5, det->p[k][1] - 0.5};
    detections.push_back(out);
  }
  apriltag_detections_destroy(found);
  return detections;
}

}  // namespace gaitkit
