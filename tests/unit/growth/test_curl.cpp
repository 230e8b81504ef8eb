// The curl map of issue 15 (growth/StrandShape): helices of the requested radius and turns per
// unit length measured from the grown nodes; no map (or zero curl) changes no strand; a painted
// curl texel regrown alone equals a full regrow on any thread count; long curly hair with
// collision on stays outside the surface by the exact inside test.
#include "AtlasSupport.h"
#include "CylinderHair.h"
#include "PenetrationCount.h"

#include "hair/analysis/InsideTest.h"
#include "hair/core/Rng.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/growth/StrandShape.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace
{
constexpr double kPi = 3.14159265358979323846;

/// Uniform hair of length 1 on a cylinder about Y, straight along each root's normal: gravity 0,
/// no comb, no jitter, no collision.
hair::Style straightStyle(int size, int segments)
{
  hair::Style style = follicle::test::uniformCylinderStyle(size, 0.5f, 1.0f);
  style.growth.segments = segments;
  style.growth.gravity = 0.0f;
  return style;
}

/// Radius and turns per unit length of the helix through @p points, fitted from the points
/// alone: the axis is their principal direction, the centre and radius a least-squares circle
/// (Kåsa) of their projections across it, the turns the slope of the unwrapped angle along it.
struct HelixFit
{
  double radius = 0.0;
  double turnsPerLength = 0.0;
};

HelixFit fitHelix(const std::vector<glm::dvec3>& points)
{
  glm::dvec3 mean(0.0);
  for (const glm::dvec3& p : points)
  {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  std::array<std::array<double, 3>, 3> cov{};
  for (const glm::dvec3& p : points)
  {
    const glm::dvec3 d = p - mean;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        cov[i][j] += d[i] * d[j];
      }
    }
  }
  glm::dvec3 axis = points.back() - points.front(); // a start; power iteration refines it
  for (int iteration = 0; iteration < 200; ++iteration)
  {
    glm::dvec3 next(0.0);
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        next[i] += cov[i][j] * axis[j];
      }
    }
    axis = glm::normalize(next);
  }
  const glm::dvec3 e1 = glm::normalize(glm::cross(
    axis, std::abs(axis.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 e2 = glm::cross(axis, e1);
  // Kåsa: x² + y² + D x + E y + F = 0 in the least-squares sense (3 × 3 normal equations).
  std::array<std::array<double, 4>, 3> m{};
  std::vector<glm::dvec3> local;
  for (const glm::dvec3& p : points)
  {
    const glm::dvec3 d = p - mean;
    const double x = glm::dot(d, e1);
    const double y = glm::dot(d, e2);
    local.emplace_back(x, y, glm::dot(d, axis));
    const std::array<double, 3> row{ x, y, 1.0 };
    const double rhs = -(x * x + y * y);
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        m[i][j] += row[i] * row[j];
      }
      m[i][3] += row[i] * rhs;
    }
  }
  for (int c = 0; c < 3; ++c) // Gauss–Jordan; the system is symmetric positive definite
  {
    for (int r = 0; r < 3; ++r)
    {
      if (r != c)
      {
        const double f = m[r][c] / m[c][c];
        for (int k = c; k < 4; ++k)
        {
          m[r][k] -= f * m[c][k];
        }
      }
    }
  }
  const double cx = -0.5 * m[0][3] / m[0][0];
  const double cy = -0.5 * m[1][3] / m[1][1];
  const double f = m[2][3] / m[2][2];
  HelixFit fit;
  fit.radius = std::sqrt(cx * cx + cy * cy - f);
  // Unwrapped angle against the axial coordinate: its slope / 2π is the turns per length.
  std::vector<double> angle;
  for (const glm::dvec3& p : local)
  {
    double a = std::atan2(p.y - cy, p.x - cx);
    if (!angle.empty())
    {
      while (a - angle.back() > kPi)
      {
        a -= 2.0 * kPi;
      }
      while (a - angle.back() < -kPi)
      {
        a += 2.0 * kPi;
      }
    }
    angle.push_back(a);
  }
  double sh = 0.0;
  double sa = 0.0;
  double shh = 0.0;
  double sha = 0.0;
  for (std::size_t i = 0; i < local.size(); ++i)
  {
    sh += local[i].z;
    sa += angle[i];
    shh += local[i].z * local[i].z;
    sha += local[i].z * angle[i];
  }
  const auto count = static_cast<double>(local.size());
  const double slope = (count * sha - sh * sa) / (count * shh - sh * sh);
  fit.turnsPerLength = std::abs(slope) / (2.0 * kPi);
  return fit;
}

