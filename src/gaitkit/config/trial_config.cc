#include "gaitkit/config/trial_config.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "gaitkit/util/error.h"
#include "gaitkit/util/units.h"
#include "gaitkit/util/yaml_reader.h"

namespace gaitkit {
namespace fs = std::filesystem;

TrialConfig LoadTrialConfig(const fs::path& path) {
  Check(fs::is_regular_file(path), path.string() + ": trial file not found");
  const YamlReader root = YamlReader::LoadFile(path);
  if (!root.IsMap()) root.Fail("expected a map of trial keys (subject, video, treadmill, ...)");
  root.CheckKeys({"subject", "camera", "plane", "video", "markers", "mapping", "fps",
                  "treadmill", "incline_deg", "frames", "notes"});
  TrialConfig c;
  c.file = path;
  {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    c.text = text.str();
  }
  const fs::path dir = path.parent_path();
  auto file = [&](const char* key, fs::path* out) {
    if (!root.Has(key)) return;
    const YamlReader node = root[key];
    const std::string value = node.String();
    if (value.empty()) node.Fail("expected a file path, got an empty value");
    const fs::path resolved = fs::path(value).is_absolute() ? fs::path(value) : dir / value;
    if (!fs::is_regular_file(resolved)) {
      node.Fail("file '" + value + "' does not exist (looked for " + resolved.string() +
                "; paths are relative to the trial file)");
    }
    *out = resolved;
  };
  file("subject", &c.subject);
  file("camera", &c.camera);
  file("plane", &c.plane);
  file("video", &c.video);
  file("markers", &c.markers);
  file("mapping", &c.mapping);
  if (root.Has("video") && root.Has("markers"))
    root["markers"].Fail("give either video or markers, not both");
  if (auto fps = root.Optional("fps")) c.fps = fps->PositiveNumber("a frame rate in frames/s, > 0");
  if (auto t = root.Optional("treadmill")) {
    if (t->IsMap()) {
      t->CheckKeys({"belt_speed_mm_s"});
      c.treadmill.mode = TreadmillMode::kGiven;
      c.treadmill.given_belt_speed_m_s =
          (*t)["belt_speed_mm_s"].PositiveNumber("a belt speed in mm/s, a number > 0") * kMmToM;
    } else {
      const std::string mode = t->String();
      if (mode == "auto") {
        c.treadmill.mode = TreadmillMode::kAuto;
      } else if (mode == "none") {
        c.treadmill.mode = TreadmillMode::kNone;
      } else {
        t->Fail("expected auto, none or {belt_speed_mm_s: <number > 0>}, got '" + mode + "'");
      }
    }
  }
  if (auto inc = root.Optional("incline_deg")) {
    c.incline_deg = inc->Number("an incline in degrees, rising along travel");
    if (std::abs(*c.incline_deg) > 45) inc->Fail("expected an incline within ±45 degrees");
  }
  if (auto frames = root.Optional("frames")) {
    const std::vector<double> f = frames->Numbers(2, "[first, last] frame numbers, 0-based");
    if (f[0] != std::floor(f[0]) || f[1] != std::floor(f[1]) || f[0] < 0 || f[1] < f[0])
      frames->Fail("expected [first, last] whole frame numbers with 0 <= first <= last");
    c.first_frame = static_cast<int>(f[0]);
    c.last_frame = static_cast<int>(f[1]);
  }
  if (auto notes = root.Optional("notes")) c.notes = notes->String();
  return c;
}

}  // namespace gaitkit
