// Style files: the versioned JSON of doc/STYLE_FORMAT.md plus the maps it names.
#include "hair/io/StyleIO.h"
#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/ImageIO.h"
#include "hair/io/MeshIO.h"
#include "hair/mapping/Atlas.h"

#include "io/ImageIOInternal.h"
#include "io/Json.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace hair
{
namespace
{
using json::Value;

/// Style files are a few kilobytes; anything this large is not one.
constexpr std::uintmax_t kMaxStyleFileBytes = std::uintmax_t{ 16 } * 1024 * 1024;
/// More single strands than this is not a hand-placed set (eyelashes are hundreds).
constexpr std::size_t kMaxSingleStrands = 1000000;
constexpr int kMaxSegments = 255;
constexpr float kMaxFitScale = 4.0f;
constexpr int kDefaultMapResolution = 256;
const glm::vec3 kDefaultColour{ 0.25f, 0.15f, 0.08f };

/// Reads a parsed style document, naming the file and the JSON path of every problem.
class Reader
{
public:
  explicit Reader(std::string file)
    : file_(std::move(file))
  {
  }

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const
  {
    throw Error(file_ + ": " + (where.empty() ? std::string() : where + ": ") + problem);
  }

  const Value& expect(const Value& v, json::Type type, const std::string& where) const
  {
    if (v.type() != type)
    {
      fail(where,
        std::string("expected ") + json::typeName(type) + ", got " + json::typeName(v.type()));
    }
    return v;
  }

  /// The member @p key of object @p parent, or nullptr if absent. A JSON null
  /// counts as absent so a tool can blank a field to mean "default".
  static const Value* member(const Value& parent, const char* key)
  {
    const Value* v = parent.find(key);
    return v != nullptr && !v->isNull() ? v : nullptr;
  }

  static std::string join(const std::string& where, const char* key)
  {
    return where.empty() ? std::string(key) : where + "." + key;
  }

  const Value* object(const Value& parent, const char* key, const std::string& where) const
  {
    const Value* v = member(parent, key);
    return v != nullptr ? &expect(*v, json::Type::Object, join(where, key)) : nullptr;
  }

  float toFloat(const Value& v, const std::string& where) const
  {
    expect(v, json::Type::Number, where);
    const std::string& text = v.numberText();
    // From the text, not the double: the shortest float text rounds to the float exactly.
    float f = 0.0f;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), f);
    if (ec == std::errc::result_out_of_range || !std::isfinite(f))
    {
      if (std::abs(v.asNumber()) > static_cast<double>(std::numeric_limits<float>::max()))
      {
        fail(where, "number " + text + " is out of range (not finite as a float)");
      }
      f = static_cast<float>(v.asNumber()); // underflow: a (sub)normal or zero is right
    }
    else if (ec != std::errc() || end != text.data() + text.size())
    {
      f = static_cast<float>(v.asNumber());
    }
    return f;
  }

  void number(const Value& parent, const char* key, const std::string& where, float& out) const
  {
    if (const Value* v = member(parent, key))
    {
      out = toFloat(*v, join(where, key));
    }
  }

  /// A number within [low, high] (open at the low end when @p lowOpen).
  void bounded(const Value& parent,
    const char* key,
    const std::string& where,
    float& out,
    float low,
    float high,
    bool lowOpen = false) const
  {
    const Value* v = member(parent, key);
    if (v == nullptr)
    {
      return;
    }
    const std::string path = join(where, key);
    const float f = toFloat(*v, path);
    if (lowOpen ? !(f > low) : !(f >= low))
    {
      fail(path,
        describe(f) +
          (low == 0.0f ? (lowOpen ? " must be positive" : " must not be negative")
                       : " is below the minimum " + describe(low)));
    }
    if (f > high)
    {
      fail(path, describe(f) + " is above the maximum " + describe(high));
    }
    out = f;
  }

  static std::string describe(float f)
  {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), f);
    return { buffer.data(), result.ptr };
  }

  /// An integer within [low, high]: "2.5" or "1e300" segments are refused, not truncated.
  long long integer(const Value& v, const std::string& where, long long low, long long high) const
  {
    expect(v, json::Type::Number, where);
    const double d = v.asNumber();
    if (d != std::floor(d))
    {
      fail(where, "expected an integer, got " + v.numberText());
    }
    if (d < static_cast<double>(low) || d > static_cast<double>(high))
    {
      fail(where,
        v.numberText() + " is outside [" + std::to_string(low) + ", " + std::to_string(high) + "]");
    }
    return static_cast<long long>(d);
  }

  std::uint64_t unsignedInteger(const Value& v, const std::string& where) const
  {
    expect(v, json::Type::Number, where);
    const std::string& text = v.numberText();
    std::uint64_t n = 0;
    // Plain digits parse exactly: seeds use all 64 bits, beyond a double's 53.
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec == std::errc() && end == text.data() + text.size())
    {
      return n;
    }
    const double d = v.asNumber();
    if (d < 0.0 || d != std::floor(d) || d >= 18446744073709551616.0)
    {
      fail(where, "expected an integer in [0, 2^64), got " + text);
    }
    return static_cast<std::uint64_t>(d);
  }

  bool boolean(const Value& parent, const char* key, const std::string& where, bool fallback) const
  {
    const Value* v = member(parent, key);
    return v != nullptr ? expect(*v, json::Type::Bool, join(where, key)).asBool() : fallback;
  }

  std::optional<std::string> string(const Value& parent,
    const char* key,
    const std::string& where) const
  {
    const Value* v = member(parent, key);
    if (v == nullptr)
    {
      return std::nullopt;
    }
    return expect(*v, json::Type::String, join(where, key)).asString();
  }

  glm::vec3 toVec3(const Value& v, const std::string& where) const
  {
    expect(v, json::Type::Array, where);
    const json::Array& a = v.asArray();
    if (a.size() != 3)
    {
      fail(where, "expected an array of 3 numbers, got " + std::to_string(a.size()) + " elements");
    }
    glm::vec3 out{};
    for (int i = 0; i < 3; ++i)
    {
      out[i] = toFloat(a[static_cast<std::size_t>(i)], where + "[" + std::to_string(i) + "]");
    }
    return out;
  }

  void vec3(const Value& parent,
    const char* key,
    const std::string& where,
    glm::vec3& out,
    bool nonZero = false) const
  {
    const Value* v = member(parent, key);
    if (v == nullptr)
    {
      return;
    }
    const std::string path = join(where, key);
    const glm::vec3 value = toVec3(*v, path);
    if (nonZero && value == glm::vec3(0.0f))
    {
      fail(path, "must not be the zero vector (it gives a direction)");
    }
    out = value;
  }

  template<typename Enum, std::size_t N>
  void enumeration(const Value& parent,
    const char* key,
    const std::string& where,
    Enum& out,
    const std::array<std::pair<const char*, Enum>, N>& names) const
  {
    const std::optional<std::string> text = string(parent, key, where);
    if (!text)
    {
      return;
    }
    std::string allowed;
    for (const auto& [name, value] : names)
    {
      if (*text == name)
      {
        out = value;
        return;
      }
      allowed += (allowed.empty() ? "" : ", ") + std::string("\"") + name + "\"";
    }
    fail(join(where, key), "unknown value \"" + *text + "\"; expected one of " + allowed);
  }

