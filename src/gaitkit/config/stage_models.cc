#include "gaitkit/config/stage_models.h"

#include <cmath>

#include "gaitkit/fit/planar_leg_model.h"

namespace gaitkit {
namespace {

// The subject with one leg's fitted link lengths (mass properties follow the inertia model).
Subject FittedSubject(const Subject& subject, const LegFitResult& leg) {
  Subject fitted = subject;
  const std::vector<const SegmentSpec*> segments = LegSegments(subject);
  for (std::size_t s = 0; s < segments.size() && s < 3; ++s) {
    if (std::isfinite(leg.link_lengths_m[s]) && leg.link_lengths_m[s] > 0) {
      fitted = WithLinkLength(fitted, segments[s]->name, leg.link_lengths_m[s]);
    }
  }
  return fitted;
}

}  // namespace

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

TrialEnergyModel TrialEnergyModelOf(const Subject& subject, const TrialFit& fit) {
  TrialEnergyModel model;
  for (const LegFitResult& leg : fit.legs) {
    const Subject fitted = FittedSubject(subject, leg);
    model.legs.push_back(BuildLegModel(fitted, fitted.chain));
  }
  model.cutoff_hz = subject.smoothing.cutoff_hz;
  model.polynomial_order = subject.smoothing.polynomial_order;
  model.cost_coefficient_j_per_n = subject.cost_coefficient_j_per_n;
  model.weight_n = subject.WeightN();
  model.mass_kg = subject.mass_kg;
  for (const SegmentSpec* s : LegSegments(subject)) model.segment_names.push_back(s->name);
  return model;
}

}  // namespace gaitkit