TEST(Curl, UniformCurlMapGrowsHelicesOfTheRequestedRadiusAndTurns)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  const int segments = 80;
  hair::Style style = straightStyle(32, segments);
  style.growth.maxCurlRadius = 0.1f;
  style.growth.maxCurlFrequency = 8.0f;
  style.growth.maxFrizz = 1.0f;
  style.curlMap.image = hair::Image(16, 16, 3, 0.0f, hair::PixelEncoding::Float);
  for (int y = 0; y < 16; ++y)
  {
    for (int x = 0; x < 16; ++x)
    {
      style.curlMap.image.at(x, y, 0) = 0.5f; // radius 0.05
      style.curlMap.image.at(x, y, 1) = 0.5f; // 4 turns per unit length
    }
  }
  const hair::Groom groom = hair::HairGrower(mesh, style).grow(2);
  ASSERT_GT(groom.strandCount(), 100u);
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  const double step = 1.0 / segments;
  const double ramp = std::max(0.05, 2.0 * step);
  std::size_t strands = 0;
  double worstRadius = 0.0;
  double worstTurns = 0.0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      ASSERT_FLOAT_EQ(tile.lengths[s], 1.0f);
      std::vector<glm::dvec3> points;
      for (std::size_t k = 0; k < n; ++k)
      {
        if (static_cast<double>(k) * step > ramp + 1e-9) // past the ramp at the root
        {
          points.emplace_back(tile.nodes[s * n + k]);
        }
      }
      const HelixFit fit = fitHelix(points);
      worstRadius = std::max(worstRadius, std::abs(fit.radius / 0.05 - 1.0));
      worstTurns = std::max(worstTurns, std::abs(fit.turnsPerLength / 4.0 - 1.0));
      ++strands;
    }
  }
  EXPECT_LT(worstRadius, 0.05) << strands << " strands";
  EXPECT_LT(worstTurns, 0.05) << strands << " strands";
}

TEST(Curl, RootsStayAndTheRampStartsAtTheSkin)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style straight = straightStyle(16, 20);
  hair::Style curly = straight;
  curly.growth.maxCurlRadius = 0.2f;
  curly.growth.maxCurlFrequency = 3.0f;
  curly.growth.maxFrizz = 0.02f;
  curly.curlMap.image = hair::Image(8, 8, 3, 1.0f);
  const hair::Groom a = hair::HairGrower(mesh, straight).grow(1);
  const hair::Groom b = hair::HairGrower(mesh, curly).grow(1);
  ASSERT_EQ(a.strandCount(), b.strandCount());
  const auto n = static_cast<std::size_t>(a.nodesPerStrand());
  std::size_t moved = 0;
  for (std::size_t t = 0; t < a.tileCount(); ++t)
  {
    const hair::StrandTile& ta = a.tile(t);
    const hair::StrandTile& tb = b.tile(t);
    ASSERT_EQ(ta.strandCount(), tb.strandCount());
    for (std::size_t s = 0; s < ta.strandCount(); ++s)
    {
      ASSERT_EQ(ta.nodes[s * n], tb.nodes[s * n]) << "a root moved";
      // Node 1 is within the ramp (w = 0.05 / 0.2): it moves by at most a quarter of the radius
      // plus the frizz.
      EXPECT_LE(glm::length(tb.nodes[s * n + 1] - ta.nodes[s * n + 1]), 0.25f * 0.2f + 0.02f);
      for (std::size_t k = 1; k < n; ++k)
      {
        moved += glm::length(tb.nodes[s * n + k] - ta.nodes[s * n + k]) > 1e-3f ? 1 : 0;
      }
      EXPECT_EQ(ta.colours[s], tb.colours[s]);
    }
  }
  EXPECT_GT(moved, b.strandCount() * (n - 2)); // it did curl
}

