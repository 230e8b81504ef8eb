// The left ventricle of tests/support/HeartModel.h (cubic Lagrange hexahedra in prolate
// spheroidal coordinates): isosurfaces of circumferential strain in the healthy heart and in
// the one with an infarct, checked against the model itself. Where the infarct lost its
// contraction the mid-wall strain surface gets a hole (its rim on the endocardium) and a
// surface of stretched tissue (E_cc = 0) appears that the healthy heart has not; elsewhere
// the two hearts' surfaces agree. Boundaries lie only on the wall's own boundary.
#include "hair/iso/ElementMesh.h"
#include "hair/iso/Isosurface.h"
#include "hair/surface/MeshTopology.h"

#include "HeartModel.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace
{
using follicle::test::HeartPoint;

struct Boundary
{
  std::vector<std::vector<std::uint32_t>> loops; ///< vertex chains of boundary edges
};

/// The boundary edges (one face) chained into loops.
Boundary boundaryLoops(const hair::TriangleMesh& mesh)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& f : mesh.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ f[static_cast<std::size_t>(k)], f[static_cast<std::size_t>((k + 1) % 3)] }];
    }
  }
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [edge, count] : directed)
  {
    if (directed.find({ edge.second, edge.first }) == directed.end())
    {
      next[edge.first] = edge.second;
    }
  }
  Boundary b;
  std::set<std::uint32_t> seen;
  for (const auto& [start, unused] : next)
  {
    if (seen.count(start) != 0)
    {
      continue;
    }
    std::vector<std::uint32_t> loop;
    std::uint32_t v = start;
    while (seen.insert(v).second)
    {
      loop.push_back(v);
      const auto it = next.find(v);
      if (it == next.end())
      {
        break;
      }
      v = it->second;
    }
    b.loops.push_back(loop);
  }
  return b;
}

double faceArea(const hair::TriangleMesh& mesh, const std::array<std::uint32_t, 3>& f)
{
  const glm::dvec3 a(mesh.positions[f[0]]);
  const glm::dvec3 b(mesh.positions[f[1]]);
  const glm::dvec3 c(mesh.positions[f[2]]);
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}

glm::dvec3 centroid(const hair::TriangleMesh& mesh, const std::array<std::uint32_t, 3>& f)
{
  return (glm::dvec3(mesh.positions[f[0]]) + glm::dvec3(mesh.positions[f[1]]) +
           glm::dvec3(mesh.positions[f[2]])) /
    3.0;
}

/// Manifold, oriented, no degenerate faces, and open only on the wall's boundary; vertices on
/// the model's level set within @p tolerance (the interpolation error of the cubic elements).
void expectSoundSurface(const hair::TriangleMesh& mesh, float iso, bool infarct, double tolerance)
{
  const hair::MeshTopology t = hair::computeMeshTopology(mesh);
  EXPECT_EQ(t.nonManifoldEdges, 0u);
  EXPECT_EQ(t.misorientedEdges, 0u);
  EXPECT_EQ(t.degenerateFaces, 0u);
  double worstBoundary = 0.0;
  for (const auto& loop : boundaryLoops(mesh).loops)
  {
    for (const std::uint32_t v : loop)
    {
      worstBoundary = std::max(worstBoundary,
        follicle::test::heartBoundaryDistance(follicle::test::heartWallPoint(mesh.positions[v])));
    }
  }
  EXPECT_LT(worstBoundary, 2e-3) << "a boundary edge inside the wall: a hole";
  double worstLevel = 0.0;
  for (const glm::vec3& p : mesh.positions)
  {
    worstLevel = std::max(worstLevel,
      std::abs(
        follicle::test::circumferentialStrain(follicle::test::heartWallPoint(p), infarct) - iso));
  }
  EXPECT_LT(worstLevel, tolerance) << "vertices off the model's level set";
}
} // namespace

