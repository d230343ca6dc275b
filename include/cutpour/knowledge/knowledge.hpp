#pragma once
/// What is known about object types: a type hierarchy (bread -> food -> thing) and, per type,
/// its size, collision shape, mass and colour. Loaded from YAML (docs/formats.md,
/// data/knowledge/objects.yaml). A Knowledge value never changes after loading; extended()
/// returns a new value with the types of another file added.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cutpour/enum_names.hpp"
#include "cutpour/geometry/container.hpp"
#include "cutpour/geometry/ellipsoid.hpp"
#include "cutpour/geometry/pose.hpp"
#include "cutpour/knowledge/manipulation.hpp"

namespace cutpour {

class YamlInput;  // the private YAML reader (src/yaml/)

/// How an object's collision body is built from its size (object frame at the box centre,
/// x = long side, z = up).
enum class ShapeKind {
  Box,        ///< a solid box of the size
  Cylinder,   ///< a solid cylinder along z, radius max(size x, size y) / 2
  Container,  ///< open at the top: a bottom and four walls of `wall_thickness` inside the size
  Slotted,    ///< a box with `slots` cut into its top (a knife block): shapes.hpp
  Ellipsoid   ///< a solid ellipsoid of diameters `size` (a round food), or a piece of one
};

inline constexpr auto kShapeNames = enum_names<ShapeKind::Ellipsoid>({
    {ShapeKind::Box, "box"},
    {ShapeKind::Cylinder, "cylinder"},
    {ShapeKind::Container, "container"},
    {ShapeKind::Slotted, "slotted"},
    {ShapeKind::Ellipsoid, "ellipsoid"},
});
static_assert(kShapeNames.complete());
inline std::string_view shape_name(ShapeKind value) {
  return kShapeNames.name(value);
}

/// A slot cut into the top of a slotted body: `width` across the body's x, `depth` down from its
/// top, running along y between end walls of the type's wall thickness.
struct Slot {
  double width = 0, depth = 0;
};

/// A container's handle: a solid box standing out of the wall on `side` (+x, -x, +y or -y of
/// the object frame), `size` = how far it stands out, how wide it is along the wall and how
/// tall, its centre `z` above the body's. A loop handle's bar is what the fingers close on; the
/// box is that bar and the bridges to the wall as one (docs/formats.md). Each handle is also a
/// grasp of its name: the fingers close across its thinner side, the hand coming toward the
/// wall.
struct Handle {
  std::string name = "handle";
  Vec3 side = Vec3::UnitY();  ///< the object-frame axis it stands out along (a unit +-x or +-y)
  Vec3 size = Vec3::Zero();   ///< out from the wall, along the wall, up (m)
  double z = 0;               ///< its centre above the body's centre (m)
};

struct ObjectType {
  std::string name;
  std::string parent;        ///< "" for a root type
  std::optional<Vec3> size;  ///< metres, x y z; types without a size are abstract
  ShapeKind shape = ShapeKind::Box;
  double wall_thickness = 0.005;  ///< metres: containers' walls, slotted bodies' end walls
  std::vector<Slot> slots;        ///< slotted bodies only, in order along x
  std::vector<Handle> handles;    ///< containers only
  Spout spout;                    ///< containers only: the notch a pour leaves by, if any
  double mass = 0.2;              ///< kg
  /// m: how far ahead of its contact a rolling body's weight bears (Bullet's rolling and
  /// spinning friction); the kitchen's physics when not given. A soft, wet food's flattened
  /// contact keeps it from rolling as a hard ball would.
  std::optional<double> rolling_friction;
  std::optional<Eigen::Vector4d> colour;  ///< rgba in [0, 1]
  /// Grasps, holding, cutting and pouring knowledge (inherited field by field from the parent).
  Manipulation manipulation;
  std::string defined_at;  ///< "file:line" of the type's entry
  /// The mass of an object of this type with `size`: the type's mass scaled by volume (its
  /// density), so that a resized object or a slice weighs its share.
  double mass_at(const Vec3& object_size) const {
    return size ? mass * object_size.prod() / size->prod() : mass;
  }
  /// The mass of a piece of an ellipsoid of this type: its share of the whole's by volume.
  double mass_at(const EllipsoidPiece& piece) const {
    return mass_at(piece.whole) * piece.volume() / EllipsoidPiece::of_whole(piece.whole).volume();
  }
};

class Knowledge {
 public:
  /// An empty knowledge base (no types).
  Knowledge() = default;

  /// @throws InputError "source:line: message" naming the offending value.
  static Knowledge from_yaml_string(const std::string& text,
                                    const std::string& source = "<knowledge>");
  /// @throws InputError naming the file if it cannot be read or is invalid.
  static Knowledge from_yaml_file(const std::string& path);
  /// This knowledge plus the types of another file; the new file may refer to types defined
  /// here as parents. @throws InputError for a type defined twice, an unknown parent or a cycle.
  Knowledge extended(const std::string& text, const std::string& source) const;
  Knowledge extended_from_file(const std::string& path) const;

  bool has(const std::string& type) const { return types_.count(type) > 0; }
  /// @throws InputError naming the type if unknown.
  const ObjectType& type(const std::string& name) const;
  /// Every type name, sorted.
  std::vector<std::string> type_names() const;
  /// The type and its ancestors, most specific first: bread, food, thing.
  /// @throws InputError if unknown.
  std::vector<std::string> lineage(const std::string& type) const;
  /// True when `type` is `ancestor` or below it. @throws InputError if either is unknown.
  bool is_a(const std::string& type, const std::string& ancestor) const;

 private:
  Knowledge extended_with(const YamlInput& in) const;

  std::map<std::string, ObjectType> types_;
};

/// data/knowledge/objects.yaml in the data directory.
std::string default_knowledge_path();

}  // namespace cutpour
