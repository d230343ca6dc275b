#pragma once
/// Pictures of episodes (docs/render.md): PNG key frames at the moments that matter with a
/// contact sheet, and the whole episode as an animated glTF binary, all drawn from the
/// episode's samples (a replay), never from the live world.
#include <string>
#include <vector>

#include "cutpour/render/gltf.hpp"
#include "cutpour/report/replay.hpp"
#include "cutpour/report/world_drawing.hpp"

namespace cutpour {

/// A key frame written to disk.
struct KeyFrame {
  KeyMoment moment;
  std::string file;  ///< the PNG's name in its directory, e.g. "03-last-slice.png"
  /// "03 slice 8 (6.7 s)": the number, what happened and when
  std::string caption() const;
};

/// The name of the contact sheet that write_key_frames() writes beside the frames.
inline constexpr const char* kContactSheet = "sheet.png";

/// Renders every key moment of the episode (at its frame: the last sample at or before it) to
/// `dir`/NN-step.png, NN counting from 00 in time order, and a contact sheet of them with
/// captions, three to a row, to `dir`/sheet.png; `dir` is created. The default camera frames the
/// union of the key frames' work views, so that every picture of an episode is taken from
/// the same place. @throws InputError naming a file that cannot be written, an unknown camera.
std::vector<KeyFrame> write_key_frames(Renderer& renderer, const WorldModel& models,
                                       const Episode& episode, const std::string& dir,
                                       const PictureOptions& options = {});

/// The episode as a glTF scene keyed at every frame: a static node per kitchen body, a moving
/// node per robot shape ("link/i") and per object (by name); an object absent from a frame is
/// hidden there (a slice before it is cut).
GltfScene episode_gltf(const WorldModel& models, const Episode& episode);

}  // namespace cutpour
