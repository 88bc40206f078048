#pragma once

// Three frames of overlay.mp4 for the report, at moments of the first whole stride: its
// touchdown, mid-stance and mid-swing, as JPEG images (base64) to embed in the page.

#include <string>
#include <vector>

#include "gaitkit/report/trial_folder.h"

namespace gaitkit {

struct OverlayStill {
  std::string label;  // "touchdown", "mid-stance", "mid-swing"
  std::string leg;
  double time_s = 0;
  int frame = 0;
  std::string jpeg_base64;
};

// Throws Error with the reason when there is no overlay, no whole stride or no such frame.
std::vector<OverlayStill> OverlayStills(const TrialFolder& trial);

std::string Base64(const std::string& bytes);

}  // namespace gaitkit
