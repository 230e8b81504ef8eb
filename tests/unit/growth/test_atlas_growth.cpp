// Growth on an atlas: roots along the seams at the requested density (no gap, no double density),
// uniform per-texel fur at uniform density on the bunny, determinism, and the atlas a grower uses.
#include "AtlasSupport.h"

#include "hair/analysis/Statistics.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/mapping/Atlas.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace
{
/// Uniform short fur, density 1 and length 1 in every texel, on the atlas mapping.
hair::Style uniformAtlasStyle(int resolution, hair::DensityMode mode, float maxDensity)
{
  hair::Style style = hair::makeEmptyStyle(resolution);
  for (int y = 0; y < resolution; ++y)
  {
    for (int x = 0; x < resolution; ++x)
    {
      style.placement.image.at(x, y, 0) = 1.0f;
      style.placement.image.at(x, y, 1) = 1.0f;
    }
  }
  style.mapping.kind = hair::MappingKind::Atlas;
  style.mapping.atlas.resolution = resolution;
  style.growth.densityMode = mode;
  style.growth.maxDensity = maxDensity;
  style.growth.maxLength = 0.02f;
  style.growth.segments = 3;
  return style;
}

double uvArea(const hair::TriangleMesh& mesh, std::size_t f)
{
  const glm::dvec2 a(mesh.uvs[mesh.faces[f][0]]);
  const glm::dvec2 b(mesh.uvs[mesh.faces[f][1]]);
  const glm::dvec2 c(mesh.uvs[mesh.faces[f][2]]);
  return 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}
} // namespace

TEST(AtlasGrowth, RootsAlongEverySeamGrowAtTheRequestedDensity)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  constexpr int kResolution = 256;
  constexpr float kPerTexel = 4.0f;
  const hair::Style style = uniformAtlasStyle(kResolution, hair::DensityMode::PerTexel, kPerTexel);
  const hair::HairGrower grower(*head, style);
  ASSERT_TRUE(grower.atlas());
  const hair::TriangleMesh& mesh = grower.displayMesh();
  const hair::Groom groom = grower.grow();

  // The band: faces with a corner on a chart border (a vertex split by a seam), per chart.
  const std::vector<std::uint32_t> chart = hair::atlasChartOfFace(mesh);
  std::vector<char> onSeam(head->positions.size(), 0);
  {
    std::vector<std::int64_t> firstChart(head->positions.size(), -1);
    for (std::size_t f = 0; f < head->faces.size(); ++f)
    {
      for (const std::uint32_t v : head->faces[f])
      {
        if (firstChart[v] < 0)
        {
          firstChart[v] = chart[f];
        }
        else if (firstChart[v] != chart[f])
        {
          onSeam[v] = 1;
        }
      }
    }
  }
  std::vector<char> band(mesh.faces.size(), 0);
  std::map<std::uint32_t, double> expected; // per chart, its band's strands at the request
  double expectedInside = 0.0;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const auto& s = head->faces[f];
    band[f] = onSeam[s[0]] || onSeam[s[1]] || onSeam[s[2]];
    const double strands = kPerTexel * uvArea(mesh, f) * kResolution * kResolution;
    (band[f] ? expected[chart[f]] : expectedInside) += strands;
  }
  ASSERT_GE(expected.size(), 2u);

  // Each root on the face it grew from, found from its texel and position.
  const follicle::test::RootLocator locator(mesh, kResolution, kResolution);
  std::map<std::uint32_t, double> achieved;
  double achievedInside = 0.0;
  std::size_t lost = 0;
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    const hair::StrandTile& tile = groom.tile(t);
    for (std::size_t i = 0; i < tile.strandCount(); ++i)
    {
      const std::int64_t f = locator.locate(tile.nodes[i * 4], tile.texels[i]);
      if (f < 0)
      {
        ++lost;
        continue;
      }
      (band[static_cast<std::size_t>(f)] ? achieved[chart[static_cast<std::size_t>(f)]]
                                         : achievedInside) += 1.0;
    }
  }
  EXPECT_EQ(lost, 0u);
  // Poisson counts: within four standard deviations, per chart's band and inside.
  double bandExpected = 0.0;
  double bandAchieved = 0.0;
  for (const auto& [c, e] : expected)
  {
    EXPECT_NEAR(achieved[c], e, 4.0 * std::sqrt(e) + 2.0) << "the band of chart " << c;
    bandExpected += e;
    bandAchieved += achieved[c];
  }
  EXPECT_NEAR(achievedInside, expectedInside, 4.0 * std::sqrt(expectedInside));
  // Neither a gap nor double density: the band as dense as the request, within 3 %.
  EXPECT_GT(bandExpected, 5000.0);
  EXPECT_NEAR(bandAchieved / bandExpected, 1.0, 0.03);
}

