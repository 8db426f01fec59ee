// PNG writing (format, atomicity, errors) and image statistics.
#include "objik/sim/render/image_io.h"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "objik/sim/render/render_error.h"

namespace objik::sim {
namespace {

namespace fs = std::filesystem;

std::vector<uint8_t> ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

uint32_t BigEndian(const std::vector<uint8_t>& bytes, size_t at) {
  return uint32_t{bytes[at]} << 24 | uint32_t{bytes[at + 1]} << 16 |
         uint32_t{bytes[at + 2]} << 8 | uint32_t{bytes[at + 3]};
}

// A w x h gradient.
std::vector<uint8_t> Gradient(int width, int height) {
  std::vector<uint8_t> rgb(3 * width * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* p = rgb.data() + 3 * (y * width + x);
      p[0] = static_cast<uint8_t>(x * 255 / width);
      p[1] = static_cast<uint8_t>(y * 255 / height);
      p[2] = 128;
    }
  }
  return rgb;
}

class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::path(::testing::TempDir()) /
        ("objik_png_" +
         std::string(
             ::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PngTest, WritesAValidPngWithTheImageSize) {
  const fs::path path = dir_ / "gradient.png";
  WritePng(path.string(), 37, 21, Gradient(37, 21));
  const std::vector<uint8_t> bytes = ReadBytes(path);
  ASSERT_GT(bytes.size(), 33u);
  const std::array<uint8_t, 8> signature = {0x89, 'P',  'N',  'G',
                                            '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), bytes.begin()));
  // IHDR: length 13, then width, height, bit depth 8, colour type 2 (RGB)
  EXPECT_EQ(BigEndian(bytes, 8), 13u);
  EXPECT_EQ(std::string(bytes.begin() + 12, bytes.begin() + 16), "IHDR");
  EXPECT_EQ(BigEndian(bytes, 16), 37u);
  EXPECT_EQ(BigEndian(bytes, 20), 21u);
  EXPECT_EQ(bytes[24], 8);
  EXPECT_EQ(bytes[25], 2);
  // ends with IEND
  EXPECT_EQ(std::string(bytes.end() - 8, bytes.end() - 4), "IEND");
}

TEST_F(PngTest, ReplacesAnExistingFileAndLeavesNoTemporaryFile) {
  const fs::path path = dir_ / "shot.png";
  { std::ofstream(path) << "old contents"; }
  WritePng(path.string(), 8, 8, Gradient(8, 8));
  EXPECT_EQ(ReadBytes(path)[1], 'P');
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "shot.png");
  }
  EXPECT_EQ(files, 1);
}

TEST_F(PngTest, FailsWithThePathWhenTheDirectoryDoesNotExist) {
  const std::string path = (dir_ / "missing" / "shot.png").string();
  try {
    WritePng(path, 8, 8, Gradient(8, 8));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos)
        << e.what();
  }
}

TEST_F(PngTest, FailsWhenTheRenameFailsAndRemovesTheTemporaryFile) {
  // a non-empty directory in the way: the temporary file is written, the
  // rename over the target fails
  const fs::path path = dir_ / "taken.png";
  fs::create_directories(path / "inside");
  EXPECT_THROW(WritePng(path.string(), 8, 8, Gradient(8, 8)), RenderError);
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "taken.png");
  }
  EXPECT_EQ(files, 1);
}

TEST_F(PngTest, RejectsABufferOfTheWrongSize) {
  EXPECT_THROW(WritePng((dir_ / "x.png").string(), 8, 8, Gradient(8, 7)),
               RenderError);
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST(ImageStats, TellsABlankImageFromAPicture) {
  const std::vector<uint8_t> blank(3 * 16 * 8, 77);
  const ImageStats flat = ComputeImageStats(16, 8, blank);
  EXPECT_EQ(flat.pixels, 128);
  EXPECT_EQ(flat.differ_fraction, 0);
  EXPECT_EQ(flat.stddev, 0);
  EXPECT_EQ(flat.distinct_colors, 1);

  const ImageStats picture = ComputeImageStats(16, 8, Gradient(16, 8));
  EXPECT_GT(picture.differ_fraction, 0.9);
  EXPECT_GT(picture.stddev, 20);
  EXPECT_EQ(picture.distinct_colors, 128);
}

TEST(FlipRowsInPlace, ReversesTheRowOrder) {
  std::vector<uint8_t> rgb = Gradient(4, 3);
  const std::vector<uint8_t> original = rgb;
  FlipRowsInPlace(4, 3, &rgb);
  EXPECT_TRUE(std::equal(rgb.begin(), rgb.begin() + 12, original.end() - 12));
  EXPECT_TRUE(
      std::equal(rgb.begin() + 12, rgb.begin() + 24, original.begin() + 12));
  FlipRowsInPlace(4, 3, &rgb);
  EXPECT_EQ(rgb, original);
}

}  // namespace
}  // namespace objik::sim
