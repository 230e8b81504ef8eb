// follicle_oiio: every OpenImageIO call of Follicle, in a module that libhair's ImageIO
// dlopen()s the first time it reads or writes a file that is not a PNG (io/OiioPlugin.h says
// why). The checks that do not need OpenImageIO (file size, header limits, row order) stay in
// ImageIO.cpp; this file opens, reads and writes.
#include "hair/style/Image.h"

#include "io/OiioPlugin.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace
{
void setError(char* error, std::size_t errorSize, const std::string& problem)
{
  if (error == nullptr || errorSize == 0)
  {
    return;
  }
  const std::size_t n = std::min(problem.size(), errorSize - 1);
  std::memcpy(error, problem.data(), n);
  error[n] = '\0';
}

/// OIIO's messages can span lines and repeat the file name; keep the first line.
std::string firstLine(std::string message)
{
  const auto newline = message.find('\n');
  if (newline != std::string::npos)
  {
    message.resize(newline);
  }
  return message.empty() ? std::string("unknown error") : message;
}

OIIO::TypeDesc typeFor(hair::PixelEncoding encoding)
{
  switch (encoding)
  {
    case hair::PixelEncoding::UInt8:
      return OIIO::TypeDesc::UINT8;
    case hair::PixelEncoding::UInt16:
      return OIIO::TypeDesc::UINT16;
    case hair::PixelEncoding::Float:
      return OIIO::TypeDesc::FLOAT;
  }
  return OIIO::TypeDesc::UINT8;
}

const char* encodingName(hair::PixelEncoding encoding)
{
  switch (encoding)
  {
    case hair::PixelEncoding::UInt8:
      return "8-bit";
    case hair::PixelEncoding::UInt16:
      return "16-bit";
    case hair::PixelEncoding::Float:
      return "float";
  }
  return "unknown";
}

hair::PixelEncoding encodingOf(const OIIO::TypeDesc& format)
{
  if (format.basetype == OIIO::TypeDesc::UINT8 || format.basetype == OIIO::TypeDesc::INT8)
  {
    return hair::PixelEncoding::UInt8;
  }
  if (format.is_floating_point())
  {
    return hair::PixelEncoding::Float;
  }
  return hair::PixelEncoding::UInt16;
}

struct Reader
{
  std::unique_ptr<OIIO::ImageInput> input;
  std::string format;
};

/// Reads the whole image as integer codes of type T and stores code / @p maxCode: OIIO
/// multiplies by 1/255, which is off by an ulp for some codes, and code k must read as exactly
/// k / 255.0f so that a value a caller writes as k / 255.0f comes back equal.
template<typename T>
bool readCodes(OIIO::ImageInput& input, OIIO::TypeDesc type, float* out, float maxCode)
{
  const OIIO::ImageSpec& spec = input.spec();
  const std::size_t count = static_cast<std::size_t>(spec.width) *
    static_cast<std::size_t>(spec.height) * static_cast<std::size_t>(spec.nchannels);
  std::vector<T> codes(count);
  if (!input.read_image(0, 0, 0, spec.nchannels, type, codes.data()))
  {
    return false;
  }
  std::transform(codes.begin(),
    codes.end(),
    out,
    [maxCode](T code) { return static_cast<float>(code) / maxCode; });
  return true;
}

void* openImageOrThrow(const char* path,
  const char* extension,
  FollicleOiioHeader* header,
  char* error,
  std::size_t errorSize)
{
  // Alpha stays unassociated: style maps are data, and OIIO would otherwise premultiply the
  // colour channels by alpha.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  // The reader is the one the extension names, and only that one: OpenImageIO would otherwise
  // hand a file that is not what its name says to every decoder it has (video, camera raw,
  // DICOM, ...), slowly, each a parser of untrusted bytes. (OpenImageIO 2.4 takes the extension
  // without its dot, or a format name.)
  const std::string ext(extension);
  auto input = ext.size() > 1 ? OIIO::ImageInput::create(ext.substr(1)) : nullptr;
  if (!input)
  {
    setError(
      error, errorSize, "no image reader for the extension '" + ext + "' (use .png, .tif or .exr)");
    return nullptr;
  }
  OIIO::ImageSpec opened;
  if (!input->open(path, opened, config))
  {
    const std::string why = input->has_error() ? input->geterror() : OIIO::geterror();
    setError(error,
      errorSize,
      "cannot read the image (not a valid " + std::string(input->format_name()) +
        " file?): " + firstLine(why));
    return nullptr;
  }
  auto reader = std::make_unique<Reader>();
  reader->format = input->format_name();
  const OIIO::ImageSpec& spec = input->spec();
  header->width = spec.width;
  header->height = spec.height;
  header->depth = spec.depth;
  header->channels = spec.nchannels;
  header->encoding = static_cast<int>(encodingOf(spec.format));
  header->bytesPerSample = static_cast<int>(spec.format.size());
  reader->input = std::move(input);
  header->format = reader->format.c_str();
  return reader.release();
}

int readImageOrThrow(void* handle, float* pixels, char* error, std::size_t errorSize)
{
  auto& input = *static_cast<Reader*>(handle)->input;
  const OIIO::ImageSpec& spec = input.spec();
  const auto encoding = encodingOf(spec.format);
  bool read = false;
  if (encoding == hair::PixelEncoding::Float)
  {
    read = input.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels);
  }
  else if (encoding == hair::PixelEncoding::UInt8)
  {
    read = readCodes<std::uint8_t>(input, OIIO::TypeDesc::UINT8, pixels, 255.0f);
  }
  else
  {
    read = readCodes<std::uint16_t>(input, OIIO::TypeDesc::UINT16, pixels, 65535.0f);
  }
  if (!read)
  {
    setError(error,
      errorSize,
      "cannot read the pixels (truncated or corrupt file?): " + firstLine(input.geterror()));
    return 0;
  }
  // Some readers report a failure only through the error state.
  if (input.has_error())
  {
    setError(error, errorSize, "corrupt image: " + firstLine(input.geterror()));
    return 0;
  }
  return 1;
}

