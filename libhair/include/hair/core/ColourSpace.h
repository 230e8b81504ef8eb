#pragma once
/**
 * @file ColourSpace.h
 * @brief sRGB (display, as maps and grooms hold colours) ↔ linear Rec.709 (what renderers and
 * USD's displayColor expect), per channel, clamped to [0, 1].
 */
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace hair
{
/// The sRGB transfer function undone: display values → linear.
inline glm::vec3 linearFromSrgb(const glm::vec3& srgb)
{
  glm::vec3 out;
  for (int c = 0; c < 3; ++c)
  {
    const float v = std::clamp(srgb[c], 0.0f, 1.0f);
    out[c] = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
  }
  return out;
}

/// Linear values → display sRGB.
inline glm::vec3 srgbFromLinear(const glm::vec3& linear)
{
  glm::vec3 out;
  for (int c = 0; c < 3; ++c)
  {
    const float v = std::clamp(linear[c], 0.0f, 1.0f);
    out[c] = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  }
  return out;
}
} // namespace hair
