// Style-map image I/O: exact round trips per encoding, row orientation, refusal of bad files.
#include "hair/core/Error.h"
#include "hair/io/ImageIO.h"

#include "TemporaryFolder.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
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

/// What OpenImageIO (an independent PNG reader, linked into the tests only) reads from @p file:
/// integer codes, top row first, as the file stores them.
struct OiioCodes
{
  int width = 0;
  int height = 0;
  int channels = 0;
  int bits = 0;
  std::vector<unsigned> codes;
};

OiioCodes readWithOpenImageIO(const fs::path& file)
{
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(file.string(), &config);
  OiioCodes result;
  if (!input)
  {
    ADD_FAILURE() << "OpenImageIO cannot open " << file << ": " << OIIO::geterror();
    return result;
  }
  const OIIO::ImageSpec& spec = input->spec();
  result.width = spec.width;
  result.height = spec.height;
  result.channels = spec.nchannels;
  result.bits = spec.format == OIIO::TypeDesc::UINT16 ? 16 : 8;
  const std::size_t count = static_cast<std::size_t>(spec.width) *
    static_cast<std::size_t>(spec.height) * static_cast<std::size_t>(spec.nchannels);
  if (result.bits == 16)
  {
    std::vector<std::uint16_t> codes(count);
    EXPECT_TRUE(input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT16, codes.data()));
    result.codes.assign(codes.begin(), codes.end());
  }
  else
  {
    std::vector<std::uint8_t> codes(count);
    EXPECT_TRUE(input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, codes.data()));
    result.codes.assign(codes.begin(), codes.end());
  }
  input->close();
  return result;
}

/// Every value of @p read (rows bottom first) is OpenImageIO's code of the same sample (rows
/// top first) over 255 or 65535, and the layouts agree.
void expectSameAsOpenImageIO(const hair::Image& read, const fs::path& file)
{
  const OiioCodes oiio = readWithOpenImageIO(file);
  ASSERT_EQ(read.width(), oiio.width) << file;
  ASSERT_EQ(read.height(), oiio.height) << file;
  ASSERT_EQ(read.channels(), oiio.channels) << file;
  EXPECT_EQ(
    read.encoding(), oiio.bits == 16 ? hair::PixelEncoding::UInt16 : hair::PixelEncoding::UInt8)
    << file;
  const float levels = oiio.bits == 16 ? 65535.0f : 255.0f;
  for (int y = 0; y < read.height(); ++y)
  {
    for (int x = 0; x < read.width(); ++x)
    {
      for (int c = 0; c < read.channels(); ++c)
      {
        const std::size_t at = (static_cast<std::size_t>(read.height() - 1 - y) *
                                   static_cast<std::size_t>(read.width()) +
                                 static_cast<std::size_t>(x)) *
            static_cast<std::size_t>(read.channels()) +
          static_cast<std::size_t>(c);
        ASSERT_EQ(read.at(x, y, c), static_cast<float>(oiio.codes[at]) / levels)
          << file << " at (" << x << ", " << y << ", " << c << ")";
      }
    }
  }
}

