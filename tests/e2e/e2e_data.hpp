#pragma once
// Designators and scene texts the end-to-end tests share.
#include <string>

#include "cli_runner.hpp"
#include "cutpour/paths.hpp"

namespace cutpour::testing {

inline const std::string kCutBread = "(an action (type cutting) (object (an object (type bread))))";

/// A shipped scene, e.g. shipped_scene("cut-bread-sink").
inline std::string shipped_scene(const std::string& name) {
  return data_dir() + "/scenes/" + name + ".yaml";
}

/// A scene text with the robot where it stands in the sink scenes and `objects` (YAML list
/// entries, one per line, each starting with "  - ").
inline std::string sink_scene(const std::string& objects) {
  return "robot:\n  base: {x: 0.73, y: 0.60, yaw: 0.0}\n  torso: 0.3\nobjects:\n" + objects;
}

/// The cutting board of the sink scenes (cut-bread-sink, cut-weisswurst-sink).
inline const std::string kSinkBoard =
    "  - {name: board-1, type: cutting-board, position: [1.50, 0.60], yaw: 1.5707963}\n";

/// The sink's bread at `yaw` (radians) on the board, optionally with the big knife beside it on
/// the board as in cut-bread-sink (its handle over the board's front edge).
inline std::string bread_at_sink(double yaw, bool with_knife = true) {
  std::string objects =
      kSinkBoard +
      "  - {name: bread-1, type: bread, position: [1.50, 0.64, 0.95], yaw: " + std::to_string(yaw) +
      "}\n";
  if (with_knife)
    objects +=
        "  - {name: big-knife-1, type: big-knife, position: [1.46, 0.45, 0.877], yaw: 0.0}\n";
  return sink_scene(objects);
}

/// `cutpour resolve` of a designator in a scene file (extra arguments appended).
inline CliResult resolve_cli(const std::string& scene, const std::string& designator,
                             const std::string& extra = "--json") {
  return run_cli("resolve --scene " + shell_quote(scene) + " " + shell_quote(designator) + " " +
                 extra);
}

}  // namespace cutpour::testing
