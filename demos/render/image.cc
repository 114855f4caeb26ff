#include "reach/render/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "reach/ik/assert.h"

namespace reach {

Image::Image(int w, int h, uint8_t r, uint8_t g, uint8_t b) {
  Resize(w, h);
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = r;
    rgb[i + 1] = g;
    rgb[i + 2] = b;
  }
}

void Image::Resize(int w, int h) {
  width = std::max(w, 0);
  height = std::max(h, 0);
  rgb.resize(static_cast<size_t>(width) * height * 3);
}

Eigen::Vector3f Rgb(uint32_t hex) {
  return Eigen::Vector3f(static_cast<float>((hex >> 16) & 0xff) / 255.0f,
                         static_cast<float>((hex >> 8) & 0xff) / 255.0f,
                         static_cast<float>(hex & 0xff) / 255.0f);
}

void WritePng(const Image& image, const std::string& path) {
  if (image.empty() || image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::runtime_error(path + ": cannot write an empty or inconsistent image as PNG");
  }
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png.flags = PNG_IMAGE_FLAG_FAST;  // frames are written per tick: speed over size
  const int ok = png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(),
                                         image.width * 3, nullptr);
  if (ok == 0) {
    const std::string why = png.message[0] ? png.message : "unknown libpng error";
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot write PNG: " + why);
  }
}

Image ReadPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) {
    const std::string why = png.message[0] ? png.message : "unknown libpng error";
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot read PNG: " + why);
  }
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.Resize(static_cast<int>(png.width), static_cast<int>(png.height));
  png_color black = {0, 0, 0};
  if (png_image_finish_read(&png, &black, image.rgb.data(), image.width * 3, nullptr) == 0) {
    const std::string why = png.message[0] ? png.message : "unknown libpng error";
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot read PNG: " + why);
  }
  return image;
}

void Resample(const Image& source, int w, int h, Image* out) {
  REACH_ASSERT(w > 0 && h > 0 && !source.empty() && out != &source, "Resample: bad sizes");
  out->Resize(w, h);
  const double sx = static_cast<double>(source.width) / w;
  const double sy = static_cast<double>(source.height) / h;
  for (int y = 0; y < h; ++y) {
    // Source rows covered by this output row: [y0, y1), at least one.
    const int y0 = std::min(static_cast<int>(std::floor(y * sy)), source.height - 1);
    const int y1 = std::clamp(static_cast<int>(std::ceil((y + 1) * sy)), y0 + 1, source.height);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::min(static_cast<int>(std::floor(x * sx)), source.width - 1);
      const int x1 = std::clamp(static_cast<int>(std::ceil((x + 1) * sx)), x0 + 1, source.width);
      unsigned sum[3] = {0, 0, 0};
      for (int yy = y0; yy < y1; ++yy) {
        const uint8_t* p = source.pixel(x0, yy);
        for (int xx = x0; xx < x1; ++xx, p += 3) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      const unsigned n = static_cast<unsigned>((y1 - y0) * (x1 - x0));
      uint8_t* q = out->pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = static_cast<uint8_t>((sum[c] + n / 2) / n);
    }
  }
}

void Paste(const Image& source, int x, int y, Image* target) {
  const int x0 = std::max(x, 0), x1 = std::min(x + source.width, target->width);
  const int y0 = std::max(y, 0), y1 = std::min(y + source.height, target->height);
  if (x0 >= x1 || y0 >= y1) return;
  for (int row = y0; row < y1; ++row) {
    std::memcpy(target->pixel(x0, row), source.pixel(x0 - x, row - y),
                static_cast<size_t>(x1 - x0) * 3);
  }
}

ImageDifference CompareImages(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height || a.rgb.size() != b.rgb.size() || a.empty()) {
    return {255, 1};
  }
  double total = 0;
  size_t over = 0;
  for (size_t i = 0; i < a.rgb.size(); i += 3) {
    int largest = 0;
    for (size_t c = 0; c < 3; ++c) {
      const int d = std::abs(static_cast<int>(a.rgb[i + c]) - static_cast<int>(b.rgb[i + c]));
      total += d;
      largest = std::max(largest, d);
    }
    if (largest > threshold) ++over;
  }
  const double pixels = static_cast<double>(a.rgb.size() / 3);
  return {total / static_cast<double>(a.rgb.size()), static_cast<double>(over) / pixels};
}

std::vector<int> ContactSheetFrames(int total, int count) {
  std::vector<int> frames;
  if (total <= 0 || count <= 0) return frames;
  if (count >= total) {
    for (int i = 0; i < total; ++i) frames.push_back(i);
    return frames;
  }
  if (count == 1) return {0};
  for (int i = 0; i < count; ++i) {
    frames.push_back(static_cast<int>(std::lround(static_cast<double>(i) * (total - 1) / (count - 1))));
  }
  return frames;
}

