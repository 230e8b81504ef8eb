// Isosurfaces of unstructured finite elements: every cell type and order against its own
// interpolant sampled finely (the truth), mixed meshes watertight, vertices on the level set,
// the same result on any thread count, and clear errors for bad cells.
#include "hair/core/Error.h"
#include "hair/iso/ElementMesh.h"
#include "hair/iso/Isosurface.h"
#include "hair/iso/ScalarField.h"
#include "hair/surface/MeshTopology.h"

#include "ElementBlocks.h"
#include "ProlateShell.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
using follicle::test::elementBlock;
using follicle::test::interpolate;
using follicle::test::resampleBlock;
using hair::CellType;

struct TypeCase
{
  const char* name;
  CellType type;
  int order;
};

const std::vector<TypeCase> kHigherOrder = {
  { "quadratic hexahedron (20 nodes)", CellType::QuadraticHexahedron, 2 },
  { "triquadratic hexahedron", CellType::TriquadraticHexahedron, 2 },
  { "Lagrange hexahedron order 2", CellType::LagrangeHexahedron, 2 },
  { "Lagrange hexahedron order 3", CellType::LagrangeHexahedron, 3 },
  { "quadratic tetrahedron", CellType::QuadraticTetra, 2 },
  { "Lagrange tetrahedron order 2", CellType::LagrangeTetrahedron, 2 },
  { "Lagrange tetrahedron order 3", CellType::LagrangeTetrahedron, 3 },
};

glm::dvec3 identity(const glm::dvec3& q)
{
  return q;
}

/// Random node values in [−1, 1], −1 on the block's border (so every surface is closed).
std::function<double(const glm::dvec3&, std::size_t)> randomInside(unsigned seed,
  const glm::dvec3& size)
{
  auto rng = std::make_shared<std::mt19937>(seed);
  return [rng, size](const glm::dvec3& q, std::size_t)
  {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double v = u(*rng);
    for (int a = 0; a < 3; ++a)
    {
      if (q[a] <= 0.0 || q[a] >= size[a])
      {
        return -1.0;
      }
    }
    return v;
  };
}

void expectClosedManifold(const hair::MeshTopology& t)
{
  EXPECT_EQ(t.boundaryEdges, 0u);
  EXPECT_EQ(t.nonManifoldEdges, 0u);
  EXPECT_EQ(t.misorientedEdges, 0u);
  EXPECT_EQ(t.degenerateFaces, 0u);
}

/// The block cell holding block coordinate q (hexahedral types: the cube; tetrahedral: the
/// Kuhn tetrahedron) and its VTK parametric coordinates.
std::pair<std::size_t, glm::dvec3> locate(CellType type, int nx, int ny, int nz, glm::dvec3 q)
{
  const int n[3] = { nx, ny, nz };
  glm::ivec3 e;
  glm::dvec3 r;
  for (int a = 0; a < 3; ++a)
  {
    e[a] = std::clamp(static_cast<int>(std::floor(q[a])), 0, n[a] - 1);
    r[a] = std::clamp(q[a] - e[a], 0.0, 1.0);
  }
  const std::size_t cube = static_cast<std::size_t>(e.x + nx * (e.y + ny * e.z));
  if (!follicle::test::isTetType(type))
  {
    return { cube, r };
  }
  std::array<int, 3> axes = { 0, 1, 2 };
  std::sort(axes.begin(), axes.end(), [&](int a, int b) { return r[a] > r[b]; });
  const auto kuhn = follicle::test::kuhnTetrahedra();
  std::size_t t = 0;
  for (; t < 6; ++t)
  {
    if (kuhn[t][1][axes[0]] == 1 && kuhn[t][2][axes[1]] == 1)
    {
      break;
    }
  }
  return { 6 * cube + t, glm::dvec3(r[axes[0]] - r[axes[1]], r[axes[1]] - r[axes[2]], r[axes[2]]) };
}
} // namespace