TEST(AtlasGrowth, UniformPerTexelFurOnTheBunnysAtlasIsUniformPerArea)
{
  const auto bunny = follicle::test::loadTestMesh("bunny00.off");
  if (!bunny)
  {
    GTEST_SKIP() << "no bunny00.off (install libcgal-demo)";
  }
  // The paper's per-texel mode, about 90,000 strands: equal texels per unit area make it
  // uniform per unit area too (cylindrical mapping misses the request by about 0.5).
  const hair::Style style = uniformAtlasStyle(256, hair::DensityMode::PerTexel, 2.0f);
  const hair::HairGrower grower(*bunny, style);
  const hair::Groom groom = grower.grow();
  const hair::GroomStatistics s = hair::computeStatistics(groom, grower);
  EXPECT_GT(s.density.blocks, 20u);
  EXPECT_LE(s.density.rmseRelative, 0.10);
  EXPECT_NEAR(s.density.achievedPerArea / s.density.requestedPerArea, 1.0, 0.03);
}

TEST(AtlasGrowth, SameStrandsOnAnyThreadCountAndWhenATileIsRegrown)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  const hair::Style style = uniformAtlasStyle(128, hair::DensityMode::PerTexel, 3.0f);
  const hair::HairGrower grower(*head, style);
  const hair::Groom one = grower.grow(1);
  const hair::Groom four = grower.grow(4);
  ASSERT_GT(one.strandCount(), 10000u);
  ASSERT_EQ(one.tileCount(), four.tileCount());
  hair::Groom regrown = grower.grow(2);
  for (std::size_t t = 0; t < one.tileCount(); ++t)
  {
    ASSERT_EQ(one.tile(t).nodes, four.tile(t).nodes) << "tile " << t;
    ASSERT_EQ(one.tile(t).colours, four.tile(t).colours) << "tile " << t;
  }
  grower.regrowTiles(regrown, { 5, 17 }, 1);
  for (std::size_t t = 0; t < one.tileCount(); ++t)
  {
    ASSERT_EQ(one.tile(t).nodes, regrown.tile(t).nodes) << "tile " << t;
  }
}

TEST(AtlasGrowth, GrowerTakesAFittingAtlasAndMakesOneOtherwise)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  hair::Style style = uniformAtlasStyle(64, hair::DensityMode::PerTexel, 1.0f);
  const hair::HairGrower first(*head, style);
  EXPECT_TRUE(first.atlasComputed());
  ASSERT_TRUE(first.atlas());
  EXPECT_EQ(first.atlas()->parameters, style.mapping.atlas);

  // Given, or kept in the style: the same atlas object, not made again.
  const hair::HairGrower given(*head, style, first.atlas());
  EXPECT_FALSE(given.atlasComputed());
  EXPECT_EQ(given.atlas(), first.atlas());
  style.atlas = first.atlas();
  const hair::HairGrower kept(*head, style);
  EXPECT_FALSE(kept.atlasComputed());
  EXPECT_EQ(kept.atlas(), first.atlas());
  EXPECT_EQ(kept.displayMesh().uvs, first.displayMesh().uvs);

  // Other parameters: made again, and different.
  style.mapping.atlas.gutter = 3;
  const hair::HairGrower wider(*head, style);
  EXPECT_TRUE(wider.atlasComputed());
  EXPECT_NE(wider.atlas(), first.atlas());
  EXPECT_NE(wider.displayMesh().uvs, first.displayMesh().uvs);

  // Another surface: made for it.
  style.mapping.atlas = {};
  style.mapping.atlas.resolution = 64;
  const hair::TriangleMesh sphere = hair::SphereSurface(1.0f).tessellate(24, 12);
  const hair::HairGrower other(sphere, style);
  EXPECT_TRUE(other.atlasComputed());
  EXPECT_TRUE(hair::atlasFits(*other.atlas(), sphere));
  EXPECT_GT(other.grow().strandCount(), 0u);

  // Other mappings ignore the atlas.
  style.mapping.kind = hair::MappingKind::Spherical;
  const hair::HairGrower spherical(*head, style);
  EXPECT_FALSE(spherical.atlas());
  EXPECT_EQ(spherical.displayMesh().positions.size(), head->positions.size());
}
