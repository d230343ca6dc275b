// Pictures of episodes: replaying the log, drawing and rendering frames, key frames, the .glb.
#include "cutpour/report/pictures.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "cutpour/errors.hpp"
#include "cutpour/report/demo.hpp"
#include "cutpour/world/world_files.hpp"
#include "world/world_fixture.hpp"

// OSMesa keeps a few hundred bytes of process-wide driver state until exit: not ours to free.
// LeakSanitizer reads this in sanitizer builds (CUTPOUR_SANITIZE); elsewhere it is unused.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}

namespace cutpour {
namespace {

using nlohmann::json;

const RobotModel& pr2() {
  return test::pr2();
}
const Kitchen& kitchen() {
  return test::kitchen();
}
const WorldModel& models() {
  return *test::model();
}

/// A demo setup performed once per test process, its log in a temporary directory.
struct Performed {
  DemoResult result;
  std::string log;  ///< path of its episode.jsonl
};
const Performed& performed(const std::string& setup) {
  static std::map<std::string, Performed> cache;
  static const testing::TempDir dir("pictures_episodes");
  if (!cache.count(setup)) {
    const auto setups =
        select_demo_setups(load_demo_setups(data_dir() + "/demo/setups.yaml"), {setup});
    cache.emplace(setup, Performed{run_setup(setups.at(0), dir.path(), test::model()),
                                   dir / (setup + "/episode.jsonl")});
  }
  return cache.at(setup);
}
const std::string kCut = "cut-bread-sink-right", kPour = "pour-cup-sink-front";

World sink_world() {
  WorldFiles files;
  files.scene = data_dir() + "/scenes/cut-bread-sink.yaml";
  return load_world(files);
}

std::vector<std::string> steps(const Episode& e) {
  std::vector<std::string> out;
  for (const KeyMoment& m : e.moments) out.push_back(m.step);
  return out;
}

TEST(Replay, ReadsTheFramesAndKeyMomentsOfACutAndAPour) {
  for (const std::string& setup : {kCut, kPour}) {
    const Performed& p = performed(setup);
    ASSERT_TRUE(p.result.outcome.success) << setup;
    const Episode e = read_episode(p.log);
    EXPECT_EQ(e.frames.size(), p.result.episode.frames.size());
    int samples = 0;
    for (const std::string& line : testing::read_lines(p.log))
      samples += json::parse(line)["kind"] == "sample";
    EXPECT_EQ(static_cast<int>(e.frames.size()), samples);
    EXPECT_EQ(e.joints.size(), static_cast<size_t>(pr2().dof()));
    EXPECT_NO_THROW(require_same_joints(e, pr2(), p.log));
    for (size_t i = 1; i < e.frames.size(); ++i) ASSERT_GT(e.frames[i].t, e.frames[i - 1].t);
    for (const KeyMoment& m : e.moments) {  // the last sample at or before the moment
      EXPECT_LE(e.frames[m.frame].t, m.t + 1e-9) << m.step;
      if (m.frame + 1 < e.frames.size()) {
        EXPECT_GT(e.frames[m.frame + 1].t, m.t) << m.step;
      }
    }
  }
  const Episode cut = performed(kCut).result.episode;
  EXPECT_EQ(steps(cut),
            (std::vector<std::string>{"start", "picked-up", "first-slice", "last-slice", "end"}));
  EXPECT_EQ(cut.moments[1].caption, "picked up big-knife-1");
  EXPECT_EQ(cut.moments[3].caption, "bread-1-slice-9 cut");
  EXPECT_EQ(cut.moments[4].caption, "end: success");
  const Episode pour = performed(kPour).result.episode;
  EXPECT_EQ(steps(pour), (std::vector<std::string>{"start", "picked-up", "full-tilt", "end"}));
  EXPECT_EQ(pour.moments[1].caption, "picked up cup-1");
  // The knife is in the hand at the first slice: above the counter, off where it lay.
  const auto knife = [&](const ReplayFrame& f) -> Vec3 {
    for (const ReplayObject& o : f.objects)
      if (o.name == "big-knife-1") return o.pose.translation();
    return Vec3::Constant(NAN);
  };
  const Vec3 lying = knife(cut.frames.front()), cutting = knife(cut.frames[cut.moments[2].frame]);
  EXPECT_GT((cutting - lying).norm(), 0.05);
}

// A small valid log: two joints, one cup, two samples.
const std::vector<std::string> kMiniLog = {
    R"({"event":"start","kind":"action","seq":0,"t":0.0})",
    R"({"joints":["a","b"],"kind":"bodies","objects":[{"name":"cup-1","shape":"container","size":[0.08,0.08,0.1],"type":"cup"}],"seq":1,"t":0.0})",
    R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0.0,0.0,0.0,1.0]],"q":[0.0,0.1],"seq":2,"t":0.0})",
    R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0.0,0.0,0.0,1.0]],"q":[0.0,0.2],"seq":3,"t":0.1})",
    R"({"checks":{"ok":true},"event":"end","failure":"","kind":"action","seq":4,"success":true,"t":0.1})"};

