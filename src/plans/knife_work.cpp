// The knife's work on a World, behind the robot interface: the blade passes through the piece
// it cuts, and a stroke that reaches through it splits it at the blade's plane.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/plans/simulated_robot.hpp"

namespace cutpour {
namespace {

/// Where the blade's edge is, measured in the food piece it is in.
struct Edge {
  std::string piece;            ///< the food piece the blade's plane crosses, "" if none
  double edge_over_bottom = 0;  ///< m, the highest point of the edge across the piece
  double uncovered = 0;         ///< m of the piece's width the edge does not span
  Vec3 point = Vec3::Zero(), normal = Vec3::UnitX();  ///< the blade's plane (map)
};

/// The blade of `knife` against the pieces of `food` (the food and the slices cut from it).
Edge measure_edge(const World& w, const std::string& knife, const std::string& food) {
  const EdgeSpec& edge = *w.knowledge().type(w.object(knife).type).manipulation.edge;
  const Pose map_T_edge = w.object_pose(knife) * edge.pose();
  Edge s;
  s.point = map_T_edge.translation();
  s.normal = map_T_edge.linear().col(1);  // across the blade
  for (const ObjectState& o : w.objects()) {
    if (o.name != food && !o.name.starts_with(food + "-slice-")) continue;
    const Pose food_T_map = cut_pose(o, s.normal).inverse();
    const Vec3 size = cut_size(o, s.normal);
    const Vec3 a = food_T_map * map_T_edge * Vec3(-edge.length / 2, 0, 0);
    const Vec3 b = food_T_map * map_T_edge * Vec3(edge.length / 2, 0, 0);
    const Vec3 mid = (a + b) / 2;
    // Where the blade's plane crosses the piece's axis: its middle, above a piece that lies
    // tilted (a half on its back), is off to one side of the piece's x.
    const Pose view = cut_pose(o, s.normal);
    const double across =
        cuts_square_to_z(o, s.normal)
            ? s.normal.dot(s.point - view.translation()) / s.normal.dot(view.linear().col(0))
            : mid.x();
    if (std::abs(across) >= size.x() / 2) continue;  // the blade is not in this piece
    // The edge's part within the piece's width (|y| <= width / 2), and its highest point.
    const double half = size.y() / 2, dy = b.y() - a.y();
    const double lo = std::min(a.y(), b.y()), hi = std::max(a.y(), b.y());
    s.uncovered = std::max(0.0, lo + half) + std::max(0.0, half - hi);
    auto z_at = [&](double y) {
      return std::abs(dy) < 1e-9 ? a.z() : a.z() + (y - a.y()) / dy * (b.z() - a.z());
    };
    const double y0 = std::clamp(-half, lo, hi), y1 = std::clamp(half, lo, hi);
    s.edge_over_bottom = std::max(z_at(y0), z_at(y1)) + size.z() / 2;
    if (cuts_square_to_z(o, s.normal)) {
      // A half on its back lies tilted on its dome: the edge over its lowest point, upright,
      // or over the top of the board it rests on (into which it sinks by the contact's depth).
      double lowest = INFINITY;
      for (const Vec3& p : o.piece->hull()) lowest = std::min(lowest, (o.pose * p).z());
      if (w.has_object(o.supported_by))
        lowest = std::max(lowest, top_of(w.object(o.supported_by)));
      const auto up_at = [&](double y) {
        const double t = std::abs(dy) < 1e-9 ? 0 : (y - a.y()) / dy;
        return (view * (a + t * (b - a))).z();
      };
      s.edge_over_bottom = std::max(up_at(y0), up_at(y1)) - lowest;
    }
    s.piece = o.name;
    return s;
  }
  return s;
}

/// The name of the next slice cut from `food`.
std::string next_slice_name(const World& w, const std::string& food) {
  for (int k = 1;; ++k)
    if (std::string name = fmt::format("{}-slice-{}", food, k); !w.has_object(name)) return name;
}

}  // namespace

void begin_stroke_in(World& w, const std::string& knife, const std::string& food) {
  const Edge before = measure_edge(w, knife, food);
  // The blade passes through the piece it cuts (the food is not deformed); it touches the
  // slices already cut and everything else.
  w.set_contacts_enabled(knife, before.piece.empty() ? food : before.piece, false);
}

StrokeResult end_stroke_in(World& w, Arm arm, const std::string& knife, const std::string& food,
                           Arm holder, double cut_through) {
  const Edge s = measure_edge(w, knife, food);
  StrokeResult r{s.piece,     s.edge_over_bottom,
                 s.uncovered, w.has_object(knife) && w.object(knife).held_by == arm,
                 false,       ""};
  // A piece that has turned (a slice rolled over) is not cut across its length: no slice.
  const bool across =
      !s.piece.empty() && cuts_across(cut_pose(w.object(s.piece), s.normal), s.normal);
  r.through = r.knife_in_hand && across && s.uncovered < 1e-3 && s.edge_over_bottom <= cut_through;
  if (!r.through) return r;
  // The slice is the part away from the hand that holds the food.
  const Vec3 hold = w.link_pose(w.model().config().arm(holder).tool_frame).translation();
  const Vec3 away = s.normal.dot(s.point - hold) >= 0 ? s.normal : Vec3(-s.normal);
  r.slice = next_slice_name(w, food);
  try {
    w.split_object(s.piece, s.point, away, r.slice);
  } catch (const InputError&) {  // through a piece's very edge (a part under 1 mm): no slice
    r.through = false;
    r.slice.clear();
  }
  return r;
}

void end_strokes_in(World& w, const std::string& knife, const std::string& food) {
  for (const ObjectState& o : w.objects())
    if (o.name == food || o.name.starts_with(food + "-slice-"))
      w.set_contacts_enabled(knife, o.name, true);
}

}  // namespace cutpour
