#include "gaitkit/util/yaml_reader.h"

#include <charconv>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>

#include "gaitkit/util/error.h"
#include "gaitkit/util/input_limits.h"

namespace gaitkit {
namespace {

std::string Join(std::initializer_list<std::string_view> items) {
  std::string out;
  for (std::string_view item : items) {
    if (!out.empty()) out += ", ";
    out += item;
  }
  return out;
}

// std::from_chars accepts "nan" and "inf"; YAML spells them ".nan"/".inf". Both parse here
// and are then rejected as non-finite, which gives a clearer message than "not a number".
std::optional<double> ParseDouble(std::string text) {
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return std::nan("");
  if (text == ".inf" || text == "+.inf" || text == ".Inf") return INFINITY;
  if (text == "-.inf" || text == "-.Inf") return -INFINITY;
  double value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

// yaml-cpp keeps both entries of a key written twice and hands out the first, so a repeated
// `mass_g` would silently lose the second value. Every map of the document is walked once.
// Nesting is bounded too: a deep document would otherwise recurse without limit.
void CheckNoDuplicateKeys(const YAML::Node& node, const std::string& source,
                          const std::string& path, int depth) {
  if (depth > 64) {
    const YAML::Mark mark = node.Mark();
    throw Error(source + (mark.is_null() ? "" : ":" + std::to_string(mark.line + 1)) + ": " +
                (path.empty() ? "(top level)" : path) +
                ": nested more than 64 levels deep; expected a flat configuration");
  }
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
      const std::string key_path = path.empty() ? key : path + "." + key;
      if (!entry.first.IsScalar() || !seen.insert(key).second) {
        const YAML::Mark mark = entry.first.Mark();
        throw Error(source + (mark.is_null() ? "" : ":" + std::to_string(mark.line + 1)) + ": " +
                    (entry.first.IsScalar()
                         ? key_path + ": the key '" + key +
                               "' appears twice in the same map; expected each key once"
                         : (path.empty() ? std::string("(top level)") : path) +
                               ": expected plain text keys, got a list or map as a key"));
      }
      CheckNoDuplicateKeys(entry.second, source, key_path, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      CheckNoDuplicateKeys(node[i], source, path + "[" + std::to_string(i) + "]", depth + 1);
    }
  }
}

YAML::Node Checked(YAML::Node node, const std::string& source) {
  CheckNoDuplicateKeys(node, source, "", 0);
  return node;
}

}  // namespace

YamlReader::YamlReader(YAML::Node node, std::shared_ptr<const std::string> source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

YamlReader YamlReader::LoadFile(const std::filesystem::path& path) {
  auto source = std::make_shared<const std::string>(path.string());
  if (!std::filesystem::exists(path)) throw Error(path.string() + ": file not found");
  CheckFileSize(path, kMaxYamlFileBytes, "YAML file");
  try {
    return YamlReader(Checked(YAML::LoadFile(path.string()), path.string()), source, "");
  } catch (const YAML::Exception& e) {
    throw Error(path.string() + ":" + std::to_string(e.mark.line + 1) +
                ": not valid YAML: " + e.msg);
  }
}

YamlReader YamlReader::LoadString(const std::string& text, const std::string& source) {
  auto name = std::make_shared<const std::string>(source);
  Check(text.size() <= kMaxYamlFileBytes,
        source + ": " + std::to_string(text.size()) + " bytes is more than the " +
            std::to_string(kMaxYamlFileBytes >> 20) +
            " MiB a YAML file may have (a bound on the memory reading it takes)");
  try {
    return YamlReader(Checked(YAML::Load(text), source), name, "");
  } catch (const YAML::Exception& e) {
    throw Error(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

std::string YamlReader::Where() const {
  std::ostringstream out;
  out << *source_;
  const YAML::Mark mark = node_.Mark();
  if (!mark.is_null()) out << ":" << mark.line + 1;
  out << ": " << (path_.empty() ? "(top level)" : path_);
  return out.str();
}

void YamlReader::Fail(const std::string& what) const { throw Error(Where() + ": " + what); }

bool YamlReader::Has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

YamlReader YamlReader::operator[](std::string_view key) const {
  if (!node_.IsMap()) Fail("expected a map with the key '" + std::string(key) + "'");
  YAML::Node child = node_[std::string(key)];
  const std::string child_path = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  if (!child.IsDefined()) {
    throw Error(*source_ + ": " + child_path + ": missing required key '" + std::string(key) + "'");
  }
  return YamlReader(child, source_, child_path);
}

std::optional<YamlReader> YamlReader::Optional(std::string_view key) const {
  if (!Has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<YamlReader> YamlReader::Items() const {
  if (!node_.IsSequence()) Fail("expected a list");
  std::vector<YamlReader> items;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    items.push_back(YamlReader(node_[i], source_, path_ + "[" + std::to_string(i) + "]"));
  }
  return items;
}

std::vector<std::string> YamlReader::Keys() const {
  if (!node_.IsMap()) Fail("expected a map");
  std::vector<std::string> keys;
  for (const auto& entry : node_) keys.push_back(entry.first.as<std::string>());
  return keys;
}

void YamlReader::CheckKeys(std::initializer_list<std::string_view> allowed) const {
  for (const std::string& key : Keys()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || key == a;
    if (!known) {
      const std::string key_path = path_.empty() ? key : path_ + "." + key;
      const YAML::Mark mark = node_[key].Mark();
      throw Error(*source_ + (mark.is_null() ? "" : ":" + std::to_string(mark.line + 1)) + ": " +
                  key_path + ": unknown key '" + key + "'; expected one of: " + Join(allowed));
    }
  }
}

std::string YamlReader::Scalar(std::string_view expected) const {
  if (!node_.IsScalar()) Fail("expected " + std::string(expected));
  return node_.Scalar();
}

double YamlReader::Number(std::string_view expected) const {
  const std::string text = Scalar(expected);
  const std::optional<double> value = ParseDouble(text);
  if (!value) Fail("expected " + std::string(expected) + ", got '" + text + "'");
  if (!std::isfinite(*value)) {
    Fail("expected " + std::string(expected) + ", got the non-finite value '" + text + "'");
  }
  if (std::abs(*value) > kMaxConfigNumber) {
    Fail("expected " + std::string(expected) + " (no more than 1e12 in size), got '" + text + "'");
  }
  return *value;
}

double YamlReader::NumberIn(double lo, double hi, std::string_view expected) const {
  const double value = Number(expected);
  if (!(value >= lo && value <= hi)) {
    std::ostringstream range;
    range << " from " << lo << " to " << hi;
    Fail("expected " + std::string(expected) + range.str() + ", got " + Scalar(expected));
  }
  return value;
}

double YamlReader::PositiveNumber(std::string_view expected) const {
  const double value = Number(expected);
  if (!(value > 0)) Fail("expected " + std::string(expected) + ", got " + Scalar(expected));
  return value;
}

double YamlReader::NonNegativeNumber(std::string_view expected) const {
  const double value = Number(expected);
  if (value < 0) Fail("expected " + std::string(expected) + ", got " + Scalar(expected));
  return value;
}

int YamlReader::Integer(std::string_view expected) const {
  const std::string text = Scalar(expected);
  int value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    Fail("expected " + std::string(expected) + ", got '" + text + "'");
  }
  return value;
}

bool YamlReader::Bool() const {
  const std::string text = Scalar("true or false");
  if (text == "true" || text == "True" || text == "yes") return true;
  if (text == "false" || text == "False" || text == "no") return false;
  Fail("expected true or false, got '" + text + "'");
}

std::string YamlReader::String() const { return Scalar("a string"); }

std::vector<double> YamlReader::Numbers(std::size_t count, std::string_view expected) const {
  const std::vector<YamlReader> items = Items();
  if (items.size() != count) {
    Fail("expected a list of " + std::to_string(count) + " numbers (" + std::string(expected) +
         "), got " + std::to_string(items.size()));
  }
  std::vector<double> values;
  for (const YamlReader& item : items) values.push_back(item.Number(expected));
  return values;
}

}  // namespace gaitkit