std::string join(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

std::string replay_error(const std::vector<std::string>& lines) {
  try {
    parse_episode(join(lines), "x.jsonl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Replay, MiniLogReadsBack) {
  const Episode e = parse_episode(join(kMiniLog), "x.jsonl");
  ASSERT_EQ(e.frames.size(), 2u);
  EXPECT_EQ(e.joints, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(e.frames[1].q[1], 0.2);
  ASSERT_EQ(e.frames[1].objects.size(), 1u);
  EXPECT_EQ(e.frames[1].objects[0].shape, ShapeKind::Container);
  EXPECT_DOUBLE_EQ(e.frames[1].objects[0].pose.translation().x(), 1.4);
  EXPECT_EQ(steps(e), (std::vector<std::string>{"start", "end"}));
  EXPECT_EQ(e.moments[1].frame, 1u);
}

TEST(Replay, AnActionWithoutAToolReadsBack) {
  // The knife taken up first (a recovery): the picking-up logs its tool as null, as
  // ResolvedAction::to_json writes it; `perform --render` failed on such a log.
  const std::vector<std::string> log = {
      kMiniLog[0],
      kMiniLog[1],
      R"({"event":"alternative","index":0,"kind":"action","resolved":{"tool":null,"type":"picking-up"},"seq":2,"t":0.0})",
      R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0.0,0.0,0.0,1.0]],"q":[0.0,0.1],"seq":3,"t":0.0})",
      R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0.0,0.0,0.0,1.0]],"q":[0.0,0.2],"seq":4,"t":0.1})",
      R"({"checks":{"ok":true},"event":"end","failure":"","kind":"action","seq":5,"success":true,"t":0.1})"};
  EXPECT_EQ(parse_episode(join(log), "x.jsonl").frames.size(), 2u);
  std::vector<std::string> bad = log;
  bad[2] =
      R"({"event":"alternative","index":0,"kind":"action","resolved":{"tool":3,"type":"cutting"},"seq":2,"t":0.0})";
  EXPECT_NE(replay_error(bad).find("x.jsonl:3: resolved.tool is not a non-empty string: 3"),
            std::string::npos)
      << replay_error(bad);
}