TEST(Heart, MidWallStrainSurfaceHasAHoleOnlyWhereTheInfarctIs)
{
  const float iso = -0.2f;
  const hair::ElementMesh healthy = follicle::test::heartMesh(false);
  const hair::ElementMesh infarct = follicle::test::heartMesh(true);
  hair::IsosurfaceReport healthyReport;
  hair::IsosurfaceReport infarctReport;
  const hair::TriangleMesh h = hair::extractIsosurface(healthy, iso, {}, &healthyReport);
  const hair::TriangleMesh s = hair::extractIsosurface(infarct, iso, {}, &infarctReport);
  ASSERT_FALSE(h.faces.empty());
  ASSERT_FALSE(s.faces.empty());
  EXPECT_EQ(healthyReport.undecidedCells, 0u);
  EXPECT_EQ(infarctReport.undecidedCells, 0u);
  expectSoundSurface(h, iso, false, 4e-3);
  expectSoundSurface(s, iso, true, 4e-3);

  // Healthy: one cup open at the apex and the base (two rims, χ = 0). Infarct: the same cup
  // with a hole (three rims, χ = −1), the hole's rim on the endocardium inside the infarct.
  const hair::MeshTopology ht = hair::computeMeshTopology(h);
  const hair::MeshTopology st = hair::computeMeshTopology(s);
  EXPECT_EQ(ht.components, 1u);
  EXPECT_EQ(st.components, 1u);
  EXPECT_EQ(ht.eulerCharacteristic, 0);
  EXPECT_EQ(st.eulerCharacteristic, -1);
  EXPECT_EQ(boundaryLoops(h).loops.size(), 2u);
  const Boundary rims = boundaryLoops(s);
  ASSERT_EQ(rims.loops.size(), 3u);
  int holeRims = 0;
  for (const auto& loop : rims.loops)
  {
    double lowest = 1.0;
    double deepest = 0.0;
    for (const std::uint32_t v : loop)
    {
      const HeartPoint p = follicle::test::heartWallPoint(s.positions[v]);
      lowest = std::min(lowest, follicle::test::infarctWeight(p));
      deepest = std::max(deepest, std::abs(p.depth));
    }
    std::printf("rim of %zu vertices: lowest infarct weight %.3f, deepest %.4f\n",
      loop.size(),
      lowest,
      deepest);
    if (lowest > 0.03)
    {
      ++holeRims;
      EXPECT_LT(deepest, 2e-3) << "the hole's rim lies on the endocardium";
    }
  }
  EXPECT_EQ(holeRims, 1);

  // Areas: equal far from the infarct, and the infarct's core holds no surface.
  double healthyFar = 0.0;
  double infarctFar = 0.0;
  double healthyCore = 0.0;
  double infarctCore = 0.0;
  for (int which = 0; which < 2; ++which)
  {
    const hair::TriangleMesh& m = which == 0 ? h : s;
    for (const auto& f : m.faces)
    {
      const double w =
        follicle::test::infarctWeight(follicle::test::heartWallPoint(centroid(m, f)));
      const double a = faceArea(m, f);
      (which == 0 ? healthyFar : infarctFar) += w < 1e-3 ? a : 0.0;
      (which == 0 ? healthyCore : infarctCore) += w > 0.5 ? a : 0.0;
    }
  }
  EXPECT_NEAR(infarctFar, healthyFar, 0.01 * healthyFar);
  EXPECT_GT(healthyCore, 0.05 * healthyFar);
  EXPECT_LT(infarctCore, 0.02 * healthyCore);
}

TEST(Heart, StretchedTissueOnlyInTheInfarct)
{
  // E_cc ≥ 0 (the dead wall stretched instead of shortening): none in the healthy heart; in
  // the infarct, one patch inside the infarct's core, reaching both wall surfaces' boundary.
  const hair::ElementMesh healthy = follicle::test::heartMesh(false);
  const hair::ElementMesh infarct = follicle::test::heartMesh(true);
  EXPECT_TRUE(hair::extractIsosurface(healthy, 0.0f).faces.empty());
  hair::IsosurfaceReport report;
  const hair::TriangleMesh s = hair::extractIsosurface(infarct, 0.0f, {}, &report);
  ASSERT_FALSE(s.faces.empty());
  EXPECT_EQ(report.undecidedCells, 0u);
  expectSoundSurface(s, 0.0f, true, 4e-3);
  EXPECT_EQ(hair::computeMeshTopology(s).components, 1u);
  double lowest = 1.0;
  for (const glm::vec3& p : s.positions)
  {
    lowest = std::min(lowest, follicle::test::infarctWeight(follicle::test::heartWallPoint(p)));
  }
  EXPECT_GT(lowest, 0.3);
}

TEST(Heart, SameSurfaceOnAnyThreadCount)
{
  const hair::ElementMesh infarct = follicle::test::heartMesh(true);
  hair::IsosurfaceOptions one;
  one.threads = 1;
  hair::IsosurfaceOptions four;
  four.threads = 4;
  const hair::TriangleMesh a = hair::extractIsosurface(infarct, -0.15f, one);
  const hair::TriangleMesh b = hair::extractIsosurface(infarct, -0.15f, four);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.faces, b.faces);
  EXPECT_TRUE(std::equal(a.positions.begin(), a.positions.end(), b.positions.begin()));
}