TEST(Elements, EveryHigherOrderTypeMatchesItsInterpolantSampledFinely)
{
  // Random node values: most elements hold several pieces, saddles and thin necks, the field
  // not trilinear in any element (an edge may be crossed twice).
  std::printf(
    "| element | truth χ, components | Follicle χ, components | elements, deepest level, "
    "undecided sub-cells | max |f − iso| at vertices |\n| --- | --- | --- | --- | --- |\n");
  for (const TypeCase& c : kHigherOrder)
  {
    SCOPED_TRACE(c.name);
    // Cubic fields this random have features 1/40 of an element across: their truth is
    // sampled finer, on smaller blocks.
    const bool cubic = c.order == 3;
    const int n = follicle::test::isTetType(c.type) || cubic ? 3 : 4;
    const int per = cubic ? 48 : 16;
    for (unsigned seed = 1; seed <= 2; ++seed)
    {
      const hair::ElementMesh mesh =
        elementBlock(c.type, c.order, n, n, n, identity, randomInside(seed, glm::dvec3(n)));
      const float iso = 0.05f;
      hair::IsosurfaceReport report;
      hair::IsosurfaceOptions options;
      options.threads = 1;
      const hair::TriangleMesh surface = hair::extractIsosurface(mesh, iso, options, &report);
      const hair::MeshTopology t = hair::computeMeshTopology(surface);
      expectClosedManifold(t);
      // The truth: the elements' interpolant sampled `per` times finer along each axis, as
      // trilinear cells (hexahedra) or linear Kuhn tetrahedra (tetrahedra).
      const hair::MeshTopology truth = follicle::test::isTetType(c.type)
        ? hair::computeMeshTopology(
            hair::extractIsosurface(follicle::test::resampleTetBlock(mesh, n, n, n, per), iso))
        : hair::computeMeshTopology(
            hair::extractIsosurface(resampleBlock(mesh, c.type, n, n, n, per), iso));
      EXPECT_EQ(t.components, truth.components) << "seed " << seed;
      EXPECT_EQ(t.eulerCharacteristic, truth.eulerCharacteristic) << "seed " << seed;
      EXPECT_EQ(report.brokenPatches, 0u);
      // Every vertex on the interpolant's level set.
      double worst = 0.0;
      for (const glm::vec3& v : surface.positions)
      {
        const auto [cell, r] = locate(c.type, n, n, n, glm::dvec3(v));
        worst = std::max(worst, std::abs(interpolate(mesh, cell, r).first - iso));
      }
      EXPECT_LT(worst, 1e-5);
      std::printf("| %s (seed %u) | %lld, %zu | %lld, %zu | %zu, %d, %zu | %.2g |\n",
        c.name,
        seed,
        truth.eulerCharacteristic,
        truth.components,
        t.eulerCharacteristic,
        t.components,
        report.higherOrderElements,
        report.deepestLevel,
        report.undecidedCells,
        worst);
    }
  }
}

TEST(Elements, LinearTetrahedraAndHexahedraMatchTheirInterpolants)
{
  for (const CellType type : { CellType::Tetra, CellType::Hexahedron })
  {
    const int n = 6;
    const hair::ElementMesh mesh =
      elementBlock(type, 1, n, n, n, identity, randomInside(9, glm::dvec3(n)));
    const hair::MeshTopology t = hair::computeMeshTopology(hair::extractIsosurface(mesh, 0.1f));
    expectClosedManifold(t);
    // The same interpolant on 4 times finer cells: trilinear cells on a regular grid for the
    // hexahedra, Kuhn tetrahedra for the tetrahedra (the same piecewise-linear function).
    const hair::MeshTopology truth = type == CellType::Tetra
      ? hair::computeMeshTopology(
          hair::extractIsosurface(follicle::test::resampleTetBlock(mesh, n, n, n, 4), 0.1f))
      : hair::computeMeshTopology(
          hair::extractIsosurface(resampleBlock(mesh, type, n, n, n, 8), 0.1f));
    EXPECT_EQ(t.components, truth.components);
    EXPECT_EQ(t.eulerCharacteristic, truth.eulerCharacteristic);
  }
}

