// Growth: pore placement, density, seams, determinism and incremental regrowth.
#include "hair/analysis/Statistics.h"
#include "hair/core/Rng.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <numeric>
#include <vector>

namespace
{
hair::Style uniformStyle(int size, float density, float length, float maxDensity)
{
  hair::Style style;
  style.placement.image = hair::Image(size, size, 3, 0.0f);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      style.placement.image.at(x, y, 0) = density;
      style.placement.image.at(x, y, 1) = length;
    }
  }
  style.colour.image = hair::Image(size, size, 3, 0.5f);
  style.comb.image = hair::Image(size, size, 3, 0.0f, hair::PixelEncoding::Float);
  style.growth.maxDensity = maxDensity;
  style.growth.maxLength = 1.0f;
  style.growth.segments = 15;
  style.mapping.kind = hair::MappingKind::Cylindrical;
  return style;
}

/// A cylinder mesh with no UVs, so the cylindrical mapping (and its seam) is exercised.
hair::TriangleMesh cylinderMesh()
{
  hair::TriangleMesh mesh = hair::CylinderSurface(5.0f, 10.0f).tessellate(73, 20);
  mesh.uvs.clear();
  return mesh;
}

TEST(Growth, ZeroDensityGivesNoStrands)
{
  const hair::Style style = uniformStyle(64, 0.0f, 0.5f, 8.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  EXPECT_EQ(grower.grow().strandCount(), 0u);
  EXPECT_EQ(grower.expectedStrandCount(), 0.0);
}

TEST(Growth, ZeroLengthGivesNoStrands)
{
  const hair::Style style = uniformStyle(64, 1.0f, 0.0f, 8.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  EXPECT_EQ(hair::HairGrower(mesh, style).grow().strandCount(), 0u);
}

TEST(Growth, UniformDensityGivesExpectedCount)
{
  const hair::Style style = uniformStyle(64, 0.5f, 0.5f, 6.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  const hair::Groom groom = grower.grow();
  // The cylinder covers the whole map: 64 × 64 texels × 3 strands.
  const double expected = grower.expectedStrandCount();
  EXPECT_NEAR(expected, 64.0 * 64.0 * 3.0, 0.01 * 64 * 64 * 3);
  const double sigma = std::sqrt(expected);
  EXPECT_NEAR(static_cast<double>(groom.strandCount()), expected, 5.0 * sigma);
}

TEST(Growth, RootsLieInsideTheirTexelAndOnTheSurface)
{
  const hair::Style style = uniformStyle(32, 1.0f, 0.5f, 4.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  const hair::Groom groom = grower.grow();
  ASSERT_GT(groom.strandCount(), 1000u);
  const int n = groom.nodesPerStrand();
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      const glm::vec3 root = tile.nodes[s * n];
      // On the (faceted) cylinder: radius between the inscribed and circumscribed polygon.
      const float radius = std::hypot(root.x, root.z);
      EXPECT_LE(radius, 5.0f + 1e-4f);
      EXPECT_GE(radius, 5.0f * std::cos(3.14159265f / 73.0f) - 1e-4f);
      // The texel the root maps back to is the texel it was grown for (the faceted surface
      // maps a point slightly off its texture-space position: allow a fraction of a texel).
      const glm::vec2 uv = grower.mapping().map(root) * 32.0f;
      const int x = static_cast<int>(tile.texels[s] % 32u);
      const int y = static_cast<int>(tile.texels[s] / 32u);
      float du = std::abs(uv.x - (static_cast<float>(x) + 0.5f));
      du = std::min(du, 32.0f - du);
      EXPECT_LE(du, 0.5f + 0.2f);
      EXPECT_LE(std::abs(uv.y - (static_cast<float>(y) + 0.5f)), 0.5f + 0.05f);
    }
  }
}

TEST(Growth, NoSeamArtefactOnCylinder)
{
  const int size = 64;
  const hair::Style style = uniformStyle(size, 1.0f, 0.3f, 8.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::Groom groom = hair::HairGrower(mesh, style).grow();
  std::vector<double> perColumn(size, 0.0);
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (const std::uint32_t texel : tile.texels)
    {
      perColumn[texel % size] += 1.0;
    }
  }
  const double mean = std::accumulate(perColumn.begin(), perColumn.end(), 0.0) / size;
  const double sigma = std::sqrt(mean);
  ASSERT_GT(mean, 400.0);
  // The seam columns (0 and size-1) get neither a gap nor a double share.
  EXPECT_NEAR(perColumn[0], mean, 5.0 * sigma);
  EXPECT_NEAR(perColumn[size - 1], mean, 5.0 * sigma);
  for (int x = 0; x < size; ++x)
  {
    EXPECT_NEAR(perColumn[x], mean, 6.0 * sigma) << "column " << x;
  }
}

TEST(Growth, SameSeedIsBitIdenticalForAnyThreadCount)
{
  hair::Style style = uniformStyle(64, 0.6f, 0.8f, 3.0f);
  style.growth.gravity = 2.0f;
  style.volume.kind = hair::VolumeKind::Explicit;
  style.volume.volume = hair::BoundingVolume::sphere(glm::vec3(0), 4.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  const hair::Groom one = grower.grow(1);
  ASSERT_GT(one.strandCount(), 1000u);
  EXPECT_TRUE(one.identical(grower.grow(2)));
  EXPECT_TRUE(one.identical(grower.grow(7)));
  EXPECT_TRUE(one.identical(hair::HairGrower(mesh, style).grow(3)));

  style.growth.seed = 2;
  EXPECT_FALSE(one.identical(hair::HairGrower(mesh, style).grow(2)));
}

TEST(Growth, IncrementalRegrowEqualsFullRegrow)
{
  hair::Style style = uniformStyle(64, 0.3f, 0.5f, 2.0f);
  style.colour.image = hair::Image(48, 40, 3, 0.3f); // other resolutions than placement
  style.comb.image = hair::Image(80, 80, 3, 0.0f, hair::PixelEncoding::Float);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  hair::Groom incremental = grower.grow(2);

  hair::KeyedRandom rng(42);
  for (int edit = 0; edit < 60; ++edit)
  {
    const int map = edit % 3;
    hair::Image& image = map == 0 ? style.placement.image
      : map == 1                  ? style.colour.image
                                  : style.comb.image;
    const int x = static_cast<int>(rng.uniform() * static_cast<float>(image.width()));
    const int y = static_cast<int>(rng.uniform() * static_cast<float>(image.height()));
    for (int c = 0; c < 3; ++c)
    {
      image.at(x, y, c) = map == 2 ? rng.symmetric() : rng.uniform();
    }
    hair::TexelRect rect{ x, y, x + 1, y + 1 };
    if (map != 0)
    {
      rect = grower.placementRectForMapRect(rect, image.width(), image.height());
    }
    const auto tiles = grower.regrow(incremental, rect, 1 + edit % 2);
    EXPECT_FALSE(tiles.empty());
  }
  EXPECT_TRUE(incremental.identical(grower.grow(2)));
}

TEST(Growth, AFewDenseTilesRegrownOnSeveralThreadsEqualAFullGrow)
{
  // Tiles of 2,048 strands: a regrow of one to four of them bends their strands in chunks the
  // threads share. Whatever the split, the strands are those of a full grow on one thread.
  hair::Style style = uniformStyle(64, 1.0f, 0.5f, 8.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  hair::Groom groom = grower.grow(1);
  ASSERT_GT(groom.tile(5).strandCount(), 1000u);
  const std::array<hair::TexelRect, 3> rects = { hair::TexelRect{ 16, 16, 32, 32 },
    hair::TexelRect{ 24, 8, 40, 24 },
    hair::TexelRect{ 0, 40, 64, 48 } };
  for (int threads = 2; threads <= 3; ++threads)
  {
    for (const hair::TexelRect& rect : rects)
    {
      for (int y = rect.y0; y < rect.y1; ++y)
      {
        for (int x = rect.x0; x < rect.x1; ++x)
        {
          style.placement.image.at(x, y, 1) = 0.2f + 0.1f * static_cast<float>((x + y) % 5);
        }
      }
      const auto tiles = grower.regrow(groom, rect, threads);
      EXPECT_FALSE(tiles.empty());
      ASSERT_TRUE(groom.identical(grower.grow(1))) << threads << " threads";
    }
  }
}

TEST(Growth, RegrowTouchesOnlyTheTilesOfTheRect)
{
  const hair::Style style = uniformStyle(64, 0.5f, 0.5f, 2.0f);
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  hair::Groom groom = grower.grow();
  std::vector<std::uint64_t> before;
  for (const hair::StrandTile& t : groom.tiles())
  {
    before.push_back(t.revision);
  }
  const auto tiles = grower.regrow(groom, { 16, 16, 32, 32 });
  ASSERT_EQ(tiles.size(), 1u);
  for (std::size_t i = 0; i < groom.tileCount(); ++i)
  {
    EXPECT_EQ(groom.tile(i).revision, before[i] + (i == tiles[0] ? 1u : 0u)) << "tile " << i;
  }
}

TEST(Growth, ParametricSphereGrowsAnalyticallyOnItsSurfaceWithoutPenetration)
{
  hair::Style style = uniformStyle(64, 1.0f, 0.4f, 2.0f);
  style.mapping.kind = hair::MappingKind::Parametric;
  style.growth.maxLength = 4.0f;
  style.growth.gravity = 0.05f;
  style.volume.kind = hair::VolumeKind::Fitted;
  const hair::SphereSurface sphere(8.0f);
  const hair::HairGrower grower(sphere, style);
  ASSERT_TRUE(grower.isAnalytic());
  const hair::Groom groom = grower.grow();
  ASSERT_GT(groom.strandCount(), 5000u);
  const int n = groom.nodesPerStrand();
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      EXPECT_NEAR(glm::length(tile.nodes[s * n]), 8.0f, 1e-4f);
    }
  }
  EXPECT_EQ(hair::computeStatistics(groom, grower).penetratingNodes, 0u);
}

TEST(Growth, PerAreaDensityFollowsSurfaceArea)
{
  hair::Style style = uniformStyle(64, 1.0f, 0.4f, 20.0f);
  style.mapping.kind = hair::MappingKind::Parametric;
  style.growth.densityMode = hair::DensityMode::PerArea;
  const hair::SphereSurface sphere(3.0f);
  const hair::HairGrower grower(sphere, style);
  const double area = 4.0 * 3.14159265358979 * 9.0;
  EXPECT_NEAR(grower.expectedStrandCount(), 20.0 * area, 0.01 * 20.0 * area);
  const hair::Groom groom = grower.grow();
  EXPECT_NEAR(static_cast<double>(groom.strandCount()), 20.0 * area, 5.0 * std::sqrt(20.0 * area));
  // Per unit area, the poles (small texels) get fewer strands per texel than the equator.
  std::vector<double> perRow(64, 0.0);
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (const std::uint32_t texel : tile.texels)
    {
      perRow[texel / 64u] += 1.0;
    }
  }
  EXPECT_LT(perRow[1] * 5.0, perRow[32]);
}

TEST(Growth, SingleStrandsGrowAtTheirExactRoots)
{
  hair::Style style = uniformStyle(16, 0.0f, 0.0f, 1.0f);
  style.singleStrands.push_back(
    { glm::vec3(1, 2, 3), glm::vec3(0, 0, 2), 0.7f, glm::vec3(0.1f, 0.2f, 0.3f) });
  style.singleStrands.push_back({ glm::vec3(-1, 0, 0), glm::vec3(1, 0, 0), 0.3f, glm::vec3(1.0f) });
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::Groom groom = hair::HairGrower(mesh, style).grow();
  ASSERT_EQ(groom.strandCount(), 2u);
  const hair::StrandTile& singles = groom.tile(groom.singleStrandTileIndex());
  ASSERT_EQ(singles.strandCount(), 2u);
  EXPECT_EQ(singles.nodes[0], glm::vec3(1, 2, 3));
  EXPECT_EQ(singles.texels[0], hair::Groom::kSingleStrandTexel);
  EXPECT_NEAR(singles.lengths[0], 0.7f, 1e-6f);
  EXPECT_EQ(singles.colours[1], glm::vec3(1.0f));
}

TEST(Growth, CombVectorTurnsInitialDirection)
{
  hair::Style style = uniformStyle(32, 1.0f, 0.5f, 2.0f);
  style.growth.gravity = 0.0f;
  style.growth.directionJitter = 0.0f;
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::Groom straight = hair::HairGrower(mesh, style).grow();
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 0; x < 32; ++x)
    {
      style.comb.image.at(x, y, 1) = 3.0f; // comb everything upwards (+Y)
    }
  }
  const hair::Groom combed = hair::HairGrower(mesh, style).grow();
  ASSERT_EQ(straight.strandCount(), combed.strandCount());
  double upStraight = 0.0;
  double upCombed = 0.0;
  const int n = straight.nodesPerStrand();
  for (std::size_t t = 0; t < straight.tileCount(); ++t)
  {
    for (std::size_t s = 0; s < straight.tile(t).strandCount(); ++s)
    {
      upStraight +=
        glm::normalize(straight.tile(t).nodes[s * n + 1] - straight.tile(t).nodes[s * n]).y;
      upCombed += glm::normalize(combed.tile(t).nodes[s * n + 1] - combed.tile(t).nodes[s * n]).y;
    }
  }
  const double count = static_cast<double>(straight.strandCount());
  EXPECT_NEAR(upStraight / count, 0.0, 0.05);
  EXPECT_GT(upCombed / count, 0.9);
}
} // namespace

