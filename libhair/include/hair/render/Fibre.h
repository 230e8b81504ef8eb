#pragma once
/**
 * @file Fibre.h
 * @brief What a strand looks like along its length, the same for every renderer: its colour
 * from root to tip, its width (taper) and its fibre parameters from the style's appearance.
 */
#include "hair/render/HairBsdf.h"
#include "hair/style/Style.h"

#include <glm/vec3.hpp>

namespace hair
{
/**
 * The root-to-tip variation of a display colour at normalised arc length @p t (0 root, 1 tip)
 * by @p amount in [0, 1]: the root darkened by 1 − 0.6 amount, the tip lightened towards white
 * by 0.3 amount, blended linearly between (vtk_widgets' shaders do the same).
 */
glm::vec3 rootToTipColour(const glm::vec3& displayColour, float t, float amount);

/// The tip width over the root width.
inline constexpr float kTipWidth = 0.25f;
/// Where the taper starts, as a fraction of the length.
inline constexpr float kTaperStart = 0.6f;

/// Width at normalised arc length @p t over the root width: 1 up to kTaperStart of the length,
/// then linear down to kTipWidth at the tip.
float strandTaper(float t);

/**
 * The fibre of a strand of display colour @p displayColour (sRGB, the colour map's) at arc
 * length @p t under @p appearance: its roughnesses, tilt and index, and its absorption — from
 * the melanin concentrations, or from the root-to-tip coloured map value made linear and
 * converted (absorptionFromColour).
 */
FibreParameters fibreFor(const AppearanceParameters& appearance,
  const glm::vec3& displayColour,
  float t);
} // namespace hair
