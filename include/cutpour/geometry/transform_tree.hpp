#pragma once
/// A tf-like tree of named frames. Each frame but a root has one parent and a pose in it;
/// lookup() answers "pose of frame A in frame B" for any two frames connected by the tree.
#include <string>
#include <unordered_map>
#include <vector>

#include "cutpour/geometry/pose.hpp"

namespace cutpour {

class TransformTree {
 public:
  /// Adds or moves `frame` under `parent` with parent_T_frame = `pose`. An unknown parent
  /// becomes a new root. @throws InputError for an empty name, a non-finite pose, or a cycle.
  void set(const std::string& frame, const std::string& parent, const Pose& pose);
  /// Removes a frame; its children become roots. @throws InputError if unknown.
  void remove(const std::string& frame);

  bool has(const std::string& frame) const { return frames_.count(frame) > 0; }
  /// The parent of `frame`, or "" for a root. @throws InputError if unknown.
  const std::string& parent(const std::string& frame) const;
  /// target_T_source: the pose of `source` expressed in `target`.
  /// @throws InputError naming the frame for unknown frames or frames in different trees.
  Pose lookup(const std::string& target, const std::string& source) const;
  /// Every known frame name, sorted.
  std::vector<std::string> frames() const;

 private:
  struct Node {
    std::string parent;  // "" for a root
    Pose parent_T_frame = Pose::Identity();
  };
  const Node& node(const std::string& frame) const;
  /// root_T_frame and the root's name.
  Pose to_root(const std::string& frame, std::string* root) const;

  std::unordered_map<std::string, Node> frames_;
};

}  // namespace cutpour
