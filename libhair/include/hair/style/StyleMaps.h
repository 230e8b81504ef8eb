#pragma once
/**
 * @file StyleMaps.h
 * @brief The three typed texture maps of a style, each an Image of its own resolution.
 */
#include "hair/style/Image.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace hair
{
/// floor() for floats in int range, without the libm call that SSE2 code makes of std::floor.
inline int floorToInt(float x)
{
  const int i = static_cast<int>(x);
  return i - (x < static_cast<float>(i) ? 1 : 0);
}

/// Nearest texel index of texture coordinate @p t in [0, 1) over @p size texels, clamped.
inline int texelIndex(float t, int size)
{
  return std::clamp(floorToInt(t * static_cast<float>(size)), 0, size - 1);
}

/**
 * @class PlacementMap
 * @brief R = density, G = length, B = growth rate, each in [0, 1] (scaled by the style).
 */
struct PlacementMap
{
  Image image;

  float density(int x, int y) const { return image.at(x, y, 0); }
  float length(int x, int y) const { return image.at(x, y, 1); }
  float growthRate(int x, int y) const { return image.at(x, y, 2); }
  int width() const { return image.width(); }
  int height() const { return image.height(); }
};

/**
 * @class Vector3Map
 * @brief Three channels per texel read as a vector, sampled at the nearest texel: the shape
 * shared by the colour and comb maps.
 */
struct Vector3Map
{
  Image image;

  glm::vec3 at(int x, int y) const
  {
    return { image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2) };
  }
  glm::vec3 sample(float u, float v) const
  {
    return at(texelIndex(u, image.width()), texelIndex(v, image.height()));
  }
};

/**
 * @class ColourMap
 * @brief Display RGB (sRGB, as painted) in [0, 1] per texel: every strand of a texel takes it.
 */
struct ColourMap : Vector3Map
{
  glm::vec3 colour(int x, int y) const { return at(x, y); }
};

/**
 * @class OptionalMap
 * @brief A map a style may leave out (stiffness, thickness, ageing, curl): empty when absent. RGB,
 * sampled at the nearest texel like the others, at its own resolution.
 */
struct OptionalMap
{
  Image image;

  bool present() const { return !image.empty(); }
  float sample(float u, float v, int channel) const
  {
    return image.at(texelIndex(u, image.width()), texelIndex(v, image.height()), channel);
  }
  glm::vec3 sampleRgb(float u, float v) const
  {
    const int x = texelIndex(u, image.width());
    const int y = texelIndex(v, image.height());
    return { image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2) };
  }
};

/// A signed unit value @p v stored in an 8/16-bit map (the normal-map encoding): c = (v + 1) / 2,
/// v clamped to [-1, 1] first. Comb files store this; float files store v itself.
inline float encodeSignedUnit(float v)
{
  return (std::clamp(v, -1.0f, 1.0f) + 1.0f) * 0.5f;
}

/// The inverse of encodeSignedUnit: v = 2c - 1.
inline float decodeSignedUnit(float c)
{
  return 2.0f * c - 1.0f;
}

/**
 * @class CombMap
 * @brief A signed 3-vector per texel (object-space X, Y, Z) added to the initial direction.
 *
 * Held decoded: 8/16-bit files use the normal-map encoding (encodeSignedUnit), float files raw
 * values.
 */
struct CombMap : Vector3Map
{
  glm::vec3 vector(int x, int y) const { return at(x, y); }
};
} // namespace hair
