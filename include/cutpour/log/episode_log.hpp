#pragma once
/// The episode log: every action, motion, failure and recovery of an episode as one JSON object
/// per line (JSON lines), stamped with simulated time only, so that the same scene, designator
/// and seed give a byte-identical log. Lines go to an injected sink as they happen (a file sink
/// flushes each line), so whatever happened before a failure is never lost.
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cutpour {

class EpisodeLog {
 public:
  using Sink = std::function<void(const std::string& line)>;
  /// Without a sink the log only keeps its records in memory.
  explicit EpisodeLog(Sink sink = {}) : sink_(std::move(sink)) {}

  /// Appends {"seq": n, "t": sim_time, "kind": kind, ...fields}. `kind` is one of action,
  /// motion, failure, recovery, fault (an injected one), event. Fields must not use the keys seq, t
  /// or kind.
  void record(const std::string& kind, double sim_time,
              nlohmann::json fields = nlohmann::json::object());

  const std::vector<nlohmann::json>& records() const { return records_; }
  /// Records of one kind.
  std::vector<nlohmann::json> of_kind(const std::string& kind) const;

 private:
  Sink sink_;
  std::vector<nlohmann::json> records_;
};

/// A sink appending lines to `path` (created or truncated), flushed after every line.
/// @throws InputError naming the path when it cannot be opened.
EpisodeLog::Sink file_sink(const std::string& path);

}  // namespace cutpour
