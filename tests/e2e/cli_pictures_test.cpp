// `cutpour render`, `cutpour replay`, `perform --render/--export` and the demo's report page end
// to end; the page is loaded in headless Chromium when it is installed.
#include <array>
#include <cstdio>
#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "cutpour/render/gltf.hpp"
#include "cutpour/render/image.hpp"
#include "e2e_data.hpp"

namespace cutpour {
namespace {

using namespace testing;

const std::string kCutRight =
    "(an action (type cutting) (object (an object (type bread))) (arm right))";

void expect_one_line_error(const CliResult& r, const std::string& part) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
}

TEST(CliRender, RendersASceneToAPng) {
  const TempDir dir("render_scene");
  const CliResult r = run_cli("render --scene " + shipped_scene("cut-bread-sink") + " --out " +
                              dir / "a.png" + " --size 320x240 --camera sink-close");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image image = read_png(dir / "a.png");
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 240);
  ASSERT_EQ(run_cli("render --scene " + shipped_scene("cut-bread-sink") + " --out " + dir / "b.png")
                .exit_code,
            0);
  EXPECT_EQ(read_png(dir / "b.png").width, 640);  // the default size
}

TEST(CliRender, BadFlagsAreOneLineErrors) {
  const TempDir dir("render_bad");
  const std::string scene = " --scene " + shipped_scene("cut-bread-sink");
  expect_one_line_error(run_cli("render" + scene + " --out " + dir / "a.png" + " --camera nope"),
                        "--camera nope: no such camera (known: default, head, kitchen");
  expect_one_line_error(run_cli("render" + scene + " --out " + dir / "a.png" + " --size 640"),
                        "--size 640: expected WIDTHxHEIGHT");
  expect_one_line_error(run_cli("render" + scene), "--out is required");
  expect_one_line_error(run_cli("render --scene /nonexistent.yaml --out " + dir / "a.png"),
                        "/nonexistent.yaml");
  expect_one_line_error(run_cli("render" + scene + " --out /nonexistent/dir/a.png"),
                        "/nonexistent/dir/a.png");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.png"));
}

TEST(CliReplay, MalformedLogExitsTwoNamingFileAndLine) {
  const TempDir dir("replay_bad");
  const std::string log =
      dir.write("episode.jsonl",
                "{\"event\":\"start\",\"kind\":\"action\",\"seq\":0,\"t\":0.0}\n"
                "{\"kind\":\"event\",\"seq\":1,\"t\":0.0}\n"
                "{\"kind\":\"sample\",\"seq\":2,\"t\":0.0,\"base\":[0,0,0],\"q\":[],"
                "\"poses\":[]}\n");
  expect_one_line_error(run_cli("replay " + log + " --out " + dir / "x.glb"),
                        log + ":3: a sample before any bodies record");
  dir.write("truncated.jsonl",
            "{\"event\":\"start\",\"kind\":\"action\",\"seq\":0,\"t\":0.0}\n{\"ki");
  expect_one_line_error(run_cli("replay " + dir / "truncated.jsonl" + " --out " + dir / "x.glb"),
                        dir / "truncated.jsonl" + ":2: not a JSON line");
  expect_one_line_error(run_cli("replay " + log), "nothing to write");
  expect_one_line_error(run_cli("replay /nonexistent.jsonl --out " + dir / "x.glb"),
                        "/nonexistent.jsonl");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.glb"));
}

const std::vector<std::string> kCutSteps = {"00-start", "01-picked-up", "02-first-slice",
                                            "03-last-slice", "04-end"};

TEST(CliPerform, RenderAndExportPicturesOfTheEpisodeDeterministically) {
  const TempDir a("perform_pictures_a"), b("perform_pictures_b");
  for (const TempDir* d : {&a, &b}) {
    const CliResult r = run_cli("perform --scene " + shipped_scene("cut-bread-sink") + " " +
                                shell_quote(kCutRight) + " --out " + d->path() + " --render " +
                                d->path() + " --export " + (*d / "cut.glb"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + d->path() + "/perform: 5 key frames"), std::string::npos)
        << r.out;
  }
  for (const std::string& step : kCutSteps) {
    const std::string file = "perform/" + step + ".png";
    ASSERT_TRUE(std::filesystem::exists(a / file)) << file;
    EXPECT_EQ(read_text(a / file), read_text(b / file)) << file << " differs between runs";
  }
  EXPECT_TRUE(std::filesystem::exists(a / "perform/sheet.png"));
  EXPECT_EQ(read_text(a / "cut.glb"), read_text(b / "cut.glb"));
  // `replay` of the log gives the same .glb as --export.
  ASSERT_EQ(run_cli("replay " + a / "episode.jsonl" + " --out " + a / "replayed.glb" +
                    " --render " + a / "replayed")
                .exit_code,
            0);
  EXPECT_EQ(read_text(a / "replayed.glb"), read_text(a / "cut.glb"));
  EXPECT_EQ(read_text(a / "replayed/03-last-slice.png"),
            read_text(a / "perform/03-last-slice.png"));
  ASSERT_EQ(run_cli("replay " + a / "episode.jsonl" + " --render " + a / "head" +
                    " --camera head --size 160x120")
                .exit_code,
            0);
  EXPECT_EQ(read_png(a / "head/02-first-slice.png").width, 160);
  expect_one_line_error(
      run_cli("replay " + a / "episode.jsonl" + " --render " + a / "x" + " --camera nope"),
      "--camera nope: no such camera");
  EXPECT_FALSE(std::filesystem::exists(a / "x"));
  const GlbSummary g = read_glb_summary(a / "cut.glb");
  EXPECT_EQ(g.animations, 1);
  int samples = 0;
  for (const std::string& line : read_lines(a / "episode.jsonl"))
    samples += line.find("\"kind\":\"sample\"") != std::string::npos;
  EXPECT_EQ(g.keyframes, samples);
}

