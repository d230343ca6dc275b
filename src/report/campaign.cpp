#include "cutpour/report/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "cutpour/designators/parse.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/simulated_robot.hpp"
#include "cutpour/random.hpp"
#include "cutpour/world/scene.hpp"

namespace cutpour {
namespace {

constexpr double kPi = std::numbers::pi;

/// The draws of one trial: its own splitmix64 stream of the campaign's seed and its index.
class Draw : public SplitMix64 {
 public:
  Draw(std::uint64_t seed, int index)
      : SplitMix64(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(index) + 1) {}
  bool chance(double p) { return uniform() < p; }
};

double round_to(double v, double per) {
  return std::round(v * per) / per;
}

/// Where a location's work is (the thesis' setups, FACTS.md 3): the robot's base, the direction
/// away from it across the counter, the counter top and the centre of the work.
struct Place {
  double base_x, base_y, base_yaw;
  double away;  ///< +1: the work lies towards +x of the robot, -1: towards -x
  double top;   ///< counter top height
  double work_x, work_y;
  double pour_x;        ///< the line of the containers across the counter
  double edge_x;        ///< the counter's front edge, toward the robot
  double y_min, y_max;  ///< the counter's extent along its front edge
};

Place place_of(const std::string& location) {
  if (location == "island")
    return {-0.30, 0.90, kPi, -1, 0.851, -0.87, 0.90, -0.85, -0.67, 0.52, 2.97};
  return {0.73, 0.60, 0.0, 1, 0.85, 1.50, 0.60, 1.40, 1.28, -0.28, 1.33};
}

std::string entry(const std::string& name, const std::string& type, double x, double y, double yaw,
                  const std::string& extra = "") {
  return fmt::format("  - {{name: {}, type: {}, position: [{:.4f}, {:.4f}], yaw: {:.4f}{}}}\n",
                     name, type, x, y, yaw, extra);
}

std::string size_of(const std::array<double, 3>& s) {
  return fmt::format(", size: [{:.4f}, {:.4f}, {:.4f}]", s[0], s[1], s[2]);
}

/// A designator property left to inference or set to one of `values`, drawn evenly in one draw:
/// " (KEY VALUE)" or "" for the designator; VALUE or "inferred" goes into `factor`.
std::string optional_property(Draw& d, const std::string& key,
                              const std::vector<std::string>& values, nlohmann::json& factor) {
  const int k = d.pick(static_cast<int>(values.size()) + 1);
  factor = k == 0 ? "inferred" : values[k - 1];
  return k == 0 ? "" : fmt::format(" ({} {})", key, values[k - 1]);
}

}  // namespace

namespace {

/// A base pose anywhere on `kitchen`'s floor, at least kStartClearance from every other body's
/// footprint and the floor's edge, at any heading: {x, y, yaw}.
constexpr double kStartClearance =
    0.7;  // m: the PR2's parked elbows reach 0.63 m out, and a margin

std::array<double, 3> free_start(Draw& d, const Kitchen& kitchen) {
  const AABB floor = kitchen.floor_bounds();
  if (!(floor.min.x() < floor.max.x()))
    throw InputError("campaign: the kitchen has no floor to start on");
  const auto clear = [&](double x, double y) {
    for (const KitchenBody& b : kitchen.bodies) {
      if (b.type == "floor") continue;
      const double dx = std::max({b.box.min.x() - x, 0.0, x - b.box.max.x()});
      const double dy = std::max({b.box.min.y() - y, 0.0, y - b.box.max.y()});
      if (std::hypot(dx, dy) < kStartClearance) return false;
    }
    return true;
  };
  for (int tries = 0; tries < 1000; ++tries) {
    const double x = d.uniform(floor.min.x() + kStartClearance, floor.max.x() - kStartClearance);
    const double y = d.uniform(floor.min.y() + kStartClearance, floor.max.y() - kStartClearance);
    if (kitchen.on_floor(x, y) && clear(x, y)) return {x, y, d.uniform(-kPi, kPi)};
  }
  throw InputError("campaign: no free place to start on the kitchen's floor");
}

}  // namespace

namespace {

/// What a trial draws of its work, and what it puts in the scene and designator.
struct Work {
  Place p;
  double across = 0, wx = 0, wy = 0, yaw = 0;  ///< moved across the counter, the work, its yaw
  std::string objects, designator;
};

/// A food a cut trial cuts: its type and knowledge size (data/knowledge/objects.yaml; the test
/// Campaign.EveryTypeAndTechniqueIsDrawnAtItsKnowledgeSize holds them equal), whether the scene
/// gives it the big knife or the small one, the techniques a designator may name for it (the
/// knowledge's own is drawn as `inferred`), whether it fits on the board (a baguette does not:
/// it lies on the counter), and whether it is round (its two equal diameters scale as one).
struct FoodKind {
  const char* type;
  std::array<double, 3> size;
  bool big_knife;
  std::vector<std::string> techniques;
  bool fits_board = true, round = false;
};
const FoodKind kBread{"bread", {0.262, 0.097, 0.065}, true, {}},
    kBaguette{"baguette", {0.600, 0.060, 0.055}, true, {}, false},
    kWeisswurst{"weisswurst", {0.110, 0.044, 0.032}, false, {}},
    kCucumber{"cucumber", {0.210, 0.044, 0.044}, false, {"slicing", "halving", "quartering"}},
    kCarrot{"carrot", {0.180, 0.028, 0.028}, false, {"slicing", "halving"}},
    kApple{"apple", {0.076, 0.076, 0.070}, false, {"slicing", "halving", "quartering"}, true, true},
    kTomato{"tomato", {0.066, 0.066, 0.054}, false, {"slicing", "halving", "quartering"}, true,
            true},
    kOnion{"onion", {0.064, 0.064, 0.058}, false, {"slicing", "halving", "quartering"}, true, true};

/// The food of a cut-bread trial (a quarter baguettes) or a cut-weisswurst one (a weisswurst,
/// a cucumber, a carrot, an apple, a tomato or an onion: 0.25, then 0.15 each), from the trial's
/// variant stream.
const FoodKind& draw_food(Draw& variant, bool bread) {
  if (bread) return variant.chance(0.25) ? kBaguette : kBread;
  static const std::array<const FoodKind*, 5> kOthers{&kCucumber, &kCarrot, &kApple, &kTomato,
                                                      &kOnion};
  const double u = variant.uniform();
  if (u < 0.25) return kWeisswurst;
  return *kOthers[std::min<std::size_t>(4, static_cast<std::size_t>((u - 0.25) / 0.15))];
}

/// Where along the counter the food's centre lies: as in the shipped scenes, 4 cm (the big
/// knife's food) or 2 cm from the middle of the work; a food longer than the board is kept with
/// its longest drawn length 3 cm within the counter's ends.
double food_centre_y(const FoodKind& food, const Place& p, double wy) {
  const double y = wy + (food.big_knife ? 0.04 : 0.02) * p.away;
  if (food.fits_board) return y;
  const double half = 0.6 * food.size[0] + 0.03;
  return std::clamp(y, p.y_min + half, p.y_max - half);
}

/// How a person left the things of a cut: the knife on the board with its handle over the
/// board's front edge (the thesis'), flat on the counter anywhere beside the work at any yaw, or
/// in a knife block beside the work; the food on a board, or on the counter with no board, near
/// its front edge.
struct Arrangement {
  bool knife_flat = false, board = true, block = false;
  double knife_x = 0, knife_y = 0, knife_yaw = 0;  ///< the flat knife's, or the block's
  double food_in = 0;  ///< with no board: the food's centre, m in from the counter's front edge
};

/// An axis-aligned footprint (x0, x1, y0, y1) of a box of length l and width w at yaw.
std::array<double, 4> footprint_of(double x, double y, double yaw, double l, double w) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const double hx = (l * c + w * s) / 2, hy = (l * s + w * c) / 2;
  return {x - hx, x + hx, y - hy, y + hy};
}
bool apart(const std::array<double, 4>& a, const std::array<double, 4>& b, double gap) {
  return a[1] + gap < b[0] || b[1] + gap < a[0] || a[3] + gap < b[2] || b[3] + gap < a[2];
}

/// A place beside the work (the board's footprint, or as long as the food when longer) on the
/// counter for a box of `length` x `width`: `in` m in from the front edge, `aside` m to either
/// side of the work, at `yaw` (none of 50 draws clear of the work by 2 cm and on the counter:
/// none).
std::optional<std::array<double, 3>> beside_the_work(Draw& d, const Place& p, double wy,
                                                     double work_length, double length,
                                                     double width, std::array<double, 2> in,
                                                     std::array<double, 2> aside,
                                                     std::array<double, 2> yaw) {
  const std::array<double, 4> work = footprint_of(p.work_x, wy, kPi / 2, work_length, 0.28);
  for (int tries = 0; tries < 50; ++tries) {
    const double x = p.edge_x + p.away * d.uniform(in[0], in[1]);
    const double y = wy + (d.chance(0.5) ? 1 : -1) * d.uniform(aside[0], aside[1]);
    const double z = d.uniform(yaw[0], yaw[1]);
    const std::array<double, 4> box = footprint_of(x, y, z, length, width);
    if (apart(box, work, 0.02) && box[2] > p.y_min + 0.02 && box[3] < p.y_max - 0.02)
      return std::array{x, y, z};
  }
  return std::nullopt;
}

/// Draws the arrangement from its own stream (the trial's other draws stay as they were): half
/// the knives flat on the counter, 0.1 to 0.3 m in from its front edge and 0.2 to 0.45 m to
/// either side of the work, clear of the board (or food) by 2 cm and on the counter; of the
/// others a third in a knife block 0.08 to 0.25 m in and 0.25 to 0.45 m aside, its front (-x)
/// toward the counter's front edge within 0.3 rad; a quarter of the foods with no board.
Arrangement draw_arrangement(Draw& d, const FoodKind& food, const Place& p, double wy) {
  Arrangement a;
  a.board = !d.chance(0.25) && food.fits_board;
  a.food_in = d.uniform(0.12, 0.18);
  // Its longest drawn size, beside the 4 cm it is moved along the work.
  const double work_length = food.fits_board ? 0.40 : 1.2 * food.size[0] + 0.08;
  const double work_y = food.fits_board ? wy : food_centre_y(food, p, wy);
  const bool big = food.big_knife;
  std::optional<std::array<double, 3>> at;
  if (d.chance(0.5)) {
    at = beside_the_work(d, p, work_y, work_length, big ? 0.372 : 0.200, big ? 0.035 : 0.021,
                         {0.10, 0.30}, {0.20, 0.45}, {-kPi, kPi});
    a.knife_flat = at.has_value();
  } else if (d.chance(1.0 / 3)) {
    const double front = p.away > 0 ? 0.0 : kPi;
    at = beside_the_work(d, p, work_y, work_length, 0.10, 0.12, {0.08, 0.25}, {0.25, 0.45},
                         {front - 0.3, front + 0.3});
    a.block = at.has_value();
  }
  if (at) a.knife_x = (*at)[0], a.knife_y = (*at)[1], a.knife_yaw = (*at)[2];
  return a;
}

/// A cut's scene: the food on its board (or on the counter, `arr`), each side of its size scaled
/// by 0.8 to 1.2; the knife beside it. A food longer than the board (a baguette) lies along the
/// counter's edge, turned from it by up to 0.3 rad; a technique for it is drawn from `variant`.
void draw_cut(Draw& d, Draw& variant, const FoodKind& food, const Arrangement& arr, Work& w,
              nlohmann::json& f) {
  const Place& p = w.p;
  const double wy = w.wy, yaw = w.yaw;
  const double wx = arr.board ? w.wx : p.edge_x + p.away * arr.food_in;
  std::string& objects = w.objects;
  const std::array<double, 3>& base_size = food.size;
  std::array<double, 3> size{};
  for (int k = 0; k < 3; ++k) size[k] = base_size[k] * d.uniform(0.8, 1.2);
  if (food.round) size[1] = size[0];  // a round food's diameters across stay equal
  const double food_z = p.top + (arr.board ? 0.025 : 0.0) + size[2] / 2 + 0.002;
  // Offsets from the board as in the shipped scenes, mirrored by the side the work lies on.
  const double a = p.away, knife_yaw = a > 0 ? 0.0 : kPi;
  const bool big = food.big_knife;
  const double along_edge = 0.3 * std::sin(yaw) + (std::cos(yaw) < 0 ? kPi : 0.0);
  const double food_yaw = food.fits_board ? yaw : std::remainder(along_edge, 2 * kPi);
  const double food_y = food_centre_y(food, p, wy);
  // The knife with its handle over an edge lies beside the work (beyond a food longer than the
  // board).
  const double knife_y =
      food.fits_board ? wy - (big ? 0.15 : 0.12) * a : food_y - (size[0] / 2 + 0.04) * a;
  // The board moves along the counter only, the food on it also across (the knife's handle
  // lies over the board's front edge: only so can the fingers close around it).
  if (arr.board) objects += entry("board-1", "cutting-board", p.work_x, wy, kPi / 2);
  objects += fmt::format(
      "  - {{name: {0}-1, type: {0}, position: [{1:.4f}, {2:.4f}, {3:.4f}], yaw: {4:.4f}{5}}}\n",
      food.type, wx, food_y, food_z, -a * kPi / 2 + food_yaw, size_of(size));
  const char* knife = big ? "big-knife-1" : "knife-1";
  const char* knife_type = big ? "big-knife" : "knife";
  if (arr.knife_flat) {
    objects += entry(knife, knife_type, arr.knife_x, arr.knife_y, arr.knife_yaw);
  } else if (arr.block) {
    objects += entry("knife-block-1", "knife-block", arr.knife_x, arr.knife_y, arr.knife_yaw);
    objects += fmt::format("  - {{name: {}, type: {}, in: knife-block-1}}\n", knife, knife_type);
  } else if (arr.board) {
    objects +=
        fmt::format("  - {{name: {}, type: {}, position: [{:.4f}, {:.4f}, {:.4f}], yaw: {:.4f}}}\n",
                    knife, knife_type, p.work_x - (big ? 0.04 : 0.11) * a, knife_y,
                    p.top + (big ? 0.027 : 0.028), knife_yaw);
  } else {  // as on the board, its handle over the counter's front edge
    objects += entry(knife, knife_type, p.edge_x + a * (big ? 0.11 : 0.045), knife_y, knife_yaw);
  }
  f["knife"] = arr.knife_flat ? "flat on the counter"
               : arr.block    ? "in a block"
                              : "handle over an edge";
  f["food_on"] = arr.board ? "board" : "counter";
  f["food"] = food.type;
  if (!food.fits_board) f["yaw_deg"] = round_to(food_yaw * 180 / kPi, 10);
  const std::string arm = optional_property(d, "arm", {"left", "right"}, f["arm"]);
  const std::string technique =
      food.techniques.empty()
          ? ""
          : optional_property(variant, "technique", food.techniques, f["technique"]);
  w.designator = fmt::format("(an action (type cutting) (object (an object (type {}))){}{})",
                             food.type, arm, technique);
  f["size_scale"] = {round_to(size[0] / base_size[0], 1e3), round_to(size[1] / base_size[1], 1e3),
                     round_to(size[2] / base_size[2], 1e3)};
}

/// A pour's scene: three places along the counter, as in the shipped scenes: the source 0.25 m
/// to one side of the target, the third container (present with probability 0.7) 0.2 m to the
/// other; each moved by up to 3 cm, at its own yaw. The source stands as far from the middle of
/// the other counter's work instead when `elsewhere` is that counter's place. From `variant`: a
/// quarter of the cups poured from are glasses, and the target is a cup, a glass or a bowl
/// (0.6, 0.2, 0.2), at their knowledge's sizes but for the cups.
void draw_pour(Draw& d, Draw& variant, bool from_bottle, const std::optional<Place>& elsewhere,
               Work& w, nlohmann::json& f) {
  const Place& p = w.p;
  const double across = w.across, wy = w.wy, yaw = w.yaw;
  std::string& objects = w.objects;
  const double lane = p.pour_x + across;
  const double ys[] = {wy - 0.25, wy, wy + 0.2};
  const auto jitter = [&] { return d.uniform(-0.03, 0.03); };
  const double scale = d.uniform(0.9, 1.1);
  const double s = variant.uniform();
  const std::string source_type = from_bottle ? "bottle"
                                  : s < 0.6   ? "cup"
                                  : s < 0.8   ? "glass"
                                  : s < 0.9   ? "mug"
                                              : "pitcher";
  // The pitcher pours into the bowl only: with the campaign's 280 ml in it, its content leaves
  // it at 85 degrees in one surge, which spills 3.5 % beside a cup even by its spout.
  const double u = variant.uniform();
  const std::string target_type = source_type == "pitcher" ? "bowl"
                                  : u < 0.5                ? "cup"
                                  : u < 0.7                ? "glass"
                                  : u < 0.85               ? "bowl"
                                                           : "mug";
  // A mug stands at any yaw (it has a body grasp too); a pitcher, taken by its handle only,
  // with the handle on the robot's half, from its right (the knowledge's -y side) round to its
  // left; it holds 280 ml (a cup's worth), not the litre and more it could.
  const double source_yaw = source_type == "mug"       ? variant.uniform(-kPi, kPi)
                            : source_type == "pitcher" ? yaw + variant.uniform(-kPi, 0.0)
                                                       : yaw;
  const std::string source_fill = source_type == "pitcher" ? ", fill: 0.15" : "";
  const std::string source = source_type + "-1", target = target_type + "-2";
  const std::string other = from_bottle ? "cup-1" : "bottle-1";
  const bool third = d.chance(0.7);
  const std::array<double, 3> cup{0.080 * scale, 0.081 * scale, 0.088 * scale};
  const auto sized = [&](const std::string& type) { return type == "cup" ? size_of(cup) : ""; };
  const double source_x = elsewhere ? elsewhere->pour_x : lane;
  const double source_y = elsewhere ? elsewhere->work_y - 0.25 : ys[0];
  objects += entry(source, source_type, source_x + jitter(), source_y + jitter(), source_yaw,
                   sized(source_type) + source_fill);
  f["source_on"] = elsewhere ? "the other counter" : "the same counter";
  objects += entry(target, target_type, lane + jitter(), ys[1] + jitter(), d.uniform(-kPi, kPi),
                   sized(target_type) + ", fill: 0");
  if (third)
    objects += entry(other, from_bottle ? "cup" : "bottle", lane + jitter(), ys[2] + jitter(),
                     d.uniform(-kPi, kPi));
  const std::string side =
      optional_property(d, "side", {"front", "back", "left", "right"}, f["side"]);
  w.designator = fmt::format(
      "(an action (type pouring) (source (an object (name {}))) (object (an object (name "
      "{}))){})",
      source, target, side);
  f["cup_scale"] = round_to(scale, 1e3);
  f["third_container"] = third;
  f["source_type"] = source_type;
  f["target_type"] = target_type;
}

}  // namespace

