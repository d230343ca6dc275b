#pragma once
/// The rendering benchmark of `cutpour bench render`: frames of a real episode (the demo's
/// bread cut at the sink: the kitchen, the PR2's shapes at its joints, bread and knife) drawn
/// from the replay as key frames are, on one llvmpipe thread, timed per frame.
#include <string>

#include <nlohmann/json.hpp>

namespace cutpour::bench {

struct RenderBenchOptions {
  int frames = 50;  ///< timed frames, spread over the episode (one more to warm up)
  int width = 640, height = 480;
  std::string setup = "cut-bread-sink-right";  ///< a setup of data/demo/setups.yaml
  std::string robot;                           ///< URDF path
};

/// {"frames", "width", "height", "drawables", "lp_num_threads", "wall_ms": {median, mean, p95,
/// max}, "cpu_ms": {...}, "png_ms": {...}} (png: encoding and writing one frame).
/// Sets LP_NUM_THREADS=1 unless it is set already (before the process's first GL context).
/// @throws InputError for frames outside 1 .. 10000.
nlohmann::json run_render_bench(const RenderBenchOptions& options);

}  // namespace cutpour::bench
