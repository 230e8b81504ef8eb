#include "hair/brush/BrushStroke.h"

#include "hair/core/Error.h"
#include "hair/style/StyleMaps.h"

#include <glm/geometric.hpp>

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

namespace hair
{
MapKind paintedMap(BrushKind kind)
{
  switch (kind)
  {
    case BrushKind::Colour:
      return MapKind::Colour;
    case BrushKind::Comb:
    case BrushKind::Smooth:
    case BrushKind::Puff:
      return MapKind::Comb;
    case BrushKind::Curl:
      return MapKind::Curl;
    case BrushKind::Clump:
      return MapKind::Clump;
    case BrushKind::Stiffness:
      return MapKind::Stiffness;
    case BrushKind::Thickness:
      return MapKind::Thickness;
    case BrushKind::Ageing:
      return MapKind::Ageing;
    case BrushKind::Placement:
    case BrushKind::Eraser:
    case BrushKind::Cut:
    case BrushKind::Length:
      break;
  }
  return MapKind::Placement;
}

bool isOptionalMap(MapKind kind)
{
  return std::find(std::begin(kOptionalMaps), std::end(kOptionalMaps), kind) !=
    std::end(kOptionalMaps);
}

const char* mapName(MapKind kind)
{
  switch (kind)
  {
    case MapKind::Placement:
      return "placement";
    case MapKind::Colour:
      return "colour";
    case MapKind::Comb:
      return "comb";
    case MapKind::Curl:
      return "curl";
    case MapKind::Clump:
      return "clump";
    case MapKind::Stiffness:
      return "stiffness";
    case MapKind::Thickness:
      return "thickness";
    case MapKind::Ageing:
      return "ageing";
  }
  return "?";
}

const char* brushName(BrushKind kind)
{
  switch (kind)
  {
    case BrushKind::Placement:
      return "placement";
    case BrushKind::Colour:
      return "colour";
    case BrushKind::Comb:
      return "comb";
    case BrushKind::Eraser:
      return "eraser";
    case BrushKind::Smooth:
      return "smooth";
    case BrushKind::Puff:
      return "puff";
    case BrushKind::Cut:
      return "cut";
    case BrushKind::Length:
      return "length";
    case BrushKind::Curl:
      return "curl";
    case BrushKind::Clump:
      return "clump";
    case BrushKind::Stiffness:
      return "stiffness";
    case BrushKind::Thickness:
      return "thickness";
    case BrushKind::Ageing:
      return "ageing";
  }
  return "?";
}

Image& mapImage(Style& style, MapKind kind)
{
  switch (kind)
  {
    case MapKind::Colour:
      return style.colour.image;
    case MapKind::Comb:
      return style.comb.image;
    case MapKind::Curl:
      return style.curlMap.image;
    case MapKind::Clump:
      return style.clumpMap.image;
    case MapKind::Stiffness:
      return style.stiffnessMap.image;
    case MapKind::Thickness:
      return style.thicknessMap.image;
    case MapKind::Ageing:
      return style.ageingMap.image;
    case MapKind::Placement:
      break;
  }
  return style.placement.image;
}

const Image& mapImage(const Style& style, MapKind kind)
{
  return mapImage(const_cast<Style&>(style), kind);
}

namespace
{
/// A float near @p target / @p share whose product with @p share (in float, as growth computes
/// it) is @p target exactly; none if there is none within a few hundred ulps.
std::optional<float> exactScale(float target, float share)
{
  const float guess = target / share;
  if (share * guess == target)
  {
    return guess;
  }
  float up = guess;
  float down = guess;
  for (int i = 0; i < 512; ++i)
  {
    up = std::nextafter(up, std::numeric_limits<float>::infinity());
    down = std::nextafter(down, 0.0f);
    if (share * up == target)
    {
      return up;
    }
    if (share * down == target)
    {
      return down;
    }
  }
  return std::nullopt;
}

std::string number(float value)
{
  std::ostringstream out;
  out << std::setprecision(4) << value;
  return out.str();
}
} // namespace

NeutralMap neutralMap(const Style& style, MapKind kind, float rootWidth)
{
  NeutralMap out;
  out.growth = style.growth;
  GrowthParameters& g = out.growth;
  const int width = std::max(1, style.placement.width());
  const int height = std::max(1, style.placement.height());
  std::vector<std::string> set;
  switch (kind)
  {
    case MapKind::Curl:
    {
      // 0 everywhere: no helix, no frizz. The scales only need to be there for painting.
      const float length = g.maxLength > 0.0f ? g.maxLength : 1.0f;
      if (!(g.maxCurlRadius > 0.0f))
      {
        g.maxCurlRadius = 0.1f * length;
        set.push_back("max curl radius " + number(g.maxCurlRadius));
      }
      if (!(g.maxCurlFrequency > 0.0f))
      {
        g.maxCurlFrequency = 4.0f / length;
        set.push_back("max curl frequency " + number(g.maxCurlFrequency));
      }
      if (!(g.maxFrizz > 0.0f))
      {
        g.maxFrizz = 0.02f * length;
        set.push_back("max frizz " + number(g.maxFrizz));
      }
      out.image = Image(width, height, 3, 0.0f);
      break;
    }
    case MapKind::Clump:
      // Strength 0 everywhere: every strand free, whatever the size.
      if (!(g.maxClumpRadius > 0.0f))
      {
        g.maxClumpRadius = 0.1f * (g.maxLength > 0.0f ? g.maxLength : 1.0f);
        set.push_back("max clump radius " + number(g.maxClumpRadius));
      }
      out.image = Image(width, height, 3, 0.0f);
      break;
    case MapKind::Stiffness:
    {
      if (!(g.stiffness > 0.0f))
      {
        out.message = "the style's stiffness is 0 (strands never bend): set growth stiffness "
                      "in the Style panel before painting a stiffness map";
        return out;
      }
      // Growth takes max(value, kMinStiffnessShare) × max_stiffness: a k / 255 fill with a
      // max_stiffness whose product with it is the style's stiffness exactly bends nothing
      // differently. Keep max_stiffness where it serves (within 1..255 codes), else about 2×.
      std::optional<float> scale;
      float share = 0.0f;
      const auto tryCode = [&](float maxStiffness)
      {
        const float code =
          std::clamp(std::round(255.0f * g.stiffness / maxStiffness), 1.0f, 255.0f);
        share = code / 255.0f;
        if (share * maxStiffness == g.stiffness)
        {
          scale = maxStiffness;
          return;
        }
        scale = exactScale(g.stiffness, share);
      };
      if (g.maxStiffness >= g.stiffness && g.stiffness / g.maxStiffness >= 1.0f / 255.0f)
      {
        tryCode(g.maxStiffness);
      }
      if (!scale)
      {
        tryCode(2.0f * g.stiffness);
      }
      if (!scale)
      {
        out.message =
          "no stiffness map can keep the style's stiffness " + number(g.stiffness) + " exactly";
        return out;
      }
      if (*scale != g.maxStiffness)
      {
        g.maxStiffness = *scale;
        set.push_back("max stiffness " + number(g.maxStiffness));
      }
      out.image = Image(width, height, 3, share);
      break;
    }
    case MapKind::Thickness:
    {
      const float root = rootWidth > 0.0f && std::isfinite(rootWidth) ? rootWidth : 1e-3f;
      if (!(g.maxWidth >= root))
      {
        g.maxWidth = 2.0f * root;
        set.push_back("max width " + number(g.maxWidth));
      }
      const float r = storableValue(root / g.maxWidth, PixelEncoding::UInt8, false);
      const float tip = storableValue(style.exports.tipShare, PixelEncoding::UInt8, false);
      out.image = Image(width, height, 3, 0.0f);
      for (int y = 0; y < height; ++y)
      {
        for (int x = 0; x < width; ++x)
        {
          out.image.at(x, y, 0) = r;
          out.image.at(x, y, 1) = tip;
        }
      }
      break;
    }
    case MapKind::Ageing:
      out.image = style.colour.image;
      if (out.image.channels() != 3)
      {
        out.image = Image();
        out.message = "the style has no colour map to age from";
        return out;
      }
      break;
    case MapKind::Placement:
    case MapKind::Colour:
    case MapKind::Comb:
      out.message = std::string("the ") + mapName(kind) + " map is always there";
      return out;
  }
  if (!set.empty())
  {
    out.message = "set ";
    for (std::size_t i = 0; i < set.size(); ++i)
    {
      out.message += (i > 0 ? ", " : "") + set[i];
    }
    out.message += " (Style panel)";
  }
  return out;
}

void StrokeRecorder::begin(const Style& style, MapKind map)
{
  const Image& image = mapImage(style, map);
  style_ = &style;
  active_ = true;
  edit_ = MapEdit{};
  edit_.map = map;
  edit_.width = image.width();
  edit_.height = image.height();
  touched_.assign(static_cast<std::size_t>(image.width()) * image.height(), 0);
}

void StrokeRecorder::touch(const BrushFootprint& footprint)
{
  if (!active_)
  {
    return;
  }
  const Image& image = mapImage(*style_, edit_.map);
  for (const TexelWeight& tw : footprint.texels)
  {
    if (tw.texel >= touched_.size() || touched_[tw.texel])
    {
      continue;
    }
    touched_[tw.texel] = 1;
    edit_.texels.push_back(tw.texel);
    const int x = static_cast<int>(tw.texel % static_cast<std::uint32_t>(edit_.width));
    const int y = static_cast<int>(tw.texel / static_cast<std::uint32_t>(edit_.width));
    for (int c = 0; c < 3; ++c)
    {
      edit_.before.push_back(c < image.channels() ? image.at(x, y, c) : 0.0f);
    }
  }
}

MapEdit StrokeRecorder::finish()
{
  active_ = false;
  MapEdit edit = std::move(edit_);
  edit_ = MapEdit{};
  touched_.clear();
  if (!style_ || edit.texels.empty())
  {
    return MapEdit{ edit.map, edit.width, edit.height, {}, {}, {} };
  }
  // Sorted texels make the record independent of the order of the stamps' footprints.
  std::vector<std::size_t> order(edit.texels.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b) { return edit.texels[a] < edit.texels[b]; });
  const Image& image = mapImage(*style_, edit.map);
  MapEdit sorted{ edit.map, edit.width, edit.height, {}, {}, {} };
  for (std::size_t i : order)
  {
    const std::uint32_t texel = edit.texels[i];
    const int x = static_cast<int>(texel % static_cast<std::uint32_t>(edit.width));
    const int y = static_cast<int>(texel / static_cast<std::uint32_t>(edit.width));
    bool changed = false;
    float after[3];
    for (int c = 0; c < 3; ++c)
    {
      after[c] = c < image.channels() ? image.at(x, y, c) : 0.0f;
      changed = changed || after[c] != edit.before[3 * i + c];
    }
    if (!changed)
    {
      continue;
    }
    sorted.texels.push_back(texel);
    sorted.before.insert(sorted.before.end(), &edit.before[3 * i], &edit.before[3 * i] + 3);
    sorted.after.insert(sorted.after.end(), after, after + 3);
  }
  return sorted;
}

