// Grounding cutting: which food, knife, arms, grasp, blade direction and cut planes.
#include <algorithm>
#include <array>
#include <initializer_list>
#include <string_view>

#include "cutpour/reasoning/choices.hpp"
#include "grounding.hpp"

namespace cutpour {

using namespace grounding;

namespace {

/// The tools that can cut `food`: the designator's, or the knowledge's tool types in order of
/// preference; a tool already in a hand comes first.
std::vector<ObjectState> cutting_tools(const Designator& d, const WorldView& w, const CutSpec& cut,
                                       std::string* why) {
  std::vector<ObjectState> tools;
  auto add = [&](const ObjectState& o) {
    if (!manipulation_of(w, o.type).edge) return;
    for (const auto& t : tools)
      if (t.name == o.name) return;
    tools.push_back(o);
  };
  if (auto given = d.find_designator("tool")) {
    for (const auto& o : ground(*given, w)) add(o);
    *why = fmt::format("given: {}", describe(*given));
  } else {
    for (const std::string& type : cut.tools)
      for (const auto& o : w.objects())
        if (w.knowledge().has(type) && w.knowledge().is_a(o.type, type)) add(o);
    *why = fmt::format("knowledge: cut with {}", fmt::join(cut.tools, ", then "));
  }
  std::stable_partition(tools.begin(), tools.end(),
                        [&](const ObjectState& t) { return t.held_by.has_value(); });
  return tools;
}

/// The arm that the thesis' slicing position names, `(grasp left-top)` or `(grasp right-top)`:
/// listing 5.1 puts the knife at +x of its object frame, which with its orientation assumption
/// (y away from the robot, z up) is the robot's right; right-top is the mirror.
std::optional<Arm> slice_position_arm(const Designator& d) {
  const std::optional<std::string_view> g = d.find_symbol("grasp");
  if (g == "left-top") return Arm::Right;
  if (g == "right-top") return Arm::Left;
  return std::nullopt;
}

/// How far inside the footprint (seen from above) of what the food rests on `p` lies, negative
/// beyond its edge; infinite when the food rests on no object (a counter top has room).
double inside_support(const WorldView& w, const ObjectState& food, const Vec3& p) {
  if (food.supported_by.empty() || !w.has_object(food.supported_by)) return INFINITY;
  return footprint_margin(w.object(food.supported_by), p);
}

/// Food that points at the robot (its length within 30 degrees of the robot's heading) has no
/// left or right end for the hands: its free end, where the slices are cut, is then the one
/// farther inside the board (by a millimetre at least) when the other lies within a slice of its
/// edge, so that the slices do not fall off it. The work frame turned half about z when that is the
/// other end.
Pose work_frame_for_slices(const Pose& map_T_work, const CutChoice& c, const WorldView& w,
                           const Pose& base, double thickness) {
  const Vec3 base_left = base.linear().col(1);
  if (std::abs(map_T_work.linear().col(1).dot(base_left)) >= 0.5) return map_T_work;
  const double s = side_sign(c.holder), half = c.work_size.y() / 2;
  const double free_end = inside_support(w, c.food, map_T_work * Vec3(0, -s * half, 0));
  const double held_end = inside_support(w, c.food, map_T_work * Vec3(0, s * half, 0));
  if (free_end >= thickness || free_end >= held_end - 1e-3) return map_T_work;
  return map_T_work * make_pose(Vec3::Zero(), Quat(Eigen::AngleAxisd(kPi, Vec3::UnitZ())));
}

bool cuts_in(const EdgeSpec& edge, const GraspSpec& g) {
  return edge.grasps.empty() ||
         std::find(edge.grasps.begin(), edge.grasps.end(), g.name) != edge.grasps.end();
}

/// Whether one of the grasps the knife cuts in can be made with it lying at `pose`.
bool cutting_grasp_at(const WorldView& w, ObjectState knife, const Pose& pose) {
  const Manipulation& m = manipulation_of(w, knife.type);
  knife.pose = pose;
  Why ignored;
  return std::any_of(m.grasps.begin(), m.grasps.end(), [&](const GraspSpec& g) {
    return cuts_in(*m.edge, g) && grasp_is_physical(w, knife, pose * g.pose(), g.name, ignored);
  });
}

constexpr double kEdgeStep = 0.05;      // m between the places tried along an edge
constexpr double kLayClearance = 0.03;  // m from every other object's footprint
constexpr size_t kMaxLayPlaces = 6;
constexpr double kOtherSide = 0.3;  // m of rank: a place on the food's left

/// An edge of a counter's top: a point on it at height z (its start), the direction into the
/// counter and the direction along it, and its length.
struct CounterEdge {
  Vec3 start, in, along;
  double length;
};
std::array<CounterEdge, 4> counter_edges(const Surface& s, double z) {
  const double dx = s.x_max - s.x_min, dy = s.y_max - s.y_min;
  return {CounterEdge{Vec3(s.x_min, s.y_min, z), Vec3::UnitX(), Vec3::UnitY(), dy},
          CounterEdge{Vec3(s.x_max, s.y_min, z), -Vec3::UnitX(), Vec3::UnitY(), dy},
          CounterEdge{Vec3(s.x_min, s.y_min, z), Vec3::UnitY(), Vec3::UnitX(), dx},
          CounterEdge{Vec3(s.x_min, s.y_max, z), -Vec3::UnitY(), Vec3::UnitX(), dx}};
}

/// Whether the space just beyond `on_edge` (out of the counter, below its top) is free of the
/// kitchen's bodies: where the robot can stand and a handle can hang over.
bool open_beyond(const WorldView& w, const Vec3& on_edge, const Vec3& in) {
  const Vec3 beyond = on_edge - 0.05 * in - Vec3(0, 0, 0.02);
  return std::none_of(w.kitchen().bodies.begin(), w.kitchen().bodies.end(),
                      [&](const KitchenBody& b) { return b.box.contains(beyond); });
}

/// The edge of `s` nearest `point` beyond which the robot can stand (of those pointing `in` into
/// the counter, if given): the foot of `point` on it and how far in from it `point` lies.
struct NearestEdge {
  CounterEdge edge;
  Vec3 foot;
  double depth;
};
std::optional<NearestEdge> nearest_open_edge(const WorldView& w, const Surface& s,
                                             const Vec3& point,
                                             const std::optional<Vec3>& in = std::nullopt) {
  std::optional<NearestEdge> nearest;
  for (const CounterEdge& e : counter_edges(s, point.z())) {
    if (in && e.in.dot(*in) < 0.99) continue;
    const Vec3 on_edge =
        e.start + std::clamp((point - e.start).dot(e.along), 0.0, e.length) * e.along;
    const double d = (point - on_edge).dot(e.in);
    if ((!nearest || d < nearest->depth) && open_beyond(w, on_edge, e.in))
      nearest = NearestEdge{e, on_edge, d};
  }
  return nearest;
}

/// Whether no object lying about (held ones do not) but those named `but` has its footprint in
/// `box`.
bool nothing_else_in(const WorldView& w, const AABB& box,
                     std::initializer_list<std::string_view> but) {
  return std::none_of(w.objects().begin(), w.objects().end(), [&](const ObjectState& o) {
    return std::find(but.begin(), but.end(), o.name) == but.end() && !o.held_by &&
           footprint(w, o.name).intersects(box);
  });
}

/// Whether no object but `o` itself and what it rests on has its footprint in `box`.
bool nothing_else_in(const WorldView& w, const ObjectState& o, const AABB& box) {
  return nothing_else_in(w, box, {o.name, o.supported_by});
}

/// Whether a box of `size` at `pose` keeps kLayClearance from every other object lying about.
bool clear_of_others(const WorldView& w, const std::string& name, const Vec3& size,
                     const Pose& pose) {
  const AABB lies = AABB{-size / 2, size / 2}.transformed(pose);
  return nothing_else_in(w,
                         {lies.min - Vec3(kLayClearance, kLayClearance, 0.01),
                          lies.max + Vec3(kLayClearance, kLayClearance, 0.01)},
                         {name});
}

/// Places along the counters' edges where `knife` can lie, its tip pointing into the counter
/// and its handle out over the edge just far enough for the grasps it cuts in (and the space
/// beyond the edge free of the kitchen's bodies), free of the other objects and 0.12 m clear of
/// the food; nearest the food and the robot first.
std::vector<Pose> edge_places(const WorldView& w, const ObjectState& knife,
                              const ObjectState& food) {
  const Vec3 near = food.pose.translation();
  // Out of the way of the food's hold and of a push of it (food_pushes), not only clear of it.
  constexpr double kFoodClearance = 0.12;
  const AABB food_area = footprint(w, food.name);
  const AABB kept_clear{food_area.min - Vec3(kFoodClearance, kFoodClearance, 0.05),
                        food_area.max + Vec3(kFoodClearance, kFoodClearance, 0.05)};
  const Manipulation& m = manipulation_of(w, knife.type);
  // How far in from the edge its centre lies: the innermost pad corner of the grasps it cuts
  // in 5 mm beyond the edge.
  ObjectState at_origin = knife;
  at_origin.pose = Pose::Identity();
  double innermost = -INFINITY;
  for (const GraspSpec& g : m.grasps)
    if (cuts_in(*m.edge, g))
      for (const Vec3& c : pad_corners(g.pose(), width_across_fingers(w, at_origin, g.pose())))
        innermost = std::max(innermost, c.x());
  const double inward = -innermost - 0.005;
  const Pose base = base_pose(w);
  std::vector<std::pair<double, Pose>> found;
  for (const Surface& s : w.model().surfaces()) {
    for (const CounterEdge& e : counter_edges(s, s.top + knife.size.z() / 2)) {
      for (double t = kEdgeStep; t <= e.length - kEdgeStep; t += kEdgeStep) {
        const Vec3 on_edge = e.start + t * e.along;
        if (!open_beyond(w, on_edge, e.in)) continue;
        const Pose pose =
            make_pose(on_edge + inward * e.in,
                      Quat(Eigen::AngleAxisd(std::atan2(e.in.y(), e.in.x()), Vec3::UnitZ())));
        if (!clear_of_others(w, knife.name, knife.size, pose)) continue;
        if (AABB{-knife.size / 2, knife.size / 2}.transformed(pose).intersects(kept_clear))
          continue;
        if (!cutting_grasp_at(w, knife, pose)) continue;
        // The right hand cuts first (thesis table 4.1): the food's right side first.
        const bool left_of_food =
            (base.inverse() * pose.translation()).y() > (base.inverse() * near).y();
        const double rank = (pose.translation() - near).head<2>().norm() +
                            0.5 * (pose.translation() - base.translation()).head<2>().norm() +
                            (left_of_food ? kOtherSide : 0.0);
        found.emplace_back(rank, pose);
      }
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Pose> places;
  for (size_t i = 0; i < found.size() && i < kMaxLayPlaces; ++i) places.push_back(found[i].second);
  return places;
}

/// The cutting board `food` lies across with its ends beyond it, when no board is as long as it
/// is (a baguette on a 0.4 m board): what is cut off over its ends would fall off the board.
std::optional<ObjectState> board_too_short_under(const WorldView& w, const ObjectState& food) {
  if (food.supported_by.empty() || !w.has_object(food.supported_by)) return std::nullopt;
  const ObjectState& board = w.object(food.supported_by);
  if (!w.knowledge().has("cutting-board") || !w.knowledge().is_a(board.type, "cutting-board") ||
      food.size.head<2>().maxCoeff() <= board.size.head<2>().maxCoeff())
    return std::nullopt;
  for (int i = 0; i < 4; ++i) {
    const Vec3 corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, 0);
    if (footprint_margin(board, food.pose * corner.cwiseProduct(food.size)) < 0) return board;
  }
  return std::nullopt;
}

/// A place on counter `s` for `o` lying along the nearest edge, its centre `near_in` in from it
/// and at height `z` (turned the lesser way): the first, from the foot of its centre outward in 5
/// cm steps up to `most_along` either way, that lies all on the counter and clear of the other
/// objects (a board among them).
std::optional<Pose> place_along_edge(const WorldView& w, const ObjectState& o, const Surface& s,
                                     const NearestEdge& nearest, double near_in, double z,
                                     double most_along) {
  const CounterEdge& edge = nearest.edge;
  double yaw = std::atan2(edge.along.y(), edge.along.x());
  if (std::abs(wrap_angle(yaw - yaw_of(o.pose))) > kPi / 2) yaw = wrap_angle(yaw + kPi);
  for (int k = 0; ((k + 1) / 2) / 20.0 <= most_along + 1e-9; ++k) {
    const double along = (k % 2 == 1 ? 1 : -1) * (((k + 1) / 2) / 20.0);
    Vec3 at = nearest.foot + along * edge.along + near_in * edge.in;
    at.z() = z;
    const Pose pose = make_pose(at, Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
    bool on_it = true;
    for (int c = 0; c < 4 && on_it; ++c) {
      const Vec3 corner = pose * Vec3(c & 1 ? o.size.x() / 2 : -o.size.x() / 2,
                                      c & 2 ? o.size.y() / 2 : -o.size.y() / 2, 0);
      on_it = s.covers(corner.x(), corner.y());
    }
    if (on_it && clear_of_others(w, o.name, o.size, pose)) return pose;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Pose> nearer_place(const WorldView& w, const std::string& food, double far_in,
                                 double near_in) {
  const ObjectState& o = w.object(food);
  const Vec3 centre = o.pose.translation();
  const std::optional<Surface> s = w.model().surface_below(centre);
  if (!s || o.supported_by != s->name) return std::nullopt;  // on a board, or not on a counter
  const std::optional<NearestEdge> nearest = nearest_open_edge(w, *s, centre);
  if (!nearest || nearest->depth <= far_in) return std::nullopt;
  return place_along_edge(w, o, *s, *nearest, near_in, nearest->foot.z(), 0.2);
}

std::optional<Pose> off_board_place(const WorldView& w, const std::string& food, double near_in) {
  const ObjectState& o = w.object(food);
  const std::optional<ObjectState> board = board_too_short_under(w, o);
  if (!board) return std::nullopt;
  const std::optional<Surface> s = w.model().surface_below(o.pose.translation());
  if (!s || board->supported_by != s->name) return std::nullopt;  // the board not on a counter
  const std::optional<NearestEdge> nearest = nearest_open_edge(w, *s, o.pose.translation());
  if (!nearest) return std::nullopt;
  // Beside the board, as far along the edge as the food is long.
  return place_along_edge(w, o, *s, *nearest, near_in, s->top + o.size.z() / 2,
                          o.size.head<2>().maxCoeff());
}

namespace {

/// A gripper pointing down, its fingers closing along `along` (horizontal).
Quat fingers_down_along(const Vec3& along) {
  Mat3 r;
  r.col(0) = -Vec3::UnitZ();
  r.col(1) = along;
  r.col(2) = r.col(0).cross(r.col(1));
  return Quat(r);
}

/// The fingertips' way from `side` pushing along `push` (horizontal) by `into` (m): straight,
/// or going round `about` in four straight legs, the gripper turning with them.
std::vector<Pose> push_way(const Vec3& side, const Vec3& push, double into,
                           const std::optional<Vec3>& about, const Quat& q) {
  constexpr int kLegs = 4;
  if (!about) return {make_pose(side + into * push, q)};
  const Vec3 arm(side.x() - about->x(), side.y() - about->y(), 0);
  const double sense = arm.cross(push).z() >= 0 ? 1.0 : -1.0;
  std::vector<Pose> way;
  for (int k = 0; k <= kLegs; ++k) {
    const Eigen::AngleAxisd turned(sense * into / arm.norm() * k / kLegs, Vec3::UnitZ());
    const Vec3 at = *about + turned * arm;
    way.push_back(make_pose(Vec3(at.x(), at.y(), side.z()), turned * q));
  }
  return way;
}

}  // namespace

std::vector<FoodPush> food_pushes(const WorldView& w, const std::string& food, double enough_deg,
                                  double far_in, double near_in,
                                  const std::optional<Vec3>& edge_in) {
  // The fingertips 25 mm over the surface; a push starts 35 mm off the food's side and turns it
  // pushing 80 mm into where the side was, 30 mm in from its end, or brings it nearer pushing
  // its far side at the middle, at most 0.1 m at a time.
  constexpr double kOver = 0.035, kInFromEnd = 0.03, kOff = 0.035, kInto = 0.08, kNearer = 0.1,
                   kAbove = 0.1;
  constexpr double kSwept = 0.06;  // m the food may go, where nothing else may lie
  // A post's fingertips' centre off the food's side, and where a push about it meets the food.
  constexpr double kPostOff = 0.02, kBeyondMiddle = 0.03;
  const ObjectState& o = w.object(food);
  const Vec3 centre = o.pose.translation();
  const std::optional<Surface> s = w.model().surface_below(centre);
  // On a board it would be pushed off the board's edge (in 2 of 4 campaign trials).
  if (!s || o.held_by || o.supported_by != s->name) return {};
  const std::optional<NearestEdge> nearest = nearest_open_edge(w, *s, centre, edge_in);
  if (!nearest) return {};
  const CounterEdge& edge = nearest->edge;
  // Its length, from the far end to the end nearer the edge.
  Vec3 toward = o.pose.linear().col(0);
  toward.z() = 0;
  if (toward.norm() < 1e-9) return {};
  toward.normalize();
  if (toward.dot(edge.in) > 0) toward = -toward;
  // The turn (counter-clockwise) from its length to along the edge, the lesser way round.
  double turn = std::atan2(toward.cross(edge.along).z(), toward.dot(edge.along));
  if (std::abs(turn) > kPi / 2) turn = wrap_angle(turn + kPi);
  const double off_deg = std::abs(turn) * 180 / kPi;
  const double z = centre.z() - o.size.z() / 2 + kOver;
  const Quat q = fingers_down_along(toward);
  const AABB lies = AABB{-o.size / 2, o.size / 2}.transformed(o.pose);
  // A push at one end turns it about a point toward its other end: the pushed end's half moves.
  const Quat along_food(Eigen::AngleAxisd(std::atan2(toward.y(), toward.x()), Vec3::UnitZ()));
  auto half = [&](double end) {
    return AABB::from_center_size(Vec3(end * o.size.x() / 4, 0, 0),
                                  Vec3(o.size.x() / 2, o.size.y(), o.size.z()))
        .transformed(make_pose(centre, along_food));
  };
  // The push from `side` along `push` (horizontal), if nothing else lies where the hand comes
  // down or the food may go. Turning it `about` a post, the fingertips go round the post,
  // staying at the spot of its side they push (a straight push would slide along the turning
  // side and shove the food along its length).
  auto push_from = [&](const Vec3& side, const Vec3& push, double into, const AABB& moves,
                       const std::optional<Vec3>& about) -> std::optional<FoodPush> {
    const Vec3 from(side.x() - kOff * push.x(), side.y() - kOff * push.y(), z);
    const AABB hand = AABB::from_center_size(from, Vec3(0.04, 0.04, 0.2));
    const AABB goes =
        lies.merged({moves.min + kSwept * push, moves.max + kSwept * push}).merged(hand);
    if (!nothing_else_in(w, o, goes)) return {};
    const Vec3 up(0, 0, kAbove);
    std::vector<Pose> way{make_pose(from + up, q), make_pose(from, q)};
    for (const Pose& p : push_way(Vec3(side.x(), side.y(), z), push, into, about, q))
      way.push_back(p);
    way.push_back(make_pose(way.back().translation() + up, Quat(way.back().linear())));
    // Seen from the edge, a push to the left comes from the right hand (and one toward the
    // edge from the right hand too, the thesis' first).
    const Vec3 left = Vec3::UnitZ().cross(edge.in);
    const Arm arm = push.dot(left) >= -1e-9 ? Arm::Right : Arm::Left;
    return FoodPush{arm, std::move(way), off_deg, off_deg > enough_deg, edge.in, {}};
  };
  std::vector<FoodPush> pushes;
  auto add = [&](std::optional<FoodPush> p) {
    if (p) pushes.push_back(std::move(*p));
  };
  if (off_deg > enough_deg) {
    // The lesser turn, and the greater when not much greater; each pushing the far end first
    // (turned about a point near the edge, the food comes nearer it; pushed at its near end it
    // goes farther in), then the near end.
    for (const double sense : {1.0, -1.0}) {
      if (sense < 0 && off_deg < 60) break;
      const Vec3 turning = sense * (turn >= 0 ? 1 : -1) * Vec3::UnitZ().cross(toward);
      for (const double end : {-1.0, 1.0}) {
        const Vec3 push = end * turning;  // the two ends move opposite ways
        add(push_from(
            centre + end * (o.size.x() / 2 - kInFromEnd) * toward - (o.size.y() / 2) * push, push,
            kInto, half(end), std::nullopt));
        if (end > 0) continue;
        // The far end out of reach: the other hand posted at the near end's side, where that
        // end would go, the food pushed just beyond its middle turns about the post.
        const Vec3 pivot =
            centre + (o.size.x() / 2 - kInFromEnd) * toward - (o.size.y() / 2) * push;
        const Vec3 post(pivot.x() - kPostOff * push.x(), pivot.y() - kPostOff * push.y(), z);
        if (!nothing_else_in(w, o, AABB::from_center_size(post, Vec3(0.04, 0.04, 0.2)))) continue;
        std::optional<FoodPush> posted =
            push_from(centre - kBeyondMiddle * toward - (o.size.y() / 2) * push, push, kInto,
                      half(end), pivot);
        if (!posted) continue;
        // The hand on that side, nearer the robot, is the post; the other reaches past it.
        posted->arm = other_arm(posted->arm);
        posted->post = {make_pose(post + Vec3(0, 0, kAbove), q), make_pose(post, q)};
        pushes.push_back(std::move(*posted));
      }
    }
  } else if (nearest->depth > far_in) {
    add(push_from(centre + (o.size.y() / 2) * edge.in, -edge.in,
                  std::min(nearest->depth - near_in, kNearer), lies, std::nullopt));
  }
  return pushes;
}

std::optional<KnifeLaying> knife_laying(const Designator& d, const WorldView& w) {
  std::vector<ObjectState> foods;
  try {
    foods = ground(d.designator("object"), w);
  } catch (const Failure&) {
    return std::nullopt;
  }
  for (const ObjectState& food : foods) {
    const Manipulation& fm = manipulation_of(w, food.type);
    if (!fm.cut) continue;
    std::string why;
    const std::vector<ObjectState> tools = cutting_tools(d, w, *fm.cut, &why);
    if (tools.empty() || tools.front().held_by) return std::nullopt;
    const ObjectState& knife = tools.front();
    // Standing in a block it is laid at an edge too: drawn out in a grasp it cuts in, pointing
    // down, a long knife's handle comes higher than the PR2's hand can point down.
    if (!standing_in(w.objects(), knife, knife.pose) && cutting_grasp_at(w, knife, knife.pose))
      return std::nullopt;
    const Manipulation& m = manipulation_of(w, knife.type);
    Why ignored;
    KnifeLaying laying{knife.name, {}, {}};
    for (const GraspSpec& g : m.grasps)
      if (!cuts_in(*m.edge, g) &&
          grasp_is_physical(w, knife, grasp_frame(knife, m, base_pose(w)) * g.pose(), g.name,
                            ignored))
        laying.grasps.push_back(g.name);
    if (laying.grasps.empty()) return std::nullopt;
    laying.places = edge_places(w, knife, food);
    return laying;
  }
  return std::nullopt;
}

std::vector<CutChoice> cut_choices(const Designator& d, const WorldView& w, const Pose& base,
                                   std::optional<Failure>& failure) {
  Why why;
  std::vector<CutChoice> out;
  const std::vector<ObjectState> foods = ground(d.designator("object"), w);
  const std::optional<Arm> slicing_arm = slice_position_arm(d);
  // Any other grasp names the knife's ("" for any).
  const std::string knife_grasp(slicing_arm ? "" : d.find_symbol("grasp").value_or(""));
  const std::optional<std::string_view> given_holder = d.find_symbol("holding-arm");
  for (const ObjectState& food : foods) {
    const Manipulation& fm = manipulation_of(w, food.type);
    if (!fm.cut || !fm.hold) {
      why.note(
          FailureKind::DesignatorUnresolvable,
          fmt::format("{} ({}) cannot be cut: the knowledge has no cut and hold entries for it",
                      food.name, food.type));
      continue;
    }
    if (const std::optional<ObjectState> board = board_too_short_under(w, food)) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("{} ({} long) lies across {} ({} long), its ends over the {}: what is "
                           "cut off beyond the board would fall off it (laid on the counter "
                           "beside the board, it is cut there)",
                           food.name, fmt_m(food.size.head<2>().maxCoeff()), board->name,
                           fmt_m(board->size.head<2>().maxCoeff()), board->supported_by));
      continue;
    }
    const CutSpec& cut = *fm.cut;
    CutChoice c;
    c.food = food;
    c.foods = foods.size();
    const std::vector<ObjectState> tools = cutting_tools(d, w, cut, &c.tool_why);
    if (tools.empty()) {
      why.note(FailureKind::NoSuitableTool, fmt::format("no tool in the world cuts {} ({}; {})",
                                                        food.name, food.type, c.tool_why));
      continue;
    }
    const Pose map_T_work = food_work_frame(food, base);
    c.work_size = food_work_size(food, map_T_work);
    const std::optional<std::string_view> technique_given = d.find_symbol("technique");
    c.technique = technique_given ? *parse_cut_technique(*technique_given) : cut.technique;
    // A round food is quartered by halving it, then each half where it comes to rest.
    c.halves_again = c.technique == CutTechnique::Quartering && food.piece.has_value();
    const int pieces = c.halves_again ? 2 : pieces_of(c.technique);
    if (c.halves_again && *food.piece != EllipsoidPiece::of_whole(food.piece->whole)) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("{} is a piece of a cut {}: quartering takes a whole one (halving "
                           "cuts a piece)",
                           food.name, food.type));
      continue;
    }
    if (pieces > 0 && (d.has("slice-count") || d.has("slice-thickness"))) {
      why.note(FailureKind::DesignatorUnresolvable,
               fmt::format("{} makes {} equal pieces of {}: slice-count and slice-thickness are "
                           "for slicing",
                           cut_technique_name(c.technique), pieces, food.name));
      continue;
    }
    c.hold_offset = hold_offset(*fm.hold, w.knowledge().type(food.type), c.work_size.y(),
                                d.find_number("hold-offset"));
    // Quartering cuts each half in its middle: the hand holds the far half beyond its cut, as
    // near its end as keeps the pads on the food.
    if (c.technique == CutTechnique::Quartering && !c.halves_again && !d.has("hold-offset"))
      c.hold_offset = hold_offset(*fm.hold, w.knowledge().type(food.type), c.work_size.y(),
                                  std::max(c.hold_offset, c.work_size.y() / 4 + cut.clearance));
    // Slicing a round food, the pads bear down on its crest (their inner end over the middle),
    // where its top is level: off it they would push it toward the knife.
    if (c.technique == CutTechnique::Slicing && food.piece && !d.has("hold-offset"))
      c.hold_offset =
          hold_offset(*fm.hold, w.knowledge().type(food.type), c.work_size.y(), kPadHalfLength);
    // A half lying on its back is cut unheld (cut_action): no hand beside any cut.
    if (lies_on_its_back(food)) c.hold_offset = c.work_size.y();
    const std::optional<double> count = d.find_number("slice-count");
    for (const ObjectState& tool : tools) {
      c.tool = tool;
      const Manipulation& tm = manipulation_of(w, tool.type);
      std::vector<Arm> preferred{Arm::Right, Arm::Left};
      if (tool.held_by) preferred = {*tool.held_by};
      if (given_holder && !d.has("arm")) preferred = {other_arm(arm_from(*given_holder))};
      if (slicing_arm && !d.has("arm")) preferred = {*slicing_arm};
      for (Arm arm : arms_to_try(d, "arm", preferred)) {
        c.arm = arm;
        c.holder = given_holder ? arm_from(*given_holder) : other_arm(arm);
        if (c.holder == arm) continue;  // validate() refuses this; kept for safety
        if (slicing_arm && arm != *slicing_arm) {
          why.note(FailureKind::DesignatorUnresolvable,
                   fmt::format("the slicing position {} is at the food's {} end (the thesis' "
                               "object frame): the {} hand cannot cut there while the {} hand "
                               "holds the other end",
                               *d.find_symbol("grasp"), arm_name(*slicing_arm), arm_name(arm),
                               arm_name(c.holder)));
          continue;
        }
        if (!hand_free_for(w, arm, tool.name) || !hand_free_for(w, c.holder, food.name)) {
          why.note(
              FailureKind::NoFreeHand,
              fmt::format(
                  "the {} hand must take {} and the {} hand hold {}, but one holds something else",
                  arm_name(arm), tool.name, arm_name(c.holder), food.name));
          continue;
        }
        CutRequest request;
        request.length = c.work_size.y();
        request.thickness = d.find_number("slice-thickness").value_or(cut.thickness);
        c.map_T_work = work_frame_for_slices(map_T_work, c, w, base, request.thickness);
        if (count) request.count = static_cast<int>(*count);
        request.hold_offset = c.hold_offset;
        request.clearance = cut.clearance;
        request.thesis_rule = cut.thesis_rule;
        c.plan = pieces > 0 ? plan_equal_pieces(request, pieces, c.holder)
                            : plan_cuts(request, c.holder);
        const int cuts = static_cast<int>(c.plan.planes_y.size());
        if (pieces > 0 && cuts == 0) {
          why.note(FailureKind::DesignatorUnresolvable,
                   fmt::format("{} {} ({} long) would cut within {} of the {} hand holding it {} "
                               "from the centre",
                               cut_technique_name(c.technique), food.name, fmt_m(c.work_size.y()),
                               fmt_m(cut.clearance), arm_name(c.holder), fmt_m(c.hold_offset)));
          continue;
        }
        if (cuts == 0 || (count && cuts < *count)) {
          why.note(FailureKind::DesignatorUnresolvable,
                   fmt::format("{} slices of {} fit on {} ({} long) with the {} hand holding it {} "
                               "from the centre",
                               cuts, fmt_m(c.plan.thickness), food.name, fmt_m(c.work_size.y()),
                               arm_name(c.holder), fmt_m(c.hold_offset)));
          continue;
        }
        if (cuts > kMaxCuts) {
          why.note(
              FailureKind::DesignatorUnresolvable,
              fmt::format("{} cuts of {} on {} ({} long): a plan has at most {} cuts", cuts,
                          fmt_m(c.plan.thickness), food.name, fmt_m(c.work_size.y()), kMaxCuts));
          continue;
        }
        c.gripper_T_tool = held_pose(w, arm, tool.name);
        std::vector<std::pair<std::string, bool>> grasps;  // name, turned
        if (c.gripper_T_tool) {
          grasps.emplace_back("held", false);
        } else {
          for (const GraspSpec& g : tm.grasps) {
            if (!knife_grasp.empty() && knife_grasp != g.name) continue;
            if (!cuts_in(*tm.edge, g)) continue;
            if (!grasp_is_physical(w, tool, grasp_frame(tool, tm, base) * g.pose(), g.name, why))
              continue;
            grasps.emplace_back(g.name, false);
            grasps.emplace_back(g.name, true);
          }
          if (grasps.empty()) {
            why.note(FailureKind::DesignatorUnresolvable,
                     fmt::format("{} has no grasp {}", tool.type, knife_grasp));
            continue;
          }
        }
        // The hand's palm trails the fingertips: the right hand holds the knife tip-away
        // (fingers pointing left, arm coming from the right), the left hand tip-toward.
        const bool natural_tip_away = arm == Arm::Right;
        for (const auto& [grasp, turned] : grasps)
          for (bool tip_away : {natural_tip_away, !natural_tip_away}) {
            c.grasp = grasp;
            c.turned = turned;
            c.tip_away = tip_away;
            out.push_back(c);
          }
      }
    }
  }
  if (out.empty()) failure = why.failure;
  return out;
}

/// The stroke the knowledge asks for; a saw goes back and forth at most as far as keeps the
/// sharp edge across the whole food (5 mm to spare each side), and presses when that is under
/// 5 mm.
SawStroke saw_stroke(const CutSpec& cut, const EdgeSpec& edge, const CutChoice& c) {
  SawStroke saw;
  if (cut.stroke != CutStroke::Sawing) return saw;
  constexpr double kSpare = 0.005;
  const double most = (edge.length - c.work_size.x()) / 2 - kSpare;
  if (most < kSpare) return saw;
  saw.along = c.map_T_work.linear().col(0);
  saw.amplitude = std::min(cut.saw_amplitude, most);
  saw.passes = cut.saw_passes;
  return saw;
}

ResolvedAction cut_action(const CutChoice& c, const WorldView& w, const Pose& base) {
  const Manipulation& fm = manipulation_of(w, c.food.type);
  const Manipulation& tm = manipulation_of(w, c.tool.type);
  const CutSpec& cut = *fm.cut;
  const HoldSpec& hold = *fm.hold;
  ResolvedAction a;
  a.type = ActionType::Cutting;
  a.object = c.food.name, a.object_type = c.food.type;
  a.tool = c.tool.name, a.tool_type = c.tool.type;
  a.arm = c.arm;
  a.grasp = c.grasp;
  a.grasp_turned = c.turned;
  a.tool_held = c.gripper_T_tool.has_value();
  a.gripper_opening = std::min(tm.opening, max_opening(w));
  a.effort = tm.effort;
  a.map_T_base = base;
  CutDetails details;
  details.technique = c.technique;
  details.holding_arm = c.holder;
  // A half lying on its back rests on its dome and does not roll; its cut face is too narrow
  // (a tomato's 5.4 cm) for fingertips clear of the blade beside the cut: it is cut unheld.
  const bool unheld = lies_on_its_back(c.food);
  details.hold = unheld ? HoldMode::None : hold.press ? HoldMode::Press : HoldMode::Grasp;
  details.hold_opening = hold.press ? 0.0 : std::min(fm.opening, max_opening(w));
  details.slice_thickness = c.plan.thickness;
  details.slice_count = static_cast<int>(c.plan.planes_y.size());
  details.thesis_slices = c.plan.thesis_n;
  details.tip_away = c.tip_away;
  details.saw = saw_stroke(cut, *tm.edge, c);
  details.stroke = details.saw.amplitude > 0 ? CutStroke::Sawing : CutStroke::Press;
  details.halves_again = c.halves_again;
  a.details = details;
  // knife_T_tool: from the grasp knowledge, or from how the knife is held now.
  const Pose knife_T_tool =
      c.gripper_T_tool ? c.gripper_T_tool->inverse() : grasp_pose(*tm.grasp(c.grasp), c.turned);
  const Pose map_T_tool_grasp = grasp_frame(c.tool, tm, base) * knife_T_tool;
  const TakeUpDistances tool_moves =
      take_up_distances(w.objects(), c.tool, c.tool.pose, {tm.pregrasp, tm.lift});
  if (!a.tool_held)
    for (const TrajectorySegment& s :
         in_role(grasp_trajectory(map_T_tool_grasp, tool_moves.pregrasp, tool_moves.lift, c.arm),
                 SegmentRole::Tool, c.tool.name))
      a.segments.push_back(s);
  const Pose map_T_hold =
      hold_pose(c.food, c.map_T_work, c.work_size, hold, c.hold_offset, c.holder);
  const Pose above_hold = with_z_offset(map_T_hold, kApproachHeight);
  if (!unheld) {
    a.segments.push_back({"pre-hold", c.holder, {above_hold}, Phase::PreHold, c.food.name});
    a.segments.push_back({"hold", c.holder, {map_T_hold}, Phase::Hold, c.food.name});
  }
  SliceGeometry g;
  g.map_T_work = c.map_T_work;
  g.work_size = c.work_size;
  g.gripper_T_edge = knife_T_tool.inverse() * tm.edge->pose();
  g.tip_away = c.tip_away;
  g.lean = tm.edge->lean_deg * kPi / 180;
  g.above = cut.above;
  g.stop = cut.stop;
  for (TrajectorySegment s : slicing_trajectory(g, c.plan, c.arm)) {
    s.object = c.food.name;
    a.segments.push_back(s);
  }
  // Letting go of the food, then putting the knife back where it lay (the order the plan
  // follows: the free arms can then cross).
  if (!unheld)
    a.segments.push_back({"release", c.holder, {above_hold}, Phase::Release, c.food.name});
  // Back along the approach, as put_back retreats: the lower finger is under the handle.
  if (!a.tool_held)
    for (const TrajectorySegment& s :
         in_role(put_back_trajectory(map_T_tool_grasp, tool_moves.pregrasp, tool_moves.lift, c.arm),
                 SegmentRole::Tool, c.tool.name))
      a.segments.push_back(s);
  return a;
}

void explain_cut(const CutChoice& c, const Designator& d, const WorldView& w, ResolvedAction& a) {
  const Manipulation& fm = manipulation_of(w, c.food.type);
  const CutSpec& cut = *fm.cut;
  const HoldSpec& hold = *fm.hold;
  const bool held = c.gripper_T_tool.has_value();
  const int cuts = static_cast<int>(c.plan.planes_y.size());
  auto& e = a.explanations;
  e["object"] = fmt::format("{}: the nearest of {} matching {}", c.food.name,
                            count_phrase(c.foods, "object"), describe(d.designator("object")));
  e["tool"] = fmt::format("{} ({}): {}{}", c.tool.name, c.tool.type, c.tool_why,
                          held ? "; already in the hand" : "");
  e["arm"] = d.has("arm") ? "given"
             : held ? fmt::format("the {} hand already holds {}", arm_name(c.arm), c.tool.name)
                    : fmt::format(
                          "{}: both assignments are alternatives; the right hand "
                          "cuts first, as in most cutting in the MPII cooking data "
                          "(thesis table 4.1)",
                          arm_name(c.arm));
  e["holding_arm"] = fmt::format("{}: the free hand holds the food at its {} end",
                                 arm_name(c.holder), arm_name(c.holder));
  e["grasp"] = held ? "the knife is already held: its current pose in the hand is used"
                    : fmt::format("{}{}: {} knowledge", c.grasp, c.turned ? " (hand turned)" : "",
                                  c.tool.type);
  e["hold"] = a.cut().hold == HoldMode::None
                  ? fmt::format(
                        "none: {} is a half lying on its back, cut face up: it rests on "
                        "its dome and does not roll, and its face has no room for "
                        "fingertips clear of the blade",
                        c.food.name)
              : !hold.press ? fmt::format("grasp across {} ({}) {} below its top", c.food.type,
                                          fmt_m(c.work_size.x()), fmt_m(hold.depth))
              : c.food.piece
                  ? fmt::format(
                        "press: {} is round; closed fingers bear down on its top{} so that it "
                        "cannot roll",
                        c.food.type, c.technique == CutTechnique::Slicing ? " over its crest" : "")
                  : fmt::format("press: {} ({} across) is wider than the gripper opens ({})",
                                c.food.type, fmt_m(c.work_size.x()), fmt_m(max_opening(w)));
  e["hold_position"] =
      a.cut().hold == HoldMode::None ? "none: it is not held"
      : d.has("hold-offset")
          ? fmt::format(
                "{} from the centre toward the {} end: the designator gives {}, the pads "
                "kept on the food",
                fmt_m(c.hold_offset), arm_name(c.holder), fmt_m(d.number("hold-offset")))
          : fmt::format(
                "{} from the centre toward the {} end: {} knowledge says {} for its own "
                "length, scaled to this one's {}, the pads kept on the food",
                fmt_m(c.hold_offset), arm_name(c.holder), c.food.type, fmt_m(hold.offset),
                fmt_m(c.work_size.y()));
  const std::string thickness_from =
      d.has("slice-thickness") ? "the designator" : c.food.type + " knowledge";
  e["slice_thickness"] =
      cut.thesis_rule
          ? fmt::format("{}: L = length / N with N = round({} / {}) = {} (thesis 5.5.1), d from {}",
                        fmt_m(c.plan.thickness), fmt_m(c.work_size.y()),
                        fmt_m(d.find_number("slice-thickness").value_or(cut.thickness)),
                        c.plan.thesis_n, thickness_from)
          : fmt::format("{}: as {} says; the heel is what remains of the {} length",
                        fmt_m(c.plan.thickness), thickness_from, fmt_m(c.work_size.y()));
  const bool counted = d.has("slice-count");
  e["slice_count"] =
      cut.thesis_rule
          ? fmt::format(
                "{}: {}the thesis' rule (knowledge: cut rule thesis): the first cut one "
                "slice in from the free end, then N - 3 = {} more",
                count_phrase(cuts, "cut"), counted ? "the designator's count, at most " : "",
                c.plan.thesis_n - 3)
          : fmt::format(
                "{}: {}cut planes from one slice in at the free end toward the holder, "
                "none within {} of the holding gripper ({} left out; the thesis left "
                "out 3)",
                count_phrase(cuts, "cut"), counted ? "the designator's count of " : "",
                fmt_m(cut.clearance), c.plan.dropped_near_holder);
  e["technique"] = d.has("technique")
                       ? fmt::format("{}: the designator's", cut_technique_name(c.technique))
                       : fmt::format("{}: {} knowledge (cut technique), for a {} food",
                                     cut_technique_name(c.technique), c.food.type,
                                     c.food.piece ? "round" : "long");
  if (c.halves_again) {
    e["slice_thickness"] =
        fmt::format("{}: two halves of the {} width, then each half in two wedges",
                    fmt_m(c.plan.thickness), fmt_m(c.work_size.y()));
    e["slice_count"] = fmt::format(
        "3 cuts: through the middle, then each half (the free one first) where it comes to rest, "
        "cut face up, through its middle the same way, none within {} of the holding gripper",
        fmt_m(cut.clearance));
  } else if (const int pieces = pieces_of(c.technique); pieces > 0) {
    e["slice_thickness"] = fmt::format("{}: {} equal pieces of the {} length",
                                       fmt_m(c.plan.thickness), pieces, fmt_m(c.work_size.y()));
    e["slice_count"] = fmt::format(
        "{}: {}, from the free end toward the holder, none within {} of the holding gripper",
        count_phrase(cuts, "cut"),
        pieces == 2 ? "through the middle" : "through the middle and each half's middle",
        fmt_m(cut.clearance));
  }
  const SawStroke& saw = a.cut().saw;
  const EdgeSpec& edge = *manipulation_of(w, c.tool.type).edge;
  if (a.cut().stroke == CutStroke::Sawing)
    e["stroke"] = fmt::format(
        "sawing: {} knowledge (cut stroke); the blade goes {} each way along itself {} times "
        "on the way down{}",
        c.food.type, fmt_m(saw.amplitude), saw.passes,
        saw.amplitude < cut.saw_amplitude
            ? fmt::format(", no farther than keeps its {} edge across the {} width",
                          fmt_m(edge.length), fmt_m(c.work_size.x()))
            : "");
  else
    e["stroke"] = cut.stroke == CutStroke::Sawing
                      ? fmt::format(
                            "press: {} knowledge saws, but the {} edge of {} is not long enough "
                            "to go back and forth across the {} width",
                            c.food.type, fmt_m(edge.length), c.tool.type, fmt_m(c.work_size.x()))
                      : fmt::format("press: {} knowledge (cut stroke), straight down through it",
                                    c.food.type);
  const bool natural = c.tip_away == (c.arm == Arm::Right);
  e["tip"] = fmt::format("knife tip {} the robot{}", c.tip_away ? "away from" : "toward",
                         natural ? ": the hand's arm then comes from its own side" : "");
  e["frame"] = "sides from the food's pose relative to the robot (work frame), so any yaw works";
  const Pose usual = food_work_frame(c.food, a.map_T_base);
  if (usual.linear().col(1).dot(c.map_T_work.linear().col(1)) < 0)
    e["frame"] += fmt::format(
        "; the food points at the robot and its other end lies at the edge of {}: the slices "
        "are cut from the end farther inside it",
        c.food.supported_by);
  if (const auto g = d.find_symbol("grasp"); g == "left-top" || g == "right-top")
    e["slice_position"] = fmt::format(
        "{} (given): the thesis' slicing position at +x of its object frame, the robot's {}: "
        "the {} hand cuts, the {} holds",
        *g, *g == "left-top" ? "right" : "left", arm_name(c.arm), arm_name(c.holder));
}

namespace grounding {

void resolve_cutting(const Designator& d, const WorldView& w, const Pose& base, Why& why,
                     std::vector<ResolvedAction>& out) {
  std::optional<Failure> failure;
  for (const CutChoice& c : cut_choices(d, w, base, failure)) {
    ResolvedAction a = cut_action(c, w, base);
    explain_cut(c, d, w, a);
    out.push_back(std::move(a));
  }
  if (failure) why.failure = failure;
}

}  // namespace grounding
}  // namespace cutpour
