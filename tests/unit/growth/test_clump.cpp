// The clump map of issue 15 (growth/Clumps, growth/StrandShape): at strength 1 every member's tip
// meets its clump's centre strand, weaker clumps gather less; clumps are keyed by position and
// seed, so they span tiles, a painted clump texel regrown alone equals a full regrow and any
// thread count gives the same strands; no map changes nothing; clumped long fur with collision on
// stays outside the surface by the exact inside test.
#include "AtlasSupport.h"
#include "CylinderHair.h"
#include "PenetrationCount.h"

#include "hair/analysis/InsideTest.h"
#include "hair/core/Rng.h"
#include "hair/growth/Clumps.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
/// Uniform hair on a cylinder about Y, gravity on, a little jitter, no collision.
hair::Style clumpedStyle(float strength, float size)
{
  hair::Style style = follicle::test::uniformCylinderStyle(64, 1.0f, 1.0f);
  style.growth.maxDensity = 3.0f;
  style.growth.maxLength = 3.0f;
  style.growth.directionJitter = 0.3f;
  style.growth.lengthJitter = 0.2f;
  style.growth.maxClumpRadius = 1.0f;
  if (strength >= 0.0f)
  {
    style.clumpMap.image = hair::Image(32, 32, 3, 0.0f, hair::PixelEncoding::Float);
    for (int y = 0; y < 32; ++y)
    {
      for (int x = 0; x < 32; ++x)
      {
        style.clumpMap.image.at(x, y, 0) = strength;
        style.clumpMap.image.at(x, y, 1) = size;
      }
    }
  }
  return style;
}

/// Per clump key: its members' tips, and the tiles its members lie in.
struct Clumps
{
  std::map<std::uint64_t, std::vector<glm::vec3>> tips;
  std::map<std::uint64_t, std::set<std::size_t>> tiles;
  std::size_t unclumped = 0;
};

Clumps clumpsOf(const hair::Groom& groom)
{
  Clumps out;
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    const hair::StrandTile& tile = groom.tile(t);
    if (tile.strandCount() > 0)
    {
      EXPECT_EQ(tile.clumps.size(), tile.strandCount()) << "tile " << t;
    }
    for (std::size_t s = 0; s < tile.clumps.size(); ++s)
    {
      if (tile.clumps[s] == 0)
      {
        ++out.unclumped;
        continue;
      }
      out.tips[tile.clumps[s]].push_back(tile.nodes[s * n + n - 1]);
      out.tiles[tile.clumps[s]].insert(t);
    }
  }
  return out;
}

/// The root-mean-square distance of each clump's tips from their mean, over every clump of two
/// or more members.
double tipSpread(const Clumps& clumps)
{
  double sum = 0.0;
  std::size_t count = 0;
  for (const auto& [key, tips] : clumps.tips)
  {
    if (tips.size() < 2)
    {
      continue;
    }
    glm::dvec3 mean(0.0);
    for (const glm::vec3& p : tips)
    {
      mean += glm::dvec3(p);
    }
    mean /= static_cast<double>(tips.size());
    for (const glm::vec3& p : tips)
    {
      const glm::dvec3 d = glm::dvec3(p) - mean;
      sum += glm::dot(d, d);
      ++count;
    }
  }
  return count > 0 ? std::sqrt(sum / static_cast<double>(count)) : 0.0;
}

/// The same spread of @p groom's tips grouped by the clumps of @p grouping (same strands).
double tipSpreadGroupedBy(const hair::Groom& groom, const hair::Groom& grouping)
{
  Clumps regrouped;
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    const hair::StrandTile& tile = groom.tile(t);
    const hair::StrandTile& keys = grouping.tile(t);
    for (std::size_t s = 0; s < keys.clumps.size(); ++s)
    {
      if (keys.clumps[s] != 0)
      {
        regrouped.tips[keys.clumps[s]].push_back(tile.nodes[s * n + n - 1]);
      }
    }
  }
  return tipSpread(regrouped);
}

TEST(Clump, AtStrengthOneEveryTipMeetsItsClumpsCentreStrand)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  const hair::Style style = clumpedStyle(1.0f, 1.0f);
  const hair::Groom groom = hair::HairGrower(mesh, style).grow(2);
  ASSERT_GT(groom.strandCount(), 5000u);
  const Clumps clumps = clumpsOf(groom);
  // Clumps of about two object units across on a cylinder of circumference 31 and height 10.
  EXPECT_GT(clumps.tips.size(), 40u);
  EXPECT_LT(clumps.tips.size(), 200u);
  EXPECT_LT(clumps.unclumped, groom.strandCount() / 50);
  std::size_t members = 0;
  for (const auto& [key, tips] : clumps.tips)
  {
    for (const glm::vec3& tip : tips)
    {
      EXPECT_LT(glm::length(tip - tips.front()), 1e-4f) << "clump " << key;
      ++members;
    }
  }
  EXPECT_GT(members, groom.strandCount() / 2);

  // The roots stay where their pores are: those of the unclumped groom.
  const hair::Groom free = hair::HairGrower(mesh, clumpedStyle(-1.0f, 0.0f)).grow(2);
  ASSERT_EQ(free.strandCount(), groom.strandCount());
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    for (std::size_t s = 0; s < groom.tile(t).strandCount(); ++s)
    {
      ASSERT_EQ(groom.tile(t).nodes[s * n], free.tile(t).nodes[s * n]);
    }
  }
}

