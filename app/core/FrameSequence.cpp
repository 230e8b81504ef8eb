#include "FrameSequence.h"

#include "BlendShapes.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include "MeshFiles.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <unordered_map>

namespace follicle
{
namespace
{
/// Whether @p name matches the glob @p pattern (`*` any run, `?` one character).
bool globMatch(const std::string& pattern, const std::string& name)
{
  std::size_t p = 0;
  std::size_t n = 0;
  std::size_t star = std::string::npos;
  std::size_t mark = 0;
  while (n < name.size())
  {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n]))
    {
      ++p;
      ++n;
    }
    else if (p < pattern.size() && pattern[p] == '*')
    {
      star = p++;
      mark = n;
    }
    else if (star != std::string::npos)
    {
      p = star + 1;
      n = ++mark;
    }
    else
    {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*')
  {
    ++p;
  }
  return p == pattern.size();
}

/// A position's bits, for exact matching.
struct PositionKey
{
  std::uint32_t x;
  std::uint32_t y;
  std::uint32_t z;
  bool operator==(const PositionKey&) const = default;
};

struct PositionHash
{
  std::size_t operator()(const PositionKey& k) const
  {
    return (static_cast<std::size_t>(k.x) * 73856093u) ^
      (static_cast<std::size_t>(k.y) * 19349663u) ^ (static_cast<std::size_t>(k.z) * 83492791u);
  }
};

PositionKey keyOf(const glm::vec3& p)
{
  PositionKey k{};
  std::memcpy(&k.x, &p.x, 4);
  std::memcpy(&k.y, &p.y, 4);
  std::memcpy(&k.z, &p.z, 4);
  return k;
}
} // namespace

