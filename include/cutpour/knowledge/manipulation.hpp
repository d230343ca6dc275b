#pragma once
/// What is known about manipulating a type: grasps, how food is held and cut, a knife's cutting
/// edge, how containers are poured from and into. The `manipulation:` entry of a knowledge type
/// (docs/formats.md); every field a type omits is inherited from its is-a parent.
///
/// Poses are tool-frame poses (x = approach direction from palm to fingertips, z = the hand's
/// "up", fingers closing along y) in the type's grasp frame: the object's *work frame*
/// (docs/trajectories.md: z up, y along an elongated object's long axis toward the robot's
/// left, x away from the robot) or, for `grasp-frame: object`, the object's own frame (for
/// objects whose ends differ, such as a knife's handle and tip).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

struct GraspSpec {
  std::string name;
  Vec3 position = Vec3::Zero();   ///< tool frame origin (m)
  Vec3 approach = Vec3::UnitX();  ///< tool x
  Vec3 up = Vec3::UnitZ();        ///< tool z
  /// grasp_frame_T_tool.
  Pose pose() const;
};

/// How the free hand holds food while it is cut: at `offset` from the centre along the long
/// axis, on its own side, either grasping across the food (`grasp`) or, when the food is wider
/// than the gripper opens, pressing on its top with closed fingers (`press`).
struct HoldSpec {
  double offset = 0.0;
  bool press = false;
  double depth = 0.01;  ///< grasp: how far below the top the tool frame goes (m)
};

/// How a food is cut: into slices of a thickness, in two equal halves (one cut through the
/// middle) or in four equal quarters (the middle, then each half's).
enum class CutTechnique { Slicing, Halving, Quartering };
std::string_view cut_technique_name(CutTechnique t);
std::optional<CutTechnique> parse_cut_technique(std::string_view name);
/// The technique's pieces: 2 for halving, 4 for quartering, none for slicing.
int pieces_of(CutTechnique t);

/// How the knife goes down through the food: straight down (a press-chop), or sawing, the
/// blade moving back and forth along itself while it lowers (a bread knife through a crust).
enum class CutStroke { Press, Sawing };
std::string_view cut_stroke_name(CutStroke s);

struct CutSpec {
  std::vector<std::string> tools;  ///< tool types that cut this food, preferred first
  CutTechnique technique = CutTechnique::Slicing;  ///< the default (`cut.technique`)
  CutStroke stroke = CutStroke::Press;             ///< `cut.stroke`
  double saw_amplitude = 0.03;  ///< sawing: how far the blade goes each way from its middle (m)
  int saw_passes = 4;           ///< sawing: moves along the blade on the way down, each way one
  double thickness = 0.02;      ///< default slice thickness d (m), thesis 5.5.1
  double above = 0.03;          ///< slice-up: edge over the top (m)
  double stop = 0.003;          ///< slice-down: edge over the bottom (m)
  double clearance = 0.05;      ///< no cut nearer the holding gripper's centre (m)
  /// `rule: thesis`: the thesis' count, N - 2 cuts of length / N (three of N + 1 planes left
  /// out), whatever the clearance; `rule: clearance` (default): none within `clearance`.
  bool thesis_rule = false;
};

/// A cutting tool's edge frame in the object frame: x along the edge toward the tip, z from the
/// edge to the spine, origin at the middle of the edge.
struct EdgeSpec {
  Vec3 position = Vec3::Zero();
  Vec3 along = Vec3::UnitX();
  Vec3 spine = Vec3::UnitY();
  /// How far the blade leans from vertical while cutting (deg), so that the hand holding the
  /// handle stays above the surface under the food.
  double lean_deg = 0.0;
  double length = 0.1;  ///< m of sharp edge, centred on the origin
  /// The grasps it cuts in (empty: every grasp); its other grasps take it up and lay it down.
  std::vector<std::string> grasps;
  Pose pose() const;
};

struct PourSpec {
  bool from = false;  ///< can be poured from (a source)
  bool into = false;  ///< can be poured into (a target)
  /// Where a source's lip goes, per side (left, right, front, back), in the target's work frame.
  std::map<std::string, Vec3> lip;
  double tilt_angle_deg = 100.0;  ///< thesis default
  double duration = 2.0;          ///< how long the source is held tilted (s)
  double fill = 0.6;              ///< a source's liquid, as a fraction of its cavity, by default
  /// A source's tilt (deg) as it comes over the target: its lip can then go low over the rim,
  /// the wall below the lip leaning away from the target. Below the liquid's onset.
  double pre_tilt_deg = 30.0;
  /// The hands a source is poured with: 2 takes it by its two opposite handles, one in each
  /// hand, and the arms tilt it together (a pot).
  int hands = 1;
};

struct Manipulation {
  bool grasp_in_object_frame = false;
  std::vector<GraspSpec> grasps;
  double pregrasp = 0.15;  ///< distance back along the approach before grasping (m)
  double lift = 0.15;      ///< lift after grasping (m)
  double opening = 0.10;   ///< gripper opening before grasping (m), clamped to the gripper's
  double effort = 50.0;    ///< gripping effort (N)
  std::optional<HoldSpec> hold;
  std::optional<CutSpec> cut;
  std::optional<EdgeSpec> edge;
  std::optional<PourSpec> pour;

  const GraspSpec* grasp(const std::string& name) const;
};

}  // namespace cutpour