TEST(Clump, WeakerClumpsGatherLessAndBiggerOnesAreFewer)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  const hair::Groom free = hair::HairGrower(mesh, clumpedStyle(-1.0f, 0.0f)).grow(2);
  const hair::Groom half = hair::HairGrower(mesh, clumpedStyle(0.5f, 1.0f)).grow(2);
  const hair::Groom full = hair::HairGrower(mesh, clumpedStyle(1.0f, 1.0f)).grow(2);
  const double freeSpread = tipSpreadGroupedBy(free, half);
  const double halfSpread = tipSpread(clumpsOf(half));
  ASSERT_GT(freeSpread, 0.3);
  // Tips halfway to their centre strand's tip: about half the spread (the centre's own tip is
  // not the mean of its members').
  EXPECT_LT(halfSpread, 0.65 * freeSpread);
  EXPECT_GT(halfSpread, 0.35 * freeSpread);
  EXPECT_LT(tipSpread(clumpsOf(full)), 1e-4);

  // Twice the size: about a quarter as many clumps.
  const std::size_t small =
    clumpsOf(hair::HairGrower(mesh, clumpedStyle(1.0f, 0.5f)).grow(2)).tips.size();
  const std::size_t big = clumpsOf(full).tips.size();
  EXPECT_GT(small, 3 * big);
  EXPECT_LT(small, 5 * big + 10);
}

TEST(Clump, ClumpsSpanTilesAndRegrowingPaintedTexelsEqualsAFullRegrowOnAnyThreadCount)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = clumpedStyle(0.8f, 0.7f);
  style.volume.kind = hair::VolumeKind::Fitted;
  style.collision.enabled = true;
  style.growth.maxCurlRadius = 0.1f;
  style.growth.maxCurlFrequency = 2.0f;
  style.growth.maxFrizz = 0.02f;
  style.curlMap.image = hair::Image(8, 8, 3, 0.5f);
  const hair::HairGrower grower(mesh, style);
  hair::Groom incremental = grower.grow(2);
  EXPECT_TRUE(incremental.identical(grower.grow(1)));
  EXPECT_TRUE(incremental.identical(grower.grow(3)));
  const Clumps clumps = clumpsOf(incremental);
  std::size_t spanning = 0;
  for (const auto& [key, tiles] : clumps.tiles)
  {
    spanning += tiles.size() > 1 ? 1 : 0;
  }
  EXPECT_GT(spanning, 5u) << "clumps across tile borders";

  hair::KeyedRandom rng(5);
  for (int edit = 0; edit < 30; ++edit)
  {
    hair::Image& image = style.clumpMap.image;
    const int x = static_cast<int>(rng.uniform() * static_cast<float>(image.width()));
    const int y = static_cast<int>(rng.uniform() * static_cast<float>(image.height()));
    image.at(x, y, 0) = rng.uniform();
    image.at(x, y, 1) = 0.3f + 0.7f * rng.uniform();
    const hair::TexelRect rect =
      grower.placementRectForMapRect({ x, y, x + 1, y + 1 }, image.width(), image.height());
    EXPECT_FALSE(grower.regrow(incremental, rect, 1 + edit % 2).empty());
  }
  EXPECT_TRUE(incremental.identical(grower.grow(2)));
  EXPECT_TRUE(incremental.identical(grower.grow(1)));
  EXPECT_TRUE(incremental.identical(hair::HairGrower(mesh, style).grow(2)));
}

TEST(Clump, NoClumpMapOrZeroStrengthChangesNoStrandBitForBit)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style plain = clumpedStyle(-1.0f, 0.0f);
  plain.collision.enabled = true;
  const hair::Groom reference = hair::HairGrower(mesh, plain).grow(2);
  hair::Style zero = plain;
  zero.clumpMap.image = hair::Image(8, 8, 3, 0.0f);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      zero.clumpMap.image.at(x, y, 1) = 1.0f; // a size but no strength
    }
  }
  const hair::Groom same = hair::HairGrower(mesh, zero).grow(2);
  ASSERT_EQ(same.strandCount(), reference.strandCount());
  const auto n = static_cast<std::size_t>(reference.nodesPerStrand());
  for (std::size_t t = 0; t < reference.tileCount(); ++t)
  {
    const hair::StrandTile& a = reference.tile(t);
    const hair::StrandTile& b = same.tile(t);
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    for (std::size_t i = 0; i < a.nodes.size(); ++i)
    {
      ASSERT_EQ(a.nodes[i], b.nodes[i]) << "tile " << t << " node " << i % n;
    }
    for (const std::uint64_t key : b.clumps)
    {
      EXPECT_EQ(key, 0u);
    }
  }
  hair::Style scaleless = zero;
  scaleless.growth.maxClumpRadius = 0.0f;
  scaleless.clumpMap.image = hair::Image(8, 8, 3, 1.0f);
  const hair::Groom unscaled = hair::HairGrower(mesh, scaleless).grow(2);
  for (std::size_t t = 0; t < reference.tileCount(); ++t)
  {
    EXPECT_EQ(reference.tile(t).nodes, unscaled.tile(t).nodes) << "tile " << t;
  }
}

