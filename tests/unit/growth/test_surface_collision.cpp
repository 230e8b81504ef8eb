// Surface collision (issue 12): long fur stays outside the surface it grows on, counted by the
// exact winding-number test (analysis/InsideTest), not by the distance field collision uses;
// segments keep their length, roots stay put, a strand combed into the skin leaves it at
// min_root_angle or more, and regrowth with collision on equals a full regrow on any thread count.
#include "AtlasSupport.h"
#include "PenetrationCount.h"

#include "hair/analysis/InsideTest.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace
{

TEST(SurfaceCollision, LongFurStaysOutsideEveryModelAndWouldNotWithoutIt)
{
  std::size_t insideWithout = 0;
  int meshes = 0;
  for (const std::string name : { "head.off", "bunny00.off", "nefertiti.off" })
  {
    const auto mesh = follicle::test::loadTestMesh(name);
    if (!mesh)
    {
      continue;
    }
    ++meshes;
    const hair::InsideTest inside(*mesh);
    const float length = 0.12f * follicle::test::meshDiagonal(*mesh);
    // About 20,000 strands: density per texel so that the map's 128² texels carry them.
    const hair::Style probeStyle = follicle::test::longFur(length, 1.0f, true);
    const hair::HairGrower probe(*mesh, probeStyle);
    const auto density = static_cast<float>(20000.0 / probe.expectedStrandCount());

    const hair::Style on = follicle::test::longFur(length, density, true);
    const hair::Groom groomOn = hair::HairGrower(*mesh, on).grow(2);
    ASSERT_GT(groomOn.strandCount(), 10000u) << name;
    EXPECT_EQ(follicle::test::nodesInside(groomOn, inside), 0u) << name;

    const hair::Style off = follicle::test::longFur(length, density, false);
    const hair::Groom groomOff = hair::HairGrower(*mesh, off).grow(2);
    insideWithout += follicle::test::nodesInside(groomOff, inside);

    // Same pores either way: collision moves nodes, never roots or strand counts, and keeps
    // every segment at its strand's length / segments.
    ASSERT_EQ(groomOn.strandCount(), groomOff.strandCount()) << name;
    const auto n = static_cast<std::size_t>(groomOn.nodesPerStrand());
    for (std::size_t t = 0; t < groomOn.tileCount(); ++t)
    {
      const hair::StrandTile& a = groomOn.tile(t);
      const hair::StrandTile& b = groomOff.tile(t);
      ASSERT_EQ(a.strandCount(), b.strandCount());
      for (std::size_t s = 0; s < a.strandCount(); ++s)
      {
        ASSERT_EQ(a.nodes[s * n], b.nodes[s * n]) << name << ": a root moved";
        const float step = a.lengths[s] / static_cast<float>(n - 1);
        for (std::size_t i = 1; i < n; ++i)
        {
          const float segment = glm::length(a.nodes[s * n + i] - a.nodes[s * n + i - 1]);
          ASSERT_NEAR(segment, step, 1e-3f * step + 1e-6f) << name << ": strand " << s;
        }
      }
    }
  }
  if (meshes == 0)
  {
    GTEST_SKIP() << "no test meshes (install libcgal-demo)";
  }
  // The check above could fail: without collision the same fur goes through the models.
  EXPECT_GT(insideWithout, 0u);
}

TEST(SurfaceCollision, StrandsCombedIntoTheSkinLeaveItAtTheMinimumRootAngle)
{
  // A unit sphere combed straight down: the lower half's strands point into the skin.
  const hair::SphereSurface sphere(1.0f);
  hair::Style style = follicle::test::longFur(0.5f, 4.0f, true);
  style.mapping.kind = hair::MappingKind::Parametric;
  style.comb.image = hair::Image(128, 128, 3, 0.0f, hair::PixelEncoding::Float);
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      style.comb.image.at(x, y, 2) = -1.0f;
    }
  }
  style.growth.combScale = 4.0f;
  style.growth.gravity = 0.0f;
  style.collision.minRootAngle = 10.0f;
  const hair::Groom groom = hair::HairGrower(sphere, style).grow(2);
  ASSERT_GT(groom.strandCount(), 1000u);
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  const float lowest = std::sin(glm::radians(style.collision.minRootAngle));
  std::size_t combedDown = 0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      const glm::vec3 root = tile.nodes[s * n];
      const glm::vec3 first = glm::normalize(tile.nodes[s * n + 1] - root);
      const glm::vec3 normal = glm::normalize(root);
      // The sine of the angle above the tangent plane, with a little room for rounding.
      EXPECT_GE(glm::dot(first, normal), lowest - 1e-3f) << "strand rooted at " << root.z;
      combedDown += root.z < -0.2f ? 1 : 0;
      for (std::size_t i = 1; i < n; ++i)
      {
        ASSERT_GE(glm::length(tile.nodes[s * n + i]), 1.0f) << "a node inside the sphere";
      }
    }
  }
  EXPECT_GT(combedDown, 100u); // the lower half grew and was combed into the skin
}

TEST(SurfaceCollision, RegrowingATexelBlockEqualsAFullRegrowOnAnyThreadCount)
{
  const auto mesh = follicle::test::loadTestMesh("bunny00.off");
  if (!mesh)
  {
    GTEST_SKIP() << "no bunny00.off (install libcgal-demo)";
  }
  hair::Style style =
    follicle::test::longFur(0.12f * follicle::test::meshDiagonal(*mesh), 1.0f, true);
  const hair::HairGrower grower(*mesh, style);
  hair::Groom groom = grower.grow(2);
  EXPECT_TRUE(groom.identical(grower.grow(1)));
  // Paint a block shorter and sparser, regrow only it, and compare with growing from scratch.
  for (int y = 40; y < 72; ++y)
  {
    for (int x = 30; x < 70; ++x)
    {
      style.placement.image.at(x, y, 0) = 0.3f;
      style.placement.image.at(x, y, 1) = 0.4f;
    }
  }
  grower.regrow(groom, { 30, 40, 70, 72 }, 2);
  EXPECT_TRUE(groom.identical(grower.grow(1)));
  EXPECT_TRUE(groom.identical(hair::HairGrower(*mesh, style).grow(2)));
}
} // namespace
