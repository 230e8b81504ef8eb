#include "hair/render/Camera.h"

#include "hair/core/Error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hair
{
ViewDirection viewDirection(const std::string& name)
{
  if (name == "front")
  {
    return { { -1, 0, 0 }, { 0, 1, 0 } };
  }
  if (name == "back")
  {
    return { { 1, 0, 0 }, { 0, 1, 0 } };
  }
  if (name == "left")
  {
    return { { 0, 0, 1 }, { 0, 1, 0 } };
  }
  if (name == "right")
  {
    return { { 0, 0, -1 }, { 0, 1, 0 } };
  }
  if (name == "top")
  {
    return { { 0, 1, 0 }, { -1, 0, 0 } };
  }
  if (name == "oblique")
  {
    // From the front (−X) and 35° above: a ring or a tube shows its opening.
    const float c = std::cos(kObliqueElevationDegrees * std::numbers::pi_v<float> / 180.0f);
    const float s = std::sin(kObliqueElevationDegrees * std::numbers::pi_v<float> / 180.0f);
    return { { -c, s, 0 }, { s, c, 0 } };
  }
  throw Error("unknown view '" + name + "' (expected front, back, left, right, top or oblique)");
}

PinholeCamera frameBox(const glm::vec3& boxMin,
  const glm::vec3& boxMax,
  const ViewDirection& view,
  double zoom,
  int width,
  int height)
{
  const bool empty = boxMin.x > boxMax.x || boxMin.y > boxMax.y || boxMin.z > boxMax.z;
  const glm::dvec3 low = empty ? glm::dvec3(-1.0) : glm::dvec3(boxMin);
  const glm::dvec3 high = empty ? glm::dvec3(1.0) : glm::dvec3(boxMax);
  const glm::dvec3 centre = 0.5 * (low + high);
  const glm::dvec3 extent = high - low;
  double radius = glm::dot(extent, extent);
  radius = radius == 0.0 ? 1.0 : radius;
  radius = 0.5 * std::sqrt(radius);
  // VTK's vertical angle, narrowed to the horizontal one's worth for a portrait image.
  double angle = 30.0 * std::numbers::pi / 180.0;
  const double aspect = static_cast<double>(width) / static_cast<double>(std::max(height, 1));
  if (aspect < 1.0)
  {
    angle = 2.0 * std::atan(std::tan(0.5 * angle) * aspect);
  }
  const double distance = radius / std::sin(0.5 * angle);
  PinholeCamera camera;
  camera.focalPoint = glm::vec3(centre);
  camera.position = glm::vec3(centre + distance * glm::dvec3(view.towardsCamera));
  camera.up = view.up;
  camera.viewAngleDegrees = static_cast<float>(30.0 / (zoom > 0.0 ? zoom : 1.0));
  return camera;
}
} // namespace hair