CampaignTrial draw_trial(std::uint64_t seed, int index, const Kitchen& kitchen) {
  if (index < 0) throw InputError(fmt::format("campaign: trial index {} is negative", index));
  Draw d(seed, index);
  CampaignTrial t;
  t.index = index;
  static const char* kinds[] = {"cut-bread", "cut-weisswurst", "pour-cup", "pour-bottle"};
  t.kind = kinds[d.pick(4)];
  t.location = d.chance(0.5) ? "island" : "sink";
  const Place p = place_of(t.location);
  // The robot starts up to 0.3 m along the counter and 0.02 to 0.12 m back from where the
  // thesis' robot stands, turned by up to 0.15 rad; the work is moved up to 0.15 m along the
  // counter and 0.04 m across it.
  const double start_along = d.uniform(-0.3, 0.3), start_back = d.uniform(0.02, 0.12);
  const double start_turn = d.uniform(-0.15, 0.15);
  // (The island ends 0.38 m before its centre line's pour source: pours there stay on it.)
  const bool pour = t.kind == "pour-cup" || t.kind == "pour-bottle";
  const double along = d.uniform(pour && t.location == "island" ? -0.08 : -0.15, 0.15);
  const double across = d.uniform(-0.04, 0.04);
  const double yaw = d.uniform(-kPi, kPi);  // of the food or the containers
  const double wx = p.work_x + across, wy = p.work_y + along;
  nlohmann::json f = {
      {"start_along_m", round_to(start_along, 1e4)}, {"start_back_m", round_to(start_back, 1e4)},
      {"start_turn_rad", round_to(start_turn, 1e4)}, {"work_along_m", round_to(along, 1e4)},
      {"work_across_m", round_to(across, 1e4)},      {"yaw_deg", round_to(yaw * 180 / kPi, 10)}};
  Work w{p, across, wx, wy, yaw, "", ""};
  // The types and techniques drawn have a stream of their own too.
  Draw variant(seed + 0x2545F4914F6CDD1Dull, index);
  if (t.kind == "cut-bread" || t.kind == "cut-weisswurst") {
    Draw own(seed + 0x5DEECE66Dull, index);  // the arrangement's own stream
    const FoodKind& food = draw_food(variant, t.kind == "cut-bread");
    draw_cut(d, variant, food, draw_arrangement(own, food, p, wy), w, f);
  } else {
    // A fifth of the sources on the other counter (their own stream, as the cut's arrangement).
    Draw own(seed + 0x5DEECE66Dull, index);
    const std::optional<Place> elsewhere =
        own.chance(0.2) ? std::optional(place_of(t.location == "sink" ? "island" : "sink"))
                        : std::nullopt;
    draw_pour(d, variant, t.kind == "pour-bottle", elsewhere, w, f);
  }
  // The robot's base: `back` away from the counter, `along` to its side; or, in half the
  // trials, anywhere free in the kitchen (drawn last: the other factors are as without it).
  const double c = std::cos(p.base_yaw), s = std::sin(p.base_yaw);
  std::array<double, 3> base = {p.base_x - start_back * c - start_along * s,
                                p.base_y - start_back * s + start_along * c,
                                p.base_yaw + start_turn};
  const bool anywhere = d.chance(0.5);
  f["start"] = anywhere ? "anywhere" : "near";
  if (anywhere) {
    base = free_start(d, kitchen);
    f["start_pose"] = {round_to(base[0], 1e4), round_to(base[1], 1e4), round_to(base[2], 1e4)};
  }
  t.scene = fmt::format(
      "robot:\n  base: {{x: {:.4f}, y: {:.4f}, yaw: {:.4f}}}\n  torso: 0.3\nobjects:\n{}", base[0],
      base[1], base[2], w.objects);
  t.designator = w.designator;
  t.factors = f;
  return t;
}