TEST(Replay, MalformedLogsNameTheFileAndLine) {
  struct Case {
    int line;  // 1-based line to replace (0: drop lines 2..4)
    std::string text, message;
  };
  const Case cases[] = {
      {3, "{not json", "x.jsonl:3: not a JSON line"},
      // Found by fuzz/episode_log_fuzz.cpp: a number too large for a double escaped as a
      // nlohmann exception (the CLI's "internal error", exit code 3).
      {3, "22e2222", "x.jsonl:3: not a JSON line: [json.exception.out_of_range.406]"},
      {3, "[1, 2]", "x.jsonl:3: a record is not a JSON object"},
      {3,
       R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0,0,0,1]],"q":[0,0.1],"seq":7,"t":0.0})",
       "x.jsonl:3: seq is 7, expected 2"},
      {2, R"({"kind":"event","seq":1,"t":0.0})", "x.jsonl:3: a sample before any bodies record"},
      {3,
       R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0,0,0,1]],"q":[0],"seq":2,"t":0.0})",
       "x.jsonl:3: q is not an array of 2 numbers"},
      {3,
       R"({"base":[0.7,"x",0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0,0,0,1]],"q":[0,0],"seq":2,"t":0.0})",
       "x.jsonl:3: base is not a finite number"},
      {3,
       R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0,0,0,2]],"q":[0,0],"seq":2,"t":0.0})",
       "x.jsonl:3: cup-1 pose has a quaternion of norm 2"},
      {3, R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[],"q":[0,0],"seq":2,"t":0.0})",
       "x.jsonl:3: poses does not hold one pose per object"},
      {3,
       R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0,0,0,1]],"q":[0,0],"seq":2,"t":0.0,"z":1})",
       "x.jsonl:3: sample record has an unknown key 'z'"},
      {2,
       R"({"joints":["a","b"],"kind":"bodies","objects":[{"name":"cup-1","shape":"cone","size":[0.08,0.08,0.1],"type":"cup"}],"seq":1,"t":0.0})",
       "x.jsonl:2: unknown shape 'cone'"},
      {2,
       R"({"joints":["a","b"],"kind":"bodies","objects":[{"name":"cup-1","shape":"box","size":[0.08,0,0.1],"type":"cup"}],"seq":1,"t":0.0})",
       "x.jsonl:2: object 'cup-1' has a size that is not positive"},
      {4,
       R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0,0,0,1]],"q":[0,0],"seq":3,"t":-1})",
       "x.jsonl:4: t = -1 goes back in time"},
      {4,
       R"({"base":[0.7,0.6,0.0],"kind":"sample","poses":[[1.4,0.6,0.9,0,0,0,1]],"q":[0,0],"seq":3,"t":0.0})",
       "x.jsonl:4: a sample at t = 0 is not after the previous one"},
      {5, R"({"event":"slice","kind":"event","seq":4,"stroke":"two","t":0.1})",
       "x.jsonl:5: slice event without an integer 'stroke'"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> lines = kMiniLog;
    lines[c.line - 1] = c.text;
    const std::string m = replay_error(lines);
    EXPECT_NE(m.find(c.message), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  EXPECT_NE(replay_error({kMiniLog[0], kMiniLog[1]}).find("x.jsonl: the log has no sample"),
            std::string::npos);
  EXPECT_NE(replay_error({}).find("no sample"), std::string::npos);
  try {
    require_same_joints(parse_episode(join(kMiniLog), "x.jsonl"), pr2(), "x.jsonl");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.jsonl: joint 0 of the log is a"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_episode("/nonexistent/episode.jsonl"), InputError);
}

TEST(WorldDrawing, DrawsTheKitchenTheRobotAndTheObjects) {
  World world = sink_world();
  const ReplayFrame f = frame_of(world);
  ASSERT_EQ(f.objects.size(), 3u);  // board, bread, knife
  EXPECT_EQ(f.q, world.robot_state().joints);
  const DrawList list = draw_frame(models(), f);
  size_t shapes = 0;
  for (const Link& l : pr2().links()) shapes += l.shapes.size();
  EXPECT_EQ(list.drawables.size(), kitchen().bodies.size() + shapes + 3);
  for (const Drawable& d : list.drawables) {
    if (d.name != "r_gripper_palm_link/0" && d.name != "bread-1") continue;
    const Pose expected =
        d.name == "bread-1"
            ? world.object_pose("bread-1")
            : world.link_pose("r_gripper_palm_link") *
                  pr2().links()[pr2().link_index("r_gripper_palm_link")].shapes[0].origin;
    EXPECT_LT(translation_distance(d.map_T_shape, expected), 1e-9) << d.name;
  }
  ReplayFrame wrong = f;
  wrong.q.resize(3);
  EXPECT_THROW(draw_frame(models(), wrong), InputError);
  EXPECT_EQ(camera_names(kitchen()).front(), "default");
  EXPECT_THROW(picture_camera("nope", models(), f, work_view(models(), f), 64, 48), InputError);
}

// A handle is drawn as a box of the container's colour where the world has it.
TEST(WorldDrawing, AHandleIsDrawnAgainstItsContainersWall) {
  ReplayFrame f;
  f.q = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pr2().dof()));
  ReplayObject mug;
  mug.name = "mug-1", mug.type = "mug", mug.shape = ShapeKind::Container;
  mug.size = Vec3(0.082, 0.082, 0.095);
  mug.pose = planar_pose(1.4, 0.4, std::numbers::pi / 2);
  f.objects.push_back(mug);
  const DrawList list = draw_frame(models(), f);
  const auto handle = std::find_if(list.drawables.begin(), list.drawables.end(),
                                   [](const Drawable& d) { return d.name == "mug-1/handle"; });
  ASSERT_NE(handle, list.drawables.end());
  // The mug's -y side turned a quarter: at +x of the map, 5.85 cm from the mug's centre.
  EXPECT_TRUE(handle->map_T_shape.translation().isApprox(Vec3(1.4585, 0.4, 0.005), 1e-6))
      << handle->map_T_shape.translation().transpose();
  EXPECT_TRUE(handle->size.isApprox(Vec3(0.012, 0.035, 0.065), 1e-9));
  const Rgba& body = list.drawables[list.drawables.size() - 2].colour;
  EXPECT_EQ(handle->colour.r, body.r);
  EXPECT_EQ(handle->colour.g, body.g);
}

