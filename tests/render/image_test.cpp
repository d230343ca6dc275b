#include "cutpour/render/image.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("cutpour_render_" + name)).string();
}

Image gradient(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      image.set(
          x, y,
          {static_cast<std::uint8_t>(x * 255 / w), static_cast<std::uint8_t>(y * 255 / h), 77});
  return image;
}

TEST(Image, PngRoundTripKeepsSizeAndPixels) {
  const Image image = gradient(37, 21);  // odd sizes: no row padding assumptions
  const std::string path = temp_path("roundtrip.png");
  write_png(path, image);
  const Image back = read_png(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_TRUE(back == image);
  std::filesystem::remove(path);
}

TEST(Image, WritePngNamesThePathItCannotWrite) {
  const std::string path = "/nonexistent-dir/x.png";
  try {
    write_png(path, gradient(4, 4));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_png(temp_path("empty.png"), Image()), InputError);
  EXPECT_THROW(read_png("/nonexistent-dir/x.png"), InputError);
}

TEST(Image, ContactSheetTilesFramesWithABorder) {
  std::vector<Image> frames(5, gradient(40, 30));
  frames[1] = Image(20, 10, {255, 0, 0});  // smaller: sits at its tile's top left
  ContactSheetOptions o;
  o.border = 2;
  o.border_colour = {1, 2, 3};
  const Image sheet = contact_sheet(frames, 3, o);
  EXPECT_EQ(sheet.width, 3 * 40 + 4 * 2);
  EXPECT_EQ(sheet.height, 2 * 30 + 3 * 2);
  EXPECT_EQ(sheet.at(0, 0), (Rgb8{1, 2, 3}));
  EXPECT_EQ(sheet.at(2, 2), frames[0].at(0, 0));
  EXPECT_EQ(sheet.at(2 + 39, 2 + 29), frames[0].at(39, 29));
  EXPECT_EQ(sheet.at(2 + 40, 10), (Rgb8{1, 2, 3}));              // between tiles
  EXPECT_EQ(sheet.at(44, 2), (Rgb8{255, 0, 0}));                 // frame 1
  EXPECT_EQ(sheet.at(44 + 25, 2 + 15), (Rgb8{1, 2, 3}));         // outside the smaller frame
  EXPECT_EQ(sheet.at(2 + 1 * 42, 32 + 2), frames[4].at(0, 0));   // second row, second tile
  EXPECT_EQ(sheet.at(2 + 2 * 42 + 5, 34 + 5), (Rgb8{1, 2, 3}));  // the empty sixth tile
  EXPECT_EQ(contact_sheet(frames, 10).width, 5 * 40 + 6 * 2);    // no more columns than frames
  EXPECT_THROW(contact_sheet(frames, 0), InputError);
}

TEST(Image, CaptionsAreDrawnInTheirTile) {
  std::vector<Image> frames(2, Image(120, 60, {200, 200, 200}));
  ContactSheetOptions o;
  o.captions = {"t = 1.5 s"};
  const Image sheet = contact_sheet(frames, 2, o);
  int white = 0, dark = 0;
  for (int y = 0; y < sheet.height; ++y)
    for (int x = 0; x < sheet.width; ++x) {
      const Rgb8 c = sheet.at(x, y);
      if (c == Rgb8{255, 255, 255}) {
        ++white;
        EXPECT_LT(x, 120);  // first tile only, near its top
        EXPECT_LT(y, 30);
      }
      if (c == Rgb8{60, 60, 60}) ++dark;
    }
  EXPECT_GT(white, 50);
  EXPECT_GT(dark, 50);  // the backing strip
}

}  // namespace
}  // namespace cutpour