nlohmann::json run_trial(const CampaignTrial& t, const WorldModelPtr& model,
                         const FaultSettings& faults, const PerformOptions& options) {
  nlohmann::json r = {{"trial", t.index},           {"kind", t.kind},
                      {"location", t.location},     {"factors", t.factors},
                      {"designator", t.designator}, {"scene", t.scene}};
  try {
    World world = World::from_scene(
        model, Scene::from_yaml_string(t.scene, fmt::format("trial {} scene", t.index)));
    world.settle(3.0);
    EpisodeLog log;
    SimulatedRobot robot(world, log);
    if (faults.any()) robot.inject_faults(faults, static_cast<std::uint64_t>(t.index));
    const Outcome o = perform(parse_designator(t.designator), robot, log, options);
    r["success"] = o.success;
    r["failure"] = o.failure;
    r["detail"] = o.detail;
    r["result"] = o.to_json();
  } catch (const InputError& e) {
    r["success"] = false;
    r["failure"] = "scene-refused";
    r["detail"] = e.what();
  }
  return r;
}

std::vector<int> shard_indices(int trials, int shard, int shards) {
  if (trials < 0 || shards < 1 || shard < 1 || shard > shards)
    throw InputError(fmt::format("--shard {}/{} of {} trials: it must be I/K with 1 <= I <= K",
                                 shard, shards, trials));
  std::vector<int> out;
  for (int i = shard - 1; i < trials; i += shards) out.push_back(i);
  return out;
}

