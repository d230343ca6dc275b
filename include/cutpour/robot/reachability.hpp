#pragma once
/// The arms' reachability map (docs/robot.md, "Reachability map"): for each cell of a grid in
/// torso_lift_link, which of a fixed set of tool orientations the arm's IK reaches at the cell's
/// centre. Computed once from the IK (`cutpour reachability`), shipped as data
/// (data/robots/pr2-reachability.txt), and read where a question "could the arm reach there?"
/// must be answered for many places without solving IK: the location designators
/// `reachable-for` (CRAM's reachability costmap).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cutpour/geometry/pose.hpp"
#include "cutpour/robot/arm_ik.hpp"

namespace cutpour {

/// One arm's map. Cells are `cell` metres wide; cell (i, j, k) is centred at
/// origin + cell * (i, j, k) in torso_lift_link; bit n of a cell's mask says that
/// orientations()[n] is reached there.
struct ReachabilityMap {
  Arm arm = Arm::Left;
  double cell = 0.05;
  Vec3 origin = Vec3::Zero();
  Eigen::Vector3i dims = Eigen::Vector3i::Zero();
  std::vector<std::uint16_t> masks;  ///< index (i * dims.y() + j) * dims.z() + k

  /// The sampled tool orientations in torso_lift_link (x along the approach): pointing ahead,
  /// 45 degrees and 90 degrees to each side, 45 degrees down and straight down, each with the
  /// fingers closing across (roll 0) and up and down (roll 90 degrees). 14 of them.
  static const std::vector<Mat3>& orientations();

  /// The map of `ik`'s arm over the cube `reach` metres around the shoulder (cells beyond that
  /// distance from it are 0), using `threads` threads. Deterministic.
  static ReachabilityMap compute(const ArmIk& ik, double cell, double reach, int threads = 1);

  /// The mask of the cell whose centre is nearest `torso_p` (0 outside the grid).
  std::uint16_t mask_at(const Vec3& torso_p) const;
  /// The share of orientations() reached at the cell nearest `torso_p`, in [0, 1].
  double fraction_at(const Vec3& torso_p) const;
  /// The mask the IK gives at cell (i, j, k) now (what compute() stores there).
  static std::uint16_t solve_cell(const ArmIk& ik, const Vec3& centre);
  Vec3 centre(int i, int j, int k) const { return origin + cell * Vec3(i, j, k); }
};

/// Both arms' maps, as the robot file names them.
struct ReachabilityMaps {
  ReachabilityMap left, right;
  const ReachabilityMap& arm(Arm a) const { return a == Arm::Left ? left : right; }

  /// The text format of docs/formats.md ("Reachability map").
  std::string to_text() const;
  /// @throws InputError "SOURCE:LINE: ..." for anything malformed.
  static ReachabilityMaps from_text(const std::string& text, const std::string& source);
  /// Read once per process and path, then shared (the maps are immutable data).
  /// @throws InputError as from_text, or when the file cannot be read.
  static std::shared_ptr<const ReachabilityMaps> shared_from_file(const std::string& path);
};

}  // namespace cutpour
