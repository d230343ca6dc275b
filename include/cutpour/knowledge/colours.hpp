#pragma once
/// Colour names for object designators, `(colour blue)`: an object has a colour name when the
/// name's reference colour is the nearest to the object's rgba (docs/designators.md).
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace cutpour {

struct NamedColour {
  std::string_view name;
  Eigen::Vector3d rgb;  ///< reference colour in [0, 1]
};

/// white, grey, black, red, orange, yellow, brown, beige, green, blue, purple, pink.
const std::vector<NamedColour>& named_colours();
/// The names of named_colours(), in order.
std::vector<std::string_view> colour_names();
/// The name whose reference colour is nearest `rgba` (alpha ignored; Euclidean in RGB).
std::string_view colour_name(const Eigen::Vector4d& rgba);

}  // namespace cutpour