std::array<double, 2> wilson_interval(int k, int n) {
  if (n <= 0) return {0, 1};
  constexpr double z = 1.959963984540054;
  const double p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {
/// "cucumber", "cucumber halving": the food, and the technique the designator names.
std::string object_bin(const std::string& food, const std::string& technique) {
  return technique == "inferred" ? food : food + " " + technique;
}
}  // namespace

nlohmann::json campaign_summary(const std::vector<nlohmann::json>& records, double wall_time_s) {
  int succeeded = 0;
  std::map<std::string, int> failures;
  std::map<std::string, std::map<std::string, std::array<int, 2>>> by;  // factor -> bin -> (n, k)
  const auto bin = [](double v, double width, const char* unit) {
    const double lo = std::floor(std::abs(v) / width) * width;
    return fmt::format("{:g}-{:g} {}", lo, lo + width, unit);
  };
  for (const nlohmann::json& r : records) {
    const bool ok = r.at("success").get<bool>();
    succeeded += ok;
    if (!ok) ++failures[r.at("failure").get<std::string>()];
    const nlohmann::json& f = r.at("factors");
    const std::string bins[][2] = {
        {"kind", r.at("kind")},
        {"location", r.at("location")},
        {"yaw", bin(f.at("yaw_deg").get<double>(), 45, "deg")},
        {"start", f.value("start", "near")},
        {"arrangement",
         r.at("kind").get<std::string>().starts_with("cut")
             ? fmt::format("knife {}, food on {}", f.value("knife", "handle over an edge"),
                           f.value("food_on", "board"))
             : fmt::format("source on {}", f.value("source_on", "the same counter"))},
        {"objects",
         r.at("kind").get<std::string>().starts_with("cut")
             ? object_bin(f.value("food", r.at("kind").get<std::string>().substr(4)),
                          f.value("technique", "inferred"))
             : fmt::format("{} into {}",
                           f.value("source_type", r.at("kind").get<std::string>().substr(5)),
                           f.value("target_type", "cup"))},
        {"start along", f.value("start", "near") == "near"
                            ? bin(f.at("start_along_m").get<double>(), 0.1, "m along")
                            : "anywhere"}};
    for (const auto& [factor, value] : bins) {
      auto& cell = by[factor][value];
      ++cell[0];
      cell[1] += ok;
    }
  }
  const int n = static_cast<int>(records.size());
  const auto ci = wilson_interval(succeeded, n);
  nlohmann::json by_json = nlohmann::json::object();
  for (const auto& [factor, cells] : by)
    for (const auto& [value, cell] : cells)
      by_json[factor][value] = {{"trials", cell[0]}, {"succeeded", cell[1]}};
  return {{"trials", n},
          {"succeeded", succeeded},
          {"success_rate", n ? round_to(static_cast<double>(succeeded) / n, 1e4) : 0.0},
          {"ci95", {round_to(ci[0], 1e4), round_to(ci[1], 1e4)}},
          {"failures", failures},
          {"wall_time_s", round_to(wall_time_s, 100)},
          {"by", by_json}};
}

std::string summary_table(const nlohmann::json& s) {
  std::string out = fmt::format(
      "{} of {} trials succeeded: {:.1f} % (95 % interval {:.1f} to {:.1f} %), {:.1f} s wall\n",
      s["succeeded"].get<int>(), s["trials"].get<int>(), 100 * s["success_rate"].get<double>(),
      100 * s["ci95"][0].get<double>(), 100 * s["ci95"][1].get<double>(),
      s["wall_time_s"].get<double>());
  for (const auto& [factor, cells] : s["by"].items()) {
    out += fmt::format("  by {}:\n", factor);
    for (const auto& [value, cell] : cells.items())
      out += fmt::format("    {:<16} {:>4} of {:>4}\n", value, cell["succeeded"].get<int>(),
                         cell["trials"].get<int>());
  }
  if (!s["failures"].empty()) out += "  failures:\n";
  for (const auto& [name, count] : s["failures"].items())
    out += fmt::format("    {:<34} {:>4}\n", name, count.get<int>());
  return out;
}

}  // namespace cutpour