ContactSheet::ContactSheet(int slots, int frame_width, int frame_height,
                           const ContactSheetOptions& options)
    : slots_(slots),
      columns_(std::max(1, std::min(options.columns, slots))),
      frame_width_(frame_width),
      frame_height_(frame_height),
      options_(options) {
  REACH_ASSERT(slots > 0 && frame_width > 0 && frame_height > 0 && options.thumb_width > 0 &&
                   options.spacing >= 0,
               "ContactSheet: slots, frame size and thumbnail width must be positive");
  thumb_width_ = options.thumb_width;
  thumb_height_ = std::max(1, static_cast<int>(std::lround(static_cast<double>(thumb_width_) *
                                                          frame_height / frame_width)));
  const int rows = (slots + columns_ - 1) / columns_;
  const int s = options.spacing;
  sheet_ = Image(columns_ * thumb_width_ + (columns_ + 1) * s, rows * thumb_height_ + (rows + 1) * s,
                 static_cast<uint8_t>(options.background >> 16),
                 static_cast<uint8_t>(options.background >> 8),
                 static_cast<uint8_t>(options.background));
}

bool ContactSheet::Set(int slot, const Image& frame, const std::string& label) {
  if (slot < 0 || slot >= slots_ || frame.width != frame_width_ || frame.height != frame_height_ ||
      frame.rgb.size() != static_cast<size_t>(frame.width) * frame.height * 3) {
    return false;
  }
  Resample(frame, thumb_width_, thumb_height_, &thumb_);
  const int s = options_.spacing;
  const int x0 = s + (slot % columns_) * (thumb_width_ + s);
  const int y0 = s + (slot / columns_) * (thumb_height_ + s);
  for (int y = 0; y < thumb_height_; ++y) {
    std::memcpy(sheet_.pixel(x0, y0 + y), thumb_.pixel(0, y), static_cast<size_t>(thumb_width_) * 3);
  }
  if (options_.label && !label.empty()) {
    const int scale = thumb_width_ >= 240 ? 2 : 1;
    DrawText(&sheet_, x0 + 3, y0 + 3, label, 0xffffff, scale, true);
  }
  return true;
}

// ---------------------------------------------------------------------------
// 5x7 font, rows top to bottom, bit 4 the leftmost column.

