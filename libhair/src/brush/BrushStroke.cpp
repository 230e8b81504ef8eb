#include "hair/brush/BrushStroke.h"

#include "hair/core/Error.h"
#include "hair/style/StyleMaps.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace hair
{
MapKind paintedMap(BrushKind kind)
{
  switch (kind)
  {
    case BrushKind::Colour:
      return MapKind::Colour;
    case BrushKind::Comb:
      return MapKind::Comb;
    case BrushKind::Placement:
    case BrushKind::Eraser:
      break;
  }
  return MapKind::Placement;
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
    case MapKind::Placement:
      break;
  }
  return style.placement.image;
}

const Image& mapImage(const Style& style, MapKind kind)
{
  return mapImage(const_cast<Style&>(style), kind);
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
  }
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
