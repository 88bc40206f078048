#pragma once

// The scene's occluder (SceneOccluder) as a shape, drawn after the subject so it hides the
// legs passing behind it; the truth's visible fractions then count it like any other cover.

#include <vector>

#include "gaitkit/synth/shape.h"
#include "gaitkit/synth/synth_scene.h"

namespace gaitkit {

// Nothing when the scene has no occluder (width 0).
std::vector<Shape> OccluderShapes(const SceneOccluder& occluder, double t);

}  // namespace gaitkit
