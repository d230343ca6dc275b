#pragma once
/// Scene files: where the robot and the objects start (docs/formats.md, data/scenes/).
/// Parsing checks syntax, keys and number ranges; World::from_scene() checks types, names,
/// support and overlaps, and names the scene line in its errors too.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

/// A planar robot base pose in map: metres and radians.
struct BasePose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

struct SceneObject {
  std::string name, type;
  double x = 0.0, y = 0.0;
  std::optional<double> z;  ///< centre height; absent: placed on the surface below (x, y)
  double yaw = 0.0;
  std::optional<Quat> orientation;  ///< a full orientation instead of the yaw
  std::optional<Vec3> size;         ///< overrides the type's size
  std::string held_by;              ///< "left" or "right": in that hand, as it is placed
  /// A slotted object listed before it (a knife block) that it stands in, its tip on a slot's
  /// floor (World::from_scene chooses the slot); then x, y, z and the orientation are unused.
  std::string in;
  /// Fraction of a container's cavity filled with liquid; absent: the knowledge's default (a
  /// source's pour fill, else empty).
  std::optional<double> fill;
  std::string where;  ///< "file:line" of the entry, for later error messages
};

struct Scene {
  std::string source;
  std::optional<BasePose> base;
  std::string robot_where;      ///< "file:line" of the robot entry (its base when given), or ""
  std::optional<double> torso;  ///< torso_lift_joint position (m)
  std::map<std::string, double> joints;  ///< further joint positions (rad or m)
  std::vector<SceneObject> objects;

  /// @throws InputError "source:line: message" naming the offending value.
  static Scene from_yaml_string(const std::string& text, const std::string& source = "<scene>");
  static Scene from_yaml_file(const std::string& path);
  /// The scene as a scene file that from_yaml_string() reads back to the same values
  /// (numbers printed so that they read back exactly).
  std::string to_yaml() const;
};

}  // namespace cutpour
