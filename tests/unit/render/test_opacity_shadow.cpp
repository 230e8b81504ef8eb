// The opacity shadow tested against physics it must reproduce: Beer–Lambert through a slab of
// randomly placed fibres (transmittance exp(−coverage) at each depth), nothing in front on the
// lit side, the same answer for the same scene turned, and the light's side mattering.
#include "hair/core/Error.h"
#include "hair/core/Rng.h"
#include "hair/render/HairBsdf.h"
#include "hair/render/OpacityShadow.h"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace
{
/// A slab of short horizontal fibres (segments along x) at random in [0, 1]² × [0, 1] (z up),
/// each a line of two nodes, and the slab's total coverage seen
/// from +z (projected area per unit area).
struct Slab
{
  std::vector<glm::vec3> points;
  std::vector<std::size_t> offsets;
  float width = 0.0f;
  double coverage = 0.0;
};

Slab randomSlab(std::size_t fibres, float length, float width)
{
  Slab slab;
  hair::KeyedRandom random(42);
  for (std::size_t f = 0; f < fibres; ++f)
  {
    const glm::vec3 a(random.uniform(), random.uniform(), random.uniform());
    slab.offsets.push_back(slab.points.size());
    slab.points.push_back(a);
    slab.points.push_back(a + glm::vec3(length, 0.0f, 0.0f));
  }
  slab.offsets.push_back(slab.points.size());
  slab.width = width;
  slab.coverage = static_cast<double>(fibres) * length * width; // over a unit square
  return slab;
}
} // namespace

TEST(OpacityShadow, ASegmentShadowsWhatIsBehindItAlongItsWholeLength)
{
  // One wide fibre along x from 0 to 1 at height 1, light from above: below its middle the light
  // is dimmed as much as below its ends (its area is spread along it, not put at its nodes), and
  // beside it not at all. Two lines, so offsets and a line of one point are exercised.
  const std::vector<glm::vec3> points{ { 0, 0, 1 }, { 1, 0, 1 }, { 5, 5, 5 } };
  const std::vector<std::size_t> offsets{ 0, 2, 3 };
  hair::OpacityShadowOptions options;
  options.columns = 40;
  options.slices = 8;
  const hair::OpacityShadow shadow(points, offsets, {}, 0.01f, glm::vec3(0, 0, 1), options);
  const float middle = shadow.transmittance(glm::vec3(0.5f, 0.0f, 0.0f));
  const float nearEnd = shadow.transmittance(glm::vec3(0.1f, 0.0f, 0.0f));
  EXPECT_LT(middle, 0.95f);
  EXPECT_NEAR(middle, nearEnd, 0.02f);
  EXPECT_FLOAT_EQ(shadow.transmittance(glm::vec3(0.5f, 0.5f, 0.0f)), 1.0f);
  // Twice the width, twice the optical depth.
  const hair::OpacityShadow wider(points, offsets, {}, 0.02f, glm::vec3(0, 0, 1), options);
  EXPECT_NEAR(wider.depth(glm::vec3(0.5f, 0.0f, 0.0f)),
    2.0f * shadow.depth(glm::vec3(0.5f, 0.0f, 0.0f)),
    1e-4f);
  // Per-point widths: zero width casts nothing.
  const std::vector<float> none{ 0.0f, 0.0f, 0.0f };
  const hair::OpacityShadow thin(points, offsets, none, 0.01f, glm::vec3(0, 0, 1), options);
  EXPECT_FLOAT_EQ(thin.transmittance(glm::vec3(0.5f, 0.0f, 0.0f)), 1.0f);
}

TEST(OpacityShadow, ASlabOfRandomFibresFollowsBeerLambert)
{
  // 20,000 fibres, coverage 2: light from above falls to exp(−2 s) at depth share s.
  const Slab slab = randomSlab(20000, 0.05f, 0.002f);
  ASSERT_NEAR(slab.coverage, 2.0, 1e-6);
  hair::OpacityShadowOptions options;
  options.columns = 32;
  options.slices = 64;
  const hair::OpacityShadow shadow(
    slab.points, slab.offsets, {}, slab.width, glm::vec3(0, 0, 1), options);
  for (const float s : { 0.1f, 0.25f, 0.5f, 0.75f, 0.9f })
  {
    // Averaged over a grid of points at depth s, away from the slab's sides.
    double sum = 0.0;
    int count = 0;
    for (int i = 0; i < 20; ++i)
    {
      for (int j = 0; j < 20; ++j)
      {
        const glm::vec3 p(
          0.2f + 0.03f * static_cast<float>(i), 0.2f + 0.03f * static_cast<float>(j), 1.0f - s);
        sum += shadow.transmittance(p);
        ++count;
      }
    }
    const double expected = std::exp(-slab.coverage * s);
    EXPECT_NEAR(sum / count, expected, 0.05 * expected + 0.01) << "depth share " << s;
  }
  // Above the slab nothing is in front; below it all of the slab is.
  EXPECT_FLOAT_EQ(shadow.transmittance(glm::vec3(0.5f, 0.5f, 1.5f)), 1.0f);
  EXPECT_NEAR(shadow.transmittance(glm::vec3(0.5f, 0.5f, -0.5f)), std::exp(-2.0), 0.05);
  // Beside it (in the light), nothing either.
  EXPECT_FLOAT_EQ(shadow.transmittance(glm::vec3(3.0f, 0.5f, 0.5f)), 1.0f);
}