private:
  std::string file_;
};

const std::array<std::pair<const char*, MappingKind>, 5> kMappingNames{ {
  { "cylindrical", MappingKind::Cylindrical },
  { "spherical", MappingKind::Spherical },
  { "uv", MappingKind::ExplicitUV },
  { "parametric", MappingKind::Parametric },
  { "atlas", MappingKind::Atlas },
} };
const std::array<std::pair<const char*, AtlasFlattening>, 2> kFlatteningNames{ {
  { "lscm", AtlasFlattening::Lscm },
  { "arap", AtlasFlattening::Arap },
} };
const std::array<std::pair<const char*, BendModel>, 2> kBendModelNames{ {
  { "discrete", BendModel::Discrete },
  { "continuous", BendModel::Continuous },
} };

const std::array<std::pair<const char*, DensityMode>, 2> kDensityNames{ {
  { "per_texel", DensityMode::PerTexel },
  { "per_area", DensityMode::PerArea },
} };
/// "sphere" is an Explicit volume with equal radii; it is only a way of writing one.
enum class VolumeSpelling
{
  None,
  Fitted,
  Ellipsoid,
  Sphere
};
const std::array<std::pair<const char*, VolumeSpelling>, 4> kVolumeNames{ {
  { "none", VolumeSpelling::None },
  { "fitted", VolumeSpelling::Fitted },
  { "ellipsoid", VolumeSpelling::Ellipsoid },
  { "sphere", VolumeSpelling::Sphere },
} };

template<typename Enum, std::size_t N>
const char* nameOf(Enum value, const std::array<std::pair<const char*, Enum>, N>& names)
{
  for (const auto& [name, v] : names)
  {
    if (v == value)
    {
      return name;
    }
  }
  return names[0].first;
}

/// mapping.atlas: what an atlas is made with (kept whatever the kind, as the volume's fields).
void readAtlasParameters(const Reader& r, const Value& mapping, AtlasParameters& a)
{
  const Value* o = r.object(mapping, "atlas", "mapping");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "mapping.atlas";
  r.bounded(*o, "max_stretch", w, a.maxStretch, 1.0f, 100.0f);
  r.bounded(*o, "max_normal_angle", w, a.maxNormalAngle, 0.0f, 180.0f, true);
  if (const Value* gutter = Reader::member(*o, "gutter"))
  {
    a.gutter = static_cast<int>(r.integer(*gutter, w + ".gutter", 1, 64));
  }
  if (const Value* resolution = Reader::member(*o, "resolution"))
  {
    a.resolution = static_cast<int>(r.integer(*resolution, w + ".resolution", 16, 16384));
  }
  if (4 * a.gutter >= a.resolution)
  {
    r.fail(w + ".gutter", "must be below a quarter of the resolution");
  }
  r.enumeration(*o, "flattening", w, a.flattening, kFlatteningNames);
}

void readMapping(const Reader& r, const Value& doc, MappingParameters& m)
{
  const Value* o = r.object(doc, "mapping", "");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "mapping";
  r.enumeration(*o, "kind", w, m.kind, kMappingNames);
  m.fitToSurface = r.boolean(*o, "fit_to_surface", w, m.fitToSurface);
  r.vec3(*o, "centre", w, m.centre);
  r.vec3(*o, "axis", w, m.axis, true);
  r.vec3(*o, "front", w, m.front, true);
  if (glm::length(glm::cross(glm::normalize(m.axis), glm::normalize(m.front))) < 1e-4f)
  {
    r.fail(w + ".front", "must not be parallel to mapping.axis (u = 0.5 would be undefined)");
  }
  if (const Value* range = Reader::member(*o, "height_range"))
  {
    const std::string p = w + ".height_range";
    r.expect(*range, json::Type::Array, p);
    if (range->asArray().size() != 2)
    {
      r.fail(
        p, "expected [min, max], got " + std::to_string(range->asArray().size()) + " elements");
    }
    const float low = r.toFloat(range->asArray()[0], p + "[0]");
    const float high = r.toFloat(range->asArray()[1], p + "[1]");
    if (!(low < high))
    {
      r.fail(p, "min " + Reader::describe(low) + " must be below max " + Reader::describe(high));
    }
    m.heightMin = low;
    m.heightMax = high;
  }
  readAtlasParameters(r, *o, m.atlas);
}

void readGrowth(const Reader& r, const Value& doc, GrowthParameters& g)
{
  const Value* o = r.object(doc, "growth", "");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "growth";
  const float inf = std::numeric_limits<float>::infinity();
  if (const Value* seed = Reader::member(*o, "seed"))
  {
    g.seed = r.unsignedInteger(*seed, w + ".seed");
  }
  r.enumeration(*o, "density_mode", w, g.densityMode, kDensityNames);
  r.enumeration(*o, "bend_model", w, g.bendModel, kBendModelNames);
  // No ceiling in strands per texel or per unit area (that would depend on the model's units):
  // the strand cap and the memory estimate (GrowthBudget) bound the work.
  r.bounded(*o, "max_density", w, g.maxDensity, 0.0f, std::numeric_limits<float>::max());
  r.bounded(*o, "max_length", w, g.maxLength, 0.0f, inf);
  r.bounded(*o, "max_growth_rate", w, g.maxGrowthRate, 0.0f, inf);
  r.bounded(*o, "time", w, g.time, 0.0f, inf);
  if (const Value* segments = Reader::member(*o, "segments"))
  {
    g.segments = static_cast<int>(r.integer(*segments, w + ".segments", 1, kMaxSegments));
  }
  r.bounded(*o, "stiffness", w, g.stiffness, 0.0f, inf, true);
  r.bounded(*o, "gravity", w, g.gravity, 0.0f, inf);
  r.vec3(*o, "gravity_direction", w, g.gravityDirection, true);
  r.bounded(*o, "direction_jitter", w, g.directionJitter, 0.0f, inf);
  // Relative length variation above 1 would give negative lengths.
  r.bounded(*o, "length_jitter", w, g.lengthJitter, 0.0f, 1.0f);
  r.bounded(*o, "colour_jitter", w, g.colourJitter, 0.0f, 1.0f);
  r.number(*o, "comb_scale", w, g.combScale);
  r.bounded(*o, "max_stiffness", w, g.maxStiffness, 0.0f, inf, true);
  r.bounded(*o, "ageing_time", w, g.ageingTime, 0.0f, inf, true);
  r.bounded(*o, "max_width", w, g.maxWidth, 0.0f, inf);
  r.bounded(*o, "max_curl_radius", w, g.maxCurlRadius, 0.0f, inf);
  r.bounded(*o, "max_curl_frequency", w, g.maxCurlFrequency, 0.0f, inf);
  r.bounded(*o, "max_frizz", w, g.maxFrizz, 0.0f, inf);
  r.bounded(*o, "max_clump_radius", w, g.maxClumpRadius, 0.0f, inf);
}

