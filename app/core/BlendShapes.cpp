#include "BlendShapes.h"

#include "hair/core/Error.h"

#include "MeshFiles.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace follicle
{
namespace
{
const nlohmann::json& member(const nlohmann::json& object,
  const std::string& key,
  nlohmann::json::value_t type,
  const std::string& where)
{
  const auto it = object.find(key);
  if (it == object.end())
  {
    throw hair::Error(where + ": no \"" + key + "\"");
  }
  if (it->type() != type)
  {
    throw hair::Error(where + ": \"" + key + "\" must be " +
      (type == nlohmann::json::value_t::object     ? "an object"
          : type == nlohmann::json::value_t::array ? "an array"
                                                   : "a string"));
  }
  return *it;
}
} // namespace

BlendShapeAnimation BlendShapeAnimation::read(const std::filesystem::path& file)
{
  const std::string where = file.string();
  std::ifstream in(file);
  if (!in)
  {
    throw hair::Error(where + ": cannot open the blend-shape animation");
  }
  nlohmann::json document;
  try
  {
    document = nlohmann::json::parse(in);
  }
  catch (const nlohmann::json::parse_error& e)
  {
    throw hair::Error(where + ": not JSON: " + e.what());
  }
  if (!document.is_object())
  {
    throw hair::Error(where + ": a blend-shape animation is a JSON object");
  }
  const std::filesystem::path folder = file.parent_path();
  BlendShapeAnimation animation;
  animation.file_ = file;
  animation.restFile_ =
    folder / member(document, "rest", nlohmann::json::value_t::string, where).get<std::string>();
  animation.rest_ = readMeshFile(animation.restFile_.string());
  const nlohmann::json& shapes = member(document, "shapes", nlohmann::json::value_t::object, where);
  for (const auto& [name, target] : shapes.items())
  {
    if (target.is_object())
    {
      // A displacement array of the rest mesh's file (or of another .vtp of its points).
      const std::string shapeWhere = where + ": shape \"" + name + "\"";
      const std::string array =
        member(target, "displacement", nlohmann::json::value_t::string, shapeWhere)
          .get<std::string>();
      std::filesystem::path arrayFile = animation.restFile_;
      if (target.contains("file"))
      {
        arrayFile = folder /
          member(target, "file", nlohmann::json::value_t::string, shapeWhere).get<std::string>();
      }
      std::vector<glm::vec3> displacement = readPointVectors(arrayFile.string(), array);
      if (displacement.size() != animation.rest_.positions.size())
      {
        throw hair::Error(arrayFile.string() + " (shape \"" + name + "\" of " + where +
          "): displacement array \"" + array + "\" has " + std::to_string(displacement.size()) +
          " vectors, not one for each of the rest mesh's " +
          std::to_string(animation.rest_.positions.size()) + " vertices");
      }
      animation.names_.push_back(name);
      animation.displacements_.push_back(std::move(displacement));
      continue;
    }
    if (!target.is_string())
    {
      throw hair::Error(where + ": shape \"" + name +
        R"(" must name a mesh file or be {"displacement": ARRAY[, "file": VTP]})");
    }
    const std::filesystem::path targetFile = folder / target.get<std::string>();
    const hair::PolygonSoup soup = readMeshFile(targetFile.string());
    if (soup.positions.size() != animation.rest_.positions.size() ||
      soup.polygons != animation.rest_.polygons)
    {
      throw hair::Error(targetFile.string() + " (shape \"" + name + "\" of " + where +
        "): " + std::to_string(soup.positions.size()) + " vertices and " +
        std::to_string(soup.polygons.size()) + " faces, not the same topology as the rest mesh " +
        animation.restFile_.string() + " (" + std::to_string(animation.rest_.positions.size()) +
        " vertices, " + std::to_string(animation.rest_.polygons.size()) + " faces)");
    }
    std::vector<glm::vec3> displacement(soup.positions.size());
    for (std::size_t v = 0; v < displacement.size(); ++v)
    {
      displacement[v] = soup.positions[v] - animation.rest_.positions[v];
    }
    animation.names_.push_back(name);
    animation.displacements_.push_back(std::move(displacement));
  }
  const nlohmann::json& frames = member(document, "frames", nlohmann::json::value_t::array, where);
  if (frames.empty())
  {
    throw hair::Error(where + ": \"frames\" is empty");
  }
  for (std::size_t k = 0; k < frames.size(); ++k)
  {
    const std::string frameWhere = where + ": frame " + std::to_string(k);
    if (!frames[k].is_object())
    {
      throw hair::Error(frameWhere + " must be an object of shape weights");
    }
    std::vector<float> weights(animation.names_.size(), 0.0f);
    for (const auto& [name, weight] : frames[k].items())
    {
      const auto shape = std::find(animation.names_.begin(), animation.names_.end(), name);
      if (shape == animation.names_.end())
      {
        throw hair::Error(frameWhere + ": no shape \"" + name + "\"");
      }
      if (!weight.is_number() || !std::isfinite(weight.get<double>()))
      {
        throw hair::Error(frameWhere + ": the weight of \"" + name + "\" must be a finite number");
      }
      weights[static_cast<std::size_t>(shape - animation.names_.begin())] = weight.get<float>();
    }
    animation.weights_.push_back(std::move(weights));
  }
  return animation;
}

hair::PolygonSoup BlendShapeAnimation::frame(std::size_t frame) const
{
  hair::PolygonSoup soup = rest_;
  soup.source = file_.string() + " frame " + std::to_string(frame);
  const std::vector<float>& weights = weights_.at(frame);
  for (std::size_t s = 0; s < weights.size(); ++s)
  {
    if (weights[s] == 0.0f)
    {
      continue; // a rest frame stays the rest mesh, bit for bit
    }
    for (std::size_t v = 0; v < soup.positions.size(); ++v)
    {
      soup.positions[v] += weights[s] * displacements_[s][v];
    }
  }
  return soup;
}
} // namespace follicle