TEST(WorldDrawing, BreadCounterAndBackgroundWhereTheyMustBe) {
  World world = sink_world();
  const ReplayFrame f = frame_of(world);
  // A camera beside the counter looking along it at the bread, the sky beyond the floor's end.
  Kitchen k = kitchen();
  k.cameras.push_back({"test", Vec3(1.55, -0.9, 1.5), Vec3(1.45, 0.6, 1.1), 60});
  const WorldModel m(pr2(), test::model()->config(), test::objects(), k);
  Renderer renderer;
  const Image image = render_frame(renderer, m, f, {"test", 320, 240});
  const Camera camera = picture_camera("test", m, f, {}, 320, 240);
  const auto pixel = [&](const Vec3& p) {
    const auto uv = camera.project(p);
    const bool inside = uv && uv->x() >= 0 && uv->x() < 319.5 && uv->y() >= 0 && uv->y() < 239.5;
    EXPECT_TRUE(inside) << p.transpose();
    if (!inside) return Rgb8{0, 0, 0};
    return image.at(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
  };
  const ObjectState bread = world.object("bread-1");
  const Rgb8 b = pixel(bread.pose.translation() + Vec3(0, 0, bread.size.z() / 2));  // its top
  EXPECT_GT(b[0], b[1] + 25) << int(b[0]) << " " << int(b[1]) << " " << int(b[2]);
  EXPECT_GT(b[1], b[2] + 30) << int(b[0]) << " " << int(b[1]) << " " << int(b[2]);
  const Rgb8 c = pixel(Vec3(1.45, 0.0, 0.85));  // the counter's top, nothing on it
  EXPECT_GT(c[2], c[0]) << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);
  EXPECT_LT(std::abs(c[0] - c[1]), 20);
  EXPECT_LT(c[0], 150);
  const Rgb8 sky = pixel(Vec3(1.5, 40, 5));  // far beyond the floor, above the horizon
  const RenderOptions defaults;
  EXPECT_NEAR(sky[0], defaults.background.r * 255, 1.5);
  EXPECT_NEAR(sky[1], defaults.background.g * 255, 1.5);
  EXPECT_NEAR(sky[2], defaults.background.b * 255, 1.5);
  // The same frame renders to the same pixels, by another Renderer too.
  Renderer other;
  EXPECT_EQ(render_frame(other, m, f, {"test", 320, 240}), image);
}