void closeImage(void* handle)
{
  auto* reader = static_cast<Reader*>(handle);
  if (reader != nullptr)
  {
    reader->input->close();
  }
  delete reader; // NOLINT(cppcoreguidelines-owning-memory): the C interface's handle
}

int writeImageOrThrow(const char* path,
  int width,
  int height,
  int channels,
  int encodingValue,
  const float* pixels,
  char* error,
  std::size_t errorSize)
{
  const auto encoding = static_cast<hair::PixelEncoding>(encodingValue);
  const std::string file(path);
  auto output = OIIO::ImageOutput::create(file);
  if (!output)
  {
    const std::string extension = file.substr(std::min(file.size(), file.rfind('.')));
    setError(error,
      errorSize,
      "no image format for the extension '" + extension + "': " + firstLine(OIIO::geterror()));
    return 0;
  }
  const OIIO::TypeDesc type = typeFor(encoding);
  OIIO::ImageSpec spec(width, height, channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (encoding == hair::PixelEncoding::Float)
  {
    // EXR keeps OIIO's default lossless zip compression; nothing to choose for TIFF.
    spec.attribute("compression", "zip");
  }
  if (!output->open(file, spec))
  {
    setError(error, errorSize, "cannot create the image: " + firstLine(output->geterror()));
    return 0;
  }
  // Formats adjust what they cannot store: refuse instead, so a comb map never loses its sign
  // or precision without the caller knowing.
  if (output->spec().format != type || output->spec().nchannels != channels)
  {
    output->close();
    setError(error,
      errorSize,
      std::string("the ") + output->format_name() + " format cannot store " +
        std::to_string(channels) + "-channel " + encodingName(encoding) + " pixels");
    return 0;
  }
  const bool written = output->write_image(OIIO::TypeDesc::FLOAT, pixels);
  const std::string writeError = written ? std::string() : firstLine(output->geterror());
  const bool closed = output->close();
  if (!written || !closed)
  {
    setError(error,
      errorSize,
      "cannot write the image: " + (written ? firstLine(output->geterror()) : writeError));
    return 0;
  }
  return 1;
}

/// Nothing may leave the C interface as an exception (out of memory inside OpenImageIO, say).
template<typename Result, typename F>
Result guarded(char* error, std::size_t errorSize, Result failed, const F& body)
{
  try
  {
    return body();
  }
  catch (const std::exception& e)
  {
    setError(error, errorSize, std::string("OpenImageIO failed: ") + e.what());
  }
  catch (...)
  {
    setError(error, errorSize, "OpenImageIO failed");
  }
  return failed;
}

void* openImage(const char* path,
  const char* extension,
  FollicleOiioHeader* header,
  char* error,
  std::size_t errorSize)
{
  return guarded<void*>(error,
    errorSize,
    nullptr,
    [&] { return openImageOrThrow(path, extension, header, error, errorSize); });
}

int readImage(void* handle, float* pixels, char* error, std::size_t errorSize)
{
  return guarded<int>(
    error, errorSize, 0, [&] { return readImageOrThrow(handle, pixels, error, errorSize); });
}

int writeImage(const char* path,
  int width,
  int height,
  int channels,
  int encoding,
  const float* pixels,
  char* error,
  std::size_t errorSize)
{
  return guarded<int>(error,
    errorSize,
    0,
    [&] {
      return writeImageOrThrow(path, width, height, channels, encoding, pixels, error, errorSize);
    });
}

constexpr FollicleOiioApi kApi{ kFollicleOiioApiVersion,
  openImage,
  readImage,
  closeImage,
  writeImage };
} // namespace

extern "C" __attribute__((visibility("default"))) const FollicleOiioApi* follicle_oiio_api()
{
  return &kApi;
}
