#pragma once
/// Strict reading of YAML input files (knowledge, kitchens, scenes). Every error is an
/// InputError whose message starts with "source:line:" and names the offending key or value.
/// Private to cutpour (the `yaml` module, docs/concepts.md): not installed, linked PRIVATE by
/// the modules that parse YAML, so that yaml-cpp's types stay out of every public header.
#include <initializer_list>
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

class YamlInput {
 public:
  /// Parses `text`; `source` (a file name) prefixes every message.
  /// @throws InputError "source:line:col: malformed YAML: ..." on a syntax error.
  YamlInput(const std::string& text, std::string source);
  /// Reads the file at `path`. @throws InputError naming the path if it cannot be read.
  static YamlInput from_file(const std::string& path);

  const YAML::Node& root() const { return root_; }
  const std::string& source() const { return source_; }

  /// "source:line" of a node (1-based line).
  std::string where(const YAML::Node& node) const;
  /// Throws InputError "source:line: message".
  [[noreturn]] void fail(const YAML::Node& node, std::string_view message) const;

  /// The value of a required `key` of mapping `map`. @throws InputError at the mapping's line
  /// naming the key when it is missing.
  YAML::Node required(const YAML::Node& map, std::string_view key, std::string_view what) const;

  /// Requires a mapping whose keys are all in `allowed`, without duplicates.
  /// @throws InputError naming the unknown or duplicate key.
  void require_map(const YAML::Node& node, std::string_view what,
                   std::initializer_list<std::string_view> allowed) const;
  /// Requires a mapping (any keys, no duplicates).
  void require_map(const YAML::Node& node, std::string_view what) const;
  void require_sequence(const YAML::Node& node, std::string_view what) const;

  /// A scalar string. @throws InputError if missing, empty or not a scalar.
  std::string string(const YAML::Node& node, std::string_view what) const;
  /// A finite number within [lo, hi]. @throws InputError naming the value otherwise.
  double number(const YAML::Node& node, std::string_view what, double lo, double hi) const;
  /// A whole number within [lo, hi]. @throws InputError naming the value otherwise.
  double whole_number(const YAML::Node& node, std::string_view what, double lo, double hi) const;
  bool boolean(const YAML::Node& node, std::string_view what) const;
  /// A sequence of exactly `n` numbers, each within [lo, hi].
  Eigen::VectorXd numbers(const YAML::Node& node, std::string_view what, int n, double lo,
                          double hi) const;
  Vec3 vec3(const YAML::Node& node, std::string_view what, double lo, double hi) const;

 private:
  YAML::Node root_;
  std::string source_;
};

}  // namespace cutpour