TEST(Curl, NoCurlMapOrZeroCurlChangesNoStrandBitForBit)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style plain = straightStyle(32, 15);
  plain.growth.gravity = 1.0f;
  plain.growth.directionJitter = 0.2f;
  plain.growth.lengthJitter = 0.2f;
  plain.growth.colourJitter = 0.1f;
  plain.volume.kind = hair::VolumeKind::Fitted;
  plain.collision.enabled = true;
  const hair::Groom reference = hair::HairGrower(mesh, plain).grow(2);
  ASSERT_GT(reference.strandCount(), 100u);

  // Scales set, no map: nothing reads them.
  hair::Style scalesOnly = plain;
  scalesOnly.growth.maxCurlRadius = 0.3f;
  scalesOnly.growth.maxCurlFrequency = 2.0f;
  scalesOnly.growth.maxFrizz = 0.1f;
  EXPECT_TRUE(hair::HairGrower(mesh, scalesOnly).grow(2).identical(reference));

  // A map of zero curl and frizz, and a map with zero scales: every strand as without the map.
  hair::Style zeroMap = scalesOnly;
  zeroMap.curlMap.image = hair::Image(8, 8, 3, 0.0f);
  EXPECT_TRUE(hair::HairGrower(mesh, zeroMap).grow(2).identical(reference));
  hair::Style zeroScales = plain;
  zeroScales.curlMap.image = hair::Image(8, 8, 3, 1.0f);
  EXPECT_TRUE(hair::HairGrower(mesh, zeroScales).grow(2).identical(reference));

  // Curl painted on the left half of the map: the right half's strands stay bit for bit.
  hair::Style half = scalesOnly;
  half.curlMap.image = hair::Image(8, 8, 3, 0.0f);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 4; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        half.curlMap.image.at(x, y, c) = 1.0f;
      }
    }
  }
  const hair::Groom curled = hair::HairGrower(mesh, half).grow(2);
  ASSERT_EQ(curled.strandCount(), reference.strandCount());
  const auto n = static_cast<std::size_t>(reference.nodesPerStrand());
  std::size_t same = 0;
  std::size_t changed = 0;
  for (std::size_t t = 0; t < reference.tileCount(); ++t)
  {
    const hair::StrandTile& a = reference.tile(t);
    const hair::StrandTile& b = curled.tile(t);
    ASSERT_EQ(a.strandCount(), b.strandCount());
    for (std::size_t s = 0; s < a.strandCount(); ++s)
    {
      bool equal = true;
      for (std::size_t k = 0; k < n; ++k)
      {
        equal = equal && a.nodes[s * n + k] == b.nodes[s * n + k];
      }
      if (a.rootUvs[s].x >= 0.5f)
      {
        EXPECT_TRUE(equal) << "an uncurled strand changed at u = " << a.rootUvs[s].x;
      }
      else
      {
        changed += equal ? 0 : 1;
      }
      same += equal ? 1 : 0;
    }
  }
  EXPECT_GT(changed, 0u);
  EXPECT_GT(same, 0u);
}

TEST(Curl, IncrementalRegrowOfPaintedCurlEqualsFullRegrowOnAnyThreadCount)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = straightStyle(64, 15);
  style.growth.gravity = 1.0f;
  style.growth.directionJitter = 0.1f;
  style.growth.maxCurlRadius = 0.1f;
  style.growth.maxCurlFrequency = 4.0f;
  style.growth.maxFrizz = 0.02f;
  style.volume.kind = hair::VolumeKind::Fitted;
  style.collision.enabled = true;
  style.curlMap.image = hair::Image(40, 56, 3, 0.5f); // another resolution than placement
  const hair::HairGrower grower(mesh, style);
  hair::Groom incremental = grower.grow(2);
  EXPECT_TRUE(incremental.identical(grower.grow(1)));
  EXPECT_TRUE(incremental.identical(grower.grow(3)));
  hair::KeyedRandom rng(11);
  for (int edit = 0; edit < 30; ++edit)
  {
    hair::Image& image = style.curlMap.image;
    const int x = static_cast<int>(rng.uniform() * static_cast<float>(image.width()));
    const int y = static_cast<int>(rng.uniform() * static_cast<float>(image.height()));
    for (int c = 0; c < 3; ++c)
    {
      image.at(x, y, c) = rng.uniform();
    }
    const hair::TexelRect rect =
      grower.placementRectForMapRect({ x, y, x + 1, y + 1 }, image.width(), image.height());
    EXPECT_FALSE(grower.regrow(incremental, rect, 1 + edit % 2).empty());
  }
  EXPECT_TRUE(incremental.identical(grower.grow(2)));
  EXPECT_TRUE(incremental.identical(grower.grow(1)));
  EXPECT_TRUE(incremental.identical(hair::HairGrower(mesh, style).grow(2)));
}