/// Runs a shell command, returns its stdout.
std::string run_shell(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf;
  while (size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  ::pclose(p);
  return out;
}

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(CliDemo, ReportPageWithKeyFramesOpensInHeadlessChromium) {
  const TempDir dir("demo_page");
  const CliResult r = run_cli("demo --only cut-bread-sink-right --only pour-cup-sink-front --out " +
                              dir.path() + " --render " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
  const std::string page = read_text(dir / "index.html");
  EXPECT_EQ(count(page, "<tr class=\"ok\">"), 2);
  EXPECT_EQ(count(page, "<img "), 5 + 4);
  EXPECT_NE(page.find("<img src=\"cut-bread-sink-right/03-last-slice.png\""), std::string::npos);
  EXPECT_NE(page.find("strokes_through 9"), std::string::npos);
  EXPECT_NE(page.find("poured_ml "), std::string::npos);  // the measured outcome
  EXPECT_NE(page.find("tilt_reached_deg "), std::string::npos);
  EXPECT_EQ(page.find("http"), std::string::npos);  // nothing from the network
  for (const std::string& step : kCutSteps)
    EXPECT_TRUE(std::filesystem::exists(dir / ("cut-bread-sink-right/" + step + ".png"))) << step;
  EXPECT_TRUE(std::filesystem::exists(dir / "pour-cup-sink-front/02-full-tilt.png"));

  if (run_shell("command -v chromium").empty())
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps installs it): the page was "
                    "checked as text only";
  // A copy of the page with a script that reports what the browser loaded into the DOM.
  std::string check = page;
  check.insert(check.rfind("</body>"),
               "<script>window.addEventListener('load', () => { const i = [...document.images];"
               " document.body.insertAdjacentHTML('beforeend', '<p id=\"check\">rows ' +"
               " document.querySelectorAll('#setups tbody tr').length + ' images ' + i.length +"
               " ' loaded ' + i.filter(x => x.complete && x.naturalWidth == 640).length +"
               " '</p>'); });</script>\n");
  dir.write("check.html", check);
  const std::string chromium =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-background-networking"
      " --disable-component-update --disable-sync --no-first-run --user-data-dir=" +
      dir / "profile" + " --window-size=1280,1600 ";
  const std::string dom = run_shell(chromium + "--virtual-time-budget=10000 --dump-dom file://" +
                                    dir / "check.html" + " 2>/dev/null");
  EXPECT_NE(dom.find("<p id=\"check\">rows 2 images 9 loaded 9</p>"), std::string::npos)
      << dom.substr(0, 2000);
  run_shell(chromium + "--screenshot=" + dir / "page.png" + " file://" + dir / "index.html" +
            " 2>/dev/null");
  const Image shot = read_png(dir / "page.png");
  EXPECT_EQ(shot.width, 1280);
  std::set<Rgb8> seen;  // a page with a table and pictures, not a blank one
  for (int y = 0; y < shot.height; y += 3)
    for (int x = 0; x < shot.width; x += 3) seen.insert(shot.at(x, y));
  EXPECT_GT(seen.size(), 100u);
}

TEST(CliDemo, ReportPageWithoutKeyFramesSaysHowToGetThem) {
  const TempDir dir("demo_page_plain");
  ASSERT_EQ(run_cli("demo --only pour-cup-sink-front --out " + dir.path()).exit_code, 0);
  const std::string page = read_text(dir / "index.html");
  EXPECT_EQ(count(page, "<tr class=\"ok\">"), 1);
  EXPECT_EQ(count(page, "<img "), 0);
  EXPECT_NE(page.find("--render DIR"), std::string::npos);
}

}  // namespace
}  // namespace cutpour
