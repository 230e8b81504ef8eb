#include "hair/io/ImageIO.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include "io/ImageIOInternal.h"
#include "io/OiioPlugin.h"
#include "io/PngCodec.h"

#include <dlfcn.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

namespace hair
{
namespace
{
[[noreturn]] void fail(const std::filesystem::path& path, const std::string& problem)
{
  throw Error(path.string() + ": " + problem);
}

std::uint32_t bigEndian32(const unsigned char* p)
{
  return (std::uint32_t{ p[0] } << 24) | (std::uint32_t{ p[1] } << 16) |
    (std::uint32_t{ p[2] } << 8) | std::uint32_t{ p[3] };
}

/**
 * Walks the chunks of a PNG file and checks its structure (every chunk whole and matching its
 * CRC, IHDR first, image data present, IEND last) before libpng sees it, so a truncated or
 * corrupt file is refused with a message that says which chunk is wrong. Files that are not
 * PNGs are left to the reader their extension names.
 */
void checkPngStructure(const std::filesystem::path& path)
{
  static constexpr std::array<unsigned char, 8> kSignature{
    0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'
  };
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> signature{};
  if (!in.read(reinterpret_cast<char*>(signature.data()), signature.size()) ||
    signature != kSignature)
  {
    return; // not a PNG (or shorter than a signature): its reader decides
  }
  bool first = true;
  bool sawData = false;
  std::vector<unsigned char> chunk;
  for (;;)
  {
    std::array<unsigned char, 8> header{};
    in.read(reinterpret_cast<char*>(header.data()), header.size());
    if (in.gcount() == 0)
    {
      fail(path, "truncated PNG: the file ends before its IEND chunk");
    }
    if (in.gcount() != static_cast<std::streamsize>(header.size()))
    {
      fail(path, "truncated PNG: the file ends inside a chunk header");
    }
    const std::uint32_t length = bigEndian32(header.data());
    // Chunk types are four ASCII letters; a corrupt one is not printed as it is.
    std::string type(reinterpret_cast<const char*>(header.data() + 4), 4);
    if (!std::all_of(type.begin(),
          type.end(),
          [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }))
    {
      type = "(garbled)";
    }
    if (length > 0x7fffffffu)
    {
      fail(path, "corrupt PNG: a chunk claims " + std::to_string(length) + " bytes");
    }
    if (first && type != "IHDR")
    {
      fail(path, "corrupt PNG: the first chunk is not IHDR");
    }
    first = false;
    // The chunk's CRC-32 (ISO 3309, zlib's) covers its type and data, read in pieces so that
    // a length that lies costs no memory.
    uLong crc = ::crc32(0UL, header.data() + 4, 4);
    std::uint32_t left = length;
    chunk.resize(65536);
    while (left > 0)
    {
      const std::uint32_t piece = std::min<std::uint32_t>(left, 65536u);
      if (!in.read(reinterpret_cast<char*>(chunk.data()), piece))
      {
        fail(path, "truncated PNG: the file ends inside its " + type + " chunk");
      }
      crc = ::crc32(crc, chunk.data(), piece);
      left -= piece;
    }
    std::array<unsigned char, 4> stored{};
    if (!in.read(reinterpret_cast<char*>(stored.data()), stored.size()))
    {
      fail(path, "truncated PNG: the file ends inside its " + type + " chunk");
    }
    if (bigEndian32(stored.data()) != crc)
    {
      fail(path, "corrupt PNG: the " + type + " chunk fails its checksum");
    }
    sawData = sawData || type == "IDAT";
    if (type == "IEND")
    {
      break;
    }
  }
  if (!sawData)
  {
    fail(path, "corrupt PNG: no image data (IDAT chunk)");
  }
}

/**
 * Walks the header(s) of an OpenEXR file and checks that every attribute fits in the file
 * before OpenEXR reads it: OpenEXR 3.1 allocates (and clears) whatever size an attribute claims,
 * so a 500-byte file claiming a 2 GiB string costs 2 GiB and seconds. Files that are not
 * OpenEXR are left to OpenImageIO.
 */
void checkExrHeader(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 8> start{};
  if (!in.read(reinterpret_cast<char*>(start.data()), start.size()) || start[0] != 0x76 ||
    start[1] != 0x2f || start[2] != 0x31 || start[3] != 0x01)
  {
    return; // not OpenEXR: OpenImageIO decides
  }
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec)
  {
    return;
  }
  const bool multipart = (start[5] & 0x10) != 0; // version flags: bit 12 of the version field
  const auto readName = [&](std::string& name) -> bool
  {
    name.clear();
    char c = 0;
    while (in.get(c))
    {
      if (c == '\0')
      {
        return true;
      }
      if (name.size() >= 255)
      {
        fail(path, "corrupt OpenEXR header: an attribute name is too long");
      }
      name.push_back(c);
    }
    fail(path, "truncated OpenEXR: the file ends inside its header");
  };
  std::string name;
  std::string type;
  for (int header = 0;; ++header)
  {
    int attributes = 0;
    for (;; ++attributes)
    {
      readName(name);
      if (name.empty())
      {
        break; // end of this header
      }
      readName(type);
      std::array<unsigned char, 4> bytes{};
      if (!in.read(reinterpret_cast<char*>(bytes.data()), bytes.size()))
      {
        fail(path, "truncated OpenEXR: the file ends inside its header");
      }
      const std::uint32_t length = std::uint32_t{ bytes[0] } | (std::uint32_t{ bytes[1] } << 8) |
        (std::uint32_t{ bytes[2] } << 16) | (std::uint32_t{ bytes[3] } << 24);
      const std::streamoff here = in.tellg();
      if (here < 0 || length > size - static_cast<std::uintmax_t>(here))
      {
        fail(path,
          "corrupt OpenEXR header: attribute '" + name + "' claims " + std::to_string(length) +
            " bytes, more than the file holds");
      }
      in.seekg(static_cast<std::streamoff>(length), std::ios::cur);
    }
    // A single-part header ends the list; in a multi-part file an empty header does.
    if (!multipart || attributes == 0 || header > 1024)
    {
      return;
    }
  }
}

/// Swaps row y with row height-1-y: files run top-down, Image rows bottom-up.
void flipRows(std::vector<float>& pixels, std::size_t rowLength, std::size_t height)
{
  for (std::size_t y = 0; y < height / 2; ++y)
  {
    const auto top = pixels.begin() + static_cast<std::ptrdiff_t>(y * rowLength);
    const auto bottom = pixels.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * rowLength);
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(rowLength), bottom);
  }
}
const char* encodingName(PixelEncoding encoding)
{
  switch (encoding)
  {
    case PixelEncoding::UInt8:
      return "8-bit";
    case PixelEncoding::UInt16:
      return "16-bit";
    case PixelEncoding::Float:
      return "float";
  }
  return "unknown";
}

