#include "cutpour/plans/episode_recorder.hpp"

#include <cmath>

#include "cutpour/log/events.hpp"

namespace cutpour {
namespace {

double rounded(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}

std::vector<double> rounded_all(const auto& values) {
  std::vector<double> out;
  for (double v : values) out.push_back(rounded(v));
  return out;
}

}  // namespace

EpisodeRecorder::EpisodeRecorder(const World& world, EpisodeLog& log, double sample_rate_hz)
    : world_(world), log_(log), rate_hz_(sample_rate_hz) {}

void EpisodeRecorder::bodies(double t) {
  const RobotModel& m = world_.robot_model();
  events::Bodies b;
  for (int i = 0; i < m.dof(); ++i) b.joints.push_back(m.actuated_joint(i).name);
  recorded_objects_.clear();
  for (const ObjectState& o : world_.objects()) {
    recorded_objects_.push_back(o.name);
    b.objects.push_back({o.name, o.type, std::string(shape_name(o.shape)), rounded_all(o.size)});
    if (o.piece) {  // the whole's size, the span in x and, for a wedge, the span in z
      std::vector<double>& p = b.objects.back().piece.emplace(rounded_all(std::array{
          o.piece->whole.x(), o.piece->whole.y(), o.piece->whole.z(), o.piece->lo, o.piece->hi}));
      if (o.piece->cut_in_z())
        for (const double z : rounded_all(o.piece->z_bounds())) p.push_back(z);
    }
  }
  events::write(log_, t, b);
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
  events::Sample s{rounded_all(std::array<double, 3>{r.base.x, r.base.y, r.base.yaw}),
                   rounded_all(r.joints),
                   {}};
  for (const ObjectState& o : objects) s.poses.push_back(rounded_all(to_array(o.pose)));
  events::write(log_, t, s);
}

}  // namespace cutpour
