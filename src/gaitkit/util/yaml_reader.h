#pragma once

// A strict reader over yaml-cpp. Every value it hands out carries where it came from (file,
// key path and line), so an error can say exactly what is wrong: the file, the field and the
// value expected. Unknown keys are errors too, because a misspelt option that is silently
// ignored gives numbers nobody asked for.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaitkit {

inline constexpr double kMaxConfigNumber = 1e12;

class YamlReader {
 public:
  // Throws Error naming the file when it is missing or is not valid YAML.
  static YamlReader LoadFile(const std::filesystem::path& path);
  // `source` names the text in messages (a file name or "<scene>").
  static YamlReader LoadString(const std::string& text, const std::string& source);

  // "file.yaml:12: chain.rows[2].a_mm".
  std::string Where() const;
  const std::string& Source() const { return *source_; }
  const std::string& Path() const { return path_; }

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool Has(std::string_view key) const;
  // The value at `key`; throws when the key is missing.
  YamlReader operator[](std::string_view key) const;
  std::optional<YamlReader> Optional(std::string_view key) const;
  // The items of a sequence; throws when the node is not a sequence.
  std::vector<YamlReader> Items() const;
  // The keys of a map, in file order.
  std::vector<std::string> Keys() const;
  // Throws naming the first key that is not in `allowed`, and lists the allowed ones.
  void CheckKeys(std::initializer_list<std::string_view> allowed) const;

  // Scalars. `expected` describes the value for the message ("a length in mm"). Every
  // number must be finite and within ±kMaxConfigNumber: no quantity in a configuration file
  // comes near it, and past it products and casts overflow.
  double Number(std::string_view expected = "a finite number") const;
  double PositiveNumber(std::string_view expected = "a positive number") const;
  double NonNegativeNumber(std::string_view expected = "a number >= 0") const;
  // A number in [lo, hi]: the physical range of a quantity, so that 1e300 is refused where
  // it would overflow a cast or print a nonsense result.
  double NumberIn(double lo, double hi, std::string_view expected) const;
  int Integer(std::string_view expected = "an integer") const;
  bool Bool() const;
  std::string String() const;
  std::vector<double> Numbers(std::size_t count, std::string_view expected) const;

  // Throws Error("<where>: <what>").
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  YamlReader(YAML::Node node, std::shared_ptr<const std::string> source, std::string path);
  std::string Scalar(std::string_view expected) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> source_;
  std::string path_;
};

}  // namespace gaitkit
