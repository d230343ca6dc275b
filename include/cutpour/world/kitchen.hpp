#pragma once
/// The kitchen: static axis-aligned boxes in the map frame, some of them work surfaces.
/// Loaded from YAML (docs/formats.md, data/kitchens/iai_kitchen.yaml).
#include <string>
#include <vector>

#include "cutpour/geometry/aabb.hpp"

namespace cutpour {

struct KitchenBody {
  std::string name;
  std::string type;      ///< a knowledge type: counter-top (surfaces), floor, wall, furniture
  AABB box;              ///< map frame, metres
  bool surface = false;  ///< a work surface objects are placed on (the floor is not one)
  std::string where;     ///< "file:line" of the entry, for later error messages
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

/// The physics of the world: Bullet's settings and the geometric tolerances of the world's
/// queries; a kitchen file may set any of them under `physics:` (docs/formats.md). The defaults
/// here are the values cutpour is measured with.
struct PhysicsParams {
  double time_step = 1.0 / 240.0;  ///< fixed internal step (s)
  int solver_iterations = 20;
  double gravity = 9.81;             ///< m/s^2, along -z
  double friction = 0.8;             ///< every body
  double rolling_friction = 0.001;   ///< objects
  double spinning_friction = 0.001;  ///< objects
  double linear_damping = 0.05;      ///< objects
  double angular_damping = 0.1;      ///< objects
  double shape_margin = 0.001;       ///< m, Bullet's collision margin (its 0.04 is a knife)
  double touching = 0.0005;          ///< m: bodies this close touch (the contact journal)
  double support_tolerance = 0.01;   ///< m between a bottom and the top it rests on
  double overlap_tolerance = 0.001;  ///< m of penetration tolerated at spawn
  /// m between the liquid's particles: 0.007 puts 720 in a cup filled to 60 %, fine enough for
  /// the onset within 10 degrees of an ideal liquid's (0.0094: 300, 11 to 12 off; docs/fluid.md)
  double liquid_spacing = 0.007;
  double liquid_step = 1.0 / 60;  ///< s between the liquid's steps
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
  PhysicsParams physics;
  std::vector<KitchenCamera> cameras;  ///< optional; names unique, not "default" or "head"

  /// @throws InputError "source:line: message" naming the offending value.
  static Kitchen from_yaml_string(const std::string& text, const std::string& source = "<kitchen>");
  static Kitchen from_yaml_file(const std::string& path);

  std::vector<Surface> surfaces() const;
  /// The floor: the bodies whose top is at z = 0. `on_floor`: (x, y) lies on one of them;
  /// `floor_bounds`: the box around them all (empty, min > max, without a floor).
  bool on_floor(double x, double y) const;
  AABB floor_bounds() const;
};

/// data/kitchens/iai_kitchen.yaml in the data directory.
std::string default_kitchen_path();

}  // namespace cutpour