void readAppearance(const Reader& r, const Value& doc, AppearanceParameters& a)
{
  const Value* o = r.object(doc, "appearance", "");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "appearance";
  if (const Value* shading = Reader::member(*o, "shading"))
  {
    r.expect(*shading, json::Type::String, w + ".shading");
    const std::string& name = shading->asString();
    if (name != "flat" && name != "kajiya-kay" && name != "marschner")
    {
      r.fail(
        w + ".shading", R"(expected "flat", "kajiya-kay" or "marschner", got ")" + name + "\"");
    }
    a.shading = name == "marschner" ? ShadingModel::Marschner
      : name == "kajiya-kay"        ? ShadingModel::KajiyaKay
                                    : ShadingModel::Flat;
  }
  r.bounded(*o, "root_to_tip", w, a.rootToTip, 0.0f, 1.0f);
  // The fibre (Chiang et al. 2016): Marschner shading and the path tracer.
  if (const Value* source = Reader::member(*o, "colour_source"))
  {
    r.expect(*source, json::Type::String, w + ".colour_source");
    const std::string& name = source->asString();
    if (name != "map" && name != "melanin")
    {
      r.fail(w + ".colour_source", R"(expected "map" or "melanin", got ")" + name + "\"");
    }
    a.colourSource = name == "melanin" ? FibreColourSource::Melanin : FibreColourSource::ColourMap;
  }
  r.bounded(*o, "eumelanin", w, a.eumelanin, 0.0f, 50.0f);
  r.bounded(*o, "pheomelanin", w, a.pheomelanin, 0.0f, 50.0f);
  r.bounded(*o, "longitudinal_roughness", w, a.longitudinalRoughness, 0.01f, 1.0f);
  r.bounded(*o, "azimuthal_roughness", w, a.azimuthalRoughness, 0.01f, 1.0f);
  r.bounded(*o, "cuticle_tilt", w, a.cuticleTilt, 0.0f, 10.0f);
  r.bounded(*o, "refractive_index", w, a.refractiveIndex, 1.0f, 3.0f);
  a.shadows = r.boolean(*o, "shadows", w, a.shadows);
}

const std::array<std::pair<const char*, LengthUnit>, 4> kUnitNames{ {
  { "unit", LengthUnit::Unit },
  { "m", LengthUnit::Metre },
  { "cm", LengthUnit::Centimetre },
  { "mm", LengthUnit::Millimetre },
} };

const std::array<std::pair<const char*, UpAxis>, 2> kUpNames{ {
  { "y", UpAxis::Y },
  { "z", UpAxis::Z },
} };

void readExport(const Reader& r, const Value& doc, ExportParameters& e)
{
  const Value* o = r.object(doc, "export", "");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "export";
  r.enumeration(*o, "units", w, e.units, kUnitNames);
  r.enumeration(*o, "up", w, e.up, kUpNames);
  r.bounded(*o, "width", w, e.width, 0.0f, std::numeric_limits<float>::max());
  r.bounded(*o, "tip_share", w, e.tipShare, 0.0f, 1.0f);
}

void readVolume(const Reader& r, const Value& doc, VolumeParameters& v)
{
  const Value* o = r.object(doc, "bounding_volume", "");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "bounding_volume";
  const float inf = std::numeric_limits<float>::infinity();
  VolumeSpelling spelling = v.kind == VolumeKind::None ? VolumeSpelling::None
    : v.kind == VolumeKind::Fitted                     ? VolumeSpelling::Fitted
                                                       : VolumeSpelling::Ellipsoid;
  r.enumeration(*o, "kind", w, spelling, kVolumeNames);
  v.kind = spelling == VolumeSpelling::None ? VolumeKind::None
    : spelling == VolumeSpelling::Fitted    ? VolumeKind::Fitted
                                            : VolumeKind::Explicit;
  r.bounded(*o, "fit_scale", w, v.fitScale, 0.0f, kMaxFitScale, true);
  r.vec3(*o, "centre", w, v.volume.centre);
  if (spelling == VolumeSpelling::Sphere)
  {
    float radius = v.volume.radii.x;
    r.bounded(*o, "radius", w, radius, 0.0f, inf, true);
    v.volume.radii = glm::vec3(radius);
  }
  else if (const Value* radii = Reader::member(*o, "radii"))
  {
    const glm::vec3 value = r.toVec3(*radii, w + ".radii");
    for (int i = 0; i < 3; ++i)
    {
      if (!(value[i] > 0.0f))
      {
        r.fail(w + ".radii[" + std::to_string(i) + "]",
          Reader::describe(value[i]) + " must be positive");
      }
    }
    v.volume.radii = value;
  }
  if (const Value* axes = Reader::member(*o, "axes"))
  {
    const std::string p = w + ".axes";
    r.expect(*axes, json::Type::Array, p);
    if (axes->asArray().size() != 3)
    {
      r.fail(p, "expected 3 axis columns, got " + std::to_string(axes->asArray().size()));
    }
    glm::mat3 m(1.0f);
    for (int c = 0; c < 3; ++c)
    {
      m[c] =
        r.toVec3(axes->asArray()[static_cast<std::size_t>(c)], p + "[" + std::to_string(c) + "]");
    }
    // level() relies on R^T being R's inverse: the columns must be orthonormal.
    const glm::mat3 gram = glm::transpose(m) * m;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        if (std::abs(gram[i][j] - (i == j ? 1.0f : 0.0f)) > 1e-3f)
        {
          r.fail(p, "the axes must be orthonormal unit columns");
        }
      }
    }
    v.volume.axes = m;
  }
}