TEST(WorldDrawing, ImageSizes) {
  EXPECT_EQ(parse_image_size("640x480"), std::make_pair(640, 480));
  for (const char* bad :
       {"640", "640x", "x480", "8x8", "640x480x2", "-640x480", "a x b", "99999x480", "640X480"})
    EXPECT_THROW(parse_image_size(bad), InputError) << bad;
}

/// Number of distinct colours in an image.
size_t colours(const Image& image) {
  std::set<std::array<std::uint8_t, 3>> seen;
  for (int y = 0; y < image.height; y += 2)
    for (int x = 0; x < image.width; x += 2) seen.insert(image.at(x, y));
  return seen.size();
}

TEST(KeyFrames, EveryStepOfACutAndAPourIsDrawnAndNotBlank) {
  const testing::TempDir dir("key_frames");
  Renderer renderer;
  for (const std::string& setup : {kCut, kPour}) {
    const Episode& e = performed(setup).result.episode;
    const std::vector<KeyFrame> frames =
        write_key_frames(renderer, models(), e, dir / setup, {"default", 320, 240});
    ASSERT_EQ(frames.size(), e.moments.size());
    std::vector<Image> images;
    for (size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(frames[i].file, fmt::format("{:02}-{}.png", i, e.moments[i].step));
      images.push_back(read_png(dir / (setup + "/" + frames[i].file)));
      EXPECT_EQ(images.back().width, 320);
      EXPECT_GT(colours(images.back()), 50u) << frames[i].file;
      for (size_t j = 0; j < i; ++j)
        EXPECT_NE(images[j], images[i]) << frames[j].file << " = " << frames[i].file;
    }
    const Image sheet = read_png(dir / (setup + "/" + kContactSheet));
    const int columns = std::min<int>(3, frames.size());
    EXPECT_EQ(sheet.width, columns * 320 + (columns + 1) * 2);
    EXPECT_EQ(frames.front().caption(), fmt::format("00 start ({:.1f} s)", e.moments.front().t));
  }
}

/// A .glb read by hand: its JSON chunk and its binary chunk.
struct Glb {
  json gltf;
  std::string bin;
  /// The floats of accessor `a` (FLOAT components).
  std::vector<float> floats(int a) const {
    const json& acc = gltf["accessors"][a];
    const json& view = gltf["bufferViews"][acc["bufferView"].get<int>()];
    const size_t offset = view.value("byteOffset", 0) + acc.value("byteOffset", 0);
    const std::map<std::string, int> width = {{"SCALAR", 1}, {"VEC3", 3}, {"VEC4", 4}};
    std::vector<float> out(acc["count"].get<size_t>() * width.at(acc["type"]));
    EXPECT_EQ(acc["componentType"], 5126);
    std::memcpy(out.data(), bin.data() + offset, out.size() * sizeof(float));
    return out;
  }
};

Glb read_glb(const std::string& path) {
  const std::string data = testing::read_text(path);
  Glb g;
  EXPECT_GE(data.size(), 28u);
  EXPECT_EQ(data.substr(0, 4), "glTF");
  std::uint32_t header[3], chunk[2];
  std::memcpy(header, data.data(), 12);
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], data.size());
  std::memcpy(chunk, data.data() + 12, 8);
  EXPECT_EQ(chunk[1], 0x4E4F534Au);  // "JSON"
  g.gltf = json::parse(data.substr(20, chunk[0]));
  const size_t bin_at = 20 + chunk[0];
  std::memcpy(chunk, data.data() + bin_at, 8);
  EXPECT_EQ(chunk[1], 0x004E4942u);  // "BIN"
  g.bin = data.substr(bin_at + 8, chunk[0]);
  return g;
}