float storableValue(float value, PixelEncoding encoding, bool signedVector)
{
  if (encoding == PixelEncoding::Float)
  {
    return value;
  }
  const float levels = encoding == PixelEncoding::UInt8 ? 255.0f : 65535.0f;
  // Exactly what writing the file and reading it back gives (ImageIO reads code k as
  // k / levels; comb maps store encodeSignedUnit(v)).
  if (signedVector)
  {
    const float code = std::round(encodeSignedUnit(value) * levels);
    return decodeSignedUnit(code / levels);
  }
  const float code = std::round(std::clamp(value, 0.0f, 1.0f) * levels);
  return code / levels;
}

namespace
{
glm::vec3 texelVector(const Image& image, int x, int y)
{
  return { image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2) };
}

/// @p v's part in the plane of unit normal @p n (all of it when @p n is zero).
glm::vec3 tangential(const glm::vec3& v, const glm::vec3& n)
{
  return v - glm::dot(v, n) * n;
}

/// Writes channels [@p first, @p first + @p count) of @p next into texel (x, y) as the file
/// stores them; true when a value changed. A value the arithmetic left exactly as it was is not
/// re-quantised (an 8-bit comb cannot store 0 itself: puffing bare skin must not move it).
bool store(Image& image,
  int x,
  int y,
  const glm::vec3& next,
  int first,
  int count,
  bool signedVector)
{
  bool any = false;
  for (int c = first; c < first + count; ++c)
  {
    float& value = image.at(x, y, c);
    if (next[c] == value)
    {
      continue;
    }
    const float stored = storableValue(next[c], image.encoding(), signedVector);
    if (stored != value)
    {
      value = stored;
      any = true;
    }
  }
  return any;
}

