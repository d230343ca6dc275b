#pragma once
/// Pictures of the world (docs/render.md, "Pictures of episodes"): a replay frame as a draw
/// list (the kitchen's boxes, the robot's collision shapes at its forward kinematics, the
/// objects in their types' colours), the cameras that look at it, and one frame rendered.
#include <string>
#include <vector>

#include "cutpour/knowledge/knowledge.hpp"
#include "cutpour/render/renderer.hpp"
#include "cutpour/report/replay.hpp"
#include "cutpour/robot/robot_model.hpp"
#include "cutpour/world/kitchen.hpp"
#include "cutpour/world/world_model.hpp"

namespace cutpour {

class World;

/// The world as it is now, as a replay frame: the one function that reads a live World.
ReplayFrame frame_of(const World& world);

/// Colours: work surfaces a dark stone, the floor light and warm, other bodies (walls) off-white.
Rgba kitchen_colour(const KitchenBody& body);
/// The PR2's greys: light shells (base mast, torso, shoulders, upper arms, forearms), dark
/// joints, head, base and fingers.
Rgba robot_colour(const std::string& link, std::size_t shape);
/// The type's colour in the knowledge (inherited), a neutral grey for types without one or
/// unknown to it.
Rgba object_colour(const Knowledge& knowledge, const std::string& type);

/// Everything in the frame: kitchen bodies (named by body), robot shapes ("link/i"), objects
/// (by name). @throws InputError when the frame's joint count is not the robot's.
DrawList draw_frame(const WorldModel& models, const ReplayFrame& frame);

/// The region the default camera frames: the robot and the part of the work surface nearest to
/// it that lies within 1 m of its base (with what stands on it).
Eigen::AlignedBox3d work_view(const WorldModel& models, const ReplayFrame& frame);

/// "default", "head" and the kitchen's cameras, in that order.
std::vector<std::string> camera_names(const Kitchen& kitchen);

/// The camera `name` for a width x height picture of the frame: "default" frames `view` (see
/// work_view) from behind the robot's left shoulder, 57 degrees wide; "head" is the robot's
/// head_camera_optical_frame with perception's 58 x 45 degrees; other names are the kitchen's.
/// @throws InputError naming the camera and the known ones when there is no such camera.
Camera picture_camera(const std::string& name, const WorldModel& models, const ReplayFrame& frame,
                      const Eigen::AlignedBox3d& view, int width, int height);

/// Render options for pictures: the light over the robot's left shoulder (turning with its
/// base), shadows resolved within `view` grown by 1 m.
RenderOptions picture_options(const ReplayFrame& frame, const Eigen::AlignedBox3d& view);

/// What a picture is taken with.
struct PictureOptions {
  std::string camera = "default";
  int width = 640, height = 480;
};

/// One frame rendered. `view` is the region the default camera frames (work_view of the frame
/// when omitted), so that several frames of one episode can share one camera.
Image render_frame(Renderer& renderer, const WorldModel& models, const ReplayFrame& frame,
                   const PictureOptions& options = {},
                   const std::optional<Eigen::AlignedBox3d>& view = std::nullopt);

/// "WxH" as width and height, each 16 .. 8192. @throws InputError naming the text.
std::pair<int, int> parse_image_size(const std::string& text);

}  // namespace cutpour
