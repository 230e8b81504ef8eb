// Physics invariants of the discrete cantilever model (pbrt-style: properties, not snapshots).
#include "hair/growth/Cantilever.h"
#include "hair/surface/BoundingVolume.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using hair::CantileverParameters;
using hair::StrandSeed;

std::vector<glm::vec3> grow(const StrandSeed& seed, const CantileverParameters& p)
{
  std::vector<glm::vec3> nodes(static_cast<std::size_t>(p.segments) + 1);
  hair::growCantileverStrands({ &seed, 1 }, p, nodes.data());
  return nodes;
}

TEST(Cantilever, SegmentsAreEquidistant)
{
  CantileverParameters p;
  p.segments = 15;
  p.gravity = 3.0f;
  p.stiffness = 1.0f;
  for (const glm::vec3 dir :
    { glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0.3f, -0.9f, 0.3f) })
  {
    for (const float length : { 0.2f, 1.0f, 3.0f })
    {
      const auto nodes = grow({ glm::vec3(1, 2, 3), glm::normalize(dir), length }, p);
      for (std::size_t i = 1; i < nodes.size(); ++i)
      {
        EXPECT_NEAR(glm::length(nodes[i] - nodes[i - 1]), length / 15.0f, 1e-5f * length);
      }
    }
  }
}

TEST(Cantilever, SegmentsStayEquidistantAtTheMostSegmentsAStyleAllows)
{
  // Bends are 2D rotations of (cos, sin) of the angle to gravity, never renormalised: the
  // rounding of 510 of them (two per segment) must not stretch or shrink the segments.
  CantileverParameters p;
  p.segments = 255;
  p.gravity = 30.0f;
  p.stiffness = 1.0f;
  for (const glm::vec3 dir :
    { glm::vec3(1, 0, 0), glm::vec3(0.3f, 0.9f, 0.3f), glm::vec3(0, 1, 0) })
  {
    const float length = 2.0f;
    const auto nodes = grow({ glm::vec3(0), glm::normalize(dir), length }, p);
    const float step = length / static_cast<float>(p.segments);
    for (std::size_t i = 1; i < nodes.size(); ++i)
    {
      ASSERT_NEAR(glm::length(nodes[i] - nodes[i - 1]), step, 2e-4f * step) << "segment " << i;
    }
  }
}

TEST(Cantilever, ZeroGravityGivesStraightStrandAlongInitialDirection)
{
  CantileverParameters p;
  p.gravity = 0.0f;
  const glm::vec3 dir = glm::normalize(glm::vec3(1, 2, -0.5f));
  const auto nodes = grow({ glm::vec3(0), dir, 2.0f }, p);
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    const glm::vec3 expected = dir * (2.0f * static_cast<float>(i) / 15.0f);
    EXPECT_NEAR(glm::length(nodes[i] - expected), 0.0f, 1e-5f);
  }
}

TEST(Cantilever, SmallLoadTipDeflectionMatchesAnalyticBeam)
{
  // Horizontal beam under uniform load w: tip deflection w L^4 / (8 EI).
  CantileverParameters p;
  p.segments = 15;
  p.stiffness = 1.0f;
  p.gravity = 0.004f;
  const float length = 1.5f;
  const auto nodes = grow({ glm::vec3(0), glm::vec3(1, 0, 0), length }, p);
  const float analytic = p.gravity * std::pow(length, 4.0f) / (8.0f * p.stiffness);
  const float deflection = -nodes.back().y;
  EXPECT_GT(deflection, 0.0f);
  EXPECT_NEAR(deflection, analytic, 0.05f * analytic);
}

TEST(Cantilever, LongerStrandsDeflectMore)
{
  CantileverParameters p;
  p.gravity = 0.5f;
  float previousAngle = -1.0f;
  for (const float length : { 0.25f, 0.5f, 1.0f, 2.0f })
  {
    const auto nodes = grow({ glm::vec3(0), glm::vec3(1, 0, 0), length }, p);
    const glm::vec3 tip = glm::normalize(nodes.back() - nodes[nodes.size() - 2]);
    const float angle = std::acos(std::clamp(glm::dot(tip, glm::vec3(1, 0, 0)), -1.0f, 1.0f));
    EXPECT_GT(angle, previousAngle) << "length " << length;
    previousAngle = angle;
  }
}