namespace
{
TEST(Growth, GrowthRateTimesTimeLengthensStrands)
{
  hair::Style style = uniformStyle(32, 1.0f, 0.25f, 2.0f);
  style.growth.lengthJitter = 0.0f;
  style.growth.maxGrowthRate = 0.5f;
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 0; x < 32; ++x)
    {
      style.placement.image.at(x, y, 2) = 1.0f;
    }
  }
  const hair::TriangleMesh mesh = cylinderMesh();
  for (const float time : { 0.0f, 1.0f, 3.0f })
  {
    style.growth.time = time;
    const hair::Groom groom = hair::HairGrower(mesh, style).grow();
    ASSERT_GT(groom.strandCount(), 0u);
    for (const float length : groom.tile(0).lengths)
    {
      EXPECT_NEAR(length, 0.25f + 0.5f * time, 1e-5f);
    }
  }
}

TEST(Growth, PerAreaModeOnAMeshGrowsDensityTimesArea)
{
  hair::Style style = uniformStyle(64, 1.0f, 0.3f, 5.0f);
  style.growth.densityMode = hair::DensityMode::PerArea;
  const hair::TriangleMesh mesh = cylinderMesh();
  const hair::HairGrower grower(mesh, style);
  const double area = hair::surfaceArea(mesh);
  EXPECT_NEAR(grower.expectedStrandCount(), 5.0 * area, 0.01 * 5.0 * area);
  EXPECT_NEAR(
    static_cast<double>(grower.grow().strandCount()), 5.0 * area, 5.0 * std::sqrt(5.0 * area));
}
} // namespace
