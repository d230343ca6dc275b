#pragma once
/// Builds a World from files: the robot description, the kitchen, the knowledge (the shipped
/// objects.yaml plus any extra files, which add types at run time) and a scene.
#include <string>
#include <vector>

#include "cutpour/paths.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

struct WorldFiles {
  std::string scene;
  std::string robot = default_robot_path();
  std::string kitchen = default_kitchen_path();
  std::vector<std::string> extra_knowledge;
};

/// The world of the scene, objects settled (at most `settle_time` simulated seconds).
/// @throws InputError naming the file, line and value of anything malformed.
World load_world(const WorldFiles& files, double settle_time = 3.0);

}  // namespace cutpour
