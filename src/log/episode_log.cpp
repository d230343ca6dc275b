#include "cutpour/log/episode_log.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {

void EpisodeLog::record(const std::string& kind, double sim_time, nlohmann::json fields) {
  CUTPOUR_ASSERT(fields.is_object() && !fields.contains("seq") && !fields.contains("t") &&
                 !fields.contains("kind"));
  fields["seq"] = records_.size();
  fields["t"] = std::round(sim_time * 1e6) / 1e6;  // microseconds: no float noise in the text
  fields["kind"] = kind;
  if (sink_) sink_(fields.dump());
  records_.push_back(std::move(fields));
}

std::vector<nlohmann::json> EpisodeLog::of_kind(const std::string& kind) const {
  std::vector<nlohmann::json> out;
  for (const auto& r : records_)
    if (r["kind"] == kind) out.push_back(r);
  return out;
}

EpisodeLog::Sink file_sink(const std::string& path) {
  std::shared_ptr<std::FILE> file(std::fopen(path.c_str(), "w"), [](std::FILE* f) {
    if (f) std::fclose(f);
  });
  if (!file) throw InputError(fmt::format("{}: cannot open the episode log for writing", path));
  return [file](const std::string& line) {
    std::fputs(line.c_str(), file.get());
    std::fputc('\n', file.get());
    std::fflush(file.get());
  };
}

}  // namespace cutpour
