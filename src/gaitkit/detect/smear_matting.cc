#include "gaitkit/detect/smear_matting.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "gaitkit/util/error.h"

namespace gaitkit {

std::vector<Smear> DetectSmears(const cv::Mat& bgr, const cv::Vec3d& marker_bgr, cv::Rect roi,
                                const SmearOptions& options) {
  Check(bgr.type() == CV_8UC3, "smear detector: expected an 8-bit, 3-channel BGR image");
  std::vector<Smear> smears;
  const cv::Rect frame(0, 0, bgr.cols, bgr.rows);
  if (roi.empty()) roi = frame;
  roi &= frame;
  if (roi.empty()) return smears;
  // The median box, and the view grown by half of it so that the roi's edge pixels have a
  // whole box around them.
  int box = static_cast<int>(std::ceil(3 * options.dot_diameter_px));
  box = std::max(7, box | 1);
  const int half = box / 2;
  const cv::Rect grown =
      cv::Rect(roi.x - half, roi.y - half, roi.width + 2 * half, roi.height + 2 * half) & frame;
  cv::Mat background;
  cv::medianBlur(bgr(grown), background, box);
  const int ox = roi.x - grown.x, oy = roi.y - grown.y;

  cv::Mat1f alpha(roi.size(), 0.0f), off(roi.size(), 0.0f);
  cv::Mat1b mask(roi.size(), 0);
  for (int y = 0; y < roi.height; ++y) {
    const cv::Vec3b* c = bgr.ptr<cv::Vec3b>(roi.y + y) + roi.x;
    const cv::Vec3b* b = background.ptr<cv::Vec3b>(oy + y) + ox;
    for (int x = 0; x < roi.width; ++x) {
      const cv::Vec3d e = marker_bgr - cv::Vec3d(b[x][0], b[x][1], b[x][2]);
      const double e2 = e.dot(e);
      if (e2 < options.min_contrast * options.min_contrast) continue;
      const cv::Vec3d d(c[x][0] - b[x][0], c[x][1] - b[x][1], c[x][2] - b[x][2]);
      const double a = d.dot(e) / e2;
      if (a < options.min_alpha) continue;
      const cv::Vec3d rest = d - a * e;
      const double o = std::sqrt(rest.dot(rest) / e2);
      if (o > options.max_off_axis) continue;
      alpha(y, x) = static_cast<float>(std::min(a, 1.0));
      off(y, x) = static_cast<float>(o);
      mask(y, x) = 255;
    }
  }
  cv::Mat labels;
  const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
  struct Sums {
    double w = 0, x = 0, y = 0, xx = 0, yy = 0, xy = 0, off = 0;
    int pixels = 0;
  };
  std::vector<Sums> sums(n);
  for (int y = 0; y < roi.height; ++y) {
    for (int x = 0; x < roi.width; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0) continue;
      const double w = alpha(y, x);
      Sums& s = sums[l];
      s.w += w, s.x += w * x, s.y += w * y;
      s.xx += w * x * x, s.yy += w * y * y, s.xy += w * x * y;
      s.off += off(y, x);
      ++s.pixels;
    }
  }
  for (int l = 1; l < n; ++l) {
    const Sums& s = sums[l];
    if (s.w <= 0) continue;
    Smear m;
    const double cx = s.x / s.w, cy = s.y / s.w;
    m.centre_px = Eigen::Vector2d(roi.x + cx, roi.y + cy);
    m.alpha_mass_px = s.w;
    m.pixels = s.pixels;
    m.off_axis = s.off / s.pixels;
    Eigen::Matrix2d cov;
    cov << s.xx / s.w - cx * cx, s.xy / s.w - cx * cy, s.xy / s.w - cx * cy, s.yy / s.w - cy * cy;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    m.minor_sd_px = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
    m.major_sd_px = std::sqrt(std::max(0.0, eig.eigenvalues()(1)));
    m.axis = eig.eigenvectors().col(1).normalized();
    smears.push_back(m);
  }
  std::sort(smears.begin(), smears.end(),
            [](const Smear& a, const Smear& b) { return a.alpha_mass_px > b.alpha_mass_px; });
  return smears;
}

}  // namespace gaitkit