TEST(Elements, MixedMeshesAreWatertight)
{
  // Hexahedra, pyramids, tetrahedra and wedges sharing faces, the quadrilaterals between
  // hexahedra and pyramids cut by the asymptotic decider on both sides.
  const auto place = [](const glm::dvec3& q)
  { return q + 0.1 * glm::dvec3(std::sin(1.3 * q.y), std::sin(1.1 * q.z), std::sin(0.9 * q.x)); };
  const hair::ElementMesh smooth = follicle::test::mixedBlock(4,
    4,
    place,
    [](const glm::dvec3& q)
    {
      const glm::dvec3 d = (q - glm::dvec3(3.5, 2.0, 2.0)) / glm::dvec3(3.0, 1.6, 1.6);
      return 1.0 - glm::length(d);
    });
  hair::IsosurfaceReport report;
  const hair::MeshTopology ellipsoid =
    hair::computeMeshTopology(hair::extractIsosurface(smooth, 0.0f, {}, &report));
  expectClosedManifold(ellipsoid);
  EXPECT_EQ(ellipsoid.components, 1u);
  EXPECT_EQ(ellipsoid.eulerCharacteristic, 2);
  EXPECT_GT(report.elements, 100u);
  // Random values: many pieces, ambiguous quadrilaterals everywhere.
  int ambiguous = 0;
  std::size_t pieces = 0;
  for (unsigned seed = 1; seed <= 4; ++seed)
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const hair::ElementMesh mesh = follicle::test::mixedBlock(5,
      5,
      place,
      [&](const glm::dvec3& q)
      {
        const double v = u(rng);
        return q.x <= 0 || q.y <= 0 || q.z <= 0 || q.x >= 7 || q.y >= 5 || q.z >= 5 ? -1.0 : v;
      });
    hair::IsosurfaceReport r;
    const hair::MeshTopology t =
      hair::computeMeshTopology(hair::extractIsosurface(mesh, 0.1f, {}, &r));
    expectClosedManifold(t);
    EXPECT_EQ(t.eulerCharacteristic % 2, 0);
    pieces += t.components;
    ambiguous += static_cast<int>(r.ambiguousFaces);
  }
  EXPECT_GT(ambiguous, 0);
  EXPECT_GT(pieces, 4u);
}

TEST(Elements, SameResultOnAnyThreadCount)
{
  for (const TypeCase& c : { kHigherOrder[1], kHigherOrder[6] })
  {
    const int n = 4;
    const hair::ElementMesh mesh =
      elementBlock(c.type, c.order, n, n, n, identity, randomInside(4, glm::dvec3(n)));
    hair::IsosurfaceOptions one;
    one.threads = 1;
    hair::IsosurfaceOptions four;
    four.threads = 4;
    const hair::TriangleMesh a = hair::extractIsosurface(mesh, 0.0f, one);
    const hair::TriangleMesh b = hair::extractIsosurface(mesh, 0.0f, four);
    ASSERT_GT(a.faces.size(), 500u);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.faces, b.faces);
  }
}

TEST(Elements, CurvedShellFollowsTheSmoothField)
{
  // The prolate-spheroidal shell as Lagrange hexahedra of order 3: node positions on the exact
  // shell, so the elements are curved; the wall bump's 0.5 level is a closed surface in the wall.
  using namespace follicle::test;
  const int nl = 3;
  const int nm = 8;
  const int nt = 16;
  const auto place = [&](const glm::dvec3& q)
  {
    const double lambda = kShellLambdaMin + (kShellLambdaMax - kShellLambdaMin) * q.x / nl;
    const double mu = kShellMuMin + (kShellMuMax - kShellMuMin) * q.y / nm;
    const double theta = 2.0 * std::numbers::pi * q.z / nt;
    return glm::dvec3(std::sinh(lambda) * std::sin(mu) * std::cos(theta),
      std::sinh(lambda) * std::sin(mu) * std::sin(theta),
      std::cosh(lambda) * std::cos(mu));
  };
  // Periodic in θ: the seam's nodes are shared, as a finite-element mesh's would be.
  const hair::ElementMesh mesh = elementBlock(
    CellType::LagrangeHexahedron,
    3,
    nl,
    nm,
    nt,
    place,
    [&](const glm::dvec3& q, std::size_t) { return wallBump(place(q)); },
    true);
  hair::IsosurfaceReport report;
  const hair::TriangleMesh surface = hair::extractIsosurface(mesh, 0.5f, {}, &report);
  const hair::MeshTopology t = hair::computeMeshTopology(surface);
  expectClosedManifold(t);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.eulerCharacteristic, 2);
  double worst = 0.0;
  for (std::size_t v = 0; v < surface.positions.size(); ++v)
  {
    const glm::dvec3 p(surface.positions[v]);
    const double h = 1e-5;
    const glm::dvec3 g(
      (wallBump(p + glm::dvec3(h, 0, 0)) - wallBump(p - glm::dvec3(h, 0, 0))) / (2 * h),
      (wallBump(p + glm::dvec3(0, h, 0)) - wallBump(p - glm::dvec3(0, h, 0))) / (2 * h),
      (wallBump(p + glm::dvec3(0, 0, h)) - wallBump(p - glm::dvec3(0, 0, h))) / (2 * h));
    worst = std::max(worst, std::abs(wallBump(p) - 0.5) / glm::length(g));
    EXPECT_GT(glm::dot(glm::dvec3(surface.normals[v]), -glm::normalize(g)), 0.8) << v;
  }
  // Cubic elements 0.13–0.32 across interpolate the Gaussian far better than trilinear ones.
  EXPECT_LT(worst, 0.01);
  std::printf("curved cubic shell: %zu triangles, deepest level %d, worst distance %.5f\n",
    surface.faces.size(),
    report.deepestLevel,
    worst);
}

