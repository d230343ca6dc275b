#pragma once
/// RGB8 images, PNG files and contact sheets.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cutpour {

using Rgb8 = std::array<std::uint8_t, 3>;

/// An 8-bit RGB image, rows top to bottom, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  Image() = default;
  Image(int w, int h, Rgb8 fill = {0, 0, 0});
  Rgb8 at(int x, int y) const;
  void set(int x, int y, Rgb8 c);
  bool operator==(const Image&) const = default;
};

/// Writes a PNG file; throws InputError naming the path when it cannot be written.
void write_png(const std::string& path, const Image& image);
/// Reads a PNG file as RGB8; throws InputError naming the path when it cannot be read.
Image read_png(const std::string& path);

struct ContactSheetOptions {
  int border = 2;  ///< pixels between and around the tiles
  Rgb8 border_colour{40, 40, 40};
  std::vector<std::string> captions;  ///< one per frame (or fewer), drawn at a tile's top left
  int caption_scale = 2;              ///< pixel size of the built-in font (stb_easy_font)
};

/// Tiles `frames` left to right, top to bottom, `columns` per row; each tile is as large as
/// the largest frame (smaller frames sit at its top left). Throws InputError for columns < 1.
Image contact_sheet(const std::vector<Image>& frames, int columns,
                    const ContactSheetOptions& options = {});

/// Draws `text` (ASCII) at (x, y), its top left, with the built-in font; `scale` pixels per
/// font unit, on a dark backing strip so that it reads on any image.
void draw_text(Image& image, int x, int y, const std::string& text, int scale = 2,
               Rgb8 colour = {255, 255, 255});

}  // namespace cutpour
