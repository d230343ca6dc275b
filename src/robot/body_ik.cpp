#include "cutpour/robot/body_ik.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

BodyIk::BodyIk(const RobotModel& model, const std::string& left_tip, const std::string& right_tip)
    : model_(&model),
      left_(model, Arm::Left, left_tip),
      right_(model, Arm::Right, right_tip),
      to_torso_(model.chain(model.root().name, left_.base_link())),
      torso_index_(model.position_index("torso_lift_joint")) {}

std::optional<JointPositions> BodyIk::solve(Arm which, const Pose& root_T_tip,
                                            const JointPositions& seed,
                                            const BodyIkOptions& options) const {
  require_finite(root_T_tip, fmt::format("IK target of the {} arm", arm_name(which)));
  if (seed.size() != model_->dof() || !seed.allFinite())
    throw InputError(fmt::format("IK seed: {} finite joint positions expected", model_->dof()));
  if (options.use_torso && !(options.torso_step > 0))
    throw InputError("IK options: torso step must be positive");
  const ArmIk& ik = arm(which);
  const Joint& torso = model_->actuated_joint(torso_index_);
  const double start = std::clamp(seed[torso_index_], torso.lower, torso.upper);
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.arm.timeout_s));
  JointPositions q = seed;
  const ArmJoints arm_seed = ik.extract(seed);
  // Torso heights: the seed's, then alternately above and below it.
  const int steps =
      options.use_torso
          ? static_cast<int>(std::ceil((torso.upper - torso.lower) / options.torso_step))
          : 0;
  for (int k = 0; k <= steps; ++k) {
    for (int sign : {1, -1}) {
      if (k == 0 && sign < 0) continue;
      const double height = start + sign * k * options.torso_step;
      if (height < torso.lower || height > torso.upper) continue;
      q[torso_index_] = height;
      IkOptions arm_options = options.arm;
      arm_options.timeout_s = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (options.accept) {
        arm_options.accept = [&](const ArmJoints& a) {
          JointPositions whole = q;
          ik.insert(a, &whole);
          return options.accept(whole);
        };
      }
      if (arm_options.timeout_s <= 0) return std::nullopt;
      if (auto a = ik.solve(root_T_torso(q).inverse() * root_T_tip, arm_seed, arm_options)) {
        ik.insert(*a, &q);
        return q;
      }
    }
  }
  return std::nullopt;
}

}  // namespace cutpour
