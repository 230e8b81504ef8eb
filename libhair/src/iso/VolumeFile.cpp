/**
 * @file VolumeFile.cpp
 * @brief Volume file headers read without the data, and their claims checked.
 */
#include "hair/iso/VolumeFile.h"

#include "hair/core/Error.h"
#include "hair/growth/GrowthBudget.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

namespace hair
{
namespace
{
std::string lower(std::string s)
{
  std::transform(s.begin(),
    s.end(),
    s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The first @p limit bytes of the file (headers come first).
std::string head(const std::string& path, std::size_t limit)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    throw Error(path + ": cannot open the file");
  }
  std::string text(limit, '\0');
  in.read(text.data(), static_cast<std::streamsize>(limit));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

/// A non-negative integer in decimal (a header's size field), or an error naming it.
std::uint64_t count(const std::string& text, const std::string& path, const std::string& what)
{
  std::uint64_t value = 0;
  if (text.empty())
  {
    throw Error(path + ": the header's " + what + " is empty");
  }
  std::size_t i = 0;
  if (text[0] == '+')
  {
    ++i;
  }
  if (i == text.size())
  {
    throw Error(path + ": the header's " + what + " '" + text + "' is not a number");
  }
  for (; i < text.size(); ++i)
  {
    const char c = text[i];
    if (c < '0' || c > '9')
    {
      throw Error(path + ": the header's " + what + " '" + text + "' is not a size");
    }
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10)
    {
      throw Error(path + ": the header's " + what + " '" + text + "' is too large");
    }
    value = value * 10 + digit;
  }
  return value;
}

/// Saturating product (a claim that overflows is simply too large).
std::uint64_t times(std::uint64_t a, std::uint64_t b)
{
  if (a != 0 && b > std::numeric_limits<std::uint64_t>::max() / a)
  {
    return std::numeric_limits<std::uint64_t>::max();
  }
  return a * b;
}

std::uint64_t plus(std::uint64_t a, std::uint64_t b)
{
  return a > std::numeric_limits<std::uint64_t>::max() - b
    ? std::numeric_limits<std::uint64_t>::max()
    : a + b;
}

std::vector<std::string> words(const std::string& text)
{
  std::istringstream in(text);
  std::vector<std::string> out;
  std::string w;
  while (in >> w)
  {
    out.push_back(w);
  }
  return out;
}

/// The value of XML attribute @p name in the first element of @p text that has it after
/// @p from, or nothing.
bool attribute(const std::string& text,
  const std::string& name,
  std::size_t from,
  std::string& value,
  std::size_t* at = nullptr)
{
  std::size_t pos = from;
  while ((pos = text.find(name + "=\"", pos)) != std::string::npos)
  {
    if (pos == 0 || std::isspace(static_cast<unsigned char>(text[pos - 1])) != 0)
    {
      const std::size_t begin = pos + name.size() + 2;
      const std::size_t end = text.find('"', begin);
      if (end == std::string::npos)
      {
        return false;
      }
      value = text.substr(begin, end - begin);
      if (at != nullptr)
      {
        *at = end;
      }
      return true;
    }
    pos += name.size();
  }
  return false;
}

std::uint64_t elementBytes(const std::string& type)
{
  const std::string t = lower(type);
  if (t.find("char") != std::string::npos)
  {
    return 1;
  }
  if (t.find("short") != std::string::npos)
  {
    return 2;
  }
  if (t.find("double") != std::string::npos || t.find("long") != std::string::npos)
  {
    return 8;
  }
  return 4;
}

VolumeClaim metaImage(const std::string& path)
{
  VolumeClaim claim;
  claim.format = "MetaImage";
  const std::string text = head(path, 1 << 16);
  std::istringstream lines(text);
  std::string line;
  std::uint64_t points = 0;
  std::uint64_t channels = 1;
  std::uint64_t bytes = 4;
  bool sawDims = false;
  claim.dataFile = path;
  while (std::getline(lines, line))
  {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos)
    {
      continue;
    }
    std::string key = line.substr(0, eq);
    key.erase(key.find_last_not_of(" \t\r") + 1);
    key.erase(0, key.find_first_not_of(" \t"));
    std::string value = line.substr(eq + 1);
    value.erase(value.find_last_not_of(" \t\r") + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    if (key == "DimSize")
    {
      points = 1;
      for (const std::string& w : words(value))
      {
        points = times(points, count(w, path, "DimSize"));
      }
      sawDims = true;
    }
    else if (key == "ElementNumberOfChannels")
    {
      channels = std::max<std::uint64_t>(1, count(value, path, "ElementNumberOfChannels"));
    }
    else if (key == "ElementType")
    {
      bytes = elementBytes(value);
    }
    else if (key == "CompressedData")
    {
      claim.compressed = lower(value) == "true";
    }
    else if (key == "ElementDataFile")
    {
      if (lower(value) != "local")
      {
        // A separate data file, named relative to the header (LIST and patterns: the header).
        const std::filesystem::path data =
          std::filesystem::path(path).parent_path() / std::filesystem::path(value);
        claim.dataFile = data.string();
      }
      break; // the data follows
    }
  }
  if (!sawDims)
  {
    return claim;
  }
  claim.points = points;
  claim.dataBytes = times(times(points, channels), bytes);
  // VTK's image (the file's type) and Follicle's floats.
  claim.memoryBytes = plus(claim.dataBytes, times(points, 4));
  return claim;
}

/// Points of a WholeExtent "x0 x1 y0 y1 z0 z1".
std::uint64_t extentPoints(const std::string& extent, const std::string& path)
{
  const std::vector<std::string> w = words(extent);
  if (w.size() != 6)
  {
    throw Error(path + ": the header's WholeExtent '" + extent + "' is not six numbers");
  }
  std::uint64_t points = 1;
  for (int a = 0; a < 3; ++a)
  {
    long long lo = 0;
    long long hi = 0;
    try
    {
      std::size_t used = 0;
      const std::size_t first = 2 * static_cast<std::size_t>(a);
      lo = std::stoll(w[first], &used);
      hi = std::stoll(w[first + 1], &used);
    }
    catch (const std::exception&)
    {
      throw Error(path + ": the header's WholeExtent '" + extent + "' is not six integers");
    }
    if (hi < lo)
    {
      throw Error(path + ": the header's WholeExtent '" + extent + "' is empty along an axis");
    }
    points = times(points, static_cast<std::uint64_t>(hi - lo) + 1);
  }
  return points;
}

VolumeClaim vtkXml(const std::string& path, const std::string& extension)
{
  VolumeClaim claim;
  claim.dataFile = path;
  std::string text = head(path, 1 << 20);
  const std::size_t appended = text.find("<AppendedData");
  if (appended != std::string::npos)
  {
    text.resize(appended);
  }
  std::string value;
  claim.compressed = attribute(text, "compressor", 0, value) && !value.empty();
  if (extension == ".vtu")
  {
    claim.format = "VTK XML UnstructuredGrid";
    std::size_t at = 0;
    while (attribute(text, "NumberOfPoints", at, value, &at))
    {
      claim.points = plus(claim.points, count(value, path, "NumberOfPoints"));
    }
    at = 0;
    while (attribute(text, "NumberOfCells", at, value, &at))
    {
      claim.cells = plus(claim.cells, count(value, path, "NumberOfCells"));
    }
    // Coordinates (3 floats, at least), a value, and per cell a type, an offset and 4 nodes.
    claim.dataBytes = plus(times(claim.points, 16), times(claim.cells, 6));
    // VTK's arrays (double coordinates, 64-bit ids, up to 27 nodes) and Follicle's copy.
    claim.memoryBytes = plus(times(claim.points, 2 * 24 + 8), times(claim.cells, 2 * 8 * 8 + 16));
    return claim;
  }
  claim.format = extension == ".vti" ? "VTK XML ImageData" : "VTK XML StructuredGrid";
  if (attribute(text, "WholeExtent", 0, value))
  {
    claim.points = extentPoints(value, path);
  }
  const bool grid = extension == ".vts";
  claim.dataBytes = times(claim.points, grid ? 13 : 1);
  claim.memoryBytes = times(claim.points, grid ? 2 * 24 + 8 + 8 * 8 : 8 + 4);
  return claim;
}

VolumeClaim legacyVtk(const std::string& path)
{
  VolumeClaim claim;
  claim.format = "legacy VTK";
  claim.dataFile = path;
  const std::string text = head(path, 1 << 16);
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  std::string dataset;
  while (std::getline(lines, line) && number < 64)
  {
    ++number;
    if (number == 3)
    {
      // ASCII or BINARY: neither is compressed.
      continue;
    }
    const std::vector<std::string> w = words(line);
    if (w.empty())
    {
      continue;
    }
    const std::string key = lower(w[0]);
    if (key == "dataset" && w.size() > 1)
    {
      dataset = lower(w[1]);
    }
    else if (key == "dimensions" && w.size() == 4)
    {
      claim.points = times(times(count(w[1], path, "DIMENSIONS"), count(w[2], path, "DIMENSIONS")),
        count(w[3], path, "DIMENSIONS"));
    }
    else if (key == "points" && w.size() >= 2)
    {
      claim.points = count(w[1], path, "POINTS count");
      break; // the coordinates follow
    }
  }
  const bool image = dataset == "structured_points";
  claim.dataBytes = times(claim.points, image ? 1 : 13);
  claim.memoryBytes = times(claim.points, image ? 12 : 2 * 24 + 8 + 8);
  return claim;
}

std::string gib(std::uint64_t bytes)
{
  char text[32];
  std::snprintf(
    text, sizeof(text), "%.1f GiB", static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0));
  return text;
}
} // namespace

