#pragma once

// The subject file (pipelines/*.yaml, DESIGN.md §4): species, mass, the leg chain as DH rows,
// the segments' mass properties, the legs, the marker set and the reference gaits. Loading is
// strict: a malformed row, a NaN, a negative mass, a missing or an unknown key is an Error
// that names the file, the key and the value expected.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gaitkit/camera/apriltag_detector.h"
#include "gaitkit/dynamics/leg_model.h"
#include "gaitkit/fit/leg_fit.h"
#include "gaitkit/gait/contact_detection.h"
#include "gaitkit/gait/floor_line.h"
#include "gaitkit/gait/stride_plausibility.h"
#include "gaitkit/gait/gait_parameters.h"
#include "gaitkit/geometry/dh_chain.h"
#include "gaitkit/geometry/marker_set.h"

namespace gaitkit {

enum class InertiaModel { kTable, kDensity };

struct SegmentSpec {
  std::string name;
  int frame = 0;  // 0 = base (trunk)
  double length_m = 0;
  // Table model (source paper Table 9).
  double mass_kg = 0;
  double com_m = 0;                                         // from the proximal joint
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d::Zero();  // (axial, transverse, transverse)
  // Density model: a frustum with these radii.
  std::optional<double> radius_proximal_m, radius_distal_m;
};

struct GaitSpec {
  std::string name, source;
  GaitParameters parameters;
  std::optional<double> stated_velocity_m_s;  // as published, when it is
};

// How joint rates and accelerations are taken from the fitted angles for the energy model.
struct SmoothingSpec {
  std::string method = "savitzky_golay";
  double cutoff_hz = 12;  // the smoother's -3 dB frequency
  int polynomial_order = 3;
};

struct Subject {
  std::string file;
  std::string species;
  double mass_kg = 0;
  double gravity_m_s2 = 0;
  DhChain chain;
  InertiaModel inertia_model = InertiaModel::kTable;
  std::optional<double> density_kg_m3;
  std::vector<SegmentSpec> segments;
  std::vector<LegSpec> legs;
  std::vector<MarkerSpec> markers;
  std::vector<GaitSpec> gaits;
  double cost_coefficient_j_per_n = 0;  // eq. 9
  // Stage options (optional sections `detection`, `fit`, `gait_events`, `smoothing`; every
  // key optional, defaults as in the option structs).
  AprilTagOptions apriltag;
  LegFitOptions fit;
  ContactOptions contact;
  FloorLineOptions floor_line;  // gait_events' floor_* keys
  PlausibilityOptions plausibility;  // gait_events' stride_* keys
  SmoothingSpec smoothing;

  double WeightN() const { return mass_kg * gravity_m_s2; }
  const SegmentSpec& Segment(const std::string& name) const;
  const GaitSpec& Gait(const std::string& name) const;
};

Subject LoadSubject(const std::filesystem::path& path);

class YamlReader;
// The marker list of a subject file (or a scene's override), checked against the subject's
// legs and chain.
std::vector<MarkerSpec> ParseMarkerSet(const YamlReader& list, const Subject& subject);

// The subject with one leg segment's link length changed (a scene override or a fitted value);
// the segment's centre of mass keeps its fraction of the length.
Subject WithLinkLength(const Subject& subject, const std::string& segment_name, double length_m);
// `source` names the text in messages.
Subject ParseSubject(const std::string& yaml_text, const std::string& source);

// The dynamics model of one leg over `chain` (the subject's chain, or one with fitted link
// lengths). With the density model, each segment's mass, centre of mass and inertia follow
// from its link length in `chain`; with the table model they are the file's. The trunk
// (frame 0) is bodies[0].
LegModel BuildLegModel(const Subject& subject, const DhChain& chain);

// Mass properties of one segment under the subject's inertia model and the given length.
BodyInertia SegmentBody(const Subject& subject, const SegmentSpec& segment, double length_m);

// The leg segments (frame > 0) in chain order, proximal to distal: the order of the fit's
// link lengths (LegFitResult::link_lengths_m).
std::vector<const SegmentSpec*> LegSegments(const Subject& subject);

// The depth at which a marker's pixels meet the walking plane: its own lateral offset when
// the subject file gives one, else its leg's.
double MarkerLateralOffsetM(const Subject& subject, const MarkerSpec& marker);

// The default subject shipped with the source tree.
std::filesystem::path DefaultDoveSubjectPath();

}  // namespace gaitkit