TEST(Curl, CurledNodesKeepTheBoundingVolumesRule)
{
  // A sphere that holds the roots near the cylinder's middle and not those near its ends: strands
  // rooted inside it and outside it.
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = straightStyle(32, 24);
  style.growth.gravity = 1.0f;
  style.growth.maxCurlRadius = 0.3f;
  style.growth.maxCurlFrequency = 3.0f;
  style.growth.maxFrizz = 0.05f;
  style.curlMap.image = hair::Image(8, 8, 3, 1.0f);
  style.volume.kind = hair::VolumeKind::Explicit;
  style.volume.volume = hair::BoundingVolume::sphere(glm::vec3(0.0f), 5.6f);
  const hair::Groom groom = hair::HairGrower(mesh, style).grow(2);
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  std::size_t rootedInside = 0;
  std::size_t inside = 0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      const glm::vec3* nodes = tile.nodes.data() + s * n;
      rootedInside += style.volume.volume.level(nodes[0]) < 1.0f ? 1 : 0;
      inside += hair::nodesInsideVolume(style.volume.volume, nodes, n);
    }
  }
  EXPECT_GT(rootedInside, 0u);
  EXPECT_LT(rootedInside, groom.strandCount());
  EXPECT_EQ(inside, 0u);
}

/// Long uniform fur with collision on, spherical mapping, gravity on; curled or not.
hair::Style longCurlyHair(float length, float maxDensity, bool withCurl)
{
  hair::Style style = follicle::test::longFur(length, maxDensity, true, 31);
  if (withCurl)
  {
    style.growth.maxCurlRadius = 0.06f * length;
    style.growth.maxCurlFrequency = 5.0f / length;
    style.growth.maxFrizz = 0.01f * length;
    style.curlMap.image = hair::Image(16, 16, 3, 1.0f);
  }
  return style;
}

TEST(Curl, LongCurlyHairWithCollisionStaysOutsideTheHeadAndBunny)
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
    const hair::Style probeStyle = longCurlyHair(length, 1.0f, true); // the grower keeps it
    const hair::HairGrower probe(*mesh, probeStyle);
    const auto density = static_cast<float>(8000.0 / probe.expectedStrandCount());
    const hair::Style curly = longCurlyHair(length, density, true);
    const hair::Groom groom = hair::HairGrower(*mesh, curly).grow(2);
    ASSERT_GT(groom.strandCount(), 4000u) << name;
    EXPECT_EQ(follicle::test::nodesInside(groom, inside), 0u) << name;

    // The check could fail: the same curl put on the collided centre lines with no care for
    // the surface sends nodes inside.
    hair::Groom careless = hair::HairGrower(*mesh, longCurlyHair(length, density, false)).grow(2);
    ASSERT_EQ(careless.strandCount(), groom.strandCount()) << name;
    hair::CurlParameters parameters;
    parameters.segments = curly.growth.segments;
    for (std::size_t t = 0; t < careless.tileCount(); ++t)
    {
      hair::StrandTile& tile = careless.tile(t);
      std::vector<hair::StrandSeed> seeds(tile.strandCount());
      std::vector<hair::CurlSeed> curls(tile.strandCount());
      for (std::size_t s = 0; s < seeds.size(); ++s)
      {
        seeds[s].length = tile.lengths[s];
        curls[s] = { curly.growth.maxCurlRadius,
          curly.growth.maxCurlFrequency,
          curly.growth.maxFrizz,
          hair::hashKey(t, s) };
      }
      hair::shapeStrands(seeds, curls, parameters, tile.nodes.data());
    }
    EXPECT_GT(follicle::test::nodesInside(careless, inside), 0u) << name;
  }
  if (meshes == 0)
  {
    GTEST_SKIP() << "no test meshes (install libcgal-demo)";
  }
}
} // namespace