/// A chunk (length, type, data, CRC) as the PNG specification lays it out.
void appendChunk(std::vector<unsigned char>& png,
  const char* type,
  const unsigned char* data,
  std::size_t size)
{
  const std::size_t start = png.size();
  png.resize(start + 12 + size);
  putBigEndian(png, start, static_cast<std::uint32_t>(size));
  std::copy(type, type + 4, png.begin() + static_cast<std::ptrdiff_t>(start + 4));
  std::copy(data, data + size, png.begin() + static_cast<std::ptrdiff_t>(start + 8));
  putBigEndian(png, start + 8 + size, crc32(png.data() + start + 4, size + 4));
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

TEST_F(ImageIOTest, PngOfEveryChannelCountAndDepthRoundTripsAndReadsAsOpenImageIOReadsIt)
{
  // PNG colour types by channel count: grey 0, grey + alpha 4, RGB 2, RGBA 6.
  const std::array<int, 4> colourTypes{ 0, 4, 2, 6 };
  for (const int channels : { 1, 2, 3, 4 })
  {
    for (const auto encoding : { hair::PixelEncoding::UInt8, hair::PixelEncoding::UInt16 })
    {
      const bool sixteen = encoding == hair::PixelEncoding::UInt16;
      const hair::Image original = gradient(19, 7, channels, sixteen ? 65535 : 255, encoding);
      const fs::path file =
        dir_ / ("layout" + std::to_string(channels) + (sixteen ? "_16" : "_8") + ".png");
      hair::writeImage(original, file, encoding);
      // The file is what was asked for: IHDR's bit depth (byte 24) and colour type (byte 25).
      const std::vector<unsigned char> bytes = readBytes(file);
      ASSERT_GT(bytes.size(), 26u);
      EXPECT_EQ(bytes[24], sixteen ? 16 : 8) << file;
      EXPECT_EQ(bytes[25], colourTypes[static_cast<std::size_t>(channels - 1)]) << file;
      const hair::Image read = hair::readImage(file);
      EXPECT_EQ(read.encoding(), encoding) << file;
      expectSame(read, original, 0.0f);
      expectSameAsOpenImageIO(read, file);
    }
  }
}

TEST_F(ImageIOTest, PaletteAndInterlacedPngsFromImageMagickReadAsOpenImageIOReadsThem)
{
  // Six colours, so that ImageMagick's palette (PNG8) is lossless.
  const std::array<std::array<float, 3>, 6> colours{ { { 0.0f, 0.0f, 0.0f },
    { 1.0f, 0.0f, 0.0f },
    { 0.0f, 128.0f / 255.0f, 1.0f },
    { 200.0f / 255.0f, 200.0f / 255.0f, 10.0f / 255.0f },
    { 1.0f, 1.0f, 1.0f },
    { 60.0f / 255.0f, 0.0f, 90.0f / 255.0f } } };
  hair::Image few(23, 11, 3, 0.0f, hair::PixelEncoding::UInt8);
  for (int y = 0; y < few.height(); ++y)
  {
    for (int x = 0; x < few.width(); ++x)
    {
      const auto& colour = colours[static_cast<std::size_t>((x * 7 + y * 3) % 6)];
      for (int c = 0; c < 3; ++c)
      {
        few.at(x, y, c) = colour[static_cast<std::size_t>(c)];
      }
    }
  }
  const hair::Image many = gradient(23, 11, 4, 65535, hair::PixelEncoding::UInt16);
  hair::writeImage(few, dir_ / "few.png", hair::PixelEncoding::UInt8);
  hair::writeImage(many, dir_ / "many.png", hair::PixelEncoding::UInt16);

  struct Case
  {
    const char* name;
    const char* options; // ImageMagick options between the source and the output
    const char* format;  // ImageMagick's output format prefix
    const char* source;
    const hair::Image* expected;
    int colourType;
    int interlace;
  };
  const std::array<Case, 3> cases{ {
    { "palette.png", "", "PNG8:", "few.png", &few, 3, 0 },
    { "interlaced.png", "-interlace PNG", "PNG24:", "few.png", &few, 2, 1 },
    { "interlaced16.png", "-interlace PNG", "PNG64:", "many.png", &many, 6, 1 },
  } };
  for (const Case& c : cases)
  {
    const fs::path file = dir_ / c.name;
    const std::string command = "convert '" + (dir_ / c.source).string() + "' " + c.options + " '" +
      c.format + file.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    // The file is a palette / interlaced PNG: IHDR's colour type (byte 25), interlace (28).
    const std::vector<unsigned char> bytes = readBytes(file);
    ASSERT_GT(bytes.size(), 29u);
    ASSERT_EQ(bytes[25], c.colourType) << command;
    ASSERT_EQ(bytes[28], c.interlace) << command;
    const hair::Image read = hair::readImage(file);
    expectSame(read, *c.expected, 0.0f);
    expectSameAsOpenImageIO(read, file);
  }
}

TEST_F(ImageIOTest, RefusesTruncatedCorruptAndMisnamedPngsNamingTheFile)
{
  hair::Image noise(64, 64, 3, 0.0f, hair::PixelEncoding::UInt8);
  std::uint32_t state = 777;
  for (float& v : noise.pixels())
  {
    state = state * 1664525u + 1013904223u;
    v = static_cast<float>(state >> 24) / 255.0f;
  }
  const fs::path good = dir_ / "good.png";
  hair::writeImage(noise, good, hair::PixelEncoding::UInt8);
  const std::vector<unsigned char> bytes = readBytes(good);

  // Cut short: the chunk walk names what is missing.
  const fs::path cut = dir_ / "cut.png";
  writeBytes(cut, { bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2) });
  EXPECT_EQ(errorOf([&] { (void)hair::readImage(cut); })
              .rfind(cut.string() + ": truncated PNG: the file ends inside its IDAT chunk", 0),
    0u);

  // Whole chunks with good checksums around half a compressed stream: only libpng can tell,
  // and its error comes back as ours, naming the file.
  std::vector<unsigned char> idat;
  std::size_t at = 8;
  std::vector<unsigned char> ihdr;
  while (at + 8 <= bytes.size())
  {
    const std::size_t length = (std::size_t{ bytes[at] } << 24) |
      (std::size_t{ bytes[at + 1] } << 16) | (std::size_t{ bytes[at + 2] } << 8) | bytes[at + 3];
    const std::string type(bytes.begin() + static_cast<std::ptrdiff_t>(at + 4),
      bytes.begin() + static_cast<std::ptrdiff_t>(at + 8));
    const auto data = bytes.begin() + static_cast<std::ptrdiff_t>(at + 8);
    if (type == "IHDR")
    {
      ihdr.assign(data, data + static_cast<std::ptrdiff_t>(length));
    }
    if (type == "IDAT")
    {
      idat.insert(idat.end(), data, data + static_cast<std::ptrdiff_t>(length));
    }
    at += 12 + length;
  }
  ASSERT_EQ(ihdr.size(), 13u);
  ASSERT_GT(idat.size(), 1000u);
  std::vector<unsigned char> starved(bytes.begin(), bytes.begin() + 8);
  appendChunk(starved, "IHDR", ihdr.data(), ihdr.size());
  appendChunk(starved, "IDAT", idat.data(), idat.size() / 2);
  appendChunk(starved, "IEND", nullptr, 0);
  const fs::path half = dir_ / "half_stream.png";
  writeBytes(half, starved);
  const std::string halfMessage = errorOf([&] { (void)hair::readImage(half); });
  EXPECT_EQ(
    halfMessage.rfind(half.string() + ": cannot read the pixels (truncated or corrupt file?): ", 0),
    0u)
    << halfMessage;

  // Not a PNG at all, named .png: refused by the PNG reader, not handed to another.
  const fs::path text = dir_ / "notes.png";
  writeBytes(text, { 'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e', '\n' });
  const std::string textMessage = errorOf([&] { (void)hair::readImage(text); });
  EXPECT_EQ(
    textMessage.rfind(text.string() + ": cannot read the image (not a valid png file?): ", 0), 0u)
    << textMessage;

  // A PNG too wide for the format (more than 4 channels) or float is refused, not converted.
  const std::string wide = errorOf(
    [&] {
      hair::writeImage(hair::Image(2, 2, 5, 0.5f), dir_ / "five.png", hair::PixelEncoding::UInt8);
    });
  EXPECT_EQ(
    wide, (dir_ / "five.png").string() + ": the png format cannot store 5-channel 8-bit pixels");
  EXPECT_FALSE(fs::exists(dir_ / "five.png"));
}