TEST(Gltf, TheEpisodeAsGlbMatchesTheLog) {
  const testing::TempDir dir("episode_glb");
  const Performed& p = performed(kCut);
  const Episode& e = p.result.episode;
  write_glb(dir / "cut.glb", episode_gltf(models(), e));
  const Glb g = read_glb(dir / "cut.glb");
  size_t shapes = 0;
  for (const Link& l : pr2().links()) shapes += l.shapes.size();
  std::set<std::string> objects;  // the scene's and the slices cut off
  for (const ReplayFrame& f : e.frames)
    for (const auto& o : f.objects) objects.insert(o.name);
  EXPECT_GT(objects.size(), 3u);
  EXPECT_EQ(g.gltf["nodes"].size(),
            1 + kitchen().bodies.size() + shapes + objects.size());  // + root "map"
  ASSERT_EQ(g.gltf["animations"].size(), 1u);
  const json& anim = g.gltf["animations"][0];
  const std::vector<float> times = g.floats(anim["samplers"][0]["input"]);
  ASSERT_EQ(times.size(), e.frames.size());
  // The knife's translation channel at the first and the last key against the log's samples.
  int knife = -1;
  for (size_t i = 0; i < g.gltf["nodes"].size(); ++i)
    if (g.gltf["nodes"][i]["name"] == "big-knife-1") knife = static_cast<int>(i);
  ASSERT_GE(knife, 0);
  std::vector<float> positions;
  for (const json& c : anim["channels"])
    if (c["target"]["node"] == knife && c["target"]["path"] == "translation")
      positions = g.floats(anim["samplers"][c["sampler"].get<int>()]["output"]);
  ASSERT_EQ(positions.size(), 3 * e.frames.size());
  std::vector<json> samples;
  for (const std::string& line : testing::read_lines(p.log))
    if (json r = json::parse(line); r["kind"] == "sample") samples.push_back(r);
  ASSERT_EQ(samples.size(), e.frames.size());
  // Where the knife is among the frame's objects (slices come and the order changes).
  const auto knife_at = [&](size_t frame) {
    const auto& in_frame = e.frames[frame].objects;
    return static_cast<size_t>(std::find_if(in_frame.begin(), in_frame.end(),
                                            [](const auto& o) { return o.name == "big-knife-1"; }) -
                               in_frame.begin());
  };
  for (const auto& [key, s] : {std::pair<size_t, json>{0, samples.front()},
                               std::pair<size_t, json>{e.frames.size() - 1, samples.back()}}) {
    EXPECT_NEAR(times[key], s["t"].get<double>(), 1e-5);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(positions[3 * key + k], s["poses"][knife_at(key)][k].get<double>(), 1e-5) << key;
  }
  const GlbSummary summary = read_glb_summary(dir / "cut.glb");  // tinygltf reads it too
  EXPECT_EQ(summary.keyframes, static_cast<int>(e.frames.size()));
}

TEST(Gltf, ObjectsThatAppearLaterAreHiddenUntilThen) {
  Episode e = parse_episode(join(kMiniLog), "x.jsonl");
  e.joints.clear();
  for (int i = 0; i < pr2().dof(); ++i) e.joints.push_back(pr2().actuated_joint(i).name);
  for (ReplayFrame& f : e.frames) f.q = pr2().neutral_positions();
  ReplayFrame later = e.frames.back();
  later.t = 0.2;
  later.objects.push_back(later.objects[0]);
  later.objects.back().name = "slice-1";
  e.frames.push_back(later);
  const GltfScene scene = episode_gltf(models(), e);
  const auto node = std::find_if(scene.nodes.begin(), scene.nodes.end(),
                                 [](const GltfNode& n) { return n.drawable.name == "slice-1"; });
  ASSERT_NE(node, scene.nodes.end());
  EXPECT_EQ(node->scales, (std::vector<Vec3>{Vec3::Zero(), Vec3::Zero(), Vec3::Ones()}));
}

}  // namespace
}  // namespace cutpour