/// PNG files are read and written with libpng here; every other format goes to the module.
bool isPng(const std::filesystem::path& path)
{
  std::string extension = path.extension().string();
  std::transform(extension.begin(),
    extension.end(),
    extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".png";
}

/// The header's size checks, all made before the pixel buffer is allocated.
void checkHeader(const std::filesystem::path& path,
  int width,
  int height,
  int depth,
  int channels,
  int bytesPerSample)
{
  if (width <= 0 || height <= 0 || depth <= 0 || channels <= 0)
  {
    fail(path,
      "the image has zero size (" + std::to_string(width) + "x" + std::to_string(height) + ", " +
        std::to_string(channels) + " channels)");
  }
  if (depth > 1)
  {
    fail(path, "volume images (depth " + std::to_string(depth) + ") are not supported");
  }
  if (width > kMaxImageDimension || height > kMaxImageDimension ||
    std::int64_t{ width } * height > kMaxImagePixels)
  {
    fail(path,
      "the image claims " + std::to_string(width) + "x" + std::to_string(height) +
        " pixels; the limit is " + std::to_string(kMaxImageDimension) + " per side and " +
        std::to_string(kMaxImagePixels) + " in all");
  }
  if (channels > kMaxImageChannels)
  {
    fail(path,
      "the image claims " + std::to_string(channels) + " channels; the limit is " +
        std::to_string(kMaxImageChannels));
  }
  // A header may claim a large image the file cannot hold: compression never packs more than
  // about 1032 bytes of pixels into one byte (deflate's limit; RLE, PIZ and LZW pack less), so a
  // file claiming more than kMaxImageCompression times its size is refused before the pixel
  // buffer (up to 1 GiB) is allocated.
  std::error_code ec;
  const std::uintmax_t fileBytes = std::filesystem::file_size(path, ec);
  const double rawBytes = static_cast<double>(width) * static_cast<double>(height) *
    static_cast<double>(channels) * static_cast<double>(bytesPerSample);
  if (!ec && rawBytes > static_cast<double>(fileBytes) * kMaxImageCompression + 65536.0)
  {
    fail(path,
      "the image claims " + std::to_string(width) + "x" + std::to_string(height) +
        " pixels but the file has only " + std::to_string(fileBytes) +
        " bytes: it is truncated or corrupt");
  }
}

Image readPng(const std::filesystem::path& path)
{
  png::Reader reader(path);
  if (!reader.ok())
  {
    fail(path, reader.problem());
  }
  const bool sixteen = reader.bitDepth() == 16;
  checkHeader(path, reader.width(), reader.height(), 1, reader.channels(), sixteen ? 2 : 1);
  std::vector<unsigned char> bytes;
  if (!reader.readRows(bytes))
  {
    fail(path, reader.problem());
  }
  Image image(reader.width(),
    reader.height(),
    reader.channels(),
    0.0f,
    sixteen ? PixelEncoding::UInt16 : PixelEncoding::UInt8);
  // Code k reads as exactly k / 255.0f (k / 65535.0f), so that a value a caller writes as
  // k / 255.0f comes back equal; the file's top row becomes the image's last.
  const std::size_t rowLength =
    static_cast<std::size_t>(reader.width()) * static_cast<std::size_t>(reader.channels());
  const auto height = static_cast<std::size_t>(reader.height());
  std::vector<float>& pixels = image.pixels();
  for (std::size_t y = 0; y < height; ++y)
  {
    float* out = pixels.data() + (height - 1 - y) * rowLength;
    if (sixteen)
    {
      const unsigned char* in = bytes.data() + y * rowLength * 2;
      for (std::size_t i = 0; i < rowLength; ++i)
      {
        const auto code = static_cast<unsigned>((in[2 * i] << 8) | in[2 * i + 1]);
        out[i] = static_cast<float>(code) / 65535.0f;
      }
    }
    else
    {
      const unsigned char* in = bytes.data() + y * rowLength;
      for (std::size_t i = 0; i < rowLength; ++i)
      {
        out[i] = static_cast<float>(in[i]) / 255.0f;
      }
    }
  }
  return image;
}

/// follicle_oiio, loaded on first use: the file name (FOLLICLE_OIIO_MODULE_NAME) is looked for
/// beside the running executable (/proc/self/exe), then at the path it was built to
/// (FOLLICLE_OIIO_MODULE_PATH), so build trees, tests and an unpacked tree all find it.
struct OiioModule
{
  const FollicleOiioApi* api = nullptr;
  std::string problem;
};

OiioModule loadOiioModule()
{
  std::vector<std::filesystem::path> candidates;
  std::error_code ec;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
  {
    candidates.push_back(executable.parent_path() / FOLLICLE_OIIO_MODULE_NAME);
  }
  candidates.emplace_back(FOLLICLE_OIIO_MODULE_PATH);
  std::string tried;
  for (const std::filesystem::path& candidate : candidates)
  {
    if (!std::filesystem::exists(candidate, ec))
    {
      tried += (tried.empty() ? "" : ", ") + candidate.string() + " (missing)";
      continue;
    }
    // Never closed: OpenImageIO keeps threads and caches for the life of the process.
    void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr)
    {
      const char* why = ::dlerror();
      tried += (tried.empty() ? "" : ", ") + candidate.string() + " (" +
        (why != nullptr ? why : "cannot load") + ")";
      continue;
    }
    auto* entry = reinterpret_cast<FollicleOiioEntry>(::dlsym(handle, kFollicleOiioEntryName));
    const FollicleOiioApi* api = entry != nullptr ? entry() : nullptr;
    if (api == nullptr || api->version != kFollicleOiioApiVersion)
    {
      tried += (tried.empty() ? "" : ", ") + candidate.string() +
        " (not this build's module: rebuild follicle_oiio)";
      continue;
    }
    return { api, {} };
  }
  return { nullptr,
    std::string("cannot load Follicle's OpenImageIO module, which reads and writes every image "
                "format but PNG: tried ") +
      tried };
}