void readCollision(const Reader& r, const Value& doc, SurfaceCollisionParameters& c)
{
  const Value* o = r.object(doc, "surface_collision", "");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "surface_collision";
  c.enabled = r.boolean(*o, "enabled", w, c.enabled);
  r.bounded(*o, "offset", w, c.offset, 0.0f, std::numeric_limits<float>::infinity());
  // 90° would leave only the normal, whatever the comb says.
  r.bounded(*o, "min_root_angle", w, c.minRootAngle, 0.0f, 89.0f);
}

void readStrands(const Reader& r, const Value& doc, std::vector<SingleStrand>& strands)
{
  const Value* list = Reader::member(doc, "single_strands");
  if (list == nullptr)
  {
    return;
  }
  r.expect(*list, json::Type::Array, "single_strands");
  if (list->asArray().size() > kMaxSingleStrands)
  {
    r.fail("single_strands", "more than " + std::to_string(kMaxSingleStrands) + " strands");
  }
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < list->asArray().size(); ++i)
  {
    const std::string w = "single_strands[" + std::to_string(i) + "]";
    const Value& o = r.expect(list->asArray()[i], json::Type::Object, w);
    SingleStrand s;
    r.vec3(o, "root", w, s.root);
    r.vec3(o, "direction", w, s.direction, true);
    r.bounded(o, "length", w, s.length, 0.0f, inf);
    r.vec3(o, "colour", w, s.colour);
    for (int c = 0; c < 3; ++c)
    {
      if (s.colour[c] < 0.0f)
      {
        r.fail(w + ".colour[" + std::to_string(c) + "]", "must not be negative");
      }
    }
    strands.push_back(s);
  }
}

/// "surface": the parametric surface the style is made for, its dimensions checked.
void readSurface(const Reader& r, const Value& doc, std::optional<StyleSurface>& surface)
{
  const Value* o = r.object(doc, "surface", "");
  if (o == nullptr)
  {
    return;
  }
  const std::string w = "surface";
  const std::optional<std::string> kind = r.string(*o, "kind", w);
  if (!kind)
  {
    r.fail(w + ".kind",
      "missing; expected one of \"sphere\", \"ellipsoid\", \"cylinder\", "
      "\"torus\"");
  }
  const std::vector<std::string> fields = parametricDimensionNames(*kind);
  if (fields.empty())
  {
    r.fail(w + ".kind",
      "unknown value \"" + *kind +
        R"("; expected one of "sphere", "ellipsoid", "cylinder", "torus")");
  }
  StyleSurface s;
  s.kind = *kind;
  const float inf = std::numeric_limits<float>::infinity();
  for (const char* field : { "radius", "radii", "height", "major_radius", "minor_radius" })
  {
    if (Reader::member(*o, field) == nullptr)
    {
      continue;
    }
    if (std::find(fields.begin(), fields.end(), field) == fields.end())
    {
      std::string list;
      for (const std::string& f : fields)
      {
        list += (list.empty() ? "" : ", ") + f;
      }
      const char* article = kind->front() == 'e' ? "an " : "a ";
      r.fail(Reader::join(w, field),
        article + *kind + " has no " + field + " (its fields: " + list + ")");
    }
  }
  const auto positive = [&](const char* field, std::optional<float>& out)
  {
    if (Reader::member(*o, field) != nullptr)
    {
      float value = 0.0f;
      r.bounded(*o, field, w, value, 0.0f, inf, true); // toFloat refuses what is not finite
      out = value;
    }
  };
  positive("radius", s.parameters.radius);
  positive("height", s.parameters.height);
  positive("major_radius", s.parameters.majorRadius);
  positive("minor_radius", s.parameters.minorRadius);
  if (const Value* radii = Reader::member(*o, "radii"))
  {
    const glm::vec3 value = r.toVec3(*radii, w + ".radii");
    for (int i = 0; i < 3; ++i)
    {
      if (!(value[i] > 0.0f) || !std::isfinite(value[i]))
      {
        r.fail(w + ".radii[" + std::to_string(i) + "]",
          Reader::describe(value[i]) + " must be finite and positive");
      }
    }
    s.parameters.radii = value;
  }
  if (s.kind == "torus")
  {
    // The defaults fill what is unset (ParametricSurface.h).
    const float big = s.parameters.majorRadius.value_or(kDefaultTorusMajorRadius);
    const float small = s.parameters.minorRadius.value_or(kDefaultTorusMinorRadius);
    if (!(small < big))
    {
      r.fail(w + ".minor_radius",
        Reader::describe(small) + " must be below major_radius " + Reader::describe(big) +
          " (the tube would cross the axis)");
    }
  }
  surface = s;
}

/// Everything but the maps; maps' file names are checked by checkMapName when used.
Style readParameters(const Reader& r, const Value& doc)
{
  r.expect(doc, json::Type::Object, "");
  const Value* version = Reader::member(doc, "follicle_style");
  if (version == nullptr)
  {
    r.fail("", "not a Follicle style: the \"follicle_style\" version field is missing");
  }
  const long long v = r.integer(*version, "follicle_style", 1, std::numeric_limits<int>::max());
  if (v > kStyleVersion)
  {
    r.fail("",
      "written by a newer Follicle (version " + std::to_string(v) + "); this build reads up to " +
        std::to_string(kStyleVersion));
  }
  Style style;
  if (auto name = r.string(doc, "name", ""))
  {
    style.name = *name;
  }
  readMapping(r, doc, style.mapping);
  readGrowth(r, doc, style.growth);
  readAppearance(r, doc, style.appearance);
  readExport(r, doc, style.exports);
  readVolume(r, doc, style.volume);
  readCollision(r, doc, style.collision);
  readStrands(r, doc, style.singleStrands);
  readSurface(r, doc, style.surface);
  return style;
}

/// Map paths stay inside the style's folder: a style is shared as a folder, and must not read
/// or, on save, overwrite files elsewhere.
void checkMapName(const Reader& r, const std::string& where, const std::string& name)
{
  if (name.empty())
  {
    r.fail(where, "the map file name is empty");
  }
  const std::filesystem::path p(name);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory())
  {
    r.fail(where,
      "\"" + name + "\" is an absolute path; map paths must be relative to the style's folder");
  }
  for (const auto& part : p)
  {
    if (part == "..")
    {
      r.fail(
        where, "\"" + name + "\" leaves the style's folder ('..'); map paths must stay inside it");
    }
  }
  if (!p.has_filename() || p.filename() == ".")
  {
    r.fail(where, "\"" + name + "\" does not name a file");
  }
}

