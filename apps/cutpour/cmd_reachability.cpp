// `cutpour reachability --out FILE [--cell M] [--threads N]`: computes the arms' reachability
// map from the IK of the robot file's arms (docs/robot.md, "Reachability map") and writes it in
// the format that the robot file's `reachability:` names (docs/formats.md).
#include <fstream>
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/robot/reachability.hpp"
#include "cutpour/world/world_model.hpp"

namespace cutpour::cli {
namespace {

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("reachability",
                           "compute the arms' reachability map from their IK and write it");
  auto out = std::make_shared<std::string>();
  auto cell = std::make_shared<double>(0.05);
  auto threads = std::make_shared<int>(2);
  sub->add_option("--out", *out, "the map file to write")->required();
  sub->add_option("--cell", *cell, "cell size, m")->capture_default_str();
  sub->add_option("--threads", *threads, "threads, 1 to 64")->capture_default_str();
  return [=](const Globals& g) {
    if (*threads < 1 || *threads > 64)
      throw InputError(fmt::format("--threads {} is not in [1, 64]", *threads));
    if (!(*cell >= 0.01 && *cell <= 0.5))
      throw InputError(fmt::format("--cell {} m is not in [0.01, 0.5]", *cell));
    const RobotConfig config = RobotConfig::from_yaml_file(g.robot_path);
    const RobotModel robot = RobotModel::from_urdf_file(config.urdf);
    ReachabilityMaps maps;
    for (Arm arm : {Arm::Left, Arm::Right}) {
      const ArmIk ik(robot, arm, config.arm(arm).tool_frame);
      (arm == Arm::Left ? maps.left : maps.right) =
          ReachabilityMap::compute(ik, *cell, ik.reach(), *threads);
    }
    std::ofstream file(*out);
    file << maps.to_text();
    if (!file.flush()) throw InputError(fmt::format("--out {}: cannot write the file", *out));
    std::cout << fmt::format("{}: cells of {} m, {} orientations\n", *out, *cell,
                             ReachabilityMap::orientations().size());
    return 0;
  };
});

}  // namespace
}  // namespace cutpour::cli