TEST_F(ImageIOTest, ExrAndTiffGoThroughTheOpenImageIOModule)
{
  // Written and read back by libhair (through follicle_oiio), checked by OpenImageIO itself.
  hair::Image original(5, 3, 2, 0.0f, hair::PixelEncoding::Float);
  int k = 0;
  for (float& v : original.pixels())
  {
    v = static_cast<float>(k++) * -0.75f + 2.5f;
  }
  const fs::path exr = dir_ / "module.exr";
  hair::writeImage(original, exr, hair::PixelEncoding::Float);
  EXPECT_EQ(hair::readImage(exr), original);
  auto input = OIIO::ImageInput::open(exr.string());
  ASSERT_TRUE(input) << OIIO::geterror();
  EXPECT_EQ(std::string(input->format_name()), "openexr");
  std::vector<float> top(original.pixels().size());
  ASSERT_TRUE(input->read_image(0, 0, 0, 2, OIIO::TypeDesc::FLOAT, top.data()));
  EXPECT_EQ(top[0], original.at(0, 2, 0)) << "the file's first value is the image's top left";
  EXPECT_EQ(top.back(), original.at(4, 0, 1));
  input->close();

  const fs::path tif = dir_ / "module.tif";
  const hair::Image codes = gradient(6, 4, 3, 65535, hair::PixelEncoding::UInt16);
  hair::writeImage(codes, tif, hair::PixelEncoding::UInt16);
  const hair::Image read = hair::readImage(tif);
  expectSame(read, codes, 0.0f);
  expectSameAsOpenImageIO(read, tif);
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