/// Reads a map and keeps its RGB: alpha, when present, carries nothing for any map.
Image readMap(const Reader& r,
  const std::string& where,
  const std::filesystem::path& file,
  const std::string& name)
{
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
  {
    r.fail(where, "map file \"" + name + "\" not found (" + file.string() + ")");
  }
  Image image;
  try
  {
    image = readImage(file);
  }
  catch (const Error& e)
  {
    r.fail(where, e.what());
  }
  if (image.channels() < 3)
  {
    r.fail(where,
      "\"" + name + "\" has " + std::to_string(image.channels()) +
        (image.channels() == 1 ? " channel" : " channels") + "; the map needs 3 (RGB) or 4 (RGBA)");
  }
  Image rgb(image.width(), image.height(), 3, 0.0f, image.encoding());
  for (int y = 0; y < image.height(); ++y)
  {
    for (int x = 0; x < image.width(); ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        const float value = image.at(x, y, c);
        if (!std::isfinite(value))
        {
          r.fail(where,
            "\"" + name + "\" has a non-finite value at pixel (" + std::to_string(x) + ", " +
              std::to_string(y) + ")");
        }
        rgb.at(x, y, c) = value;
      }
    }
  }
  return rgb;
}

bool isInteger(PixelEncoding e)
{
  return e == PixelEncoding::UInt8 || e == PixelEncoding::UInt16;
}

/// Integer comb files store encodeSignedUnit(v); float files store v.
void decodeComb(Image& image)
{
  if (isInteger(image.encoding()))
  {
    for (float& value : image.pixels())
    {
      value = decodeSignedUnit(value);
    }
  }
}

Image encodeComb(const Image& decoded)
{
  Image encoded = decoded;
  if (isInteger(decoded.encoding()))
  {
    for (float& value : encoded.pixels())
    {
      value = encodeSignedUnit(value);
    }
  }
  return encoded;
}

/// Builds the document, naming the field of any non-finite number (JSON has no NaN/inf).
class Writer
{
public:
  explicit Writer(const Reader& reader)
    : r_(reader)
  {
  }

  Value num(float f, const std::string& where) const
  {
    if (!std::isfinite(f))
    {
      r_.fail(where, "cannot save a non-finite number");
    }
    return { f };
  }

  Value vec3(const glm::vec3& v, const std::string& where) const
  {
    return Value(json::Array{ num(v.x, where), num(v.y, where), num(v.z, where) });
  }

private:
  const Reader& r_;
};