TEST(Elements, CarriedFieldIsInterpolated)
{
  // Carry the x coordinate: the elements are isoparametric, so at every vertex the carried
  // value is the vertex's x.
  for (const TypeCase& c : { kHigherOrder[0], kHigherOrder[3], kHigherOrder[6] })
  {
    SCOPED_TRACE(c.name);
    const auto place = [](const glm::dvec3& q)
    { return q + 0.08 * glm::dvec3(std::sin(2 * q.y), std::sin(2 * q.z), std::sin(2 * q.x)); };
    const hair::ElementMesh mesh = elementBlock(c.type,
      c.order,
      3,
      3,
      3,
      place,
      [](const glm::dvec3& q, std::size_t)
      { return 1.0 - glm::length(q - glm::dvec3(1.5)) / 1.2; });
    std::vector<float> x;
    for (const glm::dvec3& p : mesh.nodes)
    {
      x.push_back(static_cast<float>(p.x));
    }
    hair::IsosurfaceOptions options;
    options.carry = &x;
    hair::IsosurfaceReport report;
    const hair::TriangleMesh surface = hair::extractIsosurface(mesh, 0.0f, options, &report);
    ASSERT_EQ(report.carried.size(), surface.positions.size());
    ASSERT_GT(surface.positions.size(), 50u);
    for (std::size_t v = 0; v < surface.positions.size(); ++v)
    {
      EXPECT_NEAR(report.carried[v], surface.positions[v].x, 1e-4);
    }
    expectClosedManifold(hair::computeMeshTopology(surface));
  }
}

TEST(Elements, BadCellsAreRefused)
{
  const auto expectError = [](const hair::ElementMesh& mesh, const std::string& words)
  {
    try
    {
      hair::extractIsosurface(mesh, 0.0f);
      ADD_FAILURE() << "no error for " << words;
    }
    catch (const hair::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  hair::ElementMesh good = elementBlock(CellType::Hexahedron,
    1,
    1,
    1,
    1,
    identity,
    [](const glm::dvec3& q, std::size_t) { return q.x - 0.5; });
  EXPECT_FALSE(hair::extractIsosurface(good, 0.0f).faces.empty());
  hair::ElementMesh wrongCount = good;
  wrongCount.connectivity.pop_back();
  wrongCount.offsets.back() -= 1;
  expectError(wrongCount, "cell 0 (hexahedron) has 7 nodes");
  hair::ElementMesh outOfRange = good;
  outOfRange.connectivity[3] = 99;
  expectError(outOfRange, "refers to node 99");
  hair::ElementMesh flat = good;
  for (glm::dvec3& p : flat.nodes)
  {
    p.z = 0.0;
  }
  expectError(flat, "degenerate");
  hair::ElementMesh folded = elementBlock(CellType::TriquadraticHexahedron,
    2,
    1,
    1,
    1,
    identity,
    [](const glm::dvec3& q, std::size_t) { return q.x - 0.5; });
  folded.nodes[folded.cell(0)[26]] = glm::dvec3(0.5, 0.5, 1.6); // the body centre pushed out
  expectError(folded, "degenerate");
  hair::ElementMesh lagrange = good;
  lagrange.types[0] = CellType::LagrangeHexahedron;
  lagrange.connectivity.resize(10, 0);
  lagrange.offsets.back() = 10;
  expectError(lagrange, "of order 1 to 3");
  hair::ElementMesh nan = good;
  nan.values[2] = std::nanf("");
  expectError(nan, "value 2 is not finite");
}
