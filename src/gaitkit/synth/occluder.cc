#include "gaitkit/synth/occluder.h"

namespace gaitkit {

std::vector<Shape> OccluderShapes(const SceneOccluder& o, double t) {
  if (o.width_m <= 0) return {};
  const double x = o.x_m + o.speed_m_s * t, h = 0.5 * o.width_m;
  return {PolygonShape({{x - h, o.bottom_m, o.z_m},
                        {x + h, o.bottom_m, o.z_m},
                        {x + h, o.top_m, o.z_m},
                        {x - h, o.top_m, o.z_m}},
                       o.bgr)};
}

}  // namespace gaitkit
