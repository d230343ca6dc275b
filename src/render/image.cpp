#include "cutpour/render/image.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <png.h>
#include <stb_easy_font.h>

#include "cutpour/errors.hpp"

namespace cutpour {

Image::Image(int w, int h, Rgb8 fill) : width(w), height(h) {
  CUTPOUR_ASSERT(w >= 0 && h >= 0);
  rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) std::copy(fill.begin(), fill.end(), &rgb[i]);
}

Rgb8 Image::at(int x, int y) const {
  CUTPOUR_ASSERT(x >= 0 && y >= 0 && x < width && y < height);
  const std::uint8_t* p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
  return {p[0], p[1], p[2]};
}

void Image::set(int x, int y, Rgb8 c) {
  CUTPOUR_ASSERT(x >= 0 && y >= 0 && x < width && y < height);
  std::copy(c.begin(), c.end(), &rgb[(static_cast<std::size_t>(y) * width + x) * 3]);
}

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw InputError(fmt::format("{}: cannot write an image of {} x {} pixels", path, image.width,
                                 image.height));
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  if (!png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw InputError(fmt::format("{}: cannot write PNG ({})", path, why));
  }
}

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw InputError(fmt::format("{}: cannot read PNG ({})", path, png.message));
  png.format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    std::string why = png.message;
    png_image_free(&png);
    throw InputError(fmt::format("{}: cannot read PNG ({})", path, why));
  }
  return image;
}

void draw_text(Image& image, int x, int y, const std::string& text, int scale, Rgb8 colour) {
  if (text.empty() || scale < 1) return;
  std::vector<char> chars(text.begin(), text.end());
  chars.push_back('\0');
  // stb_easy_font builds characters from axis-aligned quads (16 bytes a vertex, 4 a quad).
  struct Vertex {
    float x, y, z;
    unsigned char c[4];
  };
  std::vector<Vertex> quads(chars.size() * 70);
  const int n = stb_easy_font_print(0, 0, chars.data(), nullptr, quads.data(),
                                    static_cast<int>(quads.size() * sizeof(Vertex)));
  auto fill = [&](int x0, int y0, int x1, int y1, auto&& paint) {
    for (int py = std::max(y0, 0); py < std::min(y1, image.height); ++py)
      for (int px = std::max(x0, 0); px < std::min(x1, image.width); ++px) paint(px, py);
  };
  // A dark strip under the text, then the quads.
  const int w = stb_easy_font_width(chars.data()), h = stb_easy_font_height(chars.data());
  fill(x, y, x + (w + 2) * scale, y + (h + 1) * scale, [&](int px, int py) {
    Rgb8 c = image.at(px, py);
    for (auto& v : c) v = static_cast<std::uint8_t>(v * 3 / 10);
    image.set(px, py, c);
  });
  for (int q = 0; q < n; ++q) {
    const Vertex& a = quads[static_cast<std::size_t>(4 * q)];
    const Vertex& b = quads[static_cast<std::size_t>(4 * q + 2)];
    auto at = [&](float v, int origin) {
      return origin + scale + static_cast<int>(std::lround(v * static_cast<float>(scale)));
    };
    fill(at(a.x, x), at(a.y, y), at(b.x, x), at(b.y, y),
         [&](int px, int py) { image.set(px, py, colour); });
  }
}

Image contact_sheet(const std::vector<Image>& frames, int columns,
                    const ContactSheetOptions& options) {
  if (columns < 1) throw InputError(fmt::format("contact sheet: {} columns, need >= 1", columns));
  if (options.border < 0)
    throw InputError(fmt::format("contact sheet: border {} is negative", options.border));
  int tile_w = 0, tile_h = 0;
  for (const Image& f : frames) {
    tile_w = std::max(tile_w, f.width);
    tile_h = std::max(tile_h, f.height);
  }
  const int count = static_cast<int>(frames.size());
  const int cols = std::min(columns, std::max(count, 1));
  const int rows = (count + cols - 1) / cols;
  const int b = options.border;
  Image sheet(cols * tile_w + (cols + 1) * b, rows * tile_h + (rows + 1) * b,
              options.border_colour);
  for (int i = 0; i < count; ++i) {
    const Image& f = frames[static_cast<std::size_t>(i)];
    const int x0 = b + (i % cols) * (tile_w + b), y0 = b + (i / cols) * (tile_h + b);
    for (int y = 0; y < f.height; ++y)
      std::copy_n(&f.rgb[static_cast<std::size_t>(y) * f.width * 3], f.width * 3,
                  &sheet.rgb[(static_cast<std::size_t>(y0 + y) * sheet.width + x0) * 3]);
    if (static_cast<std::size_t>(i) < options.captions.size())
      draw_text(sheet, x0, y0, options.captions[static_cast<std::size_t>(i)],
                options.caption_scale);
  }
  return sheet;
}

}  // namespace cutpour
