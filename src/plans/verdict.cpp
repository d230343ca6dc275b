#include "cutpour/plans/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cutpour/fluid/fluid.hpp"

namespace cutpour {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const ObjectState* find(const std::vector<ObjectState>& objects, const std::string& name) {
  for (const ObjectState& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// How far the food's held end moved: of its two ends along x, the one that stayed (cutting
/// takes slices off the other).
double held_end_moved(const ObjectState& before, const ObjectState& after) {
  double best = std::numeric_limits<double>::infinity();
  for (double side : {-1.0, 1.0}) {
    const Vec3 a = before.pose * Vec3(side * before.size.x() / 2, 0, 0);
    const Vec3 b = after.pose * Vec3(side * after.size.x() / 2, 0, 0);
    best = std::min(best, (a - b).norm());
  }
  return best;
}

// To a decimal unit (0.1, 1e-5): divided by its inverse, so that 1.7 prints as 1.7.
double round_to(double v, double unit) {
  const double per = std::round(1 / unit);
  return std::round(v * per) / per;
}

/// How far an object's z axis leans from `up` (the vertical, or how it stood at the start).
double tilt_deg(const ObjectState& o, const Vec3& up = Vec3::UnitZ()) {
  return std::acos(std::clamp(o.pose.linear().col(2).dot(up), -1.0, 1.0)) / kDeg;
}

}  // namespace

std::vector<Violation> judge_world(const std::vector<ObjectState>& start,
                                   const std::vector<ObjectState>& end, const ObjectRoles& roles,
                                   const std::map<std::string, std::string>& causes,
                                   const VerdictRules& rules) {
  std::vector<Violation> out;
  for (const ObjectState& before : start) {
    const std::string& name = before.name;
    const auto cause = causes.find(name);
    const std::string because = cause == causes.end() ? "" : "; " + cause->second;
    const ObjectState* after = find(end, name);
    if (!after) {
      out.push_back({name, "vanished", 0, 0, fmt::format("{} is no longer in the world", name)});
      continue;
    }
    const double moved = translation_distance(before.pose, after->pose);
    const double turned = rotation_distance(before.pose, after->pose) / kDeg;
    auto violate = [&](const char* rule, const std::string& what) {
      out.push_back({name, rule, moved, turned,
                     fmt::format("{} {} (moved {:.3f} m, turned {:.1f} deg){}", name, what, moved,
                                 turned, because)});
    };
    const auto must_hold = roles.held.find(name);
    if (must_hold != roles.held.end()) {
      if (after->held_by != must_hold->second)
        violate("not-held", fmt::format("is not in the {} hand", arm_name(must_hold->second)));
      continue;
    }
    if (after->held_by) {
      violate("still-held", fmt::format("is still in the {} hand", arm_name(*after->held_by)));
      continue;
    }
    // Where it already was at the start (on the floor, say) it may stay, untouched.
    const bool stayed = moved <= rules.move_tolerance && turned <= rules.turn_tolerance_deg &&
                        after->supported_by == before.supported_by;
    if (after->supported_by == "floor" && !stayed) {
      violate("on-floor", "ended on the floor");
      continue;
    }
    if (after->supported_by.empty() && !stayed) {
      violate("unsupported", "rests on no surface or object");
      continue;
    }
    // What it took up and returned stands as it stood (upright, or a knife in its block); what
    // it placed stands upright.
    if (contains(roles.returned, name) || contains(roles.placed, name)) {
      const bool returned = contains(roles.returned, name);
      const double tilt =
          tilt_deg(*after, returned ? before.pose.linear().col(2) : Vec3(Vec3::UnitZ()));
      if (tilt > rules.upright_tolerance_deg)
        violate("not-upright", fmt::format("is tilted {:.1f} deg from {}", tilt,
                                           returned ? "how it stood" : "upright"));
      continue;
    }
    if (roles.food == name) {
      // Judged from where the plan laid it down to cut it, when it did.
      ObjectState laid = before;
      if (roles.food_laid) laid.pose = *roles.food_laid;
      const std::string on = roles.food_laid_on.value_or(before.supported_by);
      // A round food's piece turns over where it lies once let go (onto its cut face or its
      // side, as a halved apple does): its centre within its diameter, not rolled away; a
      // wedge, a half cut again where it lay, within its diameter and half its height.
      const auto within = [&](const EllipsoidPiece& p) {
        return std::max(rules.food_tolerance, p.whole.x() + (p.cut_in_z() ? p.whole.z() / 2 : 0));
      };
      const bool left = after->piece
                            ? translation_distance(laid.pose, after->pose) > within(*after->piece)
                            : held_end_moved(laid, *after) > rules.food_tolerance;
      if (left || after->supported_by != on)
        violate("food-moved", fmt::format("left where it was held on {}", on));
      continue;
    }
    if (moved > rules.move_tolerance || turned > rules.turn_tolerance_deg)
      violate("moved", "was disturbed");
  }
  for (const ObjectState& o : end) {
    if (find(start, o.name)) continue;
    if (o.supported_by == "floor")
      out.push_back({o.name, "on-floor", 0, 0, fmt::format("{} (new) ended on the floor", o.name)});
    else if (o.supported_by.empty() && !o.held_by)
      out.push_back({o.name, "unsupported", 0, 0,
                     fmt::format("{} (new) rests on no surface or object", o.name)});
  }
  return out;
}

bool at_rest(const ObjectState& o) {
  return o.linear_velocity.norm() < 0.01 && o.angular_velocity.norm() < 0.1;
}

CutOutcome measure_cut(const std::vector<ObjectState>& start, const std::vector<ObjectState>& end,
                       const std::string& food, int slices_planned, double thickness,
                       const std::optional<std::string>& laid_on) {
  CutOutcome c;
  c.slices_planned = slices_planned;
  c.thickness_planned = thickness;
  const ObjectState* whole = find(start, food);
  if (!whole) return c;
  double mass = 0, lightest = INFINITY, heaviest = 0;
  int pieces = 0, thick = 0;
  for (const ObjectState& o : end) {
    const bool slice = o.name.starts_with(food + "-slice-") && !find(start, o.name);
    if (o.name == food || slice) {
      mass += o.mass, ++pieces;
      lightest = std::min(lightest, o.mass), heaviest = std::max(heaviest, o.mass);
    }
    if (!slice) continue;
    ++c.slices_made;
    // A wedge of a quartered round food has no thickness: its mass is what is judged.
    if (!o.piece || !o.piece->cut_in_z()) {
      ++thick;
      c.slice_thickness_mean += o.size.x();
      c.slice_thickness_max_error =
          std::max(c.slice_thickness_max_error, std::abs(o.size.x() - thickness));
    }
    if (o.supported_by != laid_on.value_or(whole->supported_by) || !at_rest(o))
      c.not_on_support.push_back(o.name);
  }
  if (thick > 0) c.slice_thickness_mean /= thick;
  if (pieces > 1) c.piece_mass_spread = (heaviest - lightest) / (mass / pieces);
  c.mass_conserved = whole->mass > 0 ? std::abs(mass - whole->mass) / whole->mass : 0;
  return c;
}

std::string CutOutcome::shortfall(double tolerance) const {
  std::vector<std::string> missing;
  if (slices_made != slices_planned)
    missing.push_back(fmt::format("{} of {} slices made", slices_made, slices_planned));
  if (slices_made > 0 && slice_thickness_max_error > tolerance)
    missing.push_back(fmt::format("a slice is {:.4f} m off the planned {:.4f} m",
                                  slice_thickness_max_error, thickness_planned));
  if (!not_on_support.empty())
    missing.push_back(
        fmt::format("not at rest where the food lay: {}", fmt::join(not_on_support, ", ")));
  if (equal_within && piece_mass_spread > *equal_within)
    missing.push_back(
        fmt::format("the pieces' masses differ by {:.1f} % of their mean (at most {:.0f} %)",
                    piece_mass_spread * 100, *equal_within * 100));
  if (mass_conserved > 0.01)
    missing.push_back(fmt::format("the pieces' mass is {:.1f} % off", mass_conserved * 100));
  return fmt::format("{}", fmt::join(missing, "; "));
}

nlohmann::json CutOutcome::to_json() const {
  nlohmann::json j = {{"slices_made", slices_made},
                      {"slice_thickness_mean", round_to(slice_thickness_mean, 1e-5)},
                      {"slice_thickness_max_error", round_to(slice_thickness_max_error, 1e-5)},
                      {"mass_conserved", round_to(mass_conserved, 1e-6)},
                      {"slices_not_on_support", not_on_support}};
  if (equal_within) j["piece_mass_spread"] = round_to(piece_mass_spread, 1e-4);
  return j;
}

PourOutcome measure_pour(const std::vector<ObjectState>& start, const std::vector<ObjectState>& end,
                         const std::string& source, const std::string& target,
                         std::optional<double> requested_ml) {
  PourOutcome p;
  p.requested_ml = requested_ml;
  auto ml = [](const std::vector<ObjectState>& objects, const std::string& name) {
    const ObjectState* o = find(objects, name);
    return o ? o->liquid_ml : 0.0;
  };
  auto in_containers = [](const std::vector<ObjectState>& objects) {
    double sum = 0;
    for (const ObjectState& o : objects) sum += o.liquid_ml;
    return sum;
  };
  p.liquid_ml = ml(start, source);
  p.remaining_ml = ml(end, source);
  p.poured_ml = ml(end, target) - ml(start, target);
  p.spilled_ml = std::max(0.0, in_containers(start) - in_containers(end));
  return p;
}

std::string PourOutcome::shortfall() const {
  std::vector<std::string> missing;
  const double left = liquid_ml - remaining_ml;
  if (liquid_ml <= 0)
    missing.push_back("the source held no liquid");
  else if (poured_ml <= 0)
    missing.push_back("no liquid reached the target");
  else if (poured_ml < 0.95 * left)
    missing.push_back(fmt::format("{:.1f} of the {:.1f} ml that left the source are in the target",
                                  poured_ml, left));
  if (spilled_ml > 0.02 * liquid_ml)
    missing.push_back(fmt::format("{:.1f} ml ({:.1f} %) spilled", spilled_ml,
                                  100 * spilled_ml / std::max(liquid_ml, 1e-9)));
  if (requested_ml && std::abs(poured_ml - *requested_ml) > 0.05 * liquid_ml)
    missing.push_back(
        fmt::format("{:.1f} ml poured of the {:.1f} ml requested", poured_ml, *requested_ml));
  return fmt::format("{}", fmt::join(missing, "; "));
}

nlohmann::json PourOutcome::to_json() const {
  return {{"liquid_ml", round_to(liquid_ml, 0.1)},
          {"poured_ml", round_to(poured_ml, 0.1)},
          {"spilled_ml", round_to(spilled_ml, 0.1)},
          {"remaining_ml", round_to(remaining_ml, 0.1)},
          {"requested_ml",
           requested_ml ? nlohmann::json(round_to(*requested_ml, 0.1)) : nlohmann::json()}};
}

OnsetMeter::OnsetMeter(const World& world, const std::string& source)
    : world_(world), source_(source) {
  const std::vector<bool> in = in_source();
  for (size_t i = 0; i < in.size(); ++i)
    if (in[i]) left_.push_back({i, -1});
}

void OnsetMeter::update(std::optional<double> tilt) {
  const std::vector<bool> in = in_source();
  for (auto& [i, at] : left_)
    if (in[i])
      at = -1;
    else if (at < 0 && tilt)
      at = *tilt;
}

std::optional<double> OnsetMeter::onset() const {
  std::vector<double> tilts;
  for (const auto& [i, at] : left_)
    if (at >= 0) tilts.push_back(at);
  const int follow = std::max(1, static_cast<int>(std::lround(0.01 * left_.size())));
  const double a = fluid::pour_onset(tilts, follow, 5 * std::numbers::pi / 180);
  return a >= 0 ? std::optional(a) : std::nullopt;
}

std::vector<bool> OnsetMeter::in_source() const {
  const ObjectState s = world_.object(source_);
  const ObjectType& type = world_.knowledge().type(s.type);
  const fluid::Container cavity{s.size, type.wall_thickness, type.spout};
  const Pose source_T_map = s.pose.inverse();
  std::vector<bool> in;
  for (const Vec3& x : world_.liquid().positions)
    in.push_back(fluid::in_cavity(cavity, Pose::Identity(), source_T_map * x, 0));
  return in;
}

}  // namespace cutpour