namespace cutpour {
namespace {

void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgb8 colour) {
  for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) image.set(x, y, colour);
}

constexpr Rgb8 kCutColour{230, 140, 40}, kPourColour{70, 150, 230};

/// One panel: per bin of `factor` (from `lo`, `bins` of `width`), a cutting and a pouring bar.
void draw_panel(Image& image, int left, const std::vector<nlohmann::json>& records,
                const std::string& factor, double lo, double width, int bins,
                const std::string& title, const std::string& unit) {
  constexpr int kTop = 40, kBottom = 360, kPanelWidth = 440;
  const Rgb8 axis{200, 200, 200};
  std::vector<std::array<int, 4>> cells(bins);  // cut trials, cut successes, pour ..., pour ...
  for (const nlohmann::json& r : records) {
    const double v = r.at("factors").at(factor).get<double>();
    const int b = std::clamp(static_cast<int>(std::floor((v - lo) / width)), 0, bins - 1);
    const int offset = r.at("kind").get<std::string>().starts_with("cut") ? 0 : 2;
    ++cells[b][offset];
    cells[b][offset + 1] += r.at("success").get<bool>();
  }
  draw_text(image, left, 8, title, 2);
  for (int pct : {0, 50, 100}) {
    const int y = kBottom - (kBottom - kTop) * pct / 100;
    fill_rect(image, left + 40, y, left + kPanelWidth, y + 1, {70, 70, 70});
    draw_text(image, left, y - 6, fmt::format("{}%", pct), 1, axis);
  }
  const int slot = (kPanelWidth - 40) / bins;
  for (int b = 0; b < bins; ++b) {
    const int x = left + 40 + b * slot;
    for (int kind = 0; kind < 2; ++kind) {
      const int n = cells[b][2 * kind], k = cells[b][2 * kind + 1];
      if (n == 0) continue;
      const int bar_left = x + 2 + kind * (slot - 4) / 2, bar_right = bar_left + (slot - 4) / 2 - 1;
      const int top = kBottom - (kBottom - kTop) * k / n;
      fill_rect(image, bar_left, std::min(top, kBottom - 2), bar_right, kBottom,
                kind == 0 ? kCutColour : kPourColour);
      draw_text(image, bar_left, kBottom + 4 + 10 * kind, std::to_string(n), 1,
                kind == 0 ? kCutColour : kPourColour);
    }
    draw_text(image, x, kBottom + 28, fmt::format("{:g}", round_to(lo + b * width, 1e6)), 1, axis);
  }
  const int unit_width = 6 * static_cast<int>(unit.size());  // the font's characters, scale 1
  draw_text(image, left + kPanelWidth - unit_width, kBottom + 42, unit, 1, axis);
}

}  // namespace

Image campaign_plot(const std::vector<nlohmann::json>& records) {
  Image image(960, 420, {28, 28, 32});
  draw_panel(image, 20, records, "yaw_deg", -180, 30, 12, "success by yaw", "yaw (deg)");
  draw_panel(image, 500, records, "work_along_m", -0.15, 0.05, 6, "success by place",
             "along the counter (m)");
  fill_rect(image, 20, 404, 30, 414, kCutColour);
  draw_text(image, 34, 404, "cutting", 1, kCutColour);
  fill_rect(image, 100, 404, 110, 414, kPourColour);
  draw_text(image, 114, 404, "pouring (labels: trials per bar)", 1, kPourColour);
  return image;
}

}  // namespace cutpour
