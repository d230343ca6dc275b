#include "cutpour/world/world_model.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/paths.hpp"
#include "cutpour/robot/reachability.hpp"
#include "cutpour/yaml/yaml_input.hpp"

namespace cutpour {
namespace {

ArmConfig read_arm(const YamlInput& in, const YAML::Node& node, const char* what) {
  in.require_map(node, what, {"tool-frame", "gripper-joint", "palm-link"});
  return {in.string(in.required(node, "tool-frame", what), "tool-frame"),
          in.string(in.required(node, "gripper-joint", what), "gripper-joint"),
          in.string(in.required(node, "palm-link", what), "palm-link")};
}

RobotConfig read_robot(const YamlInput& in) {
  const YAML::Node& root = in.root();
  in.require_map(root, "robot file",
                 {"urdf", "reachability", "torso-joint", "head", "arms", "postures", "start"});
  RobotConfig c;
  c.urdf = in.string(in.required(root, "urdf", "robot file"), "urdf");
  if (root["torso-joint"]) c.torso_joint = in.string(root["torso-joint"], "torso-joint");
  if (const YAML::Node head = root["head"]) {
    in.require_map(head, "head", {"pan-joint", "tilt-joint", "camera-frame"});
    if (head["pan-joint"]) c.head_pan_joint = in.string(head["pan-joint"], "pan-joint");
    if (head["tilt-joint"]) c.head_tilt_joint = in.string(head["tilt-joint"], "tilt-joint");
    if (head["camera-frame"]) c.camera_frame = in.string(head["camera-frame"], "camera-frame");
  }
  const YAML::Node arms = in.required(root, "arms", "robot file");
  in.require_map(arms, "arms", {"left", "right"});
  c.left = read_arm(in, in.required(arms, "left", "arms"), "left arm");
  c.right = read_arm(in, in.required(arms, "right", "arms"), "right arm");
  if (const YAML::Node postures = root["postures"]) {
    in.require_map(postures, "postures");
    for (const auto& p : postures) {
      in.require_map(p.second, "posture");
      auto& joints = c.postures[p.first.as<std::string>()];
      for (const auto& j : p.second)
        joints[j.first.as<std::string>()] = in.number(j.second, "joint position", -100, 100);
    }
  }
  if (const YAML::Node start = root["start"]) {
    in.require_map(start, "start", {"base", "torso", "posture"});
    if (const YAML::Node base = start["base"]) {
      in.require_map(base, "start base", {"x", "y", "yaw"});
      c.start_base.x = in.number(in.required(base, "x", "start base"), "x", -100, 100);
      c.start_base.y = in.number(in.required(base, "y", "start base"), "y", -100, 100);
      if (base["yaw"]) c.start_base.yaw = in.number(base["yaw"], "yaw", -7, 7);
    }
    if (start["torso"]) c.start_torso = in.number(start["torso"], "torso", -10, 10);
    if (start["posture"]) c.start_posture = in.string(start["posture"], "posture");
  }
  if (!c.postures.count(c.start_posture))
    in.fail(root["start"],
            fmt::format("start posture '{}' is not among the postures", c.start_posture));
  if (root["reachability"]) c.reachability = in.string(root["reachability"], "reachability");
  for (std::string* path : {&c.urdf, &c.reachability})
    if (!path->empty() && std::filesystem::path(*path).is_relative())
      *path = (std::filesystem::path(in.source()).parent_path() / *path).string();
  return c;
}

}  // namespace

RobotConfig RobotConfig::from_yaml_string(const std::string& text, const std::string& source) {
  return read_robot(YamlInput(text, source));
}

RobotConfig RobotConfig::from_yaml_file(const std::string& path) {
  return read_robot(YamlInput::from_file(path));
}

ModelFiles default_model_files() {
  return {default_robot_path(), default_kitchen_path(), default_knowledge_path(), {}};
}

WorldModel::WorldModel(RobotModel robot, RobotConfig config, Knowledge knowledge, Kitchen kitchen)
    : robot_(std::move(robot)),
      config_(std::move(config)),
      knowledge_(std::move(knowledge)),
      kitchen_(std::move(kitchen)),
      surfaces_(kitchen_.surfaces()),
      reachability_(config_.reachability.empty()
                        ? nullptr
                        : ReachabilityMaps::shared_from_file(config_.reachability)) {
  auto need_joint = [&](const std::string& joint, const std::string& what) {
    try {
      robot_.position_index(joint);
    } catch (const InputError&) {
      throw InputError(fmt::format("robot file: {} '{}' is not an actuated joint of {}", what,
                                   joint, robot_.name()));
    }
  };
  auto need_link = [&](const std::string& link, const std::string& what) {
    if (!robot_.find_link(link))
      throw InputError(
          fmt::format("robot file: {} '{}' is not a link of {}", what, link, robot_.name()));
  };
  need_joint(config_.torso_joint, "torso joint");
  need_joint(config_.head_pan_joint, "head pan joint");
  need_joint(config_.head_tilt_joint, "head tilt joint");
  need_link(config_.camera_frame, "camera frame");
  for (const ArmConfig* a : {&config_.left, &config_.right}) {
    need_link(a->tool_frame, "tool frame");
    need_link(a->palm_link, "palm link");
    need_joint(a->gripper_joint, "gripper joint");
  }
  for (const auto& [name, joints] : config_.postures)
    for (const auto& [joint, value] : joints) need_joint(joint, "joint of posture " + name);
  for (const KitchenBody& kb : kitchen_.bodies)
    if (!knowledge_.has(kb.type))
      throw InputError(
          fmt::format("{}{}kitchen body '{}' has type '{}', which the knowledge "
                      "does not know",
                      kb.where, kb.where.empty() ? "" : ": ", kb.name, kb.type));
}

std::shared_ptr<const WorldModel> WorldModel::load(const ModelFiles& files) {
  RobotConfig config = RobotConfig::from_yaml_file(files.robot);
  RobotModel robot = RobotModel::from_urdf_file(config.urdf);
  Knowledge knowledge = Knowledge::from_yaml_file(files.knowledge);
  for (const std::string& path : files.extra_knowledge)
    knowledge = knowledge.extended_from_file(path);
  return std::make_shared<const WorldModel>(std::move(robot), std::move(config),
                                            std::move(knowledge),
                                            Kitchen::from_yaml_file(files.kitchen));
}

JointPositions WorldModel::with_posture(const JointPositions& q, const std::string& posture) const {
  const auto p = config_.postures.find(posture);
  if (p == config_.postures.end()) throw InputError(fmt::format("unknown posture '{}'", posture));
  JointPositions out = q;
  for (const auto& [joint, value] : p->second) out[robot_.position_index(joint)] = value;
  return robot_.clamped(out);
}

JointPositions WorldModel::start_joints() const {
  JointPositions q = robot_.neutral_positions();
  q[robot_.position_index(config_.torso_joint)] = config_.start_torso;
  return with_posture(q, config_.start_posture);
}

double WorldModel::max_gripper_opening(Arm arm) const {
  return robot_.actuated_joint(robot_.position_index(config_.arm(arm).gripper_joint)).upper;
}

std::optional<Surface> WorldModel::surface_below(const Vec3& point) const {
  std::optional<Surface> best;
  for (const Surface& s : surfaces_)
    if (s.covers(point.x(), point.y()) && s.top <= point.z() + 1e-9 && (!best || s.top > best->top))
      best = s;
  return best;
}

}  // namespace cutpour