TEST(OpacityShadow, LightFromBelowShadowsTheTopInstead)
{
  const Slab slab = randomSlab(20000, 0.05f, 0.002f);
  const hair::OpacityShadow fromAbove(
    slab.points, slab.offsets, {}, slab.width, glm::vec3(0, 0, 1));
  const hair::OpacityShadow fromBelow(
    slab.points, slab.offsets, {}, slab.width, glm::vec3(0, 0, -1));
  // Averaged over a patch of points at each height (a single point sees the few fibres of its
  // own column).
  const auto mean = [](const hair::OpacityShadow& shadow, float z)
  {
    double sum = 0.0;
    for (int i = 0; i < 20; ++i)
    {
      for (int j = 0; j < 20; ++j)
      {
        sum += shadow.transmittance(
          glm::vec3(0.2f + 0.03f * static_cast<float>(i), 0.2f + 0.03f * static_cast<float>(j), z));
      }
    }
    return sum / 400.0;
  };
  EXPECT_GT(mean(fromAbove, 0.9f), mean(fromAbove, 0.1f) + 0.5);
  EXPECT_GT(mean(fromBelow, 0.1f), mean(fromBelow, 0.9f) + 0.5);
  const glm::vec3 bottom(0.5f, 0.5f, 0.1f);
  EXPECT_LT(fromAbove.transmittance(bottom), 0.6f);
  // Zero opacity: fibres that let all light through cast no shadow.
  hair::OpacityShadowOptions clear;
  clear.opacity = 0.0f;
  const hair::OpacityShadow glass(
    slab.points, slab.offsets, {}, slab.width, glm::vec3(0, 0, 1), clear);
  EXPECT_FLOAT_EQ(glass.transmittance(bottom), 1.0f);
}

TEST(OpacityShadow, TurningTheSceneAndTheLightTogetherChangesNothing)
{
  const Slab slab = randomSlab(8000, 0.05f, 0.004f);
  const glm::quat turn = glm::angleAxis(0.7f, glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f)));
  std::vector<glm::vec3> turned;
  for (const glm::vec3& p : slab.points)
  {
    turned.push_back(turn * p);
  }
  const glm::vec3 light = glm::normalize(glm::vec3(0.3f, -0.2f, 1.0f));
  const hair::OpacityShadow straight(slab.points, slab.offsets, {}, slab.width, light);
  const hair::OpacityShadow rotated(turned, slab.offsets, {}, slab.width, turn * light);
  std::vector<float> a(slab.points.size());
  std::vector<float> b(slab.points.size());
  straight.transmittances(slab.points, a, 2);
  rotated.transmittances(turned, b, 1);
  double meanA = 0.0;
  double difference = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    meanA += a[i];
    difference += std::abs(a[i] - b[i]);
  }
  double meanB = 0.0;
  for (const float t : b)
  {
    meanB += t;
  }
  meanA /= static_cast<double>(a.size());
  meanB /= static_cast<double>(b.size());
  EXPECT_LT(meanA, 0.8); // there is a shadow to compare
  // The grids are laid differently (their axes across the light differ), so a point's value
  // moves with its place in its cell: compare the means closely and points loosely.
  EXPECT_NEAR(meanA, meanB, 0.01);
  EXPECT_LT(difference / static_cast<double>(a.size()), 0.05);
}

TEST(OpacityShadow, ThreadCountDoesNotChangeAPointsValue)
{
  const Slab slab = randomSlab(30000, 0.05f, 0.002f);
  const hair::OpacityShadow shadow(
    slab.points, slab.offsets, {}, slab.width, glm::vec3(0.2f, 0.1f, 1.0f));
  std::vector<float> one(slab.points.size());
  std::vector<float> two(slab.points.size());
  shadow.transmittances(slab.points, one, 1);
  shadow.transmittances(slab.points, two, 2);
  EXPECT_EQ(one, two);
}

TEST(OpacityShadow, BadInputIsRefusedWithAReason)
{
  const std::vector<glm::vec3> points{ { 0, 0, 0 }, { 1, 0, 0 } };
  const std::vector<std::size_t> offsets{ 0, 2 };
  EXPECT_THROW(
    hair::OpacityShadow(points, offsets, std::vector<float>{ 1.0f }, 0.1f, glm::vec3(0, 0, 1)),
    hair::Error);
  EXPECT_THROW(hair::OpacityShadow(points, offsets, {}, 0.1f, glm::vec3(0.0f)), hair::Error);
  EXPECT_THROW(
    hair::OpacityShadow(points, std::vector<std::size_t>{ 0, 3 }, {}, 0.1f, glm::vec3(0, 0, 1)),
    hair::Error);
  // Nothing to shadow: every point lit.
  const hair::OpacityShadow none({}, {}, {}, 0.1f, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(none.transmittance(glm::vec3(0.0f)), 1.0f);
}

TEST(HairBsdfColour, ColourFromAbsorptionInvertsAbsorptionFromColour)
{
  for (const float betaN : { 0.1f, 0.3f, 0.8f })
  {
    for (const glm::vec3 colour : { glm::vec3(0.05f, 0.03f, 0.02f), glm::vec3(0.6f, 0.4f, 0.2f) })
    {
      const glm::vec3 back =
        hair::colourFromAbsorption(hair::absorptionFromColour(colour, betaN), betaN);
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(back[c], colour[c], 1e-4f * colour[c] + 1e-6f);
      }
    }
  }
  // More melanin, darker hair.
  const glm::vec3 dark = hair::colourFromAbsorption(hair::absorptionFromMelanin(8.0f, 0.2f), 0.3f);
  const glm::vec3 blond = hair::colourFromAbsorption(hair::absorptionFromMelanin(0.3f, 0.2f), 0.3f);
  EXPECT_LT(dark.x, blond.x);
  EXPECT_LT(dark.y, blond.y);
}
