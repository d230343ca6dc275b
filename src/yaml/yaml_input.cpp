#include "cutpour/yaml/yaml_input.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/text_file.hpp"

namespace cutpour {

YamlInput::YamlInput(const std::string& text, std::string source) : source_(std::move(source)) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: malformed YAML: {}", source_, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
}

YamlInput YamlInput::from_file(const std::string& path) {
  return YamlInput(read_text_file(path), path);
}

std::string YamlInput::where(const YAML::Node& node) const {
  if (!node.IsDefined()) return source_;  // a missing key has no position of its own
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return source_;
  return fmt::format("{}:{}", source_, mark.line + 1);
}

void YamlInput::fail(const YAML::Node& node, std::string_view message) const {
  throw InputError(fmt::format("{}: {}", where(node), message));
}

YAML::Node YamlInput::required(const YAML::Node& map, std::string_view key,
                               std::string_view what) const {
  const YAML::Node value = map[std::string(key)];
  if (!value.IsDefined()) fail(map, fmt::format("{}: '{}' is missing", what, key));
  return value;
}

void YamlInput::require_map(const YAML::Node& node, std::string_view what) const {
  if (!node.IsDefined()) fail(node, fmt::format("{} is missing", what));
  if (!node.IsMap()) fail(node, fmt::format("{} must be a mapping", what));
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) fail(kv.first, fmt::format("{}: keys must be plain names", what));
    if (!seen.insert(kv.first.Scalar()).second)
      fail(kv.first, fmt::format("duplicate key '{}' in {}", kv.first.Scalar(), what));
  }
}

void YamlInput::require_map(const YAML::Node& node, std::string_view what,
                            std::initializer_list<std::string_view> allowed) const {
  require_map(node, what);
  for (const auto& kv : node) {
    bool known = false;
    for (std::string_view a : allowed) known = known || kv.first.Scalar() == a;
    if (!known) fail(kv.first, fmt::format("unknown key '{}' in {}", kv.first.Scalar(), what));
  }
}

void YamlInput::require_sequence(const YAML::Node& node, std::string_view what) const {
  if (!node.IsDefined()) fail(node, fmt::format("{} is missing", what));
  if (!node.IsSequence()) fail(node, fmt::format("{} must be a list", what));
}

std::string YamlInput::string(const YAML::Node& node, std::string_view what) const {
  if (!node.IsDefined() || node.IsNull()) fail(node, fmt::format("{} is missing", what));
  if (!node.IsScalar() || node.Scalar().empty())
    fail(node, fmt::format("{} must be a non-empty name", what));
  return node.Scalar();
}

double YamlInput::number(const YAML::Node& node, std::string_view what, double lo,
                         double hi) const {
  if (!node.IsDefined() || node.IsNull()) fail(node, fmt::format("{} is missing", what));
  if (!node.IsScalar()) fail(node, fmt::format("{} must be a number", what));
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v))
    fail(node, fmt::format("{} must be a number, not '{}'", what, node.Scalar()));
  if (!std::isfinite(v) || v < lo || v > hi)
    fail(node, fmt::format("{} = {} is out of range [{}, {}]", what, node.Scalar(), lo, hi));
  return v;
}

double YamlInput::whole_number(const YAML::Node& node, std::string_view what, double lo,
                               double hi) const {
  const double v = number(node, what, lo, hi);
  if (v != std::floor(v)) fail(node, fmt::format("{} must be a whole number, got {}", what, v));
  return v;
}

bool YamlInput::boolean(const YAML::Node& node, std::string_view what) const {
  bool v = false;
  if (!node.IsDefined() || !node.IsScalar() || !YAML::convert<bool>::decode(node, v))
    fail(node, fmt::format("{} must be true or false", what));
  return v;
}

Eigen::VectorXd YamlInput::numbers(const YAML::Node& node, std::string_view what, int n, double lo,
                                   double hi) const {
  if (!node.IsDefined() || !node.IsSequence() || static_cast<int>(node.size()) != n)
    fail(node, fmt::format("{} must be a list of {} numbers", what, n));
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = number(node[i], what, lo, hi);
  return v;
}

Vec3 YamlInput::vec3(const YAML::Node& node, std::string_view what, double lo, double hi) const {
  return numbers(node, what, 3, lo, hi);
}

}  // namespace cutpour