Value toJson(const Reader& r, const Style& s)
{
  const Writer w(r);
  Value doc;
  doc.set("follicle_style", Value(kStyleVersion));
  doc.set("name", Value(s.name));

  Value maps;
  maps.set("placement", Value(s.placementFile));
  maps.set("colour", Value(s.colourFile));
  maps.set("comb", Value(s.combFile));
  if (s.stiffnessMap.present())
  {
    maps.set("stiffness", Value(s.stiffnessFile));
  }
  if (s.ageingMap.present())
  {
    maps.set("ageing", Value(s.ageingFile));
  }
  if (s.thicknessMap.present())
  {
    maps.set("thickness", Value(s.thicknessFile));
  }
  if (s.curlMap.present())
  {
    maps.set("curl", Value(s.curlFile));
  }
  if (s.clumpMap.present())
  {
    maps.set("clump", Value(s.clumpFile));
  }
  doc.set("maps", std::move(maps));

  const MappingParameters& m = s.mapping;
  Value mapping;
  mapping.set("kind", Value(nameOf(m.kind, kMappingNames)));
  mapping.set("fit_to_surface", Value(m.fitToSurface));
  mapping.set("centre", w.vec3(m.centre, "mapping.centre"));
  mapping.set("axis", w.vec3(m.axis, "mapping.axis"));
  mapping.set("front", w.vec3(m.front, "mapping.front"));
  mapping.set("height_range",
    Value(json::Array{
      w.num(m.heightMin, "mapping.height_range"), w.num(m.heightMax, "mapping.height_range") }));
  const AtlasParameters& at = m.atlas;
  Value atlas;
  atlas.set("file", Value(s.atlasFile));
  atlas.set("max_stretch", w.num(at.maxStretch, "mapping.atlas.max_stretch"));
  atlas.set("max_normal_angle", w.num(at.maxNormalAngle, "mapping.atlas.max_normal_angle"));
  atlas.set("gutter", Value(at.gutter));
  atlas.set("resolution", Value(at.resolution));
  atlas.set("flattening", Value(nameOf(at.flattening, kFlatteningNames)));
  mapping.set("atlas", std::move(atlas));
  doc.set("mapping", std::move(mapping));

  const GrowthParameters& g = s.growth;
  Value growth;
  growth.set("seed", Value(g.seed));
  growth.set("density_mode", Value(nameOf(g.densityMode, kDensityNames)));
  growth.set("max_density", w.num(g.maxDensity, "growth.max_density"));
  growth.set("max_length", w.num(g.maxLength, "growth.max_length"));
  growth.set("max_growth_rate", w.num(g.maxGrowthRate, "growth.max_growth_rate"));
  growth.set("time", w.num(g.time, "growth.time"));
  growth.set("segments", Value(g.segments));
  growth.set("stiffness", w.num(g.stiffness, "growth.stiffness"));
  growth.set("bend_model", Value(nameOf(g.bendModel, kBendModelNames)));
  growth.set("gravity", w.num(g.gravity, "growth.gravity"));
  growth.set("gravity_direction", w.vec3(g.gravityDirection, "growth.gravity_direction"));
  growth.set("direction_jitter", w.num(g.directionJitter, "growth.direction_jitter"));
  growth.set("length_jitter", w.num(g.lengthJitter, "growth.length_jitter"));
  growth.set("colour_jitter", w.num(g.colourJitter, "growth.colour_jitter"));
  growth.set("comb_scale", w.num(g.combScale, "growth.comb_scale"));
  growth.set("max_stiffness", w.num(g.maxStiffness, "growth.max_stiffness"));
  growth.set("ageing_time", w.num(g.ageingTime, "growth.ageing_time"));
  growth.set("max_width", w.num(g.maxWidth, "growth.max_width"));
  growth.set("max_curl_radius", w.num(g.maxCurlRadius, "growth.max_curl_radius"));
  growth.set("max_curl_frequency", w.num(g.maxCurlFrequency, "growth.max_curl_frequency"));
  growth.set("max_frizz", w.num(g.maxFrizz, "growth.max_frizz"));
  growth.set("max_clump_radius", w.num(g.maxClumpRadius, "growth.max_clump_radius"));
  doc.set("growth", std::move(growth));

  Value appearance;
  const AppearanceParameters& a = s.appearance;
  appearance.set("shading",
    Value(std::string(a.shading == ShadingModel::Marschner ? "marschner"
        : a.shading == ShadingModel::KajiyaKay             ? "kajiya-kay"
                                                           : "flat")));
  appearance.set("root_to_tip", w.num(a.rootToTip, "appearance.root_to_tip"));
  appearance.set("colour_source",
    Value(std::string(a.colourSource == FibreColourSource::Melanin ? "melanin" : "map")));
  appearance.set("eumelanin", w.num(a.eumelanin, "appearance.eumelanin"));
  appearance.set("pheomelanin", w.num(a.pheomelanin, "appearance.pheomelanin"));
  appearance.set(
    "longitudinal_roughness", w.num(a.longitudinalRoughness, "appearance.longitudinal_roughness"));
  appearance.set(
    "azimuthal_roughness", w.num(a.azimuthalRoughness, "appearance.azimuthal_roughness"));
  appearance.set("cuticle_tilt", w.num(a.cuticleTilt, "appearance.cuticle_tilt"));
  appearance.set("refractive_index", w.num(a.refractiveIndex, "appearance.refractive_index"));
  appearance.set("shadows", Value(a.shadows));
  doc.set("appearance", std::move(appearance));

  Value exports;
  exports.set("units", Value(nameOf(s.exports.units, kUnitNames)));
  exports.set("up", Value(nameOf(s.exports.up, kUpNames)));
  exports.set("width", w.num(s.exports.width, "export.width"));
  exports.set("tip_share", w.num(s.exports.tipShare, "export.tip_share"));
  doc.set("export", std::move(exports));

  const VolumeParameters& v = s.volume;
  const BoundingVolume& b = v.volume;
  const bool sphere = v.kind == VolumeKind::Explicit && b.radii.x == b.radii.y &&
    b.radii.y == b.radii.z && b.axes == glm::mat3(1.0f);
  Value volume;
  volume.set("kind",
    Value(sphere ? "sphere"
                 : nameOf(v.kind == VolumeKind::None  ? VolumeSpelling::None
                       : v.kind == VolumeKind::Fitted ? VolumeSpelling::Fitted
                                                      : VolumeSpelling::Ellipsoid,
                     kVolumeNames)));
  volume.set("fit_scale", w.num(v.fitScale, "bounding_volume.fit_scale"));
  volume.set("centre", w.vec3(b.centre, "bounding_volume.centre"));
  if (sphere)
  {
    volume.set("radius", w.num(b.radii.x, "bounding_volume.radius"));
  }
  else
  {
    volume.set("radii", w.vec3(b.radii, "bounding_volume.radii"));
    volume.set("axes",
      Value(json::Array{ w.vec3(b.axes[0], "bounding_volume.axes"),
        w.vec3(b.axes[1], "bounding_volume.axes"),
        w.vec3(b.axes[2], "bounding_volume.axes") }));
  }
  doc.set("bounding_volume", std::move(volume));

  const SurfaceCollisionParameters& c = s.collision;
  Value collision;
  collision.set("enabled", Value(c.enabled));
  if (c.offset >= 0.0f)
  {
    collision.set("offset", w.num(c.offset, "surface_collision.offset")); // absent: the default
  }
  collision.set("min_root_angle", w.num(c.minRootAngle, "surface_collision.min_root_angle"));
  doc.set("surface_collision", std::move(collision));

  Value strands{ json::Array{} };
  for (std::size_t i = 0; i < s.singleStrands.size(); ++i)
  {
    const SingleStrand& strand = s.singleStrands[i];
    const std::string where = "single_strands[" + std::to_string(i) + "]";
    Value o;
    o.set("root", w.vec3(strand.root, where + ".root"));
    o.set("direction", w.vec3(strand.direction, where + ".direction"));
    o.set("length", w.num(strand.length, where + ".length"));
    o.set("colour", w.vec3(strand.colour, where + ".colour"));
    strands.push(std::move(o));
  }
  doc.set("single_strands", std::move(strands));

  if (const std::optional<StyleSurface>& surface = s.surface)
  {
    const ParametricParameters& p = surface->parameters;
    Value o;
    o.set("kind", Value(surface->kind));
    if (p.radius)
    {
      o.set("radius", w.num(*p.radius, "surface.radius"));
    }
    if (p.radii)
    {
      o.set("radii", w.vec3(*p.radii, "surface.radii"));
    }
    if (p.height)
    {
      o.set("height", w.num(*p.height, "surface.height"));
    }
    if (p.majorRadius)
    {
      o.set("major_radius", w.num(*p.majorRadius, "surface.major_radius"));
    }
    if (p.minorRadius)
    {
      o.set("minor_radius", w.num(*p.minorRadius, "surface.minor_radius"));
    }
    doc.set("surface", std::move(o));
  }
  return doc;
}

