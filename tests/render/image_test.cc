#include "reach/render/image.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

#include "render_test_util.h"

namespace reach {
namespace {

using test::TempPath;

Image RandomImage(int w, int h, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Image image(w, h);
  for (uint8_t& v : image.rgb) v = static_cast<uint8_t>(rng() & 0xff);
  return image;
}

TEST(Png, RoundTripsEveryByte) {
  const uint64_t seed = 7;
  for (const auto& [w, h] : {std::pair{1, 1}, std::pair{17, 5}, std::pair{640, 480}}) {
    SCOPED_TRACE("seed " + std::to_string(seed) + " size " + std::to_string(w) + "x" + std::to_string(h));
    const Image image = RandomImage(w, h, seed);
    const std::string path = TempPath(std::to_string(w) + ".png");
    WritePng(image, path);
    std::ifstream file(path, std::ios::binary);
    char signature[8] = {};
    file.read(signature, 8);
    EXPECT_EQ(std::string(signature, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const Image back = ReadPng(path);
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.rgb, image.rgb);
    std::remove(path.c_str());
  }
}

TEST(Png, ErrorsNameTheFile) {
  const std::string missing = TempPath("no/such/dir/frame.png");
  try {
    WritePng(Image(4, 4), missing);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadPng(missing), std::runtime_error);
  EXPECT_THROW(WritePng(Image(), TempPath("empty.png")), std::runtime_error);
  const std::string not_png = TempPath("text.png");
  std::ofstream(not_png) << "not a png";
  EXPECT_THROW(ReadPng(not_png), std::runtime_error);
  std::remove(not_png.c_str());
}

TEST(Resample, AveragesTheAreaEachPixelCovers) {
  Image image(4, 2);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<uint8_t>(10 * x + 100 * y);
      p[1] = 200;
      p[2] = static_cast<uint8_t>(x == 0 ? 255 : 0);
    }
  }
  Image small;
  Resample(image, 2, 1, &small);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  EXPECT_EQ(small.pixel(0, 0)[0], 55);   // (0 + 10 + 100 + 110) / 4
  EXPECT_EQ(small.pixel(1, 0)[0], 75);   // (20 + 30 + 120 + 130) / 4
  EXPECT_EQ(small.pixel(0, 0)[1], 200);
  EXPECT_EQ(small.pixel(0, 0)[2], 128);  // (255 + 0 + 255 + 0) / 4, rounded
  EXPECT_EQ(small.pixel(1, 0)[2], 0);
  Image same;
  Resample(image, 4, 2, &same);
  EXPECT_EQ(same.rgb, image.rgb);
}

TEST(CompareImages, MeasuresDifferences) {
  Image a(10, 10, 100, 100, 100), b = a;
  EXPECT_EQ(CompareImages(a, b).mean_abs, 0);
  b.pixel(3, 3)[0] = 200;
  const ImageDifference d = CompareImages(a, b, 32);
  EXPECT_NEAR(d.mean_abs, 100.0 / 300.0, 1e-12);
  EXPECT_NEAR(d.fraction_over, 0.01, 1e-12);
  EXPECT_EQ(CompareImages(a, Image(5, 5)).fraction_over, 1);
}

TEST(ContactSheetFrames, SpreadsPicksEvenlyWithBothEnds) {
  EXPECT_EQ(ContactSheetFrames(100, 5), (std::vector<int>{0, 25, 50, 74, 99}));
  EXPECT_EQ(ContactSheetFrames(3, 8), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ContactSheetFrames(10, 1), (std::vector<int>{0}));
  EXPECT_TRUE(ContactSheetFrames(0, 4).empty());
}

TEST(ContactSheet, HasTheDocumentedSize) {
  ContactSheetOptions options;
  options.columns = 4;
  options.thumb_width = 320;
  options.spacing = 4;
  const ContactSheet sheet(10, 640, 480, options);
  EXPECT_EQ(sheet.thumb_width(), 320);
  EXPECT_EQ(sheet.thumb_height(), 240);
  EXPECT_EQ(sheet.image().width, 4 * 320 + 5 * 4);
  EXPECT_EQ(sheet.image().height, 3 * 240 + 4 * 4);  // ceil(10 / 4) rows
  const ContactSheet narrow(3, 640, 480, options);   // fewer slots than columns
  EXPECT_EQ(narrow.image().width, 3 * 320 + 4 * 4);
  EXPECT_EQ(narrow.image().height, 240 + 2 * 4);
}

TEST(ContactSheet, FillsSlotsRowByRow) {
  ContactSheetOptions options;
  options.columns = 3;
  options.thumb_width = 40;
  options.spacing = 2;
  options.label = false;
  options.background = 0x000000;
  ContactSheet sheet(5, 80, 60, options);
  for (int slot = 0; slot < 5; ++slot) {
    EXPECT_TRUE(sheet.Set(slot, Image(80, 60, static_cast<uint8_t>(50 * (slot + 1)), 0, 0)));
  }
  EXPECT_FALSE(sheet.Set(5, Image(80, 60)));
  EXPECT_FALSE(sheet.Set(0, Image(81, 60)));
  const Image& image = sheet.image();
  for (int slot = 0; slot < 5; ++slot) {
    const int x = 2 + (slot % 3) * 42 + 20, y = 2 + (slot / 3) * 32 + 15;
    EXPECT_EQ(image.pixel(x, y)[0], 50 * (slot + 1)) << slot;
  }
  EXPECT_EQ(image.pixel(2 + 2 * 42 + 20, 2 + 32 + 15)[0], 0);  // the sixth slot stays empty
  EXPECT_EQ(image.pixel(1, 1)[0], 0);                          // spacing
}

TEST(DrawText, DrawsTheFontsPixels) {
  Image image(20, 10, 0, 0, 0);
  DrawText(&image, 1, 1, "1", 0xffffff, 1, false);
  // '1': rows 00100 01100 00100 ... 01110.
  EXPECT_EQ(image.pixel(3, 1)[0], 255);
  EXPECT_EQ(image.pixel(1, 1)[0], 0);
  EXPECT_EQ(image.pixel(2, 2)[0], 255);
  EXPECT_EQ(image.pixel(2, 7)[0], 255);
  EXPECT_EQ(image.pixel(4, 7)[0], 255);
  EXPECT_EQ(image.pixel(5, 7)[0], 0);
  EXPECT_EQ(TextSize("ab1", 2), Eigen::Vector2i(34, 14));
  DrawText(&image, 15, 5, "W", 0xff0000, 3, true);  // clipped, no crash
}

TEST(Image, PasteCopiesIntoPlaceAndClips) {
  Image target(8, 6, 10, 20, 30);
  const Image source(3, 2, 200, 100, 50);
  Paste(source, 2, 1, &target);
  Paste(source, 6, 5, &target);    // one column, one row inside
  Paste(source, -10, 0, &target);  // wholly outside
  int changed = 0;
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 8; ++x) {
      const bool inside = (x >= 2 && x < 5 && y >= 1 && y < 3) || (x >= 6 && y == 5);
      EXPECT_EQ(target.pixel(x, y)[0], inside ? 200 : 10) << x << " " << y;
      changed += inside;
    }
  }
  EXPECT_EQ(changed, 8);
}

}  // namespace
}  // namespace reach
