// Style-map image I/O: exact round trips per encoding, row orientation, refusal of bad files.
#include "hair/core/Error.h"
#include "hair/io/ImageIO.h"

#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;

/// A fresh, empty folder per test, removed afterwards.
class ImageIOTest : public ::testing::Test
{
protected:
  follicle::test::TemporaryFolder folder_{ "image_io" };
  const fs::path dir_ = folder_.path();
};

/// Values exactly representable in @p levels + 1 steps, different in every channel and texel.
hair::Image gradient(int w, int h, int c, int levels, hair::PixelEncoding encoding)
{
  hair::Image image(w, h, c, 0.0f, encoding);
  int k = 0;
  for (float& v : image.pixels())
  {
    v = static_cast<float>((k * 37) % (levels + 1)) / static_cast<float>(levels);
    ++k;
  }
  return image;
}

std::vector<unsigned char> readBytes(const fs::path& p)
{
  std::ifstream in(p, std::ios::binary);
  return { std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>() };
}

void writeBytes(const fs::path& p, const std::vector<unsigned char>& bytes)
{
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(
    reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::uint32_t crc32(const unsigned char* data, std::size_t n)
{
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i)
  {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b)
    {
      crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
  }
  return ~crc;
}

void putBigEndian(std::vector<unsigned char>& bytes, std::size_t at, std::uint32_t v)
{
  for (int i = 0; i < 4; ++i)
  {
    bytes[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(v >> (24 - 8 * i));
  }
}

/// The message of the hair::Error @p f throws, or "" if it throws nothing.
template<typename F>
std::string errorOf(F&& f)
{
  try
  {
    f();
  }
  catch (const hair::Error& e)
  {
    return e.what();
  }
  return {};
}

void expectSame(const hair::Image& a, const hair::Image& b, float tolerance)
{
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  ASSERT_EQ(a.channels(), b.channels());
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
  {
    ASSERT_NEAR(a.pixels()[i], b.pixels()[i], tolerance) << "at index " << i;
  }
}

TEST_F(ImageIOTest, Png8BitRoundTripIsExact)
{
  for (const int channels : { 1, 3, 4 })
  {
    const hair::Image original = gradient(17, 9, channels, 255, hair::PixelEncoding::UInt8);
    const fs::path file = dir_ / ("eight" + std::to_string(channels) + ".png");
    hair::writeImage(original, file, hair::PixelEncoding::UInt8);
    const hair::Image read = hair::readImage(file);
    EXPECT_EQ(read.encoding(), hair::PixelEncoding::UInt8);
    // Exact: k/255 goes to byte k and back to the same float, and alpha does not premultiply.
    expectSame(read, original, 0.0f);
  }
}

TEST_F(ImageIOTest, Png16BitRoundTrip)
{
  const hair::Image original = gradient(13, 7, 3, 65535, hair::PixelEncoding::UInt16);
  const fs::path file = dir_ / "sixteen.png";
  hair::writeImage(original, file, hair::PixelEncoding::UInt16);
  const hair::Image read = hair::readImage(file);
  EXPECT_EQ(read.encoding(), hair::PixelEncoding::UInt16);
  // Exact, so all 16 bits were stored: k/65535 goes to code k and back to the same float.
  expectSame(read, original, 0.0f);
  hair::writeImage(read, file, hair::PixelEncoding::UInt16);
  EXPECT_EQ(hair::readImage(file), read); // once quantised, exactly stable
}

TEST_F(ImageIOTest, Tiff16BitRoundTrip)
{
  const hair::Image original = gradient(11, 5, 4, 65535, hair::PixelEncoding::UInt16);
  const fs::path file = dir_ / "sixteen.tif";
  hair::writeImage(original, file, hair::PixelEncoding::UInt16);
  const hair::Image read = hair::readImage(file);
  EXPECT_EQ(read.encoding(), hair::PixelEncoding::UInt16);
  expectSame(read, original, 0.0f);
}

TEST_F(ImageIOTest, ExrFloatRoundTripKeepsNegativeAndLargeValues)
{
  hair::Image original(6, 4, 3, 0.0f, hair::PixelEncoding::Float);
  int k = 0;
  for (float& v : original.pixels())
  {
    v = (static_cast<float>(k) - 30.0f) * 0.123456789f; // negative, fractional, beyond 1
    ++k;
  }
  const fs::path file = dir_ / "float.exr";
  hair::writeImage(original, file, hair::PixelEncoding::Float);
  const hair::Image read = hair::readImage(file);
  EXPECT_EQ(read.encoding(), hair::PixelEncoding::Float);
  EXPECT_EQ(read, original);
}

TEST_F(ImageIOTest, RowZeroIsTheBottomOfTheFile)
{
  // Binary PGM is a text header plus raw bytes, top scanline first: ground truth written by
  // hand, independent of OIIO. File layout (4 x 3): the top-right byte is 200, bottom-left 100.
  const fs::path handWritten = dir_ / "hand.pgm";
  std::vector<unsigned char> bytes{ 'P', '5', '\n', '4', ' ', '3', '\n', '2', '5', '5', '\n' };
  const std::array<unsigned char, 12> pixels{ 0, 0, 0, 200, 0, 0, 0, 0, 100, 0, 0, 0 };
  bytes.insert(bytes.end(), pixels.begin(), pixels.end());
  writeBytes(handWritten, bytes);
  const hair::Image read = hair::readImage(handWritten);
  ASSERT_EQ(read.width(), 4);
  ASSERT_EQ(read.height(), 3);
  EXPECT_EQ(read.at(0, 0, 0), 100.0f / 255.0f) << "image (0, 0) is the file's bottom-left";
  EXPECT_EQ(read.at(3, 2, 0), 200.0f / 255.0f) << "image (w-1, h-1) is the file's top-right";

  // Writing flips back: PNG and TIFF files read back the same, and a written PGM has the same
  // bytes as the hand-written one.
  for (const char* name : { "flip.png", "flip.tif", "flip.pgm" })
  {
    hair::writeImage(read, dir_ / name, hair::PixelEncoding::UInt8);
    EXPECT_EQ(hair::readImage(dir_ / name), read) << name;
  }
  const std::vector<unsigned char> written = readBytes(dir_ / "flip.pgm");
  ASSERT_GE(written.size(), pixels.size());
  EXPECT_TRUE(std::equal(pixels.begin(), pixels.end(), written.end() - 12));
}

TEST_F(ImageIOTest, WriteIsAtomicAndLeavesNoTemporaryFiles)
{
  const fs::path file = dir_ / "atomic.png";
  hair::writeImage(
    gradient(8, 8, 3, 255, hair::PixelEncoding::UInt8), file, hair::PixelEncoding::UInt8);
  hair::writeImage(
    gradient(4, 4, 3, 255, hair::PixelEncoding::UInt8), file, hair::PixelEncoding::UInt8);
  EXPECT_EQ(hair::readImage(file).width(), 4);
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_))
  {
    ++entries;
  }
  EXPECT_EQ(entries, 1);
}

