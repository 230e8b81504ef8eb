// The ellipsoidal collision volume: level set, normal, push-out, and the CGAL fit.
#include "hair/core/Error.h"
#include "hair/surface/BoundingVolume.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace
{
// A rotated, off-centre ellipsoid, so that no test passes by the axes being the identity.
hair::BoundingVolume tiltedVolume()
{
  hair::BoundingVolume v;
  v.centre = glm::vec3(1.0f, -2.0f, 0.5f);
  v.axes = glm::mat3(glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3))));
  v.radii = glm::vec3(3.0f, 5.0f, 2.0f);
  return v;
}

std::vector<glm::vec3> randomPointsInBox(std::size_t n, float half, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(-half, half);
  std::vector<glm::vec3> points(n);
  for (auto& p : points)
  {
    p = glm::vec3(d(rng), d(rng), d(rng));
  }
  return points;
}
} // namespace

TEST(BoundingVolume, LevelIsOneOnTheSurfaceAndBelowInside)
{
  const hair::BoundingVolume v = tiltedVolume();
  EXPECT_FLOAT_EQ(v.level(v.centre), 0.0f);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(v.level(v.centre + v.radii[i] * v.axes[i]), 1.0f, 1e-5f);
    EXPECT_NEAR(v.level(v.centre - 0.5f * v.radii[i] * v.axes[i]), 0.25f, 1e-5f);
  }
  const hair::BoundingVolume s = hair::BoundingVolume::sphere(glm::vec3(1, 2, 3), 2.0f);
  EXPECT_NEAR(s.level(glm::vec3(1, 2, 5)), 1.0f, 1e-6f);
  EXPECT_NEAR(s.level(glm::vec3(1, 6, 3)), 4.0f, 1e-6f);
}

TEST(BoundingVolume, NormalIsTheNumericalGradientDirection)
{
  const hair::BoundingVolume v = tiltedVolume();
  const float h = 1e-3f;
  for (const glm::vec3& p : randomPointsInBox(200, 6.0f, 7))
  {
    const glm::vec3 offset = p - v.centre;
    if (glm::length(offset) < 0.5f)
    {
      continue;
    }
    glm::vec3 g;
    for (int k = 0; k < 3; ++k)
    {
      glm::vec3 e(0.0f);
      e[k] = h;
      g[k] = (v.level(p + e) - v.level(p - e)) / (2.0f * h);
    }
    const glm::vec3 n = v.normal(p);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(n, glm::normalize(g)), 0.9999f);
  }
}

TEST(BoundingVolume, PushOutLandsExactlyOnTheTargetLevelAlongTheNormal)
{
  const hair::BoundingVolume v = tiltedVolume();
  int pushed = 0;
  for (const glm::vec3& p : randomPointsInBox(500, 4.0f, 11))
  {
    for (const float target : { 1.0f, 1.21f, 0.64f })
    {
      const glm::vec3 q = v.pushOut(p, target);
      if (v.level(p) >= target)
      {
        EXPECT_EQ(q, p); // no-op at or above the target
        continue;
      }
      ++pushed;
      EXPECT_NEAR(v.level(q), target, 1e-5f * target);
      // The move is along the normal at p, outward.
      const glm::vec3 move = q - p;
      if (glm::length(move) > 1e-4f)
      {
        EXPECT_GT(glm::dot(glm::normalize(move), v.normal(p)), 0.99999f);
      }
    }
  }
  EXPECT_GT(pushed, 200);
  // From the centre, out along the shortest axis.
  const glm::vec3 q = v.pushOut(v.centre, 1.0f);
  EXPECT_NEAR(v.level(q), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(q - v.centre), 2.0f, 1e-5f);
}

