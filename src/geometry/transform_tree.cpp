#include "cutpour/geometry/transform_tree.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

void TransformTree::set(const std::string& frame, const std::string& parent, const Pose& pose) {
  if (frame.empty() || parent.empty()) throw InputError("transform tree: empty frame name");
  if (frame == parent)
    throw InputError(fmt::format("transform tree: frame '{}' cannot be its own parent", frame));
  require_finite(pose, fmt::format("transform tree: frame '{}'", frame));
  for (std::string up = parent; !up.empty();) {
    if (up == frame)
      throw InputError(fmt::format("transform tree: making '{}' a child of '{}' would form a cycle",
                                   frame, parent));
    auto it = frames_.find(up);
    up = it == frames_.end() ? "" : it->second.parent;
  }
  if (!has(parent)) frames_[parent] = Node{};
  frames_[frame] = Node{parent, pose};
}

void TransformTree::remove(const std::string& frame) {
  node(frame);
  for (auto& [name, n] : frames_) {
    if (n.parent == frame) n.parent.clear();
  }
  frames_.erase(frame);
}

const TransformTree::Node& TransformTree::node(const std::string& frame) const {
  auto it = frames_.find(frame);
  if (it == frames_.end())
    throw InputError(fmt::format("transform tree: unknown frame '{}'", frame));
  return it->second;
}

const std::string& TransformTree::parent(const std::string& frame) const {
  return node(frame).parent;
}

Pose TransformTree::to_root(const std::string& frame, std::string* root) const {
  Pose root_T_frame = Pose::Identity();
  std::string current = frame;
  for (;;) {
    const Node& n = node(current);
    if (n.parent.empty()) break;
    root_T_frame = n.parent_T_frame * root_T_frame;
    current = n.parent;
  }
  *root = current;
  return root_T_frame;
}

Pose TransformTree::lookup(const std::string& target, const std::string& source) const {
  std::string target_root, source_root;
  const Pose root_T_target = to_root(target, &target_root);
  const Pose root_T_source = to_root(source, &source_root);
  if (target_root != source_root) {
    throw InputError(
        fmt::format("transform tree: frames '{}' and '{}' are not connected", target, source));
  }
  return root_T_target.inverse() * root_T_source;
}

std::vector<std::string> TransformTree::frames() const {
  std::vector<std::string> names;
  names.reserve(frames_.size());
  for (const auto& [name, n] : frames_) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace cutpour