TEST_F(ImageIOTest, RefusesEncodingTheFormatCannotStore)
{
  const hair::Image image = gradient(4, 4, 3, 255, hair::PixelEncoding::Float);
  const std::string message =
    errorOf([&] { hair::writeImage(image, dir_ / "float.png", hair::PixelEncoding::Float); });
  EXPECT_NE(message.find("float.png: "), std::string::npos) << message;
  EXPECT_NE(message.find("cannot store"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir_ / "float.png"));
  EXPECT_NE(
    errorOf([&] { hair::writeImage(image, dir_ / "x.unknownext", hair::PixelEncoding::UInt8); }),
    "");
}

TEST_F(ImageIOTest, MissingFileIsNamed)
{
  const fs::path file = dir_ / "nothere.png";
  EXPECT_EQ(errorOf([&] { (void)hair::readImage(file); }), file.string() + ": no such file");
}

TEST_F(ImageIOTest, CorruptFileThrows)
{
  const fs::path file = dir_ / "garbage.png";
  std::vector<unsigned char> bytes(1000);
  for (std::size_t i = 0; i < bytes.size(); ++i)
  {
    bytes[i] = static_cast<unsigned char>((i * 131 + 7) % 251);
  }
  writeBytes(file, bytes);
  const std::string message = errorOf([&] { (void)hair::readImage(file); });
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
}

TEST_F(ImageIOTest, TruncatedFileThrows)
{
  // Noise does not compress, so the truncated half really lacks pixel data.
  hair::Image noise(64, 64, 3, 0.0f, hair::PixelEncoding::UInt8);
  std::uint32_t state = 12345;
  for (float& v : noise.pixels())
  {
    state = state * 1664525u + 1013904223u;
    v = static_cast<float>(state >> 24) / 255.0f;
  }
  for (const char* name : { "truncated.png", "truncated.tif", "truncated.exr" })
  {
    const fs::path file = dir_ / name;
    const auto encoding = fs::path(name).extension() == ".exr" ? hair::PixelEncoding::Float
                                                               : hair::PixelEncoding::UInt8;
    hair::writeImage(noise, file, encoding);
    std::vector<unsigned char> bytes = readBytes(file);
    bytes.resize(bytes.size() / 2);
    writeBytes(file, bytes);
    const std::string message = errorOf([&] { (void)hair::readImage(file); });
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << name << ": " << message;
  }
}

TEST_F(ImageIOTest, RefusesHugeHeaderBeforeAllocating)
{
  const fs::path file = dir_ / "huge.png";
  hair::writeImage(hair::Image(2, 2, 3, 0.5f), file, hair::PixelEncoding::UInt8);
  std::vector<unsigned char> bytes = readBytes(file);
  // PNG: 8-byte signature, then IHDR: length(4) "IHDR"(4) width(4) height(4) ... CRC over
  // type + 13 data bytes. Patch the size and fix the CRC so only our limit can refuse it.
  ASSERT_EQ(std::string(bytes.begin() + 12, bytes.begin() + 16), "IHDR");
  putBigEndian(bytes, 16, 100000);
  putBigEndian(bytes, 20, 100000);
  putBigEndian(bytes, 29, crc32(bytes.data() + 12, 17));
  writeBytes(file, bytes);
  const std::string message = errorOf([&] { (void)hair::readImage(file); });
  EXPECT_EQ(message.rfind(file.string() + ": the image claims 100000x100000 pixels", 0), 0u)
    << message;
}

TEST_F(ImageIOTest, RefusesZeroSize)
{
  const fs::path file = dir_ / "empty.png";
  writeBytes(file, {});
  EXPECT_EQ(errorOf([&] { (void)hair::readImage(file); }), file.string() + ": the file is empty");
  const std::string message = errorOf(
    [&] { hair::writeImage(hair::Image(0, 5, 3), dir_ / "zero.png", hair::PixelEncoding::UInt8); });
  EXPECT_NE(message.find("zero size"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir_ / "zero.png"));
}

TEST(ImageTest, ConstructorFillsAndRefusesNegativeSizes)
{
  const hair::Image image(3, 2, 4, 0.25f, hair::PixelEncoding::UInt16);
  EXPECT_EQ(image.pixels().size(), 24u);
  EXPECT_EQ(image.at(2, 1, 3), 0.25f);
  EXPECT_EQ(image.encoding(), hair::PixelEncoding::UInt16);
  EXPECT_THROW(hair::Image(-1, 2, 3), hair::Error);
}
} // namespace
