#pragma once
// Independent tasks (a campaign's trials, the demo's setups) in forked worker processes: each
// task builds a fresh world, so the processes share nothing and the records do not depend on
// how the tasks were dealt out.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace cutpour::cli {

/// Runs task(k) for k in [0, count) in min(jobs, count) forked workers (worker w takes k = w,
/// w + jobs, ...), each task returning one record, with a progress bar labelled `label` on a
/// terminal; returns the records in task order. The workers pass their records through files
/// in a temporary directory (removed after).
/// @throws InputError when a task threw one (the first failed worker's, its message), else
/// std::runtime_error when a worker failed.
std::vector<nlohmann::json> run_in_workers(int count, int jobs, const std::string& label,
                                           const std::function<nlohmann::json(int)>& task);

}  // namespace cutpour::cli
