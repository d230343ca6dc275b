#pragma once
/// The steps of the two richest grounding rules, each usable (and tested) on its own with a
/// WorldView of any state: enumerate the ways the designator can be carried out (choices, best
/// first), build the resolved action of one choice (trajectories included), and explain it.
/// resolve() is these three in a row.
#include <optional>
#include <string>
#include <vector>

#include "cutpour/designators/designator.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/reasoning/action.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

/// One way to cut: which food, knife, arms, grasp and blade direction, and the cut plan.
struct CutChoice {
  ObjectState food, tool;
  Arm arm = Arm::Right;                ///< holds the knife
  Arm holder = Arm::Left;              ///< holds the food
  std::string grasp;                   ///< the knife's grasp, "held" when already in the hand
  bool turned = false;                 ///< the grasp with the hand rolled half a turn
  std::optional<Pose> gripper_T_tool;  ///< how the knife is held, when it is
  bool tip_away = true;
  Pose map_T_work = Pose::Identity();  ///< the food's work frame
  Vec3 work_size = Vec3::Zero();
  double hold_offset = 0;  ///< the holding hand's distance from the centre (m)
  CutTechnique technique = CutTechnique::Slicing;
  bool halves_again = false;  ///< quartering a round food: halved, then each half (CutDetails)
  CutPlan plan;
  std::string tool_why;  ///< how the knife was found
  size_t foods = 1;      ///< how many objects matched the designator's object
};

/// Every way to carry out a cutting designator in this world, best first. Why there is none is
/// noted in `failure` (the first reason found); an empty result with no reason cannot happen.
std::vector<CutChoice> cut_choices(const Designator& cutting, const WorldView& w, const Pose& base,
                                   std::optional<Failure>& failure);
/// The cutting action of one choice, every trajectory segment included.
ResolvedAction cut_action(const CutChoice& c, const WorldView& w, const Pose& base);
/// Fills in a.explanations: why each inferred property of the choice is what it is.
void explain_cut(const CutChoice& c, const Designator& cutting, const WorldView& w,
                 ResolvedAction& a);

/// One way to pour: which target, source, arm, side and grasp.
struct PourChoice {
  ObjectState target, source;
  Arm arm = Arm::Right;
  PourSide side = PourSide::Front;
  std::string grasp;             ///< the source's grasp, "held" when already in the hand
  bool grasp_of_handle = false;  ///< the grasp takes one of the source's handles
  int grasp_rank = 0;            ///< 0 best: pouring.cpp's RankedGrasp
  int source_turn = 0;  ///< quarter turns of the source on its way (its handles off the stream)
  std::optional<Pose> gripper_T_source;  ///< how the source is held, when it is
  Pose map_T_grasp = Pose::Identity();   ///< where the hand takes the source (or is now)
  std::vector<std::string> sides_tried;  ///< the order sides were tried in
  size_t targets = 1;
  /// A source poured with both hands (PourSpec::hands 2): the other arm, the handle its hand
  /// takes and where. `arm` leads: its hand's poses are the pour's, the other's keep their place
  /// to them.
  std::optional<Arm> second_arm;
  std::string second_grasp;
  Pose map_T_second_grasp = Pose::Identity();
};

std::vector<PourChoice> pour_choices(const Designator& pouring, const WorldView& w,
                                     const Pose& base, std::optional<Failure>& failure);
ResolvedAction pour_action(const PourChoice& c, const Designator& pouring, const WorldView& w,
                           const Pose& base);
void explain_pour(const PourChoice& c, const Designator& pouring, const WorldView& w,
                  ResolvedAction& a);

}  // namespace cutpour