/// The smooth, puff, cut and length brushes: each texel's new value depends on the texel (and,
/// for smooth, on the footprint's mean), not on a target value.
std::vector<TexelRect> applyShapingStamp(Image& image,
  const BrushSettings& settings,
  const BrushFootprint& footprint)
{
  const float strength = std::clamp(settings.strength, 0.0f, 1.0f);
  const int width = image.width();
  const auto at = [width](const TexelWeight& tw)
  {
    return std::pair<int, int>(static_cast<int>(tw.texel % static_cast<std::uint32_t>(width)),
      static_cast<int>(tw.texel / static_cast<std::uint32_t>(width)));
  };
  glm::vec3 mean(0.0f);
  if (settings.kind == BrushKind::Smooth)
  {
    // The falloff-weighted mean, in double so that the order of the texels barely matters; a
    // footprint of equal vectors has nothing to smooth (and is left bit for bit).
    glm::dvec3 sum(0.0);
    double weights = 0.0;
    bool uniform = true;
    std::optional<glm::vec3> first;
    for (const TexelWeight& tw : footprint.texels)
    {
      const auto [x, y] = at(tw);
      if (y >= image.height())
      {
        continue;
      }
      const glm::vec3 c = texelVector(image, x, y);
      uniform = uniform && (!first || *first == c);
      first = first ? first : c;
      sum += static_cast<double>(tw.weight) * glm::dvec3(c);
      weights += tw.weight;
    }
    if (uniform || !(weights > 0.0))
    {
      return {};
    }
    mean = glm::vec3(sum / weights);
  }
  const float factor = std::clamp(settings.lengthFactor, 0.5f, 2.0f);
  const float cutTo = std::clamp(settings.cutLength, 0.0f, 1.0f);
  std::vector<std::uint32_t> changed;
  changed.reserve(footprint.texels.size());
  for (const TexelWeight& tw : footprint.texels)
  {
    const auto [x, y] = at(tw);
    if (y >= image.height())
    {
      continue;
    }
    const float w = strength * tw.weight;
    const glm::vec3 c = texelVector(image, x, y);
    const float normalLength = glm::length(tw.normal);
    const glm::vec3 n = normalLength > 0.0f ? tw.normal / normalLength : glm::vec3(0.0f);
    glm::vec3 next = c;
    bool any = false;
    switch (settings.kind)
    {
      case BrushKind::Smooth:
        next = c + w * (tangential(mean, n) - tangential(c, n));
        any = store(image, x, y, next, 0, 3, true);
        break;
      case BrushKind::Puff:
      {
        const float up = glm::dot(c, n);
        next = c - w * tangential(c, n) - (up < 0.0f ? w * up * n : glm::vec3(0.0f));
        any = store(image, x, y, next, 0, 3, true);
        break;
      }
      case BrushKind::Cut:
        next[1] = c[1] + w * (std::min(c[1], cutTo) - c[1]);
        any = store(image, x, y, next, 1, 1, false);
        break;
      case BrushKind::Length:
        next[1] = std::clamp(c[1] * (1.0f + w * (factor - 1.0f)), 0.0f, 1.0f);
        any = store(image, x, y, next, 1, 1, false);
        break;
      case BrushKind::Placement:
      case BrushKind::Colour:
      case BrushKind::Comb:
      case BrushKind::Eraser:
      case BrushKind::Curl:
      case BrushKind::Clump:
      case BrushKind::Stiffness:
      case BrushKind::Thickness:
      case BrushKind::Ageing:
        break;
    }
    if (any)
    {
      changed.push_back(tw.texel);
    }
  }
  return rectsOfTexels(changed, width);
}
} // namespace

