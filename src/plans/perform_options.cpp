#include <string>

#include "cutpour/plans/plans.hpp"
#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {
namespace {

/// Sets the value of `key` in `node` when it is there: a number within [lo, hi] (a whole one
/// for an int).
struct Setter {
  const YamlInput& in;
  const YAML::Node& node;
  void operator()(const char* key, double& value, double lo, double hi) const {
    if (node[key]) value = in.number(node[key], key, lo, hi);
  }
  void operator()(const char* key, int& value, int lo, int hi) const {
    if (node[key]) value = static_cast<int>(in.whole_number(node[key], key, lo, hi));
  }
};

VerdictRules read_rules(const YamlInput& in, const YAML::Node& node) {
  in.require_map(node, "verdict",
                 {"move-tolerance", "turn-tolerance", "food-tolerance", "upright-tolerance"});
  VerdictRules r;
  const Setter set{in, node};
  set("move-tolerance", r.move_tolerance, 0, 1);
  set("turn-tolerance", r.turn_tolerance_deg, 0, 180);
  set("food-tolerance", r.food_tolerance, 0, 1);
  set("upright-tolerance", r.upright_tolerance_deg, 0, 90);
  return r;
}

PerformOptions read(const YamlInput& in) {
  const YAML::Node& root = in.root();
  in.require_map(root, "plans file",
                 {"max-alternatives", "detect-attempts",   "choose-base",    "settle-time",
                  "max-sim-time",     "max-wall-time",     "verdict",        "motion-retries",
                  "tilt-tries",       "back-off",          "nearby",         "place-drop",
                  "pour-step",        "slow-before-onset", "tilt-back-step", "max-pour-time",
                  "drip-time",        "full-fraction",     "cut-through",    "reach-ahead",
                  "base-search-step", "torso-step"});
  PerformOptions o;
  const Setter set{in, root};
  set("max-alternatives", o.max_alternatives, 1, 100);
  set("detect-attempts", o.detect_attempts, 1, 100);
  if (root["choose-base"]) o.choose_base = in.boolean(root["choose-base"], "choose-base");
  set("settle-time", o.settle_time, 0, 60);
  set("max-sim-time", o.max_sim_time, 1, 86400);
  set("max-wall-time", o.max_wall_time, 1, 86400);
  if (root["verdict"]) o.rules = read_rules(in, root["verdict"]);
  PlanParams& p = o.plan;
  set("motion-retries", p.motion_retries, 0, 20);
  set("tilt-tries", p.tilt_tries, 1, 100);
  set("back-off", p.back_off, 0, 0.5);
  set("nearby", p.nearby, 0, 0.5);
  set("place-drop", p.place_drop, 0, 0.05);
  set("pour-step", p.pour_step, 0.005, 1);
  set("slow-before-onset", p.slow_before_onset_deg, 0, 90);
  set("tilt-back-step", p.tilt_back_step_deg, 0.5, 90);
  set("max-pour-time", p.max_pour_time, 1, 600);
  set("drip-time", p.drip_time, 0, 10);
  set("full-fraction", p.full_fraction, 0.1, 1);
  set("cut-through", p.cut_through, 0, 0.01);
  set("reach-ahead", p.reach_ahead, 0.2, 1.2);
  set("base-search-step", p.base_search_step, 0, 0.5);
  set("torso-step", p.torso_step, 0.01, 0.35);
  return o;
}

}  // namespace

PerformOptions PerformOptions::from_yaml_string(const std::string& text,
                                                const std::string& source) {
  return read(YamlInput(text, source));
}

PerformOptions PerformOptions::from_yaml_file(const std::string& path) {
  return read(YamlInput::from_file(path));
}

}  // namespace cutpour
