#pragma once
/// The kitchen: static axis-aligned boxes in the map frame, some of them work surfaces.
/// Loaded from YAML (docs/formats.md, data/kitchens/iai_kitchen.yaml).
#include <string>
#include <vector>

#include "cutpour/geometry/aabb.hpp"

namespace cutpour {

struct KitchenBody {
  std::string name;
  AABB box;              ///< map frame, metres
  bool surface = false;  ///< a work surface objects are placed on (the floor is not one)
};

/// A work surface: the top face of a surface body.
struct Surface {
  std::string name;
  double top = 0.0;  ///< height of the top face in map (m)
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;

  bool covers(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

/// A named viewpoint for pictures (`cutpour render --camera NAME`): a pinhole camera at `eye`
/// looking at `target`, image up along map z.
struct KitchenCamera {
  std::string name;
  Vec3 eye = Vec3::Zero(), target = Vec3::UnitX();  ///< map frame, metres
  double fov_deg = 60.0;                            ///< horizontal field of view
};

struct Kitchen {
  std::string name;
  std::vector<KitchenBody> bodies;
  std::vector<KitchenCamera> cameras;  ///< optional; names unique, not "default" or "head"

  /// @throws InputError "source:line: message" naming the offending value.
  static Kitchen from_yaml_string(const std::string& text, const std::string& source = "<kitchen>");
  static Kitchen from_yaml_file(const std::string& path);

  std::vector<Surface> surfaces() const;
};

/// data/kitchens/iai_kitchen.yaml in the data directory.
std::string default_kitchen_path();

}  // namespace cutpour
