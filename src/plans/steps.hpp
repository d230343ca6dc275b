#pragma once
/// The plans' shared steps (src/plans/ only): what one perform() call carries, the motions every
/// plan is made of, the per-type plans and the recoveries, each in its own file:
///   motions.cpp     arm motions of a phase, retries, atomic motions, parking
///   handling.cpp    detecting, taking up, putting back, laying down, holding
///   placement.cpp   where to stand (Projection in projection.cpp)
///   cut.cpp, pour.cpp, actions.cpp   the plans per action type, and their table
///   preparations.cpp  a knife laid at a counter's edge before the cut and back after it
///   recoveries.cpp  the recovery table and what each recovery does
///   outcome.cpp     the end of an episode and the verdict; perform.cpp the alternatives
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cutpour/log/events.hpp"
#include "cutpour/plans/plans.hpp"
#include "cutpour/plans/recovery.hpp"

namespace cutpour::steps {

inline constexpr double kDeg = 3.14159265358979323846 / 180;

/// What one perform() call carries between its steps and alternatives.
struct Context {
  const PerformOptions& options;
  EpisodeLog& log;
  int retries = 0;
  std::map<std::string, Pose> picked_from;  ///< where each object the robot took up lay
  /// Slices this episode made before its last cutting alternative began (an earlier one
  /// failed partway): the verdict expects them too.
  int slices_before_last = 0;
  std::optional<Pose> food_laid;  ///< where the plan laid the food down, turned, to cut it
  std::optional<std::string> food_laid_on;  ///< what it put the food on (a board), when it did
  /// What the robot laid down itself this episode (a knife laid at an edge): it knows where that
  /// lies without seeing it again.
  std::set<std::string> laid_by_hand;
};

/// A failure record of `f`, what it happened during and at which attempt.
inline void log_failure(EpisodeLog& log, double t, const Failure& f,
                        std::optional<std::string> during = std::nullopt,
                        std::optional<int> attempt = std::nullopt) {
  events::write(log, t, events::FailureRecord{std::string(f.name()), f.what(), during, attempt});
}

// ---- What the robot believes (motions.cpp) ---------------------------------------------------
/// The alternative's segment of `phase` and `role` (of `arm`, when given; it has one).
const TrajectorySegment& segment(const ResolvedAction& a, Phase phase,
                                 SegmentRole role = SegmentRole::Own,
                                 std::optional<Arm> arm = std::nullopt);
const std::string& tool_frame(const World& w, Arm arm);
bool held_in(const World& w, const std::string& object, Arm arm);
bool holds_something(const World& w, Arm arm);
/// What `object` rests on, held or not (a grasped weisswurst still lies on its board).
std::string support_of(const World& w, const std::string& object);
const Manipulation& manipulation_of(const World& w, const std::string& object);

// ---- Motions (motions.cpp) -------------------------------------------------------------------
/// How a phase's motion is made and what it may touch, the same when projected and executed.
ArmMoveRequest request_for(const World& w, const TrajectorySegment& s);
/// Runs `motion`, tried again from where the arm is when it ends short of its goal.
void with_retries(RobotInterface& robot, Context& ctx, const std::string& label,
                  const std::function<void()>& motion);
/// One arm motion as the plan makes it.
struct Move {
  Arm arm;
  Phase phase;
  ArmMoveRequest request;
  std::vector<Pose> poses;
  std::string object;  ///< what the segment acts on (grasped, placed, ...)
  SegmentRole role = SegmentRole::Own;
};
/// The motions the plan makes for an alternative, in order: slices interleaved (up, down, up).
std::vector<Move> planned_moves(const World& w, const ResolvedAction& a);
/// The poses the arm of moves[i] goes on to in straight legs after it, up to its next free move.
std::vector<Pose> straight_legs_after(const std::vector<Move>& moves, size_t i);
/// Carries out a segment: a free move into its first pose (free phases), straight lines for the
/// rest, the free move ending where the segment's legs and `then` can be followed.
void run_segment(RobotInterface& robot, Context& ctx, const TrajectorySegment& s,
                 const std::vector<Pose>& then = {});
/// The alternative's segment of `phase` and `role` (of `arm`, when given), looked ahead at as the
/// plan's moves make it.
void run_segment(RobotInterface& robot, Context& ctx, const ResolvedAction& a, Phase phase,
                 SegmentRole role = SegmentRole::Own, std::optional<Arm> arm = std::nullopt);

/// An atomic action of the language (thesis 5.6), called typed: each arm's poses, in order,
/// and the collision mode. The poses are those the language carries (position and unit
/// quaternion), so that a typed call moves exactly as its designator form.
struct AtomicMotion {
  ActionType type = ActionType::Approaching;
  std::vector<Pose> left, right;
  CollisionMode collision = CollisionMode::AllowAll;
  /// Of a resolved atomic designator.
  static AtomicMotion of(const ResolvedAction& atomic);
};
/// How an atomic motion is made beyond its designator: whether the first pose is reached by a
/// free move (by default unless the hand is within PlanParams::nearby of it), what it may touch,
/// the straight legs after it, and a jump made a free move.
struct AtomicRule {
  std::optional<bool> free_first;
  std::vector<std::string> may_touch;
  std::vector<Pose> then;
  bool free_if_jump = false;
};
/// move-arms-in-sequence, the one plan behind every atomic action.
void move_arms_in_sequence(RobotInterface& robot, Context& ctx, const AtomicMotion& motion,
                           const AtomicRule& rule = {});
/// The atomic action `type` through a phase's poses, with the phase's collision rule.
void atomic_motion(RobotInterface& robot, Context& ctx, ActionType type,
                   const TrajectorySegment& phase, bool free_first = false,
                   const std::vector<Pose>& then = {});
/// Parks (one arm or both); a failure is logged and returned instead of thrown.
std::optional<Failure> try_park(RobotInterface& robot, EpisodeLog& log, const std::string& during,
                                std::optional<Arm> only = std::nullopt);

// ---- Handling objects (handling.cpp) ---------------------------------------------------------
/// Detects `q` looking at `look`, each retry from another torso height (restored after).
std::vector<Detection> detect_with_retries(RobotInterface& robot, Context& ctx,
                                           const PerceptionQuery& q, const Vec3& look);
/// Points the camera at `object` and tells whether enough of it is in view to be detected.
bool in_view(RobotInterface& robot, const std::string& object);
/// Takes `object` up with the pre-grasp, grasp and lift segments of `role`.
void pick_up(RobotInterface& robot, Context& ctx, const ResolvedAction& a,
             const std::string& object, SegmentRole role, Arm arm);
/// Closes the `arm` gripper on `object`. @throws Failure manipulation-low-level-failure when it
/// closes on something else (`what`: "took", "held").
void close_on(RobotInterface& robot, Arm arm, const std::string& object, double effort,
              std::string_view what);
/// A tool pose backed out `distance` along its approach (its x).
Pose backed_out(Pose p, double distance);
/// Where the hand holding `object` (as it holds it now) goes to put it back where the robot took
/// it up: above, on the surface (a little over it, to drop the last millimetres) and back out.
struct PutBackPoses {
  Pose above, place, retreat;
  double retreat_distance = 0;  ///< m back along the hand's approach
};
std::optional<PutBackPoses> put_back_poses(const World& w, const Context& ctx,
                                           const std::string& object, Arm arm,
                                           const Manipulation& m);
/// Puts a held object back where the robot took it up; false when it never took it up.
bool put_back(RobotInterface& robot, Context& ctx, const std::string& object, Arm arm,
              const Manipulation& m);
void hold_food(RobotInterface& robot, Context& ctx, const ResolvedAction& a, Arm holder,
               HoldMode mode, double opening);
/// A pose as the language writes it: "(x y z qx qy qz qw)"; and as a log event's list.
std::string pose_list(const Pose& p);
std::vector<double> pose_values(const Pose& p);
/// The picking-up of `object` with `grasp` (any when empty), in the `arm` hand (else either).
Designator picking_up(const std::string& object, const std::string& grasp,
                      std::optional<Arm> arm = std::nullopt);
/// Takes `object` up with `grasp` (any when empty, in the `arm` hand, else either) from a place
/// that reaches it; the outcome of the picking-up (a failure recorded in it, not thrown).
Outcome take_up(RobotInterface& robot, Context& ctx, const std::string& object,
                const std::string& grasp, std::optional<Arm> arm = std::nullopt);
/// Lays the held `object` down at `location` (a location designator's properties: "(pose ...)",
/// "(on ...)") from a place that reaches it, or from `from` (a base pose and torso height), the
/// arms parked before and after; the outcome of the placing (a failure recorded, not thrown).
Outcome lay_down(RobotInterface& robot, Context& ctx, const std::string& object,
                 const std::string& location,
                 const std::optional<std::pair<Pose, double>>& from = std::nullopt);

// ---- The plans per action type (cut.cpp, pour.cpp, actions.cpp) ------------------------------
Checks cut(RobotInterface& robot, Context& ctx, const ResolvedAction& a);
Checks pour(RobotInterface& robot, Context& ctx, const ResolvedAction& a);
/// Which arms the end of an episode parks: all (what a hand holds stays in it), all but the
/// acting one (it goes on holding), or none (motions and perception leave the arms as they are).
enum class EndPark { All, AllButActing, None };
/// How each action type is carried out, and what the verdict must know of it.
struct Plan {
  ActionType type;
  Checks (*carry_out)(RobotInterface&, Context&, const ResolvedAction&);
  bool needs_placement;  ///< choose a base pose and torso height from which it is reachable
  EndPark end_park;
};
const Plan& plan_of(ActionType type);

// ---- Where to stand (placement.cpp) ----------------------------------------------------------
/// Drives to the placement's base pose (when it is elsewhere) and torso height.
void go_to_placement(const Designator& d, RobotInterface& robot, EpisodeLog& log,
                     const PerformOptions& options);
void go_to_placement(const ResolvedAction& motions, RobotInterface& robot, EpisodeLog& log,
                     const PerformOptions& options);

// ---- Alternatives and the episode (perform.cpp, outcome.cpp) ---------------------------------
/// A key telling alternatives apart, so that none is tried twice.
std::string alternative_key(const ResolvedAction& a);
/// Carries out the designator's alternatives until one has been carried out or none is left.
void try_alternatives(const Designator& d, RobotInterface& robot, Context& ctx, Outcome& out);
/// The failure `f` ends the outcome, and is logged.
void record_failure(Outcome& out, const Failure& f, EpisodeLog& log, double t);
/// The end of every episode: the free arms park, the world settles, the verdict is taken.
void end_episode(RobotInterface& robot, Outcome& out, const Context& ctx,
                 std::optional<ActionType> type);

// ---- Preparations (preparations.cpp) ---------------------------------------------------------
/// A knife laid at a counter's edge to be cut with: it goes back where it lay, with `grasp`, from
/// where the robot took it up (base pose, torso height): the taking up reversed.
struct KnifeLaid {
  std::string knife{}, grasp{};
  Pose where = Pose::Identity();
  std::pair<Pose, double> taken_from{};
  std::optional<Arm> arm{};         ///< the hand that took it up
  Pose at_edge = Pose::Identity();  ///< where it was laid at the edge
};
// Food with no board to go on that lies farther in from the counter's edge than a hand holding
// the knife level reaches (the forearm would be on the counter) is brought nearer first: a
// weisswurst cut with the small knife is reached up to 0.22 m in, not at 0.26 (docs/plans.md).
constexpr double kFoodWithinReach = 0.18;  // m from the edge to the food's centre
constexpr double kFoodBroughtTo = 0.14;
/// Pushes `food`, which no hand takes up, with the closed fingers as food_pushes() says (turned
/// to within `along_enough_deg` of along the nearest edge, then nearer it) until it needs no more
/// push, at most ten times, each the first way a place reaches and both hands come down for; a
/// push stopped short counts and the pushing goes on; a motion failing otherwise ends it
/// (logged). ctx.food_laid is then where it lies. Returns the pushes made.
int push_the_food(RobotInterface& robot, Context& ctx, const std::string& food,
                  double along_enough_deg);
/// Food that lies on no cutting board while the kitchen has one is taken up and put on the
/// nearest board first; with no board, food lying far in on a counter is laid nearer its edge
/// (nearer_place). Both when a hand can take it up (else it is cut where it lies,
/// logged, pushed nearer first when it lies far in).
void put_the_food_where_it_is_cut(const Designator& d, RobotInterface& robot, Context& ctx);
/// Lays the knife a cut would use at a counter's edge when none of the grasps it cuts in can be
/// made where it lies (knife_laying); nothing when that is not needed or cannot help.
/// @throws Failure when it was taken up and could not be laid (it is then put back).
std::optional<KnifeLaid> lay_the_knife_at_an_edge(const Designator& d, RobotInterface& robot,
                                                  Context& ctx);
/// Lays the knife back where it lay before it was laid at the edge; a failure fails `out`.
void lay_the_knife_back(const KnifeLaid& laid, RobotInterface& robot, Context& ctx, Outcome& out);

// ---- Recoveries (recoveries.cpp) -------------------------------------------------------------
/// Before the next alternative: what the hands took up goes back, both arms park.
void put_everything_back(RobotInterface& robot, Context& ctx);
/// Parks `arm`, backing the base away when what it holds is in the way (`during` for the log).
std::optional<Failure> park_holding(RobotInterface& robot, EpisodeLog& log, Arm arm,
                                    const std::string& during);
/// The recoveries when no place reaches a cut or a pour (the recovery table's object-unreachable
/// rows of its type): returns whether a place now reaches it (it is then carried out as usual);
/// false when a recovery ended the episode (`out` says how). @throws Failure `unreachable` when no
/// recovery applies. `d` may be changed (the food held at its middle).
bool recover_unreachable(Designator& d, RobotInterface& robot, Context& ctx, Outcome& out,
                         const Failure& unreachable, const std::function<bool()>& placed);

}  // namespace cutpour::steps
