#include "gaitkit/io/point_mapping.h"

#include "gaitkit/util/error.h"
#include "gaitkit/util/yaml_reader.h"

namespace gaitkit {
namespace {

PointMapping Parse(const YamlReader& root, const Subject& subject) {
  PointMapping m;
  m.source = root.Source();
  if (!root.IsMap()) root.Fail("expected a map of mapping keys (format, fps, markers, ...)");
  root.CheckKeys(
      {"format", "fps", "likelihood_min", "individual", "camera", "y_origin", "markers"});
  for (const std::string& key : root.Keys()) m.keys_given.emplace_back(key, root[key].Where());
  if (auto f = root.Optional("format")) {
    const std::string text = f->String();
    if (text == "deeplabcut") {
      m.format = PointFormat::kDeepLabCut;
    } else if (text == "dltdv") {
      m.format = PointFormat::kDltdv;
    } else if (text == "gaitkit") {
      m.format = PointFormat::kGaitkit;
    } else {
      f->Fail("expected deeplabcut, dltdv or gaitkit, got '" + text + "'");
    }
  }
  if (auto f = root.Optional("fps")) m.fps = f->PositiveNumber("a frame rate in frames/s > 0");
  if (auto l = root.Optional("likelihood_min")) {
    const double value = l->Number("a likelihood cutoff in [0, 1]");
    if (value < 0 || value > 1) {
      l->Fail("expected a likelihood cutoff in [0, 1], got " + std::to_string(value));
    }
    m.likelihood_min = value;
  }
  if (auto i = root.Optional("individual")) {
    m.individual = i->String();
    if (m.individual->empty()) i->Fail("expected the name of a DeepLabCut individual");
  }
  if (auto c = root.Optional("camera")) {
    m.camera = c->Integer("a DLTdv camera number >= 1");
    if (*m.camera < 1)
      c->Fail("expected a DLTdv camera number >= 1, got " + std::to_string(*m.camera));
  }
  if (auto y = root.Optional("y_origin")) {
    const std::string text = y->String();
    if (text == "top") {
      m.y_origin = DltdvYOrigin::kTop;
    } else if (text == "bottom") {
      m.y_origin = DltdvYOrigin::kBottom;
    } else {
      y->Fail("expected top (DLTdv8) or bottom (DLTdv 5-7, Argus), got '" + text + "'");
    }
  }
  if (auto markers = root.Optional("markers")) {
    if (!markers->IsMap()) {
      markers->Fail("expected a map of <subject marker>: <bodypart name | point number>");
    }
    std::string known;
    for (const MarkerSpec& spec : subject.markers) known += (known.empty() ? "" : ", ") + spec.name;
    for (const std::string& name : markers->Keys()) {
      const YamlReader entry = (*markers)[name];
      bool found = false;
      for (const MarkerSpec& spec : subject.markers) found = found || spec.name == name;
      if (!found) {
        entry.Fail("'" + name + "' is not a marker of the subject file " + subject.file +
                   "; its markers are: " + known);
      }
      const std::string column = entry.String();
      if (column.empty()) entry.Fail("expected a bodypart name or a point number");
      for (const PointMappingEntry& other : m.markers) {
        if (other.column == column) {
          entry.Fail("'" + column + "' is already mapped to " + other.marker + " (" + other.where +
                     "); one column can be one marker only");
        }
      }
      m.markers.push_back({name, column, entry.Where()});
    }
    if (m.markers.empty()) markers->Fail("expected at least one marker");
  }
  return m;
}

}  // namespace

PointMapping ReadPointMapping(const std::filesystem::path& path, const Subject& subject) {
  return Parse(YamlReader::LoadFile(path), subject);
}

PointMapping ParsePointMapping(const std::string& yaml_text, const std::string& source,
                               const Subject& subject) {
  return Parse(YamlReader::LoadString(yaml_text, source), subject);
}

}  // namespace gaitkit
