// 8-bit RGB images, PNG files and the contact sheet that sums up a run.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace reach {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3 bytes, rows top to bottom

  Image() = default;
  Image(int w, int h, uint8_t r = 0, uint8_t g = 0, uint8_t b = 0);

  bool empty() const { return width <= 0 || height <= 0; }
  // Resizes (reusing the buffer's capacity); contents are unspecified.
  void Resize(int w, int h);
  uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<size_t>(y) * width + x) * 3; }
  const uint8_t* pixel(int x, int y) const {
    return rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
  }
};

// An sRGB colour from 0xRRGGBB, components in [0, 1].
Eigen::Vector3f Rgb(uint32_t hex);

// Writes an 8-bit RGB PNG. Throws std::runtime_error naming the file and the
// reason (cannot open, libpng error, empty image).
void WritePng(const Image& image, const std::string& path);
// Reads any PNG libpng understands (palette, grey, 16-bit, alpha) as 8-bit
// RGB; alpha is composited on black. Throws std::runtime_error naming the file.
Image ReadPng(const std::string& path);

// Area-averaged resampling to w x h (w, h > 0; any ratio: box filter when
// shrinking, nearest neighbour when growing). Writes into `out` (reused).
void Resample(const Image& source, int w, int h, Image* out);

// Copies `source` into `target` with its top-left corner at pixel (x, y),
// clipped to `target` (figures beside renders, panels of a layout).
void Paste(const Image& source, int x, int y, Image* target);

// Mean absolute difference per channel in [0, 255], and the fraction of
// pixels whose largest channel difference exceeds `threshold`; for golden
// image checks. Images of different sizes give {255, 1}.
struct ImageDifference {
  double mean_abs = 0;
  double fraction_over = 0;
};
ImageDifference CompareImages(const Image& a, const Image& b, int threshold = 32);

// `count` frame indices in [0, total) spread evenly, first and last included
// (fewer when total < count).
std::vector<int> ContactSheetFrames(int total, int count);

struct ContactSheetOptions {
  int columns = 4;                // thumbnails per row, > 0
  int thumb_width = 320;          // px; the height keeps the frames' aspect
  int spacing = 4;                // px between thumbnails and around the edge
  uint32_t background = 0x202020;  // 0xRRGGBB
  bool label = true;              // each thumbnail's label (e.g. frame number) in its corner
};

// A grid of downscaled frames: slots fill row by row; the sheet is
//   columns * thumb_width + (columns + 1) * spacing wide and
//   rows * thumb_height + (rows + 1) * spacing high,
// rows = ceil(slots / columns), thumb_height = round(thumb_width * frame_h / frame_w).
class ContactSheet {
 public:
  // slots > 0, frame size > 0 (REACH_ASSERT).
  ContactSheet(int slots, int frame_width, int frame_height, const ContactSheetOptions& options = {});

  int slots() const { return slots_; }
  int thumb_width() const { return thumb_width_; }
  int thumb_height() const { return thumb_height_; }

  // Downscales `frame` (frame_width x frame_height) into slot `slot` with an
  // optional label (see DrawText). Returns false,
  // leaving the sheet alone, for a slot out of range or a frame of another size.
  bool Set(int slot, const Image& frame, const std::string& label = {});

  const Image& image() const { return sheet_; }

 private:
  int slots_, columns_, frame_width_, frame_height_, thumb_width_, thumb_height_;
  ContactSheetOptions options_;
  Image sheet_, thumb_;
};

// Draws `text` with the built-in 5x7 pixel font, `scale` pixels per font
// pixel, top-left corner at (x, y). The font has digits, letters (lower case
// is drawn as upper case), spaces and . : - / _ % ( ) = + , ! ? < >; other
// characters are drawn as boxes. Clipped to the image. A dark backdrop is drawn behind when `backdrop` is set.
void DrawText(Image* image, int x, int y, const std::string& text, uint32_t color = 0xffffff,
              int scale = 1, bool backdrop = true);
// Width and height in pixels that DrawText would cover.
Eigen::Vector2i TextSize(const std::string& text, int scale = 1);

}  // namespace reach
