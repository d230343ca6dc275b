#pragma once
#include <cstdlib>
#include <string>

namespace cutpour {

/// The data directory (robots, knowledge, scenes): $CUTPOUR_DATA_DIR if set, else the
/// source tree's data/ that the build was configured with.
inline std::string data_dir() {
  if (const char* env = std::getenv("CUTPOUR_DATA_DIR"); env && *env) return env;
  return CUTPOUR_DATA_DIR;
}

/// The PR2's URDF as shipped (data/robots/pr2.urdf).
inline std::string default_urdf_path() {
  return data_dir() + "/robots/pr2.urdf";
}

/// The robot file (data/robots/pr2.yaml), which names its URDF.
inline std::string default_robot_path() {
  return data_dir() + "/robots/pr2.yaml";
}

}  // namespace cutpour