namespace {

struct Glyph {
  char c;
  uint8_t rows[7];
};

constexpr Glyph kFont[] = {
    {'0', {0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110}},
    {'1', {0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'2', {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111}},
    {'3', {0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110}},
    {'4', {0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010}},
    {'5', {0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110}},
    {'6', {0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110}},
    {'7', {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000}},
    {'8', {0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110}},
    {'9', {0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100}},
    {'A', {0b01110, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001}},
    {'B', {0b11110, 0b10001, 0b10001, 0b11110, 0b10001, 0b10001, 0b11110}},
    {'C', {0b01110, 0b10001, 0b10000, 0b10000, 0b10000, 0b10001, 0b01110}},
    {'D', {0b11100, 0b10010, 0b10001, 0b10001, 0b10001, 0b10010, 0b11100}},
    {'E', {0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b11111}},
    {'F', {0b11111, 0b10000, 0b10000, 0b11110, 0b10000, 0b10000, 0b10000}},
    {'G', {0b01110, 0b10001, 0b10000, 0b10111, 0b10001, 0b10001, 0b01111}},
    {'H', {0b10001, 0b10001, 0b10001, 0b11111, 0b10001, 0b10001, 0b10001}},
    {'I', {0b01110, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'J', {0b00111, 0b00010, 0b00010, 0b00010, 0b00010, 0b10010, 0b01100}},
    {'K', {0b10001, 0b10010, 0b10100, 0b11000, 0b10100, 0b10010, 0b10001}},
    {'L', {0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b10000, 0b11111}},
    {'M', {0b10001, 0b11011, 0b10101, 0b10101, 0b10001, 0b10001, 0b10001}},
    {'N', {0b10001, 0b10001, 0b11001, 0b10101, 0b10011, 0b10001, 0b10001}},
    {'O', {0b01110, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110}},
    {'P', {0b11110, 0b10001, 0b10001, 0b11110, 0b10000, 0b10000, 0b10000}},
    {'Q', {0b01110, 0b10001, 0b10001, 0b10001, 0b10101, 0b10010, 0b01101}},
    {'R', {0b11110, 0b10001, 0b10001, 0b11110, 0b10100, 0b10010, 0b10001}},
    {'S', {0b01111, 0b10000, 0b10000, 0b01110, 0b00001, 0b00001, 0b11110}},
    {'T', {0b11111, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00100}},
    {'U', {0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01110}},
    {'V', {0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b01010, 0b00100}},
    {'W', {0b10001, 0b10001, 0b10001, 0b10101, 0b10101, 0b10101, 0b01010}},
    {'X', {0b10001, 0b10001, 0b01010, 0b00100, 0b01010, 0b10001, 0b10001}},
    {'Y', {0b10001, 0b10001, 0b10001, 0b01010, 0b00100, 0b00100, 0b00100}},
    {'Z', {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b11111}},
    {'.', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b01100, 0b01100}},
    {':', {0b00000, 0b01100, 0b01100, 0b00000, 0b01100, 0b01100, 0b00000}},
    {'-', {0b00000, 0b00000, 0b00000, 0b11111, 0b00000, 0b00000, 0b00000}},
    {'/', {0b00000, 0b00001, 0b00010, 0b00100, 0b01000, 0b10000, 0b00000}},
    {'_', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b11111}},
    {'%', {0b11000, 0b11001, 0b00010, 0b00100, 0b01000, 0b10011, 0b00011}},
    {'(', {0b00010, 0b00100, 0b01000, 0b01000, 0b01000, 0b00100, 0b00010}},
    {')', {0b01000, 0b00100, 0b00010, 0b00010, 0b00010, 0b00100, 0b01000}},
    {'=', {0b00000, 0b00000, 0b11111, 0b00000, 0b11111, 0b00000, 0b00000}},
    {'+', {0b00000, 0b00100, 0b00100, 0b11111, 0b00100, 0b00100, 0b00000}},
    {',', {0b00000, 0b00000, 0b00000, 0b00000, 0b01100, 0b00100, 0b01000}},
    {'!', {0b00100, 0b00100, 0b00100, 0b00100, 0b00100, 0b00000, 0b00100}},
    {'?', {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b00000, 0b00100}},
    {'<', {0b00010, 0b00100, 0b01000, 0b10000, 0b01000, 0b00100, 0b00010}},
    {'>', {0b01000, 0b00100, 0b00010, 0b00001, 0b00010, 0b00100, 0b01000}},
    {' ', {0, 0, 0, 0, 0, 0, 0}},
};
constexpr Glyph kUnknownGlyph = {'?', {0b11111, 0b10001, 0b10001, 0b10001, 0b10001, 0b10001, 0b11111}};

const Glyph& FindGlyph(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  for (const Glyph& glyph : kFont) {
    if (glyph.c == c) return glyph;
  }
  return kUnknownGlyph;
}

constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kAdvance = 6;

void FillRect(Image* image, int x0, int y0, int x1, int y1, uint8_t r, uint8_t g, uint8_t b,
              bool darken) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image->width);
  y1 = std::min(y1, image->height);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      uint8_t* p = image->pixel(x, y);
      if (darken) {
        for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(p[c] * 2 / 5);
      } else {
        p[0] = r;
        p[1] = g;
        p[2] = b;
      }
    }
  }
}

}  // namespace

Eigen::Vector2i TextSize(const std::string& text, int scale) {
  scale = std::max(scale, 1);
  if (text.empty()) return Eigen::Vector2i::Zero();
  return Eigen::Vector2i((static_cast<int>(text.size()) * kAdvance - 1) * scale, kGlyphHeight * scale);
}

void DrawText(Image* image, int x, int y, const std::string& text, uint32_t color, int scale,
              bool backdrop) {
  if (image == nullptr || image->empty() || text.empty()) return;
  scale = std::max(scale, 1);
  const uint8_t r = static_cast<uint8_t>(color >> 16), g = static_cast<uint8_t>(color >> 8),
                b = static_cast<uint8_t>(color);
  if (backdrop) {
    const Eigen::Vector2i size = TextSize(text, scale);
    FillRect(image, x - scale, y - scale, x + size.x() + scale, y + size.y() + scale, 0, 0, 0, true);
  }
  for (size_t i = 0; i < text.size(); ++i) {
    const Glyph& glyph = FindGlyph(text[i]);
    const int gx = x + static_cast<int>(i) * kAdvance * scale;
    for (int row = 0; row < kGlyphHeight; ++row) {
      for (int col = 0; col < kGlyphWidth; ++col) {
        if ((glyph.rows[row] >> (kGlyphWidth - 1 - col)) & 1) {
          FillRect(image, gx + col * scale, y + row * scale, gx + (col + 1) * scale,
                   y + (row + 1) * scale, r, g, b, false);
        }
      }
    }
  }
}

}  // namespace reach
