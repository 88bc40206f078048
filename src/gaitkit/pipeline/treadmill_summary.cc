#include "gaitkit/pipeline/treadmill_summary.h"

#include <cmath>

#include "gaitkit/util/json_number.h"
#include "gaitkit/util/units.h"

namespace gaitkit {

const char* const kTreadmillGaitDefinitions =
    "; treadmill: every foot and hip path is first carried into the belt frame (moved forward "
    "by the belt's displacement since the first frame, along the belt's direction), so contact "
    "is the foot moving with the belt at its floor level; stride length = belt speed x stride "
    "time + the hip's forward drift over the stride; velocity is relative to the belt";
const char* const kTreadmillEnergyDefinitions =
    "; treadmill: the trunk's velocity (the hip path) is relative to the belt, the inertial "
    "frame of a steady belt, so the kinetic energy and work are those of walking overground at "
    "the belt-relative velocity";

nlohmann::json TreadmillJson(const TreadmillEstimate& e) {
  nlohmann::json j = {
      {"mode", e.mode},
      {"treadmill", e.treadmill},
      {"decision", e.decision},
      {"belt_speed_mm_s", e.treadmill ? NumberOrNull(e.belt_speed_m_s * kMToMm) : nullptr},
      {"measured_belt_speed_mm_s", NumberOrNull(e.measured_speed_m_s * kMToMm)},
      {"measured_belt_speed_sd_mm_s", NumberOrNull(e.measured_speed_sd_m_s * kMToMm)},
      {"measured_belt_speed_se_mm_s", NumberOrNull(e.measured_speed_se_m_s * kMToMm)},
      {"variation_percent", NumberOrNull(e.variation * 100)},
      {"window_min_mm_s", NumberOrNull(e.window_min_m_s * kMToMm)},
      {"window_max_mm_s", NumberOrNull(e.window_max_m_s * kMToMm)},
      {"stance_samples", e.stance_samples},
      {"belt_direction_deg",
       e.treadmill ? NumberOrNull(std::atan2(-e.direction.y(), -e.direction.x()) * kRadToDeg)
                   : nullptr},
      {"hip_speed_before_mm_s", NumberOrNull(e.hip_speed_m_s * kMToMm)},
      {"warnings", e.warnings},
      {"definitions",
       "treadmill detected when the feet's most common velocity (foot-frames within 50 mm/s of "
       "it) is backward and faster than 50 mm/s while the hip's mean speed is under half of it; "
       "measured belt speed: median of the stance feet's speed along the belt over the frames "
       "moving with it (a fifth of each run trimmed at either end), sd 1.4826 x MAD, se 1.2533 sd / sqrt(n); the speed used per frame is "
       "the running median over 1 s; variation: largest minus smallest median over 1 s "
       "windows / the median, warned past 3 %; belt_direction_deg: the belt's upper surface "
       "against the sagittal X axis (positive: rising forward)"}};
  return j;
}

}  // namespace gaitkit