TEST(Cantilever, ShortStrandIsNotATruncatedLongStrand)
{
  // Same segment length: node 15 of both lies at arc length 1. A truncated long strand would put
  // them at the same place; the long strand carries more weight beyond, so it has bent more.
  CantileverParameters p;
  p.gravity = 0.5f;
  p.segments = 15;
  const auto shortStrand = grow({ glm::vec3(0), glm::vec3(1, 0, 0), 1.0f }, p);
  p.segments = 30;
  const auto longStrand = grow({ glm::vec3(0), glm::vec3(1, 0, 0), 2.0f }, p);
  EXPECT_LT(longStrand[15].y, shortStrand[15].y - 0.05f);
}

TEST(Cantilever, HeavyStrandHangsTowardsGravityWithoutOvershoot)
{
  CantileverParameters p;
  p.gravity = 200.0f;
  const auto nodes = grow({ glm::vec3(0), glm::vec3(1, 0, 0), 1.0f }, p);
  float previous = -2.0f;
  for (std::size_t i = 1; i < nodes.size(); ++i)
  {
    const glm::vec3 d = glm::normalize(nodes[i] - nodes[i - 1]);
    const float alongGravity = -d.y;
    EXPECT_GE(alongGravity, previous - 1e-6f);
    EXPECT_NEAR(d.z, 0.0f, 1e-6f); // stays in the plane of direction and gravity
    previous = alongGravity;
  }
  EXPECT_GT(previous, 0.99f);
}

TEST(Cantilever, NoNodeEntersTheVolume)
{
  const hair::BoundingVolume sphere = hair::BoundingVolume::sphere(glm::vec3(0), 1.0f);
  CantileverParameters p;
  p.gravity = 20.0f;
  p.volume = &sphere;
  int strands = 0;
  for (float theta = 0.1f; theta < 3.1f; theta += 0.2f)
  {
    for (float phi = 0.0f; phi < 6.2f; phi += 0.4f)
    {
      const glm::vec3 n(
        std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      const auto nodes = grow({ n, n, 1.5f }, p);
      for (std::size_t i = 1; i < nodes.size(); ++i)
      {
        EXPECT_GE(sphere.level(nodes[i]), 1.0f - 1e-4f);
      }
      ++strands;
    }
  }
  EXPECT_GT(strands, 100);
}

TEST(Cantilever, StrandRootedInsideTheVolumeIsFreeUntilItLeavesIt)
{
  const hair::BoundingVolume sphere = hair::BoundingVolume::sphere(glm::vec3(0), 1.0f);
  CantileverParameters p;
  p.gravity = 20.0f;
  const glm::vec3 root(0.0f, 0.9f, 0.0f); // level 0.81, inside
  const StrandSeed seed{ root, glm::vec3(0, 1, 0), 2.0f };
  p.gravityDirection = glm::normalize(glm::vec3(0.3f, -1.0f, 0.0f)); // up, over and down again
  const auto free = grow(seed, p);
  p.volume = &sphere;
  const auto nodes = grow(seed, p);
  // Until the strand first leaves the volume it grows as without one ...
  std::size_t left = 0;
  while (left < nodes.size() && sphere.level(free[left]) < 1.0f)
  {
    EXPECT_EQ(nodes[left], free[left]) << "node " << left;
    ++left;
  }
  ASSERT_LT(left, nodes.size());
  // ... then it hangs over it, never back in, where without it it falls through.
  bool throughWithout = false;
  for (std::size_t i = left; i < nodes.size(); ++i)
  {
    EXPECT_GE(sphere.level(nodes[i]), 1.0f - 1e-4f) << "node " << i;
    throughWithout = throughWithout || sphere.level(free[i]) < 0.99f;
  }
  EXPECT_TRUE(throughWithout);
  EXPECT_EQ(hair::nodesInsideVolume(sphere, nodes.data(), nodes.size()), 0u);
  EXPECT_GT(hair::nodesInsideVolume(sphere, free.data(), free.size()), 0u);
}
} // namespace