std::vector<TexelRect> applyStamp(Style& style,
  const BrushSettings& settings,
  const BrushFootprint& footprint,
  const glm::vec3& combDirection,
  float cursorSpeed)
{
  Image& image = mapImage(style, paintedMap(settings.kind));
  if (image.channels() < 3 || footprint.empty())
  {
    return {};
  }
  switch (settings.kind)
  {
    case BrushKind::Smooth:
    case BrushKind::Puff:
    case BrushKind::Cut:
    case BrushKind::Length:
      return applyShapingStamp(image, settings, footprint);
    case BrushKind::Placement:
    case BrushKind::Colour:
    case BrushKind::Comb:
    case BrushKind::Eraser:
    case BrushKind::Curl:
    case BrushKind::Clump:
    case BrushKind::Stiffness:
    case BrushKind::Thickness:
    case BrushKind::Ageing:
      break;
  }
  const float strength = std::clamp(settings.strength, 0.0f, 1.0f);
  glm::vec3 target(0.0f);
  switch (settings.kind)
  {
    case BrushKind::Placement:
      target = glm::clamp(glm::vec3(settings.density, settings.length, settings.growthRate),
        glm::vec3(0.0f),
        glm::vec3(1.0f));
      break;
    case BrushKind::Eraser:
      break;
    case BrushKind::Colour:
      target = glm::clamp(settings.colour, glm::vec3(0.0f), glm::vec3(1.0f));
      break;
    case BrushKind::Curl:
      target = glm::vec3(settings.curlRadius, settings.curlFrequency, settings.frizz);
      break;
    case BrushKind::Clump:
      target = glm::vec3(settings.clumpStrength, settings.clumpSize, 0.0f);
      break;
    case BrushKind::Stiffness:
      target = glm::vec3(settings.stiffness);
      break;
    case BrushKind::Thickness:
      target = glm::vec3(settings.rootWidth, settings.tipShare, 0.0f);
      break;
    case BrushKind::Ageing:
      target = settings.ageingColour;
      break;
    case BrushKind::Comb:
    {
      const float length = glm::length(combDirection);
      if (!(length > 1e-12f) || !std::isfinite(length))
      {
        return {}; // no motion yet: nothing to comb towards
      }
      const float reference = std::max(settings.combReferenceSpeed, 1e-6f);
      const float speed = std::isfinite(cursorSpeed) ? std::max(cursorSpeed, 0.0f) : 0.0f;
      const float amount =
        std::min(1.0f, std::max(settings.combStrength, 0.0f) * speed / reference);
      target = combDirection / length * amount;
      break;
    }
    case BrushKind::Smooth:
    case BrushKind::Puff:
    case BrushKind::Cut:
    case BrushKind::Length:
      break;
  }
  target = settings.kind == BrushKind::Comb ? target
                                            : glm::clamp(target, glm::vec3(0.0f), glm::vec3(1.0f));
  const bool signedVector = settings.kind == BrushKind::Comb;
  std::vector<std::uint32_t> changed;
  changed.reserve(footprint.texels.size());
  const int width = image.width();
  for (const TexelWeight& tw : footprint.texels)
  {
    const int x = static_cast<int>(tw.texel % static_cast<std::uint32_t>(width));
    const int y = static_cast<int>(tw.texel / static_cast<std::uint32_t>(width));
    if (y >= image.height())
    {
      continue;
    }
    const float w = strength * tw.weight;
    bool any = false;
    glm::vec3 next(0.0f);
    if (settings.kind == BrushKind::Comb)
    {
      // The comb adds: the stroke's speed sets how much a stamp adds towards its direction, so
      // a slower stroke combs on more gently and never takes combing away. At most length 1.
      const glm::vec3 value(image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2));
      next = value + w * target;
      const float length = glm::length(next);
      if (length > 1.0f)
      {
        next /= length;
      }
    }
    // The eraser moves density only; length and growth rate stay for the next placement.
    const int channels = settings.kind == BrushKind::Eraser ? 1 : 3;
    for (int c = 0; c < channels; ++c)
    {
      float& value = image.at(x, y, c);
      // Stored as the file will store it, so that saving and loading changes nothing.
      const float stored =
        storableValue(settings.kind == BrushKind::Comb ? next[c] : value + w * (target[c] - value),
          image.encoding(),
          signedVector);
      if (stored != value)
      {
        value = stored;
        any = true;
      }
    }
    if (any)
    {
      changed.push_back(tw.texel);
    }
  }
  return rectsOfTexels(changed, width);
}

