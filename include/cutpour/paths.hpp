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

inline std::string default_robot_path() {
  return data_dir() + "/robots/pr2.urdf";
}

}  // namespace cutpour
