#include "render_bench.hpp"

#include <cmath>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/report/demo.hpp"
#include "cutpour/report/world_drawing.hpp"
#include "stats.hpp"

namespace cutpour::bench {
namespace {

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

nlohmann::json stats(const std::vector<double>& ms) {
  const Summary s = summarize(ms);
  const auto round = [](double v) { return std::round(v * 100) / 100; };
  return {{"median", round(s.median)},
          {"mean", round(s.mean)},
          {"p95", round(s.p95)},
          {"max", round(s.max)}};
}

}  // namespace

nlohmann::json run_render_bench(const RenderBenchOptions& o) {
  if (o.frames < 1 || o.frames > 10000)
    throw InputError(fmt::format("bench render: --frames {} is not in [1, 10000]", o.frames));
  setenv("LP_NUM_THREADS", "1", 0);  // one rasteriser thread: one core
  const std::vector<DemoSetup> setups =
      select_demo_setups(load_demo_setups(data_dir() + "/demo/setups.yaml"), {o.setup});
  ModelFiles files = default_model_files();
  files.robot = o.robot;
  const WorldModelPtr model = WorldModel::load(files);
  const WorldModel& models = *model;
  const DemoResult performed = run_setup(setups.front(), "", model);
  const Episode& e = performed.episode;
  Eigen::AlignedBox3d view;  // one camera for every frame, as for key frames
  for (const KeyMoment& m : e.moments) view.extend(work_view(models, e.frames[m.frame]));

  Renderer renderer;
  const std::string png = (std::filesystem::temp_directory_path() /
                           fmt::format("cutpour_render_bench_{}.png", ::getpid()))
                              .string();
  std::vector<double> wall, cpu, encode;
  for (int i = 0; i <= o.frames; ++i) {  // frame 0 warms up (meshes, shaders)
    const ReplayFrame& f = e.frames[e.frames.size() * i / (o.frames + 1)];
    Stopwatch clock;
    const double c0 = cpu_seconds();
    const Image image = render_frame(renderer, models, f, {"default", o.width, o.height}, view);
    const double frame_ms = clock.ms(), c1 = cpu_seconds();
    clock.restart();
    write_png(png, image);
    if (i == 0) continue;
    wall.push_back(frame_ms);
    cpu.push_back((c1 - c0) * 1e3);
    encode.push_back(clock.ms());
  }
  std::filesystem::remove(png);
  return {{"setup", o.setup},
          {"frames", o.frames},
          {"width", o.width},
          {"height", o.height},
          {"drawables", draw_frame(models, e.frames.front()).drawables.size()},
          {"lp_num_threads", std::getenv("LP_NUM_THREADS")},
          {"wall_ms", stats(wall)},
          {"cpu_ms", stats(cpu)},
          {"png_ms", stats(encode)}};
}

}  // namespace cutpour::bench
