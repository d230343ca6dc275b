#include "cutpour/report/pictures.hpp"

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/text_file.hpp"

namespace cutpour {
std::string KeyFrame::caption() const {
  return fmt::format("{} {} ({:.1f} s)", file.substr(0, 2), moment.caption, moment.t);
}

std::vector<KeyFrame> write_key_frames(Renderer& renderer, const WorldModel& models,
                                       const Episode& episode, const std::string& dir,
                                       const PictureOptions& options) {
  make_directory(dir);
  Eigen::AlignedBox3d view;
  for (const KeyMoment& m : episode.moments)
    view.extend(work_view(models, episode.frames[m.frame]));
  std::vector<KeyFrame> out;
  std::vector<Image> tiles;
  ContactSheetOptions sheet;
  for (std::size_t i = 0; i < episode.moments.size(); ++i) {
    const KeyMoment& m = episode.moments[i];
    KeyFrame k{m, fmt::format("{:02}-{}.png", i, m.step)};
    const Image image = render_frame(renderer, models, episode.frames[m.frame], options, view);
    write_png(dir + "/" + k.file, image);
    tiles.push_back(image);
    sheet.captions.push_back(k.caption());
    out.push_back(k);
  }
  sheet.caption_scale = options.width >= 400 ? 2 : 1;
  write_png(dir + "/" + kContactSheet,
            contact_sheet(tiles, std::min<int>(3, static_cast<int>(tiles.size())), sheet));
  return out;
}

GltfScene episode_gltf(const WorldModel& models, const Episode& episode) {
  std::vector<double> times;
  std::vector<DrawList> frames;
  for (const ReplayFrame& f : episode.frames) {
    times.push_back(f.t);
    frames.push_back(draw_frame(models, f));
  }
  return gltf_scene_from_frames(times, frames);
}

}  // namespace cutpour
