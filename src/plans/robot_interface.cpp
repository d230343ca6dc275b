#include "cutpour/plans/robot_interface.hpp"

namespace cutpour {

Pose RobotInterface::base() const {
  const BasePose& b = belief().robot_state().base;
  return planar_pose(b.x, b.y, b.yaw);
}

double RobotInterface::torso() const {
  return belief().robot_state().joints[ik().torso_index()];
}

}  // namespace cutpour
