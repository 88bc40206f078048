#include "gaitkit/config/subject.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "gaitkit/dynamics/body_inertia.h"
#include "gaitkit/dynamics/metabolic.h"
#include "gaitkit/source_paths.h"
#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"
#include "gaitkit/util/yaml_reader.h"

namespace gaitkit {
namespace {

// Families libapriltag 3 can detect.
const std::set<std::string> kTagFamilies = {
    "tag36h11",       "tag25h9",          "tag16h5",          "tagCircle21h7",
    "tagCircle49h12", "tagStandard41h12", "tagStandard52h13", "tagCustom48h12"};

std::string Name(const YamlReader& node) {
  const std::string name = node["name"].String();
  if (name.empty()) node["name"].Fail("expected a non-empty name");
  return name;
}

void CheckUnique(const YamlReader& node, std::set<std::string>* seen, const std::string& name) {
  if (!seen->insert(name).second) node["name"].Fail("the name '" + name + "' is used twice");
}

DhRow ParseRow(const YamlReader& node) {
  node.CheckKeys({"name", "alpha_deg", "a_mm", "theta_deg", "theta_rad", "d_mm", "type", "min_deg",
                  "max_deg"});
  if (!node.IsMap()) node.Fail("expected a DH row {name, alpha_deg, a_mm, theta_*, d_mm, type}");
  DhRow row;
  row.name = Name(node);
  row.alpha_prev_rad = node["alpha_deg"].Number("alpha_{i-1} in degrees") * kDegToRad;
  row.a_prev_m = node["a_mm"].NonNegativeNumber("a_{i-1} in mm, >= 0 (Craig)") * kMmToM;
  row.d_m = node["d_mm"].Number("d_i in mm") * kMmToM;
  const bool has_deg = node.Has("theta_deg"), has_rad = node.Has("theta_rad");
  if (has_deg == has_rad) node.Fail("give exactly one of theta_deg or theta_rad (theta_i offset)");
  row.theta_offset_rad = has_deg ? node["theta_deg"].Number("theta_i in degrees") * kDegToRad
                                 : node["theta_rad"].Number("theta_i in radians");
  const std::string type = node["type"].String();
  if (type == "revolute") {
    row.type = JointType::kRevolute;
  } else if (type == "fixed") {
    row.type = JointType::kFixed;
  } else {
    node["type"].Fail("expected 'revolute' or 'fixed', got '" + type + "'");
  }
  const bool has_min = node.Has("min_deg"), has_max = node.Has("max_deg");
  if ((has_min || has_max) && row.type != JointType::kRevolute) {
    node.Fail("joint limits (min_deg/max_deg) apply to revolute rows only");
  }
  if (has_min != has_max) node.Fail("give both min_deg and max_deg, or neither");
  if (has_min) {
    row.min_rad = node["min_deg"].Number("the lower joint limit in degrees") * kDegToRad;
    row.max_rad = node["max_deg"].Number("the upper joint limit in degrees") * kDegToRad;
    if (!(row.min_rad < row.max_rad)) node["max_deg"].Fail("expected max_deg > min_deg");
  }
  return row;
}

DhChain ParseChain(const YamlReader& node) {
  std::vector<DhRow> rows;
  std::set<std::string> names = {"base"};
  for (const YamlReader& item : node.Items()) {
    rows.push_back(ParseRow(item));
    CheckUnique(item, &names, rows.back().name);
  }
  if (rows.empty()) node.Fail("expected at least one DH row");
  DhChain chain(std::move(rows));
  if (chain.NumJoints() == 0) node.Fail("expected at least one revolute row");
  return chain;
}

SegmentSpec ParseSegment(const YamlReader& node, const DhChain& chain, InertiaModel model) {
  node.CheckKeys({"name", "frame", "length_mm", "mass_g", "com_mm", "inertia_g_cm2", "radius_mm"});
  SegmentSpec s;
  s.name = Name(node);
  const std::string frame = node["frame"].String();
  s.frame = chain.FrameIndex(frame);
  if (s.frame < 0) node["frame"].Fail("no chain row is called '" + frame + "'");
  if (s.frame == 0) {
    s.length_m = node["length_mm"].PositiveNumber("the trunk length in mm, > 0") * kMmToM;
  } else {
    s.length_m = chain.LinkLength(s.frame);
    if (s.length_m <= 0) {
      node["frame"].Fail("frame '" + frame + "' has no link after it (a = 0), so no segment");
    }
    if (auto length = node.Optional("length_mm")) {
      const double given = length->PositiveNumber("a length in mm") * kMmToM;
      if (std::abs(given - s.length_m) > 1e-9) {
        length->Fail("expected the chain's link length from '" + frame + "', " +
                     std::to_string(s.length_m * kMToMm) + " mm");
      }
    }
  }
  const bool table = model == InertiaModel::kTable;
  if (table || node.Has("mass_g")) {
    s.mass_kg = node["mass_g"].PositiveNumber("a mass in g, > 0") * kGToKg;
    s.com_m = node["com_mm"].NonNegativeNumber("the centre of mass in mm from the proximal joint") *
              kMmToM;
    if (s.com_m > s.length_m) {
      node["com_mm"].Fail("expected a centre of mass within the segment (0 to " +
                          std::to_string(s.length_m * kMToMm) + " mm)");
    }
    const std::vector<double> i = node["inertia_g_cm2"].Numbers(
        3, "the inertia diagonal (axial, transverse, transverse) in g·cm², each >= 0");
    for (double v : i) {
      if (v < 0) node["inertia_g_cm2"].Fail("expected inertia values >= 0 g·cm²");
    }
    // Principal moments of a real body obey the triangle inequality.
    if (i[0] > i[1] + i[2] || i[1] > i[0] + i[2] || i[2] > i[0] + i[1]) {
      node["inertia_g_cm2"].Fail("expected physical principal moments (each <= sum of the others)");
    }
    s.inertia_kg_m2 = Eigen::Vector3d(i[0], i[1], i[2]) * kGCm2ToKgM2;
  }
  if (!table || node.Has("radius_mm")) {
    const std::vector<double> r =
        node["radius_mm"].Numbers(2, "proximal and distal radius in mm, each > 0");
    if (r[0] <= 0 || r[1] <= 0) node["radius_mm"].Fail("expected radii > 0 mm");
    s.radius_proximal_m = r[0] * kMmToM;
    s.radius_distal_m = r[1] * kMmToM;
  }
  return s;
}

MarkerSpec ParseMarker(const YamlReader& node, const Subject& subject) {
  node.CheckKeys(
      {"name", "leg", "joint", "offset_mm", "lateral_offset_mm", "size_mm", "color", "tag"});
  MarkerSpec m;
  m.name = Name(node);
  m.leg = node["leg"].String();
  const bool known_leg = std::any_of(subject.legs.begin(), subject.legs.end(),
                                     [&](const LegSpec& leg) { return leg.name == m.leg; });
  if (!known_leg) node["leg"].Fail("no leg is called '" + m.leg + "' (see legs:)");
  m.joint = node["joint"].String();
  m.frame = subject.chain.FrameIndex(m.joint);
  if (m.frame < 0) {
    std::string names;
    for (int f = 0; f < subject.chain.NumFrames(); ++f) names += " " + subject.chain.FrameName(f);
    node["joint"].Fail("the chain has no joint '" + m.joint + "'; expected one of:" + names);
  }
  if (auto offset = node.Optional("offset_mm")) {
    const std::vector<double> o =
        offset->Numbers(2, "the position in the joint's frame, along and across the segment, mm");
    m.offset_m = Eigen::Vector2d(o[0], o[1]) * kMmToM;
  }
  if (auto lateral = node.Optional("lateral_offset_mm")) {
    m.lateral_offset_m = lateral->Number("a depth from the calibrated plane in mm") * kMmToM;
  }
  m.size_m = node["size_mm"].PositiveNumber("the dot diameter or tag edge in mm, > 0") * kMmToM;
  if (node.Has("color") == node.Has("tag")) node.Fail("give exactly one of color or tag");
  if (auto c = node.Optional("color")) {
    c->CheckKeys({"hue", "hue_tol", "sat_min", "val_min"});
    ColorRule rule;
    rule.hue = (*c)["hue"].NonNegativeNumber("an OpenCV hue, 0 to 180");
    if (rule.hue >= 180) (*c)["hue"].Fail("expected an OpenCV hue, 0 to 180");
    rule.hue_tol = (*c)["hue_tol"].PositiveNumber("a hue tolerance, 0 to 90");
    if (rule.hue_tol > 90) (*c)["hue_tol"].Fail("expected a hue tolerance, 0 to 90");
    rule.sat_min = (*c)["sat_min"].NonNegativeNumber("a saturation, 0 to 255");
    rule.val_min = (*c)["val_min"].NonNegativeNumber("a value, 0 to 255");
    if (rule.sat_min > 255) (*c)["sat_min"].Fail("expected a saturation, 0 to 255");
    if (rule.val_min > 255) (*c)["val_min"].Fail("expected a value, 0 to 255");
    m.color = rule;
  }
  if (auto t = node.Optional("tag")) {
    t->CheckKeys({"family", "id"});
    TagRule rule;
    rule.family = (*t)["family"].String();
    if (!kTagFamilies.count(rule.family)) {
      (*t)["family"].Fail("unknown AprilTag family '" + rule.family +
                          "'; expected e.g. tag36h11 or tagStandard41h12");
    }
    rule.id = (*t)["id"].Integer("a tag id >= 0");
    if (rule.id < 0) (*t)["id"].Fail("expected a tag id >= 0");
    m.tag = rule;
  }
  return m;
}

GaitSpec ParseGait(const std::string& name, const YamlReader& node) {
  node.CheckKeys(
      {"stride_length_mm", "stride_frequency_hz", "duty_factor", "velocity_mm_s", "source"});
  GaitSpec g;
  g.name = name;
  g.parameters.stride_length_m =
      node["stride_length_mm"].PositiveNumber("a stride length in mm, > 0") * kMmToM;
  g.parameters.stride_frequency_hz =
      node["stride_frequency_hz"].PositiveNumber("a stride frequency in Hz, > 0");
  g.parameters.duty_factor = node["duty_factor"].PositiveNumber("a duty factor in (0, 1)");
  if (g.parameters.duty_factor >= 1) node["duty_factor"].Fail("expected a duty factor in (0, 1)");
  if (auto v = node.Optional("velocity_mm_s")) {
    g.stated_velocity_m_s = v->PositiveNumber("a velocity in mm/s, > 0") * kMmToM;
  }
  if (auto s = node.Optional("source")) g.source = s->String();
  return g;
}

}  // namespace

std::vector<MarkerSpec> ParseMarkerSet(const YamlReader& list, const Subject& subject) {
  std::vector<MarkerSpec> markers;
  std::set<std::string> names;
  for (const YamlReader& item : list.Items()) {
    markers.push_back(ParseMarker(item, subject));
    CheckUnique(item, &names, markers.back().name);
  }
  return markers;
}

Subject WithLinkLength(const Subject& subject, const std::string& segment_name, double length_m) {
  Check(length_m > 0 && std::isfinite(length_m),
        subject.file + ": link length of '" + segment_name + "' must be > 0 mm");
  const SegmentSpec& segment = subject.Segment(segment_name);
  Check(segment.frame > 0,
        subject.file + ": '" + segment_name + "' is not a leg segment, so it has no link length");
  std::vector<DhRow> rows = subject.chain.Rows();
  rows[segment.frame].a_prev_m = length_m;  // row `frame` leads from frame `frame` to the next
  Subject changed = subject;
  changed.chain = DhChain(rows);
  for (SegmentSpec& s : changed.segments) {
    if (s.name == segment_name) {
      s.com_m *= length_m / s.length_m;  // keep the centre of mass at the same fraction
      s.length_m = length_m;
    }
  }
  return changed;
}

const SegmentSpec& Subject::Segment(const std::string& name) const {
  for (const SegmentSpec& s : segments) {
    if (s.name == name) return s;
  }
  throw Error(file + ": segments: no segment is called '" + name + "'");
}

const GaitSpec& Subject::Gait(const std::string& name) const {
  for (const GaitSpec& g : gaits) {
    if (g.name == name) return g;
  }
  throw Error(file + ": gaits: no gait is called '" + name + "'");
}

namespace {

// The optional per-stage sections. Each value is range-checked here so the message names the
// key; the option structs' own Check() guards what the library receives.
void ParseStageOptions(const YamlReader& root, Subject* s) {
  if (auto detection = root.Optional("detection")) {
    detection->CheckKeys({"apriltag"});
    if (auto a = detection->Optional("apriltag")) {
      a->CheckKeys({"quad_decimate", "quad_sigma", "refine_edges", "threads", "max_hamming"});
      if (auto v = a->Optional("quad_decimate")) {
        const std::string expected = "a decimation factor >= 1 (1 = full resolution) or auto";
        // A list or map is not "auto": PositiveNumber below names what is expected.
        bool is_auto = false;
        try {
          is_auto = v->String() == "auto";
        } catch (const Error&) {
        }
        if (is_auto) {
          s->apriltag.quad_decimate = AprilTagOptions::kAutoDecimate;
        } else {
          s->apriltag.quad_decimate = v->PositiveNumber(expected);
          if (s->apriltag.quad_decimate < 1) v->Fail("expected " + expected);
        }
      }
      if (auto v = a->Optional("quad_sigma"))
        s->apriltag.quad_sigma = v->NonNegativeNumber("a blur sigma in px, >= 0");
      if (auto v = a->Optional("refine_edges")) s->apriltag.refine_edges = v->Bool();
      if (auto v = a->Optional("threads")) {
        s->apriltag.threads = v->Integer("a thread count >= 1");
        if (s->apriltag.threads < 1) v->Fail("expected a thread count >= 1");
      }
      if (auto v = a->Optional("max_hamming")) {
        s->apriltag.max_hamming = v->Integer("0-3 corrected bits");
        if (s->apriltag.max_hamming < 0 || s->apriltag.max_hamming > 3)
          v->Fail("expected 0-3 corrected bits");
      }
    }
  }
  if (auto fit = root.Optional("fit")) {
    fit->CheckKeys({"marker_sigma_mm", "huber_mm", "angle_jerk_sigma_rad_s3",
                    "hip_accel_sigma_m_s2", "segment_angle_sigma_deg"});
    if (auto v = fit->Optional("marker_sigma_mm"))
      s->fit.marker_sigma_m = v->PositiveNumber("a sigma in mm, > 0") * kMmToM;
    if (auto v = fit->Optional("huber_mm"))
      s->fit.huber_m = v->PositiveNumber("a loss scale in mm, > 0") * kMmToM;
    if (auto v = fit->Optional("angle_jerk_sigma_rad_s3"))
      s->fit.angle_jerk_sigma_rad_s3 = v->PositiveNumber("a jerk sigma in rad/s³, > 0");
    if (auto v = fit->Optional("hip_accel_sigma_m_s2"))
      s->fit.hip_accel_sigma_m_s2 = v->PositiveNumber("an acceleration sigma in m/s², > 0");
    if (auto v = fit->Optional("segment_angle_sigma_deg"))
      s->fit.segment_angle_sigma_rad = v->PositiveNumber("an angle sigma in deg, > 0") * kDegToRad;
  }
  if (auto g = root.Optional("gait_events")) {
    g->CheckKeys({"height_on_mm", "height_off_mm", "speed_on_mm_s", "speed_off_mm_s", "min_phase_s",
                  "floor_percentile", "refine_events", "refine_min_height_mm", "same_footprint_mm",
                  "speed_fraction_of_walk", "height_fraction_of_excursion",
                  "floor_still_speed_mm_s", "floor_still_fraction_of_walk", "floor_min_still_s",
                  "stride_outlier_mad", "stride_outlier_min_fraction", "stride_flag_fraction",
                  "stride_fall_hip_fraction", "stride_stop_speed_fraction",
                  "stride_hidden_stance_fraction"});
    ContactOptions& c = s->contact;
    if (auto v = g->Optional("height_on_mm"))
      c.height_on_m = v->PositiveNumber("a height in mm, > 0") * kMmToM;
    if (auto v = g->Optional("height_off_mm"))
      c.height_off_m = v->PositiveNumber("a height in mm, > 0") * kMmToM;
    if (auto v = g->Optional("speed_on_mm_s"))
      c.speed_on_m_s = v->PositiveNumber("a speed in mm/s, > 0") * kMmToM;
    if (auto v = g->Optional("speed_off_mm_s"))
      c.speed_off_m_s = v->PositiveNumber("a speed in mm/s, > 0") * kMmToM;
    if (auto v = g->Optional("min_phase_s"))
      c.min_phase_s = v->NumberIn(1e-6, 10, "a duration in s (a walking phase lasts < 10 s)");
    if (auto v = g->Optional("floor_percentile")) {
      c.floor_percentile = v->Number("a fraction in [0, 1)");
      if (c.floor_percentile < 0 || c.floor_percentile >= 1)
        v->Fail("expected a fraction in [0, 1)");
    }
    if (auto v = g->Optional("refine_events")) c.refine_events = v->Bool();
    if (auto v = g->Optional("refine_min_height_mm")) {
      c.refine_min_height_m = v->PositiveNumber("a height in mm, > 0") * kMmToM;
    }
    if (auto v = g->Optional("same_footprint_mm"))
      c.same_footprint_m = v->PositiveNumber("a distance in mm, > 0") * kMmToM;
    if (auto v = g->Optional("speed_fraction_of_walk")) {
      c.speed_fraction_of_walk = v->Number("a fraction of the walking speed, >= 0");
      if (c.speed_fraction_of_walk < 0) v->Fail("expected a fraction >= 0");
    }
    if (auto v = g->Optional("height_fraction_of_excursion")) {
      c.height_fraction_of_excursion = v->Number("a fraction of the foot's height excursion, >= 0");
      if (c.height_fraction_of_excursion < 0) v->Fail("expected a fraction >= 0");
    }
    FloorLineOptions& f = s->floor_line;
    if (auto v = g->Optional("floor_still_speed_mm_s"))
      f.still_speed_m_s = v->PositiveNumber("a speed in mm/s, > 0") * kMmToM;
    if (auto v = g->Optional("floor_still_fraction_of_walk")) {
      f.still_fraction_of_walk = v->Number("a fraction of the walking speed, >= 0");
      if (f.still_fraction_of_walk < 0) v->Fail("expected a fraction >= 0");
    }
    if (auto v = g->Optional("floor_min_still_s"))
      f.min_still_s = v->PositiveNumber("a duration in s, > 0");
    PlausibilityOptions& p = s->plausibility;
    if (auto v = g->Optional("stride_outlier_mad"))
      p.outlier_mad = v->NumberIn(0.5, 100, "a number of robust SDs");
    if (auto v = g->Optional("stride_outlier_min_fraction"))
      p.min_outlier_fraction = v->NumberIn(0, 1, "a fraction of the median");
    if (auto v = g->Optional("stride_flag_fraction"))
      p.flag_fraction = v->NumberIn(1e-4, 1, "a fraction of the median");
    if (auto v = g->Optional("stride_fall_hip_fraction"))
      p.fall_height_fraction = v->NumberIn(0, 1, "a fraction of the median hip height");
    if (auto v = g->Optional("stride_stop_speed_fraction"))
      p.stop_speed_fraction = v->NumberIn(0, 1, "a fraction of the walking speed");
    if (auto v = g->Optional("stride_hidden_stance_fraction"))
      p.hidden_stance_fraction = v->NumberIn(0.05, 10, "a fraction of the stride's stance");
    if (c.height_off_m < c.height_on_m)
      (*g)["height_off_mm"].Fail("expected >= height_on_mm (hysteresis)");
    if (c.speed_off_m_s < c.speed_on_m_s)
      (*g)["speed_off_mm_s"].Fail("expected >= speed_on_mm_s (hysteresis)");
  }
  if (auto sm = root.Optional("smoothing")) {
    sm->CheckKeys({"method", "cutoff_hz", "order"});
    if (auto v = sm->Optional("method")) {
      s->smoothing.method = v->String();
      if (s->smoothing.method != "savitzky_golay")
        v->Fail("expected 'savitzky_golay', got '" + s->smoothing.method + "'");
    }
    if (auto v = sm->Optional("cutoff_hz"))
      s->smoothing.cutoff_hz = v->PositiveNumber("a cutoff frequency in Hz, > 0");
    if (auto v = sm->Optional("order")) {
      s->smoothing.polynomial_order = v->Integer("a polynomial order 2-5");
      if (s->smoothing.polynomial_order < 2 || s->smoothing.polynomial_order > 5)
        v->Fail("expected a polynomial order 2-5 (accelerations need >= 2)");
    }
  }
}

}  // namespace

Subject ParseSubject(const std::string& yaml_text, const std::string& source) {
  const YamlReader root = YamlReader::LoadString(yaml_text, source);
  if (!root.IsMap()) root.Fail("expected a subject file (a map with species, mass_g, chain, ...)");
  root.CheckKeys({"species", "source", "mass_g", "gravity_m_s2", "chain", "inertia", "segments",
                  "legs", "markers", "gaits", "metabolic", "detection", "fit", "gait_events",
                  "smoothing"});
  Subject s;
  s.file = source;
  s.species = root["species"].String();
  s.mass_kg = root["mass_g"].PositiveNumber("the body mass in g, > 0") * kGToKg;
  s.gravity_m_s2 = kStandardGravityMS2;
  if (auto g = root.Optional("gravity_m_s2")) s.gravity_m_s2 = g->PositiveNumber("g in m/s², > 0");
  s.chain = ParseChain(root["chain"]);

  const YamlReader inertia = root["inertia"];
  inertia.CheckKeys({"model", "density_kg_m3"});
  const std::string model = inertia["model"].String();
  if (model == "table") {
    s.inertia_model = InertiaModel::kTable;
  } else if (model == "density") {
    s.inertia_model = InertiaModel::kDensity;
  } else {
    inertia["model"].Fail("expected 'table' (measured segments) or 'density', got '" + model + "'");
  }
  if (s.inertia_model == InertiaModel::kDensity || inertia.Has("density_kg_m3")) {
    s.density_kg_m3 = inertia["density_kg_m3"].PositiveNumber("a density in kg/m³, > 0");
  }

  std::set<std::string> names, frames_used;
  for (const YamlReader& item : root["segments"].Items()) {
    s.segments.push_back(ParseSegment(item, s.chain, s.inertia_model));
    CheckUnique(item, &names, s.segments.back().name);
    if (!frames_used.insert(item["frame"].String()).second) {
      item["frame"].Fail("two segments are fixed to the same frame");
    }
  }
  if (s.segments.empty()) root["segments"].Fail("expected at least one segment");
  // Every link of the leg carries a segment: a segment line deleted by mistake would drop its
  // mass and inertia from the energy without a word.
  for (int f = 1; f < s.chain.NumFrames(); ++f) {
    if (s.chain.LinkLength(f) <= 0 || frames_used.count(s.chain.FrameName(f))) continue;
    root["segments"].Fail("no segment on frame '" + s.chain.FrameName(f) + "' (the " +
                          std::to_string(s.chain.LinkLength(f) * kMToMm) +
                          " mm link after it); expected one segment per link of the chain");
  }

  names.clear();
  for (const YamlReader& item : root["legs"].Items()) {
    item.CheckKeys({"name", "lateral_offset_mm"});
    LegSpec leg{Name(item), item["lateral_offset_mm"].Number("a lateral offset in mm") * kMmToM};
    CheckUnique(item, &names, leg.name);
    s.legs.push_back(leg);
  }
  if (s.legs.empty()) root["legs"].Fail("expected at least one leg");

  s.markers = ParseMarkerSet(root["markers"], s);

  if (auto gaits = root.Optional("gaits")) {
    for (const std::string& name : gaits->Keys())
      s.gaits.push_back(ParseGait(name, (*gaits)[name]));
  }
  s.cost_coefficient_j_per_n = kQuailCostCoefficientJPerN;
  if (auto metabolic = root.Optional("metabolic")) {
    metabolic->CheckKeys({"cost_coefficient_j_per_n"});
    s.cost_coefficient_j_per_n =
        (*metabolic)["cost_coefficient_j_per_n"].NumberIn(
            1e-6, 10, "a cost coefficient in J/N (quail: 0.225)");
  }
  ParseStageOptions(root, &s);
  return s;
}

Subject LoadSubject(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path.string() + ": file not found");
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSubject(text.str(), path.string());
}