namespace
{
/// An XML attribute's value with its five predefined entities read back.
std::string unescaped(std::string value)
{
  for (const auto& [entity, c] : { std::pair{ "&quot;", '"' },
         std::pair{ "&apos;", '\'' },
         std::pair{ "&lt;", '<' },
         std::pair{ "&gt;", '>' },
         std::pair{ "&amp;", '&' } })
  {
    for (std::size_t at = value.find(entity); at != std::string::npos;
         at = value.find(entity, at + 1))
    {
      value.replace(at, std::strlen(entity), 1, c);
    }
  }
  return value;
}

/// The data sets of a .pvd collection, by time step (a stable sort: equal steps keep file order).
std::vector<std::filesystem::path> collectionFrames(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw hair::Error(path + ": cannot open the collection");
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  static const std::regex dataSet(R"re(<DataSet\b[^>]*>)re");
  static const std::regex timestep(R"re(\btimestep\s*=\s*"([^"]*)")re");
  static const std::regex file(R"re(\bfile\s*=\s*"([^"]*)")re");
  std::vector<std::pair<double, std::filesystem::path>> frames;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), dataSet);
       it != std::sregex_iterator();
       ++it)
  {
    const std::string element = it->str();
    std::smatch name;
    std::smatch step;
    if (!std::regex_search(element, name, file))
    {
      throw hair::Error(path + ": a DataSet without a file: " + element);
    }
    auto time = static_cast<double>(frames.size());
    if (std::regex_search(element, step, timestep))
    {
      char* end = nullptr;
      time = std::strtod(step[1].str().c_str(), &end);
      if (end == step[1].str().c_str() || !std::isfinite(time))
      {
        throw hair::Error(path + ": timestep \"" + step[1].str() + "\" is not a number");
      }
    }
    const std::string relative = unescaped(name[1].str());
    const std::filesystem::path frame = folder / relative;
    if (!std::filesystem::is_regular_file(frame))
    {
      throw hair::Error(path + ": names " + relative + ", which does not exist");
    }
    frames.emplace_back(time, frame);
  }
  if (frames.empty())
  {
    throw hair::Error(path + ": the collection names no data set");
  }
  std::stable_sort(
    frames.begin(), frames.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::filesystem::path> out;
  out.reserve(frames.size());
  for (const auto& [time, frame] : frames)
  {
    out.push_back(frame);
  }
  return out;
}
} // namespace

std::vector<std::filesystem::path> listFrames(const std::string& pattern)
{
  if (pattern.size() > 4 && pattern.compare(pattern.size() - 4, 4, ".pvd") == 0 &&
    pattern.find_first_of("*?") == std::string::npos)
  {
    return collectionFrames(pattern);
  }
  const std::filesystem::path path(pattern);
  std::filesystem::path folder = path.parent_path();
  if (folder.empty())
  {
    folder = ".";
  }
  const std::string name = path.filename().string();
  std::vector<std::filesystem::path> frames;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error))
  {
    if (entry.is_regular_file() && globMatch(name, entry.path().filename().string()))
    {
      frames.push_back(entry.path());
    }
  }
  if (error)
  {
    throw hair::Error(pattern + ": cannot list " + folder.string() + ": " + error.message());
  }
  if (frames.empty())
  {
    throw hair::Error(pattern + ": no frame file matches");
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

AnimationFrames::AnimationFrames(const std::string& pattern)
{
  const std::filesystem::path path(pattern);
  if (path.extension() == ".json" && pattern.find_first_of("*?") == std::string::npos)
  {
    blend_ = std::make_unique<const BlendShapeAnimation>(BlendShapeAnimation::read(path));
  }
  else
  {
    files_ = listFrames(pattern);
  }
}

AnimationFrames::~AnimationFrames() = default;

std::size_t AnimationFrames::size() const
{
  return blend_ ? blend_->frameCount() : files_.size();
}

std::string AnimationFrames::name(std::size_t frame) const
{
  return blend_ ? blend_->file().filename().string() + " frame " + std::to_string(frame)
                : files_.at(frame).filename().string();
}

hair::PolygonSoup AnimationFrames::surface(std::size_t frame) const
{
  return blend_ ? blend_->frame(frame) : readMeshFile(files_.at(frame).string());
}

FrameBinding::FrameBinding(const hair::PolygonSoup& rest, const hair::TriangleMesh& prepared)
  : vertices_(rest.positions.size())
  , polygons_(rest.polygons)
  , restName_(rest.source)
{
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> index;
  index.reserve(rest.positions.size());
  for (std::size_t v = 0; v < rest.positions.size(); ++v)
  {
    index.try_emplace(keyOf(rest.positions[v]), static_cast<std::uint32_t>(v));
  }
  source_.reserve(prepared.positions.size());
  for (std::size_t v = 0; v < prepared.positions.size(); ++v)
  {
    const auto it = index.find(keyOf(prepared.positions[v]));
    if (it == index.end())
    {
      throw hair::Error(rest.source + ": its prepared vertex " + std::to_string(v) +
        " is none of the file's (remeshed?): frames cannot be bound to it");
    }
    source_.push_back(it->second);
  }
}

std::vector<glm::vec3> FrameBinding::pose(const hair::PolygonSoup& frame) const
{
  if (frame.positions.size() != vertices_ || frame.polygons.size() != polygons_.size())
  {
    std::ostringstream message;
    message << frame.source << ": " << frame.positions.size() << " vertices and "
            << frame.polygons.size() << " faces, but the rest mesh " << restName_ << " has "
            << vertices_ << " and " << polygons_.size() << ": not the same topology";
    throw hair::Error(message.str());
  }
  if (frame.polygons != polygons_)
  {
    throw hair::Error(frame.source + ": its faces are not the rest mesh's (" + restName_ +
      "): not the same topology");
  }
  std::vector<glm::vec3> pose;
  pose.reserve(source_.size());
  for (const std::uint32_t v : source_)
  {
    pose.push_back(frame.positions[v]);
  }
  return pose;
}

void writeCollection(const std::string& path, const std::vector<std::string>& files)
{
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    std::string file;
    for (const char c : files[i])
    {
      switch (c)
      {
        case '&':
          file += "&amp;";
          break;
        case '<':
          file += "&lt;";
          break;
        case '>':
          file += "&gt;";
          break;
        case '"':
          file += "&quot;";
          break;
        default:
          file += c;
      }
    }
    xml << R"(    <DataSet timestep=")" << i << R"(" group="" part="0" file=")" << file << "\"/>\n";
  }
  xml << "  </Collection>\n</VTKFile>\n";
  hair::writeFileAtomically(path, xml.str());
}
} // namespace follicle