const FollicleOiioApi& oiioModule(const std::filesystem::path& path)
{
  static const OiioModule module = loadOiioModule();
  if (module.api == nullptr)
  {
    fail(path, module.problem);
  }
  return *module.api;
}

Image readWithModule(const std::filesystem::path& path)
{
  const FollicleOiioApi& api = oiioModule(path);
  std::array<char, 1024> error{};
  FollicleOiioHeader header{};
  const std::string extension = path.extension().string();
  const std::unique_ptr<void, void (*)(void*)> reader(
    api.open(path.c_str(), extension.c_str(), &header, error.data(), error.size()), api.close);
  if (!reader)
  {
    fail(path, error.data());
  }
  checkHeader(
    path, header.width, header.height, header.depth, header.channels, header.bytesPerSample);
  Image image(header.width,
    header.height,
    header.channels,
    0.0f,
    static_cast<PixelEncoding>(header.encoding));
  if (api.read(reader.get(), image.pixels().data(), error.data(), error.size()) == 0)
  {
    fail(path, error.data());
  }
  flipRows(image.pixels(),
    static_cast<std::size_t>(header.width) * static_cast<std::size_t>(header.channels),
    static_cast<std::size_t>(header.height));
  return image;
}

void removeQuietly(const std::filesystem::path& file)
{
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
}

