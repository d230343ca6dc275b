// `cutpour replay EPISODE.jsonl [--out FILE.glb] [--render DIR] [--camera NAME] [--size WxH]`: an
// episode log, replayed from its samples, as an animated glTF binary and/or key frames
// (docs/render.md).
#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/report/pictures.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

struct ReplayOptions {
  std::string log, glb, render_dir;
  std::string camera = "default", size = "640x480";
  std::string kitchen = default_kitchen_path();
  std::vector<std::string> knowledge;
};

int run_replay(const Globals& g, const ReplayOptions& o) {
  if (o.glb.empty() && o.render_dir.empty())
    throw InputError("replay: nothing to write: give --out FILE.glb and/or --render DIR");
  const auto [width, height] = parse_image_size(o.size);
  ModelFiles files = default_model_files();
  files.robot = g.robot_path;
  files.kitchen = o.kitchen;
  files.extra_knowledge = o.knowledge;
  const WorldModelPtr model = WorldModel::load(files);
  const WorldModel& models = *model;
  const Kitchen& kitchen = models.kitchen();
  const Episode episode = read_episode(o.log);
  require_same_joints(episode, models.robot(), o.log);
  if (!o.render_dir.empty()) {  // an unknown camera is refused before anything is written
    const std::vector<std::string> names = camera_names(kitchen);
    if (std::find(names.begin(), names.end(), o.camera) == names.end())
      picture_camera(o.camera, models, episode.frames.front(), {}, width, height);  // throws
  }
  if (!o.glb.empty()) {
    write_glb(o.glb, episode_gltf(models, episode));
    std::cout << fmt::format("{}: {} frames, {:.1f} s\n", o.glb, episode.frames.size(),
                             episode.frames.back().t - episode.frames.front().t);
  }
  if (!o.render_dir.empty()) {
    Renderer renderer;
    const std::vector<KeyFrame> frames =
        write_key_frames(renderer, models, episode, o.render_dir, {o.camera, width, height});
    std::cout << fmt::format("{}: {} key frames and {}\n", o.render_dir, frames.size(),
                             kContactSheet);
  }
  return 0;
}

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("replay", "an episode log as an animated glTF binary and key frames");
  auto o = std::make_shared<ReplayOptions>();
  sub->add_option("EPISODE", o->log, "episode log (episode.jsonl)")->required();
  sub->add_option("--out", o->glb, "the .glb file to write");
  sub->add_option("--render", o->render_dir, "directory for key frames and a contact sheet");
  sub->add_option("--camera", o->camera, "key frames' camera: default, head or the kitchen's")
      ->capture_default_str();
  sub->add_option("--size", o->size, "key frames' size WIDTHxHEIGHT")->capture_default_str();
  sub->add_option("--kitchen", o->kitchen, "kitchen file (YAML)")->capture_default_str();
  add_knowledge_option(sub, o->knowledge);
  return [o](const Globals& g) { return run_replay(g, *o); };
});

}  // namespace
}  // namespace cutpour::cli
