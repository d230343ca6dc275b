#pragma once
/// What every robot records of an episode for replay (docs/formats.md, "Episode logs"): a
/// `bodies` record naming the joints and objects (again whenever the objects change, as a cut
/// adds a slice), and a `sample` of the robot's base and joints and every object's pose.
#include <string>
#include <vector>

#include "cutpour/log/episode_log.hpp"
#include "cutpour/world/world.hpp"

namespace cutpour {

class EpisodeRecorder {
 public:
  /// Samples of `world`, into `log`, at `sample_rate_hz` of its time (0: only when asked).
  EpisodeRecorder(const World& world, EpisodeLog& log, double sample_rate_hz);
  /// The bodies record at time `t`.
  void bodies(double t);
  /// A sample at time `t` (none when one was taken at `t` already).
  void sample(double t);
  /// The next sample from `t` on is the first.
  void restart() { last_sample_ = -1; }
  /// When the next sample at the rate is due.
  double next_sample() const { return next_sample_; }

 private:
  const World& world_;
  EpisodeLog& log_;
  double rate_hz_;
  double next_sample_ = 0, last_sample_ = -1;
  std::vector<std::string> recorded_objects_;  ///< the objects of the last bodies record
};

}  // namespace cutpour