VolumeClaim readVolumeClaim(const std::string& path)
{
  std::string extension = lower(std::filesystem::path(path).extension().string());
  if (extension == ".mha" || extension == ".mhd")
  {
    return metaImage(path);
  }
  if (extension == ".vti" || extension == ".vts" || extension == ".vtu")
  {
    return vtkXml(path, extension);
  }
  if (extension == ".vtk")
  {
    return legacyVtk(path);
  }
  return {};
}

void checkVolumeFile(const std::string& path)
{
  const VolumeClaim claim = readVolumeClaim(path);
  const auto says = [&]
  {
    std::ostringstream s;
    s << path << ": its " << claim.format << " header claims " << claim.points << " points";
    if (claim.cells > 0)
    {
      s << " and " << claim.cells << " cells";
    }
    return s.str();
  };
  if (claim.points > kMaxVolumePoints || claim.cells > kMaxVolumePoints)
  {
    throw Error(says() + ", more than the " + std::to_string(kMaxVolumePoints) + " Follicle reads");
  }
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(claim.dataFile, error);
  if (error)
  {
    throw Error(path + ": its data file " + claim.dataFile + " cannot be read");
  }
  const double factor = claim.compressed ? kMaxVolumeCompression : kMaxVolumeExpansion;
  if (static_cast<double>(claim.dataBytes) > factor * static_cast<double>(size) + 65536.0)
  {
    std::ostringstream s;
    s << says() << " (at least " << claim.dataBytes << " bytes of data"
      << (claim.compressed ? ", compressed" : "") << ") but "
      << (claim.dataFile == path ? "the file" : claim.dataFile) << " has " << size
      << " bytes: truncated or corrupt";
    throw Error(s.str());
  }
  const std::uint64_t memory = physicalMemoryBytes();
  if (memory > 0 &&
    static_cast<double>(claim.memoryBytes) > kMaxVolumeMemoryShare * static_cast<double>(memory))
  {
    throw Error(says() + ": reading it needs about " + gib(claim.memoryBytes) +
      ", more than this machine's " + gib(memory) + " allows");
  }
}
} // namespace hair
