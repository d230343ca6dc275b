#pragma once
/// Where cutpour's data (robots, knowledge, kitchens, scenes, the demo's setups) is found at run
/// time (docs/concepts.md, "The data directory").
#include <string>

namespace cutpour {

/// The data directory, the first of:
///  1. $CUTPOUR_DATA_DIR, when set and not empty;
///  2. `<the running executable's folder>/../share/cutpour/data`, when it exists (an installed
///     `cutpour`, wherever the install tree was moved);
///  3. the source tree's data/, when the running executable is inside the build tree that this
///     library was built in (the build's own tools and tests, whatever else is installed);
///  4. the installed data, `<install prefix>/share/cutpour/data` as configured, when it exists
///     (programs linking an installed cutpour);
///  5. the source tree's data/, when it exists;
///  6. else the installed data's path (so that messages name where it was looked for).
std::string data_dir();

/// The inputs of data_dir()'s lookup, for tests; data_dir() fills them from the environment,
/// /proc/self/exe and the paths configured at build time.
struct DataDirLookup {
  std::string environment;     ///< $CUTPOUR_DATA_DIR, "" when unset
  std::string executable;      ///< absolute path of the running executable, "" when unknown
  std::string from_bin;        ///< the installed data relative to the executable's folder
  std::string build_dir;       ///< the build tree this library was built in
  std::string source_data;     ///< the source tree's data/
  std::string installed_data;  ///< <install prefix>/share/cutpour/data
};
/// The lookup of data_dir() on given inputs (existence checked on the file system).
std::string find_data_dir(const DataDirLookup& lookup);

/// The PR2's URDF as shipped (data/robots/pr2.urdf).
inline std::string default_urdf_path() {
  return data_dir() + "/robots/pr2.urdf";
}

/// The robot file (data/robots/pr2.yaml), which names its URDF.
inline std::string default_robot_path() {
  return data_dir() + "/robots/pr2.yaml";
}

}  // namespace cutpour