TEST(Clump, CellsAreKeyedByPositionAndSeedAndWrapRoundTheSeam)
{
  const hair::ClumpGrid grid = hair::makeClumpGrid(10.0f, 64, 32, true, 7);
  EXPECT_EQ(grid.cellsX, 6); // 64 / 10, rounded: a whole number of cells round the map
  EXPECT_FLOAT_EQ(grid.cellWidth, 64.0f / 6.0f);
  const hair::ClumpCell a = hair::nearestClump(grid, { 3.0f, 5.0f }, 64);
  EXPECT_EQ(a.key, hair::nearestClump(grid, { 3.0f, 5.0f }, 64).key);
  EXPECT_NE(
    a.key, hair::nearestClump(hair::makeClumpGrid(10.0f, 64, 32, true, 8), { 3.0f, 5.0f }, 64).key);
  // Either side of the seam, points a texel apart mostly share a clump.
  std::size_t shared = 0;
  for (int y = 0; y < 32; ++y)
  {
    const auto v = static_cast<float>(y) + 0.5f;
    shared += hair::nearestClump(grid, { 63.75f, v }, 64).key ==
        hair::nearestClump(grid, { 0.25f, v }, 64).key
      ? 1
      : 0;
  }
  EXPECT_GT(shared, 20u);
  // Without the wrap, no clump has its centre across the seam.
  const hair::ClumpGrid open = hair::makeClumpGrid(10.0f, 64, 32, false, 7);
  for (int y = 0; y < 32; ++y)
  {
    const hair::ClumpCell c = hair::nearestClump(open, { 0.25f, static_cast<float>(y) }, 64);
    EXPECT_LT(c.centre.x, 20.0f);
  }
}

TEST(Clump, OneFinderOverManyPointsInAnyOrderAnswersAsAFreshOne)
{
  // More cells than the finder keeps, visited back and forth (as a tile's faces do), on a
  // wrapping and an open grid: a kept cell must never answer for another.
  for (const bool wraps : { true, false })
  {
    const hair::ClumpGrid grid = hair::makeClumpGrid(3.0f, 96, 64, wraps, 11);
    ASSERT_GT(grid.cellsX * grid.cellsY, 256);
    hair::ClumpFinder finder(grid, 96);
    hair::KeyedRandom rng(5);
    std::size_t changes = 0;
    std::uint64_t last = 0;
    for (int i = 0; i < 20000; ++i)
    {
      const glm::vec2 texel(96.0f * rng.uniform(), 64.0f * rng.uniform());
      const hair::ClumpCell fresh = hair::nearestClump(grid, texel, 96);
      const hair::ClumpCell kept = finder.find(texel);
      ASSERT_EQ(kept.key, fresh.key) << "point " << i;
      ASSERT_EQ(kept.centre, fresh.centre) << "point " << i;
      changes += kept.key != last ? 1 : 0;
      last = kept.key;
    }
    EXPECT_GT(changes, 15000u); // the walk does jump between cells
  }
}

TEST(Clump, ClumpedLongFurWithCollisionStaysOutsideTheHeadAndBunny)
{
  int meshes = 0;
  for (const std::string name : { "head.off", "bunny00.off" })
  {
    const auto mesh = follicle::test::loadTestMesh(name);
    if (!mesh)
    {
      continue;
    }
    ++meshes;
    const hair::InsideTest inside(*mesh);
    const float length = 0.15f * follicle::test::meshDiagonal(*mesh);
    hair::Style style = follicle::test::longFur(length, 1.0f, true, 15);
    style.growth.maxClumpRadius = 0.3f * length;
    style.clumpMap.image = hair::Image(16, 16, 3, 1.0f);
    const hair::HairGrower probe(*mesh, style);
    style.growth.maxDensity = static_cast<float>(8000.0 / probe.expectedStrandCount());
    const hair::Groom groom = hair::HairGrower(*mesh, style).grow(2);
    ASSERT_GT(groom.strandCount(), 4000u) << name;
    const Clumps clumps = clumpsOf(groom);
    EXPECT_GT(clumps.tips.size(), 20u) << name;
    EXPECT_EQ(follicle::test::nodesInside(groom, inside), 0u) << name;
  }
  if (meshes == 0)
  {
    GTEST_SKIP() << "no test meshes (install libcgal-demo)";
  }
}
} // namespace