std::string readText(const std::filesystem::path& path)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
  {
    throw Error(path.string() + ": " +
      (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxStyleFileBytes)
  {
    throw Error(path.string() + ": " +
      (ec ? "cannot read the file size: " + ec.message() : "too large for a style file"));
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in)
  {
    throw Error(path.string() + ": cannot read the file");
  }
  return text.str();
}

/// Every map the style has (and its atlas) in a file of its own.
void checkDistinctMapNames(const Reader& r, const Style& style)
{
  std::vector<std::pair<std::string, std::string>> files = { { "maps.placement",
                                                               style.placementFile },
    { "maps.colour", style.colourFile },
    { "maps.comb", style.combFile } };
  if (style.stiffnessMap.present())
  {
    files.emplace_back("maps.stiffness", style.stiffnessFile);
  }
  if (style.ageingMap.present())
  {
    files.emplace_back("maps.ageing", style.ageingFile);
  }
  if (style.thicknessMap.present())
  {
    files.emplace_back("maps.thickness", style.thicknessFile);
  }
  if (style.curlMap.present())
  {
    files.emplace_back("maps.curl", style.curlFile);
  }
  if (style.clumpMap.present())
  {
    files.emplace_back("maps.clump", style.clumpFile);
  }
  for (std::size_t i = 3; i < files.size(); ++i)
  {
    for (std::size_t j = 0; j < i; ++j)
    {
      if (files[i].second == files[j].second)
      {
        r.fail(files[i].first,
          "\"" + files[i].second + "\" is also " + files[j].first +
            "'s file: each map needs a file of its own");
      }
    }
    if (files[i].second == style.atlasFile)
    {
      r.fail(files[i].first, "\"" + files[i].second + "\" is also the atlas's file");
    }
  }
}

/// A thickness map's widths are in object units only through growth.max_width.
void checkThicknessScale(const Reader& r, const Style& style)
{
  if (style.thicknessMap.present() && !(style.growth.maxWidth > 0.0f))
  {
    r.fail("growth.max_width",
      "the style has a thickness map, so max_width (the root width at thickness 1, in object "
      "units) must be positive");
  }
}

void checkMap(const Reader& r, const std::string& where, const Image& image)
{
  if (image.width() <= 0 || image.height() <= 0)
  {
    r.fail(where, "the map is empty");
  }
  if (image.channels() < 3)
  {
    r.fail(
      where, "the map has " + std::to_string(image.channels()) + " channels; it needs 3 (RGB)");
  }
}
/// The style's atlas mesh, or null when the file is absent (the atlas is then made again when
/// grown: the same surface and parameters give the same atlas).
std::shared_ptr<const Atlas> readAtlas(const Reader& r,
  const std::filesystem::path& file,
  const std::string& name,
  const AtlasParameters& parameters)
{
  const std::string where = "mapping.atlas.file";
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
  {
    return nullptr;
  }
  PolygonSoup soup;
  try
  {
    soup = readOff(file);
  }
  catch (const Error& e)
  {
    r.fail(where, e.what());
  }
  if (soup.uvs.empty())
  {
    r.fail(where,
      "\"" + name +
        "\" has no texture coordinates; an atlas is an STOFF mesh (x y z u v a vertex)");
  }
  auto atlas = std::make_shared<Atlas>();
  atlas->parameters = parameters;
  atlas->mesh.positions = std::move(soup.positions);
  atlas->mesh.uvs = std::move(soup.uvs);
  atlas->mesh.faces.reserve(soup.polygons.size());
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    const std::vector<std::uint32_t>& polygon = soup.polygons[f];
    if (polygon.size() != 3)
    {
      r.fail(where,
        "\"" + name + "\": face " + std::to_string(f) + " has " + std::to_string(polygon.size()) +
          " vertices; an atlas has triangles only");
    }
    atlas->mesh.faces.push_back({ polygon[0], polygon[1], polygon[2] });
  }
  try
  {
    validateMesh(atlas->mesh, file.string());
  }
  catch (const Error& e)
  {
    r.fail(where, e.what());
  }
  if (atlas->mesh.faces.empty())
  {
    r.fail(where, "\"" + name + "\" has no faces");
  }
  const std::vector<std::uint32_t> chart = atlasChartOfFace(atlas->mesh);
  atlas->charts = *std::max_element(chart.begin(), chart.end()) + 1;
  return atlas;
}
} // namespace

Style makeEmptyStyle(int resolution)
{
  if (resolution < 1 || resolution > kMaxImageDimension)
  {
    throw Error("style map resolution " + std::to_string(resolution) + " is outside [1, " +
      std::to_string(kMaxImageDimension) + "]");
  }
  Style style;
  style.placement.image = Image(resolution, resolution, 3, 0.0f, PixelEncoding::UInt8);
  style.colour.image = Image(resolution, resolution, 3, 0.0f, PixelEncoding::UInt8);
  for (int y = 0; y < resolution; ++y)
  {
    for (int x = 0; x < resolution; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        style.colour.image.at(x, y, c) = kDefaultColour[c];
      }
    }
  }
  style.comb.image = Image(resolution, resolution, 3, 0.0f, PixelEncoding::UInt8);
  return style;
}

Style loadStyle(const std::filesystem::path& path)
{
  const Reader r(path.string());
  Value doc;
  try
  {
    doc = json::parse(readText(path));
  }
  catch (const json::ParseError& e)
  {
    r.fail("", std::string("invalid JSON at ") + e.what());
  }
  Style style = readParameters(r, doc);

  const std::filesystem::path folder = path.parent_path();
  const Value* maps = r.object(doc, "maps", "");
  const auto mapName = [&](const char* key, std::string& name) -> bool
  {
    if (maps == nullptr)
    {
      return false;
    }
    const auto value = r.string(*maps, key, "maps");
    if (!value)
    {
      return false;
    }
    checkMapName(r, std::string("maps.") + key, *value);
    name = *value;
    return true;
  };

  // The placement map sets the resolution of any map left out.
  int width = kDefaultMapResolution;
  int height = kDefaultMapResolution;
  if (mapName("placement", style.placementFile))
  {
    style.placement.image =
      readMap(r, "maps.placement", folder / style.placementFile, style.placementFile);
    width = style.placement.image.width();
    height = style.placement.image.height();
  }
  else
  {
    style.placement.image = Image(width, height, 3, 0.0f, PixelEncoding::UInt8);
  }
  if (mapName("colour", style.colourFile))
  {
    style.colour.image = readMap(r, "maps.colour", folder / style.colourFile, style.colourFile);
  }
  else
  {
    style.colour.image = Image(width, height, 3, 0.0f, PixelEncoding::UInt8);
    for (std::size_t i = 0; i < style.colour.image.pixels().size(); ++i)
    {
      style.colour.image.pixels()[i] = kDefaultColour[static_cast<int>(i % 3)];
    }
  }
  if (mapName("comb", style.combFile))
  {
    style.comb.image = readMap(r, "maps.comb", folder / style.combFile, style.combFile);
    decodeComb(style.comb.image);
  }
  else
  {
    style.comb.image = Image(width, height, 3, 0.0f, PixelEncoding::UInt8);
  }

  // The optional maps: absent unless named.
  if (mapName("stiffness", style.stiffnessFile))
  {
    style.stiffnessMap.image =
      readMap(r, "maps.stiffness", folder / style.stiffnessFile, style.stiffnessFile);
  }
  if (mapName("ageing", style.ageingFile))
  {
    style.ageingMap.image = readMap(r, "maps.ageing", folder / style.ageingFile, style.ageingFile);
  }
  if (mapName("thickness", style.thicknessFile))
  {
    style.thicknessMap.image =
      readMap(r, "maps.thickness", folder / style.thicknessFile, style.thicknessFile);
  }
  if (mapName("curl", style.curlFile))
  {
    style.curlMap.image = readMap(r, "maps.curl", folder / style.curlFile, style.curlFile);
  }
  if (mapName("clump", style.clumpFile))
  {
    style.clumpMap.image = readMap(r, "maps.clump", folder / style.clumpFile, style.clumpFile);
  }
  checkDistinctMapNames(r, style);
  checkThicknessScale(r, style);

  // The atlas the maps were painted on, beside them.
  if (const Value* mapping = r.object(doc, "mapping", ""))
  {
    if (const Value* atlas = r.object(*mapping, "atlas", "mapping"))
    {
      if (const auto file = r.string(*atlas, "file", "mapping.atlas"))
      {
        checkMapName(r, "mapping.atlas.file", *file);
        style.atlasFile = *file;
      }
    }
  }
  if (style.mapping.kind == MappingKind::Atlas)
  {
    style.atlas = readAtlas(r, folder / style.atlasFile, style.atlasFile, style.mapping.atlas);
  }
  return style;
}

