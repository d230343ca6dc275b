#include "cutpour/plans/episode_recorder.hpp"

#include <cmath>

namespace cutpour {
namespace {

double rounded(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}

nlohmann::json rounded_array(const auto& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double v : values) out.push_back(rounded(v));
  return out;
}

}  // namespace

EpisodeRecorder::EpisodeRecorder(const World& world, EpisodeLog& log, double sample_rate_hz)
    : world_(world), log_(log), rate_hz_(sample_rate_hz) {}

void EpisodeRecorder::bodies(double t) {
  const RobotModel& m = world_.robot_model();
  nlohmann::json joints = nlohmann::json::array();
  for (int i = 0; i < m.dof(); ++i) joints.push_back(m.actuated_joint(i).name);
  nlohmann::json objects = nlohmann::json::array();
  recorded_objects_.clear();
  for (const ObjectState& o : world_.objects()) {
    recorded_objects_.push_back(o.name);
    objects.push_back({{"name", o.name},
                       {"type", o.type},
                       {"shape", shape_name(o.shape)},
                       {"size", rounded_array(o.size)}});
  }
  log_.record("bodies", t, {{"joints", joints}, {"objects", objects}});
}

void EpisodeRecorder::sample(double t) {
  if (rate_hz_ > 0) next_sample_ = (std::floor(t * rate_hz_ + 1e-6) + 1) / rate_hz_;
  if (t <= last_sample_ + 1e-9) return;
  last_sample_ = t;
  const std::vector<ObjectState> objects = world_.state().objects;  // poses only: no supports
  bool same = objects.size() == recorded_objects_.size();
  for (size_t i = 0; same && i < objects.size(); ++i)
    same = objects[i].name == recorded_objects_[i];
  if (!same) bodies(t);
  const RobotState& r = world_.robot_state();
  nlohmann::json poses = nlohmann::json::array();
  for (const ObjectState& o : objects) poses.push_back(rounded_array(to_array(o.pose)));
  log_.record("sample", t,
              {{"base", rounded_array(std::array<double, 3>{r.base.x, r.base.y, r.base.yaw})},
               {"q", rounded_array(r.joints)},
               {"poses", poses}});
}

}  // namespace cutpour
