#include "cutpour/knowledge/colours.hpp"

namespace cutpour {

const std::vector<NamedColour>& named_colours() {
  static const std::vector<NamedColour> colours{
      {"white", {0.95, 0.95, 0.95}},  {"grey", {0.7, 0.7, 0.72}},    {"black", {0.08, 0.08, 0.08}},
      {"red", {0.8, 0.1, 0.1}},       {"orange", {0.95, 0.55, 0.1}}, {"yellow", {0.95, 0.9, 0.2}},
      {"brown", {0.7, 0.5, 0.3}},     {"beige", {0.9, 0.85, 0.7}},   {"green", {0.2, 0.6, 0.25}},
      {"blue", {0.2, 0.35, 0.8}},     {"purple", {0.5, 0.2, 0.6}},   {"pink", {0.95, 0.6, 0.7}}};
  return colours;
}

std::vector<std::string_view> colour_names() {
  std::vector<std::string_view> names;
  for (const NamedColour& c : named_colours()) names.push_back(c.name);
  return names;
}

std::string_view colour_name(const Eigen::Vector4d& rgba) {
  const Eigen::Vector3d rgb = rgba.head<3>();
  const NamedColour* best = &named_colours().front();
  for (const NamedColour& c : named_colours())
    if ((c.rgb - rgb).squaredNorm() < (best->rgb - rgb).squaredNorm()) best = &c;
  return best->name;
}

}  // namespace cutpour