/// Integer codes of @p image, top row first, as PNG stores them (16-bit big-endian): each
/// value clamped to [0, 1] and rounded to the nearest code, as storableValue predicts.
std::vector<unsigned char> pngBytes(const Image& image, bool sixteen)
{
  const std::size_t rowLength =
    static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.channels());
  const auto height = static_cast<std::size_t>(image.height());
  const float levels = sixteen ? 65535.0f : 255.0f;
  const std::size_t sampleBytes = sixteen ? 2 : 1;
  std::vector<unsigned char> bytes(rowLength * height * sampleBytes);
  for (std::size_t y = 0; y < height; ++y)
  {
    const float* in = image.pixels().data() + (height - 1 - y) * rowLength;
    unsigned char* out = bytes.data() + y * rowLength * sampleBytes;
    for (std::size_t i = 0; i < rowLength; ++i)
    {
      const float v = std::isnan(in[i]) ? 0.0f : std::clamp(in[i], 0.0f, 1.0f);
      const auto code = static_cast<unsigned>(std::round(v * levels));
      if (sixteen)
      {
        out[2 * i] = static_cast<unsigned char>(code >> 8);
        out[2 * i + 1] = static_cast<unsigned char>(code & 0xffu);
      }
      else
      {
        out[i] = static_cast<unsigned char>(code);
      }
    }
  }
  return bytes;
}
} // namespace

Image readImage(const std::filesystem::path& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    fail(path, std::filesystem::exists(path, ec) ? "not a regular file" : "no such file");
  }
  if (std::filesystem::file_size(path, ec) == 0)
  {
    fail(path, "the file is empty");
  }
  checkPngStructure(path);
  checkExrHeader(path);
  return isPng(path) ? readPng(path) : readWithModule(path);
}

void writeImage(const Image& image, const std::filesystem::path& path, PixelEncoding encoding)
{
  const std::filesystem::path temporary = temporarySiblingPath(path);
  writeImageFile(image, temporary, path, encoding);
  replaceWithTemporary(temporary, path);
}

void writeImageFile(const Image& image,
  const std::filesystem::path& temporary,
  const std::filesystem::path& path,
  PixelEncoding encoding)
{
  if (image.width() <= 0 || image.height() <= 0 || image.channels() <= 0)
  {
    fail(path,
      "cannot write an image of zero size (" + std::to_string(image.width()) + "x" +
        std::to_string(image.height()) + ", " + std::to_string(image.channels()) + " channels)");
  }
  const std::size_t rowLength =
    static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.channels());
  if (image.pixels().size() != rowLength * static_cast<std::size_t>(image.height()))
  {
    fail(path, "the image's pixel buffer does not match its size");
  }

  if (isPng(path))
  {
    // PNG stores 8- or 16-bit grey, grey + alpha, RGB or RGBA: anything else is refused rather
    // than silently converted, so a comb map never loses its sign or precision.
    if (encoding == PixelEncoding::Float || image.channels() > 4)
    {
      fail(path,
        "the png format cannot store " + std::to_string(image.channels()) + "-channel " +
          encodingName(encoding) + " pixels");
    }
    const bool sixteen = encoding == PixelEncoding::UInt16;
    const std::string problem = png::write(temporary,
      image.width(),
      image.height(),
      image.channels(),
      sixteen ? 16 : 8,
      pngBytes(image, sixteen));
    if (!problem.empty())
    {
      removeQuietly(temporary);
      fail(path, problem);
    }
    return;
  }

  const FollicleOiioApi& api = oiioModule(path);
  std::vector<float> flipped = image.pixels();
  flipRows(flipped, rowLength, static_cast<std::size_t>(image.height()));
  std::array<char, 1024> error{};
  if (api.write(temporary.c_str(),
        image.width(),
        image.height(),
        image.channels(),
        static_cast<int>(encoding),
        flipped.data(),
        error.data(),
        error.size()) == 0)
  {
    removeQuietly(temporary);
    fail(path, error.data());
  }
}
} // namespace hair
