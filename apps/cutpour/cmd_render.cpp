// `cutpour render --scene FILE --out FILE.png [--camera NAME] [--size WxH]`: the scene, loaded and
// settled as `cutpour scene` does, rendered to a PNG (docs/render.md, "Pictures of episodes").
#include <iostream>

#include <fmt/format.h>

#include "command.hpp"
#include "cutpour/report/world_drawing.hpp"
#include "world_options.hpp"

namespace cutpour::cli {
namespace {

const bool registered = register_command([](CLI::App& app, CLI::App*& sub) -> Runner {
  sub = app.add_subcommand("render", "render a scene, settled, to a PNG");
  auto files = add_world_options(sub);
  auto out = std::make_shared<std::string>();
  auto camera = std::make_shared<std::string>("default");
  auto size = std::make_shared<std::string>("640x480");
  sub->add_option("--out", *out, "the PNG file to write")->required();
  sub->add_option("--camera", *camera, "default, head or a camera of the kitchen file")
      ->capture_default_str();
  sub->add_option("--size", *size, "image size WIDTHxHEIGHT")->capture_default_str();
  return [=](const Globals& g) {
    const auto [width, height] = parse_image_size(*size);
    files->model.robot = g.robot_path;
    const World world = load_world(*files);
    const WorldModel& models = world.model();
    const ReplayFrame frame = frame_of(world);
    Renderer renderer;
    write_png(*out, render_frame(renderer, models, frame, {*camera, width, height}));
    std::cout << fmt::format("{}: {} x {}, camera {}\n", *out, width, height, *camera);
    return 0;
  };
});

}  // namespace
}  // namespace cutpour::cli
