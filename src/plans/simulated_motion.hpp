#pragma once
// What the simulated robot's pieces share (src/plans/simulated_*.cpp only): the speeds it moves
// at and the frames of its hands.
#include <string>

#include "cutpour/world/world.hpp"

namespace cutpour::simulated {

inline const std::string& tool_frame(const World& w, Arm arm) {
  return w.model().config().arm(arm).tool_frame;
}
inline const std::string& gripper_joint(const World& w, Arm arm) {
  return w.model().config().arm(arm).gripper_joint;
}

inline constexpr double kBaseSpeed = 0.5;      // m/s
inline constexpr double kBaseTurnSpeed = 1.0;  // rad/s
inline constexpr double kBaseCarryTick =
    1.0 / 60;                                  // s between the base's steps while carrying liquid
inline constexpr double kGripperSpeed = 0.05;  // m/s
inline constexpr double kCarryTilt = 0.35;     // rad (20 deg): liquid in a held container stays in
// A held container with liquid moves gently: a liquid's surface tilts by atan(a / g) under an
// acceleration a (8.7 deg at 1.5 m/s^2), and a container stopped dead at speed v throws its
// liquid v^2 / 2g high (8 cm at 1.25 m/s, more than a cup's headroom).
inline constexpr double kCarrySpeed = 0.25;      // m/s
inline constexpr double kCarryAccel = 1.5;       // m/s^2
inline constexpr double kCarryTurnSpeed = 0.8;   // rad/s
inline constexpr double kCarryTurnAccel = 2.5;   // rad/s^2
inline constexpr double kCarryStep = 0.002;      // m a fine step moves the container at most
inline constexpr double kCarryTurnStep = 0.015;  // rad a fine step turns it at most
inline constexpr double kReachTolerance =
    1e-3;  // metres / radians between commanded and reached tool pose

}  // namespace cutpour::simulated
