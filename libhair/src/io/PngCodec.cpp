#include "io/PngCodec.h"

#include <png.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <csetjmp>
#include <cstring>

// libpng reports errors by longjmp() out of its own functions. The functions below that call
// setjmp() hold no object with a destructor across a libpng call, so nothing is skipped.
namespace hair::png
{
namespace
{
[[noreturn]] void onError(png_structp png, png_const_charp message)
{
  auto* where = static_cast<ErrorMessage*>(png_get_error_ptr(png));
  if (where != nullptr && message != nullptr)
  {
    std::strncpy(where->text.data(), message, where->text.size() - 1);
  }
  png_longjmp(png, 1);
}

/// libpng's warnings (an unknown ancillary chunk, an sRGB profile it dislikes) are not errors
/// of the map: they are not printed on stderr, as OpenImageIO did not print them either.
void onWarning(png_structp /*png*/, png_const_charp /*message*/) {}

std::string messageOr(const ErrorMessage& message, const char* fallback)
{
  return message.text[0] != '\0' ? std::string(message.text.data()) : std::string(fallback);
}

bool readImageRows(png_structp png, png_infop info, png_bytepp rows)
{
  if (setjmp(png_jmpbuf(png))) // NOLINT(cert-err52-cpp): libpng's error handling
  {
    return false;
  }
  png_read_image(png, rows);
  png_read_end(png, info);
  return true;
}

struct WriteLayout
{
  int width;
  int height;
  int bitDepth;
  int colourType;
};

bool writeImageRows(png_structp png,
  png_infop info,
  std::FILE* file,
  WriteLayout layout,
  png_bytepp rows)
{
  if (setjmp(png_jmpbuf(png))) // NOLINT(cert-err52-cpp): libpng's error handling
  {
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png,
    info,
    static_cast<png_uint_32>(layout.width),
    static_cast<png_uint_32>(layout.height),
    layout.bitDepth,
    layout.colourType,
    PNG_INTERLACE_NONE,
    PNG_COMPRESSION_TYPE_DEFAULT,
    PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, info);
  return true;
}
} // namespace

Reader::Reader(const std::filesystem::path& path)
{
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr)
  {
    problem_ = "cannot read the image (not a valid png file?): cannot open the file";
    return;
  }
  std::array<unsigned char, 8> signature{};
  if (std::fread(signature.data(), 1, signature.size(), file_) != signature.size() ||
    png_sig_cmp(signature.data(), 0, signature.size()) != 0)
  {
    problem_ = "cannot read the image (not a valid png file?): the file does not start with "
               "the PNG signature";
    return;
  }
  png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error_, onError, onWarning);
  info_ = png_ != nullptr ? png_create_info_struct(static_cast<png_structp>(png_)) : nullptr;
  if (png_ == nullptr || info_ == nullptr)
  {
    problem_ = "cannot read the image: out of memory";
    return;
  }
  if (!readHeader())
  {
    problem_ =
      "cannot read the image (not a valid png file?): " + messageOr(error_, "corrupt header");
  }
}

Reader::~Reader()
{
  if (png_ != nullptr)
  {
    auto* png = static_cast<png_structp>(png_);
    auto* info = static_cast<png_infop>(info_);
    png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
  }
  if (file_ != nullptr)
  {
    std::fclose(file_);
  }
}

bool Reader::readHeader()
{
  auto* png = static_cast<png_structp>(png_);
  auto* info = static_cast<png_infop>(info_);
  if (setjmp(png_jmpbuf(png))) // NOLINT(cert-err52-cpp): libpng's error handling
  {
    return false;
  }
  png_init_io(png, file_);
  png_set_sig_bytes(png, 8);
  // Checked by ImageIO's walk over the chunks before libpng sees the file; libpng's own
  // limits (1,000,000 per side by default) would refuse sizes beyond ours with a worse message.
  png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
  png_read_info(png, info);
  // As OpenImageIO's PNG reader: palette to RGB, grey below 8 bits to 8, tRNS to alpha.
  png_set_expand(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  width_ = static_cast<int>(png_get_image_width(png, info));
  height_ = static_cast<int>(png_get_image_height(png, info));
  channels_ = png_get_channels(png, info);
  bitDepth_ = png_get_bit_depth(png, info);
  return true;
}

bool Reader::readRows(std::vector<unsigned char>& bytes)
{
  if (!ok())
  {
    return false;
  }
  auto* png = static_cast<png_structp>(png_);
  auto* info = static_cast<png_infop>(info_);
  const std::size_t rowBytes = png_get_rowbytes(png, info);
  bytes.assign(rowBytes * static_cast<std::size_t>(height_), 0);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height_));
  for (std::size_t y = 0; y < rows.size(); ++y)
  {
    rows[y] = bytes.data() + y * rowBytes;
  }
  if (!readImageRows(png, info, rows.data()))
  {
    problem_ = "cannot read the pixels (truncated or corrupt file?): " +
      messageOr(error_, "corrupt image data");
    return false;
  }
  return true;
}

std::string write(const std::filesystem::path& path,
  int width,
  int height,
  int channels,
  int bitDepth,
  const std::vector<unsigned char>& bytes)
{
  static constexpr std::array<int, 4> kColourTypes{
    PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA
  };
  const int colourType = kColourTypes[static_cast<std::size_t>(std::clamp(channels, 1, 4) - 1)];
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr)
  {
    return std::string("cannot create the image: ") + std::strerror(errno);
  }
  ErrorMessage error;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, onError, onWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  const std::size_t rowBytes = static_cast<std::size_t>(width) *
    static_cast<std::size_t>(channels) * static_cast<std::size_t>(bitDepth / 8);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (std::size_t y = 0; y < rows.size(); ++y)
  {
    // libpng's interface is not const-correct; it only reads the rows it writes.
    rows[y] = const_cast<png_bytep>(bytes.data() + y * rowBytes); // NOLINT
  }
  const bool written = png != nullptr && info != nullptr &&
    writeImageRows(png, info, file, { width, height, bitDepth, colourType }, rows.data());
  if (png != nullptr)
  {
    png_destroy_write_struct(&png, info != nullptr ? &info : nullptr);
  }
  const bool flushed = std::fflush(file) == 0 && std::ferror(file) == 0;
  const int flushError = errno;
  const bool closed = std::fclose(file) == 0;
  if (!written)
  {
    return "cannot write the image: " + messageOr(error, "out of memory");
  }
  if (!flushed || !closed)
  {
    return std::string("cannot write the image: ") + std::strerror(flushError);
  }
  return {};
}
} // namespace hair::png