void checkStyleParameters(const Style& style, const std::string& source)
{
  const Reader r(source);
  (void)readParameters(r, toJson(r, style));
}

void saveStyle(const Style& style, const std::filesystem::path& path)
{
  const Reader r(path.string());
  const Value doc = toJson(r, style);
  // Refuse to write what loadStyle would refuse to read: the same checks, on the same document.
  (void)readParameters(r, doc);
  checkMapName(r, "maps.placement", style.placementFile);
  checkMapName(r, "maps.colour", style.colourFile);
  checkMapName(r, "maps.comb", style.combFile);
  checkMapName(r, "mapping.atlas.file", style.atlasFile);
  if (style.stiffnessMap.present())
  {
    checkMapName(r, "maps.stiffness", style.stiffnessFile);
    checkMap(r, "maps.stiffness", style.stiffnessMap.image);
  }
  if (style.ageingMap.present())
  {
    checkMapName(r, "maps.ageing", style.ageingFile);
    checkMap(r, "maps.ageing", style.ageingMap.image);
  }
  if (style.thicknessMap.present())
  {
    checkMapName(r, "maps.thickness", style.thicknessFile);
    checkMap(r, "maps.thickness", style.thicknessMap.image);
  }
  if (style.curlMap.present())
  {
    checkMapName(r, "maps.curl", style.curlFile);
    checkMap(r, "maps.curl", style.curlMap.image);
  }
  if (style.clumpMap.present())
  {
    checkMapName(r, "maps.clump", style.clumpFile);
    checkMap(r, "maps.clump", style.clumpMap.image);
  }
  checkDistinctMapNames(r, style);
  checkThicknessScale(r, style);
  if (style.placementFile == style.colourFile || style.placementFile == style.combFile ||
    style.colourFile == style.combFile)
  {
    r.fail("maps", "the three maps need three different file names");
  }
  if (style.atlasFile == style.placementFile || style.atlasFile == style.colourFile ||
    style.atlasFile == style.combFile)
  {
    r.fail("mapping.atlas.file", "the atlas needs a file name of its own, not a map's");
  }
  checkMap(r, "maps.placement", style.placement.image);
  checkMap(r, "maps.colour", style.colour.image);
  checkMap(r, "maps.comb", style.comb.image);
  std::string text;
  try
  {
    text = json::write(doc);
  }
  catch (const Error& e)
  {
    r.fail("", e.what()); // text that is not UTF-8 (a name, a map's file name)
  }

  // Every file is written to a temporary sibling and flushed first; only when all are on disk
  // are they renamed over their targets, maps first and the JSON last. A failure (or a kill)
  // while writing leaves the previous style untouched; a reader never finds a style naming maps
  // not yet written.
  const std::filesystem::path folder = path.parent_path();
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> written; // temp, target
  const auto discardFrom = [&written](std::size_t first)
  {
    for (std::size_t i = first; i < written.size(); ++i)
    {
      std::error_code ignored;
      std::filesystem::remove(written[i].first, ignored);
    }
  };
  const auto stage = [&](const Image& image, const std::string& name, const char* where)
  {
    const std::filesystem::path file = folder / name;
    std::error_code ec;
    if (file.has_parent_path())
    {
      std::filesystem::create_directories(file.parent_path(), ec);
    }
    const std::filesystem::path temporary = temporarySiblingPath(file);
    try
    {
      writeImageFile(image, temporary, file, image.encoding());
    }
    catch (const Error& e)
    {
      r.fail(where, e.what());
    }
    written.emplace_back(temporary, file);
  };
  try
  {
    stage(style.placement.image, style.placementFile, "maps.placement");
    stage(style.colour.image, style.colourFile, "maps.colour");
    stage(encodeComb(style.comb.image), style.combFile, "maps.comb");
    if (style.stiffnessMap.present())
    {
      stage(style.stiffnessMap.image, style.stiffnessFile, "maps.stiffness");
    }
    if (style.ageingMap.present())
    {
      stage(style.ageingMap.image, style.ageingFile, "maps.ageing");
    }
    if (style.thicknessMap.present())
    {
      stage(style.thicknessMap.image, style.thicknessFile, "maps.thickness");
    }
    if (style.curlMap.present())
    {
      stage(style.curlMap.image, style.curlFile, "maps.curl");
    }
    if (style.clumpMap.present())
    {
      stage(style.clumpMap.image, style.clumpFile, "maps.clump");
    }
    if (style.atlas)
    {
      // The atlas the maps were painted on: without it they would mean nothing on the surface.
      const std::filesystem::path file = folder / style.atlasFile;
      std::error_code ec;
      if (file.has_parent_path())
      {
        std::filesystem::create_directories(file.parent_path(), ec);
      }
      const std::filesystem::path temporary = temporarySiblingPath(file);
      writeTemporaryFile(temporary, offText(style.atlas->mesh), file);
      written.emplace_back(temporary, file);
    }
    const std::filesystem::path temporary = temporarySiblingPath(path);
    writeTemporaryFile(temporary, text, path);
    written.emplace_back(temporary, path);
  }
  catch (...)
  {
    discardFrom(0);
    throw;
  }
  for (std::size_t i = 0; i < written.size(); ++i)
  {
    try
    {
      replaceWithTemporary(written[i].first, written[i].second);
    }
    catch (...)
    {
      discardFrom(i + 1);
      throw;
    }
  }
}
} // namespace hair
