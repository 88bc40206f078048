#include "gaitkit/config/stage_models.h"

#include "gaitkit/fit/planar_leg_model.h"

namespace gaitkit {

std::vector<std::string> LinkNames(const Subject& subject) {
  std::vector<std::string> names;
  for (const SegmentSpec* s : LegSegments(subject)) names.push_back(s->name);
  const PlanarLegFrames frames = PlanarLegFrames::FromChain(subject.chain);
  for (int f : {frames.hip, frames.knee, frames.ankle}) {
    if (static_cast<int>(names.size()) < 3) names.push_back(subject.chain.FrameName(f) + "_link");
  }
  names.resize(3);
  return names;
}

TrialFitModel TrialFitModelOf(const Subject& subject) {
  TrialFitModel model;
  model.source = subject.file;
  model.chain = subject.chain;
  model.legs = subject.legs;
  model.markers = subject.markers;
  const std::vector<std::string> names = LinkNames(subject);
  for (int s = 0; s < 3; ++s) model.link_names[s] = names[s];
  return model;
}

TrackModel TrackModelOf(const Subject& subject) {
  TrackModel model;
  model.source = subject.file;
  model.markers = subject.markers;
  for (const MarkerSpec& m : subject.markers) {
    model.lateral_offset_m.push_back(MarkerLateralOffsetM(subject, m));
  }
  model.chain = subject.chain;
  model.apriltag = subject.apriltag;
  return model;
}

}  // namespace gaitkit