std::vector<TexelRect> applyEdit(Style& style, const MapEdit& edit, bool undo)
{
  Image& image = mapImage(style, edit.map);
  if (image.width() != edit.width || image.height() != edit.height)
  {
    throw Error("undo: the map is " + std::to_string(image.width()) + " x " +
      std::to_string(image.height()) + " texels, the edit was made on " +
      std::to_string(edit.width) + " x " + std::to_string(edit.height));
  }
  const std::vector<float>& values = undo ? edit.before : edit.after;
  for (std::size_t i = 0; i < edit.texels.size(); ++i)
  {
    const int x = static_cast<int>(edit.texels[i] % static_cast<std::uint32_t>(edit.width));
    const int y = static_cast<int>(edit.texels[i] / static_cast<std::uint32_t>(edit.width));
    for (int c = 0; c < std::min(3, image.channels()); ++c)
    {
      image.at(x, y, c) = values[3 * i + c];
    }
  }
  return rectsOfTexels(edit.texels, edit.width);
}

std::vector<std::size_t> tilesForMapRects(const HairGrower& grower,
  const Style& style,
  MapKind map,
  const std::vector<TexelRect>& rects)
{
  const Image& image = mapImage(style, map);
  std::vector<std::size_t> tiles;
  for (const TexelRect& rect : rects)
  {
    const TexelRect placement = map == MapKind::Placement
      ? rect
      : grower.placementRectForMapRect(rect, image.width(), image.height());
    const std::vector<std::size_t> covering = grower.tilesCovering(placement);
    tiles.insert(tiles.end(), covering.begin(), covering.end());
  }
  std::sort(tiles.begin(), tiles.end());
  tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
  return tiles;
}
} // namespace hair