TEST(BoundingVolume, FitContainsEveryPointAndScaleShrinksIt)
{
  std::vector<glm::vec3> points = randomPointsInBox(2000, 3.0f, 3);
  for (auto& p : points)
  {
    p = glm::vec3(2.0f, 1.0f, 0.5f) * p + glm::vec3(10.0f, -4.0f, 2.0f);
  }
  const hair::BoundingVolume fit = hair::fitBoundingEllipsoid(points);
  float worst = 0.0f;
  for (const auto& p : points)
  {
    worst = std::max(worst, fit.level(p));
  }
  EXPECT_LE(worst, 1.0f);
  // Minimal: some points touch the surface (the box's corners), within CGAL's eps.
  EXPECT_GT(worst, 0.95f);
  EXPECT_NEAR(glm::determinant(fit.axes), 1.0f, 1e-4f);
  // Containment alone is easy (a huge ellipsoid): the volume must be close to the minimum,
  // which for a box is its half-extents (here 6, 3, 1.5) times √3 and for a sample of it
  // less; eps = 0.01 allows 1 % more.
  const double boxMinimum = std::pow(std::sqrt(3.0), 3.0) * 6.0 * 3.0 * 1.5;
  const double fitted = double(fit.radii.x) * fit.radii.y * fit.radii.z;
  EXPECT_LT(fitted, 1.011 * boxMinimum);
  EXPECT_GT(fitted, 0.6 * boxMinimum); // 2000 samples reach the corners only roughly

  const hair::BoundingVolume small = hair::fitBoundingEllipsoid(points, 0.8f);
  EXPECT_NEAR(small.radii.x, 0.8f * fit.radii.x, 1e-4f * fit.radii.x);
  EXPECT_NEAR(small.radii.z, 0.8f * fit.radii.z, 1e-4f * fit.radii.z);
}

TEST(BoundingVolume, FitRecoversTheAxesOfARotatedEllipsoid)
{
  // Points on an ellipsoid with radii 1, 2, 3, rotated: the minimal enclosing ellipsoid is that
  // ellipsoid, so every axis direction must carry its own radius (CGAL 5.5.1 mixes them up).
  const glm::mat3 rotation(
    glm::rotate(glm::mat4(1.0f), 0.9f, glm::normalize(glm::vec3(0.3f, -1.0f, 0.6f))));
  const glm::vec3 radii(1.0f, 2.0f, 3.0f);
  const glm::vec3 centre(0.5f, 7.0f, -1.0f);
  std::mt19937 rng(5);
  std::normal_distribution<float> gauss;
  std::vector<glm::vec3> points;
  for (int i = 0; i < 3000; ++i)
  {
    const glm::vec3 unit = glm::normalize(glm::vec3(gauss(rng), gauss(rng), gauss(rng)));
    points.push_back(centre + rotation * (radii * unit));
  }
  const hair::BoundingVolume fit = hair::fitBoundingEllipsoid(points);
  EXPECT_LT(glm::length(fit.centre - centre), 0.05f);
  for (int i = 0; i < 3; ++i)
  {
    // Find the fitted axis along the true axis i; its radius must be radii[i].
    int match = 0;
    float best = 0.0f;
    for (int k = 0; k < 3; ++k)
    {
      const float c = std::abs(glm::dot(fit.axes[k], rotation[i]));
      if (c > best)
      {
        best = c;
        match = k;
      }
    }
    EXPECT_GT(best, 0.99f) << "axis " << i;
    EXPECT_NEAR(fit.radii[match], radii[i], 0.03f * radii[i]) << "axis " << i;
  }
  for (const auto& p : points)
  {
    EXPECT_LE(fit.level(p), 1.0f);
  }
}

TEST(BoundingVolume, FitRefusesTooFewOrFlatPoints)
{
  const std::vector<glm::vec3> three = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  EXPECT_THROW(hair::fitBoundingEllipsoid(three), hair::Error);
  std::vector<glm::vec3> flat = randomPointsInBox(100, 1.0f, 9);
  for (auto& p : flat)
  {
    p.z = 2.0f;
  }
  EXPECT_THROW(hair::fitBoundingEllipsoid(flat), hair::Error);
  EXPECT_THROW(hair::fitBoundingEllipsoid(randomPointsInBox(100, 1.0f, 9), 0.0f), hair::Error);
}
