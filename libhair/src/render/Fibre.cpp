#include "hair/render/Fibre.h"

#include <glm/common.hpp>

#include <algorithm>

namespace hair
{
glm::vec3 rootToTipColour(const glm::vec3& displayColour, float t, float amount)
{
  const float s = std::clamp(t, 0.0f, 1.0f);
  const glm::vec3 root = displayColour * (1.0f - 0.6f * amount);
  const glm::vec3 tip = glm::mix(displayColour, glm::vec3(1.0f), 0.3f * amount);
  return glm::mix(root, tip, s);
}

float strandTaper(float t)
{
  const float s = std::clamp((t - kTaperStart) / (1.0f - kTaperStart), 0.0f, 1.0f);
  return 1.0f - (1.0f - kTipWidth) * s;
}

FibreParameters fibreFor(const AppearanceParameters& appearance,
  const glm::vec3& displayColour,
  float t)
{
  FibreParameters f;
  f.longitudinalRoughness = appearance.longitudinalRoughness;
  f.azimuthalRoughness = appearance.azimuthalRoughness;
  f.cuticleTiltDegrees = appearance.cuticleTilt;
  f.refractiveIndex = appearance.refractiveIndex;
  if (appearance.colourSource == FibreColourSource::Melanin)
  {
    f.absorption = absorptionFromMelanin(appearance.eumelanin, appearance.pheomelanin);
  }
  else
  {
    const glm::vec3 colour = rootToTipColour(displayColour, t, appearance.rootToTip);
    f.absorption = absorptionFromColour(linearFromSrgb(colour), appearance.azimuthalRoughness);
  }
  return f;
}
} // namespace hair
