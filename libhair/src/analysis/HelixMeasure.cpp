#include "hair/analysis/HelixMeasure.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace hair
{
namespace
{
float median(std::vector<float>& v)
{
  const auto middle = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}
} // namespace

std::optional<HelixMeasure> measureHelix(std::span<const glm::vec3> nodes)
{
  if (nodes.size() < 5)
  {
    return std::nullopt;
  }
  const double minTurn = 10.0 * 3.14159265358979323846 / 180.0;
  const double maxTurn = 170.0 * 3.14159265358979323846 / 180.0;
  std::vector<float> radii;
  std::vector<float> pitches;
  std::size_t windows = 0;
  for (std::size_t k = 0; k + 3 < nodes.size(); ++k)
  {
    ++windows;
    const glm::dvec3 x0(nodes[k]);
    const glm::dvec3 x1(nodes[k + 1]);
    const glm::dvec3 x2(nodes[k + 2]);
    const glm::dvec3 x3(nodes[k + 3]);
    const glm::dvec3 d0 = x2 - 2.0 * x1 + x0;
    const glm::dvec3 d1 = x3 - 2.0 * x2 + x1;
    const double l0 = glm::length(d0);
    const double l1 = glm::length(d1);
    if (!(l0 > 0.0) || !(l1 > 0.0))
    {
      continue;
    }
    const glm::dvec3 axis = glm::cross(d0, d1);
    const double turn = std::atan2(glm::length(axis), glm::dot(d0, d1));
    if (!(turn >= minTurn && turn <= maxTurn))
    {
      continue;
    }
    const double rise = std::abs(glm::dot(x2 - x1, glm::normalize(axis)));
    radii.push_back(static_cast<float>(0.5 * (l0 + l1) / (2.0 * (1.0 - std::cos(turn)))));
    pitches.push_back(static_cast<float>(rise * 2.0 * 3.14159265358979323846 / turn));
  }
  if (radii.size() < 2 || 2 * radii.size() < windows)
  {
    return std::nullopt;
  }
  return HelixMeasure{ median(radii), median(pitches) };
}
} // namespace hair
