#pragma once
/// The PR2 gripper's finger pads as reasoning and the simulated grip see them, in the tool frame
/// (x the approach, fingers closing along y, z the hand's up).
namespace cutpour {

inline constexpr double kPadReach = 0.01;        // finger pads reach this far past the tool frame
inline constexpr double kPadHalfLength = 0.012;  // the pads' half extent along the tool's z
inline constexpr double kPadThickness = 0.01;    // a finger pad's thickness, outside the object
inline constexpr double kPadLength = 0.03;       // how far the pads reach back from their tips

}  // namespace cutpour