BodyInertia SegmentBody(const Subject& subject, const SegmentSpec& segment, double length_m) {
  if (subject.inertia_model == InertiaModel::kDensity) {
    assert(segment.radius_proximal_m && segment.radius_distal_m && subject.density_kg_m3);
    return FrustumBody(segment.name, length_m, *segment.radius_proximal_m, *segment.radius_distal_m,
                       *subject.density_kg_m3);
  }
  BodyInertia body;
  body.name = segment.name;
  body.mass_kg = segment.mass_kg;
  body.com_in_frame_m = Eigen::Vector3d(segment.com_m, 0, 0);
  body.inertia_com_kg_m2 = segment.inertia_kg_m2.asDiagonal();
  return body;
}

LegModel BuildLegModel(const Subject& subject, const DhChain& chain) {
  Check(chain.NumFrames() == subject.chain.NumFrames(),
        subject.file + ": the chain given has " + std::to_string(chain.NumFrames()) +
            " frames, the subject's has " + std::to_string(subject.chain.NumFrames()));
  LegModel model(chain);
  model.gravity_world_m_s2 = Eigen::Vector3d(0, -subject.gravity_m_s2, 0);
  for (const SegmentSpec& segment : subject.segments) {
    const double length = segment.frame == 0 ? segment.length_m : chain.LinkLength(segment.frame);
    model.bodies[segment.frame] = SegmentBody(subject, segment, length);
  }
  return model;
}

std::vector<const SegmentSpec*> LegSegments(const Subject& subject) {
  std::vector<const SegmentSpec*> out;
  for (const SegmentSpec& s : subject.segments) {
    if (s.frame > 0) out.push_back(&s);
  }
  std::sort(out.begin(), out.end(),
            [](const SegmentSpec* a, const SegmentSpec* b) { return a->frame < b->frame; });
  return out;
}

double MarkerLateralOffsetM(const Subject& subject, const MarkerSpec& marker) {
  if (marker.lateral_offset_m) return *marker.lateral_offset_m;
  for (const LegSpec& leg : subject.legs) {
    if (leg.name == marker.leg) return leg.lateral_offset_m;
  }
  return 0.0;
}

std::filesystem::path DefaultDoveSubjectPath() {
  return std::filesystem::path(GAITKIT_SOURCE_DIR) / "pipelines" / "dove.yaml";
}

}  // namespace gaitkit
