// Isosurfaces of trilinear fields: topology against refinement and flood fill, watertightness,
// normals, curvilinear hexahedra, determinism.
#include "hair/core/Error.h"
#include "hair/iso/Isosurface.h"
#include "hair/iso/ScalarField.h"
#include "hair/surface/MeshTopology.h"

#include "PaddedCell.h"
#include "ProlateShell.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

namespace
{
using hair::RegularGrid;

RegularGrid sampleGrid(int n, double lo, double hi, const std::function<double(glm::dvec3)>& f)
{
  RegularGrid grid;
  grid.dims = { n, n, n };
  grid.origin = glm::dvec3(lo);
  grid.spacing = glm::dvec3((hi - lo) / (n - 1));
  grid.values.resize(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        grid.values[grid.index(i, j, k)] = static_cast<float>(f(grid.point(i, j, k)));
      }
    }
  }
  return grid;
}

/// The trilinear interpolant of @p grid sampled @p factor times finer.
RegularGrid refine(const RegularGrid& grid, int factor)
{
  RegularGrid fine;
  for (int a = 0; a < 3; ++a)
  {
    fine.dims[static_cast<std::size_t>(a)] =
      (grid.dims[static_cast<std::size_t>(a)] - 1) * factor + 1;
  }
  fine.origin = grid.origin;
  fine.spacing = grid.spacing / static_cast<double>(factor);
  fine.values.resize(static_cast<std::size_t>(fine.dims[0]) * fine.dims[1] * fine.dims[2]);
  for (int k = 0; k < fine.dims[2]; ++k)
  {
    for (int j = 0; j < fine.dims[1]; ++j)
    {
      for (int i = 0; i < fine.dims[0]; ++i)
      {
        const int c[3] = { std::min(i / factor, grid.dims[0] - 2),
          std::min(j / factor, grid.dims[1] - 2),
          std::min(k / factor, grid.dims[2] - 2) };
        const double t[3] = { double(i - c[0] * factor) / factor,
          double(j - c[1] * factor) / factor,
          double(k - c[2] * factor) / factor };
        double v = 0.0;
        for (int corner = 0; corner < 8; ++corner)
        {
          const int o[3] = { corner & 1, (corner >> 1) & 1, (corner >> 2) & 1 };
          double w = 1.0;
          for (int a = 0; a < 3; ++a)
          {
            w *= o[a] != 0 ? t[a] : 1.0 - t[a];
          }
          v += w * grid.values[grid.index(c[0] + o[0], c[1] + o[1], c[2] + o[2])];
        }
        fine.values[fine.index(i, j, k)] = static_cast<float>(v);
      }
    }
  }
  return fine;
}

void expectClosedManifold(const hair::MeshTopology& t)
{
  EXPECT_EQ(t.boundaryEdges, 0u);
  EXPECT_EQ(t.nonManifoldEdges, 0u);
  EXPECT_EQ(t.misorientedEdges, 0u);
  EXPECT_EQ(t.degenerateFaces, 0u);
}

using follicle::test::paddedCell;

/// Connected components of {f ≥ 0} and {f < 0} of the trilinear cell, by flood fill of an n³
/// sampling.
std::pair<int, int> floodComponents(const std::array<float, 8>& d, int n)
{
  std::vector<signed char> side(static_cast<std::size_t>(n) * n * n);
  std::vector<int> label(side.size(), -1);
  const auto at = [n](int i, int j, int k)
  { return static_cast<std::size_t>(i + n * (j + n * k)); };
  const auto& corner = hair::kHexCorners;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double p[3] = { double(i) / (n - 1), double(j) / (n - 1), double(k) / (n - 1) };
        double v = 0.0;
        for (int c = 0; c < 8; ++c)
        {
          double w = 1.0;
          for (int a = 0; a < 3; ++a)
          {
            w *= corner[c][a] != 0 ? p[a] : 1.0 - p[a];
          }
          v += w * d[static_cast<std::size_t>(c)];
        }
        side[at(i, j, k)] = v >= 0.0 ? 1 : 0;
      }
    }
  }
  int counts[2] = { 0, 0 };
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < side.size(); ++s)
  {
    if (label[s] >= 0)
    {
      continue;
    }
    ++counts[side[s]];
    label[s] = 1;
    stack.push_back(s);
    while (!stack.empty())
    {
      const std::size_t x = stack.back();
      stack.pop_back();
      const int i = static_cast<int>(x % n);
      const int j = static_cast<int>((x / n) % n);
      const int k = static_cast<int>(x / (static_cast<std::size_t>(n) * n));
      const int nb[6][3] = { { i - 1, j, k },
        { i + 1, j, k },
        { i, j - 1, k },
        { i, j + 1, k },
        { i, j, k - 1 },
        { i, j, k + 1 } };
      for (const auto& q : nb)
      {
        if (q[0] < 0 || q[1] < 0 || q[2] < 0 || q[0] >= n || q[1] >= n || q[2] >= n)
        {
          continue;
        }
        const std::size_t y = at(q[0], q[1], q[2]);
        if (label[y] < 0 && side[y] == side[x])
        {
          label[y] = 1;
          stack.push_back(y);
        }
      }
    }
  }
  return { counts[1], counts[0] };
}

RegularGrid singleCell(const std::array<float, 8>& d)
{
  RegularGrid grid;
  grid.dims = { 2, 2, 2 };
  grid.values.resize(8);
  const auto& corner = hair::kHexCorners;
  for (int c = 0; c < 8; ++c)
  {
    grid.values[grid.index(corner[c][0], corner[c][1], corner[c][2])] =
      d[static_cast<std::size_t>(c)];
  }
  return grid;
}

// One representative cell per ambiguous Marching Cubes case and sub-case (Chernyaev's MC33
// configurations), values relative to the isovalue 0.
struct NamedCell
{
  const char* name;
  std::array<float, 8> d;
};
const std::vector<NamedCell> kAmbiguousCells = {
  { "3.1 face separates", { 1, -1.2f, 1, -1.2f, -1, -1, -1, -1 } },
  { "3.2 face joins", { 1, -0.2f, 1, -0.2f, -1, -1, -1, -1 } },
  { "4.1.1 two caps", { 1, -1, -1, -1, -1, -1, 1, -1 } },
  { "4.1.2 tunnel", { 1, -0.1f, -0.1f, -0.1f, -0.1f, -0.1f, 1, -0.1f } },
  { "6.1.1", { 1, 1, -1, -1, -1, -1, 1, -1 } },
  { "6.1.2 tunnel", { 1, 1, -0.1f, -0.4f, -0.4f, -0.1f, 1, -0.4f } },
  { "6.2 face joins", { 1, 1, -0.2f, -1, -1, -0.2f, 1, -1 } },
  { "7.1", { 1, -1, 1, -1, -1, -1, -1, 1 } },
  { "7.2", { 1, -0.2f, 1, -1, -0.2f, -1, -1, 1 } },
  { "7.3", { 1, -0.2f, 1, -0.2f, -0.2f, -1, -1, 1 } },
  { "7.4.1", { 1, -0.3f, 1, -0.3f, -0.3f, -1, -0.3f, 1 } },
  { "7.4.2 tunnel", { 1, -0.2f, 1, -0.2f, -0.2f, -0.05f, -0.2f, 1 } },
  { "10.1.1", { 1, -1, -1, 1, -1, 1, 1, -1 } },
  { "10.1.2 tunnel", { 1, -0.1f, -0.1f, 1, -0.1f, 1, 1, -0.1f } },
  { "10.2", { 1, -0.5f, -1, 0.2f, -1, 0.2f, 1, -0.5f } },
  { "12.1.1", { 1, 1, -1, -1, -1, -1, 1, 1 } },
  { "12.1.2 tunnel", { 1, 1, -0.1f, -0.3f, -0.3f, -0.1f, 1, 1 } },
  { "12.2", { 1, 1, -0.2f, -1, -1, -0.2f, 1, 1 } },
  { "13.1", { 1, -1, 1, -1, -1, 1, -1, 1 } },
  { "13.1 inverse", { -1, 1, -1, 1, 1, -1, 1, -1 } },
  { "13.2", { 1, -0.2f, 1, -0.2f, -1, 1, -1, 1 } },
  { "13.5 centre", { 1.2f, -1, 1, -1, -1, 1, -1, 1.1f } },
};

hair::MeshTopology topologyOf(const RegularGrid& grid, float iso = 0.0f, int threads = 1)
{
  hair::IsosurfaceOptions options;
  options.threads = threads;
  return hair::computeMeshTopology(hair::extractIsosurface(grid, iso, options));
}
} // namespace

TEST(Isosurface, EmptyOutsideTheRangeAndClosedSphere)
{
  const RegularGrid grid =
    sampleGrid(17, -1.0, 1.0, [](glm::dvec3 p) { return 0.7 - glm::length(p); });
  EXPECT_TRUE(hair::extractIsosurface(grid, 5.0f).faces.empty());
  EXPECT_TRUE(hair::extractIsosurface(grid, -5.0f).faces.empty());
  const hair::TriangleMesh mesh = hair::extractIsosurface(grid, 0.0f);
  const hair::MeshTopology t = hair::computeMeshTopology(mesh);
  expectClosedManifold(t);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.eulerCharacteristic, 2);
  // On the sphere, with outward normals and outward faces (the inside is the higher values).
  ASSERT_TRUE(mesh.hasNormals());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
  {
    EXPECT_NEAR(glm::length(mesh.positions[v]), 0.7f, 0.02f);
    EXPECT_GT(glm::dot(mesh.normals[v], glm::normalize(mesh.positions[v])), 0.95f);
  }
  for (const auto& f : mesh.faces)
  {
    const glm::vec3 n = glm::cross(
      mesh.positions[f[1]] - mesh.positions[f[0]], mesh.positions[f[2]] - mesh.positions[f[0]]);
    EXPECT_GT(glm::dot(n, mesh.positions[f[0]]), 0.0f);
  }
}

TEST(Isosurface, EveryCaseOfOneCellMatchesFloodFill)
{
  // Each surface piece of a cell lies between one inside and one outside region of the cell, and
  // they form a tree: pieces = inside regions + outside regions − 1. Each piece is a sphere with
  // as many holes as loops, so χ = 2·pieces − loops; loops = boundary components.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial)
  {
    std::array<float, 8> d{};
    for (float& v : d)
    {
      v = u(rng);
      v = std::abs(v) < 0.02f ? 0.02f : v;
    }
    // Near-ties of the asymptotic decider are beyond what sampling resolves.
    const int face[6][4] = {
      { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 3, 0, 4, 7 }, { 1, 2, 6, 5 }
    };
    bool nearTie = false;
    for (const auto& f : face)
    {
      const float p02 = d[f[0]] * d[f[2]];
      const float p13 = d[f[1]] * d[f[3]];
      nearTie = nearTie || (p02 > 0 && p13 > 0 && std::abs(p02 - p13) < 0.03f * std::max(p02, p13));
    }
    if (nearTie)
    {
      continue;
    }
    const auto [inCoarse, outCoarse] = floodComponents(d, 16);
    const auto [inFine, outFine] = floodComponents(d, 28);
    if (inCoarse != inFine || outCoarse != outFine || inFine == 0 || outFine == 0)
    {
      continue; // too thin to resolve by sampling, or no surface
    }
    hair::IsosurfaceReport report;
    const hair::TriangleMesh mesh = hair::extractIsosurface(singleCell(d), 0.0f, {}, &report);
    const hair::MeshTopology t = hair::computeMeshTopology(mesh);
    EXPECT_EQ(t.nonManifoldEdges, 0u);
    EXPECT_EQ(t.misorientedEdges, 0u);
    EXPECT_EQ(static_cast<int>(t.components), inFine + outFine - 1) << "trial " << trial;
    // A disc has χ = 1, a tube χ = 0.
    EXPECT_EQ(t.eulerCharacteristic,
      static_cast<long long>(t.components) - static_cast<long long>(report.tunnels))
      << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 240);
}

TEST(Isosurface, AmbiguousCasesAreClosedAndMatchRefinement)
{
  for (const NamedCell& cell : kAmbiguousCells)
  {
    SCOPED_TRACE(cell.name);
    const RegularGrid grid = paddedCell(cell.d);
    const hair::MeshTopology coarse = topologyOf(grid);
    expectClosedManifold(coarse);
    // Sampled 8 times finer, the interpolant's saddles are resolved: same surface topology.
    const hair::MeshTopology fine = topologyOf(refine(grid, 8));
    expectClosedManifold(fine);
    EXPECT_EQ(coarse.components, fine.components);
    EXPECT_EQ(coarse.eulerCharacteristic, fine.eulerCharacteristic);
  }
}

TEST(Isosurface, EachAmbiguousCaseMatchesFloodFill)
{
  // The sign patterns of Marching Cubes' ambiguous cases (inside corners, VTK order), each with
  // random magnitudes: every configuration (MC33's sub-cases) that comes up must give the
  // pieces that flood fill finds.
  const std::vector<std::pair<const char*, std::vector<int>>> cases = { { "3", { 0, 2 } },
    { "4", { 0, 6 } },
    { "6", { 0, 1, 6 } },
    { "7", { 0, 2, 7 } },
    { "10", { 0, 3, 5, 6 } },
    { "12", { 0, 1, 6, 7 } },
    { "13", { 0, 2, 5, 7 } } };
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> magnitude(0.05f, 1.0f);
  int tunnels = 0;
  for (const auto& [name, inside] : cases)
  {
    int agreeing = 0;
    int withTunnel = 0;
    for (int draw = 0; draw < 40; ++draw)
    {
      std::array<float, 8> d{};
      for (int c = 0; c < 8; ++c)
      {
        const bool in = std::find(inside.begin(), inside.end(), c) != inside.end();
        d[static_cast<std::size_t>(c)] = in ? magnitude(rng) : -magnitude(rng);
      }
      const auto [in, out] = floodComponents(d, 28);
      hair::IsosurfaceReport report;
      const hair::MeshTopology t =
        hair::computeMeshTopology(hair::extractIsosurface(singleCell(d), 0.0f, {}, &report));
      EXPECT_EQ(t.nonManifoldEdges, 0u);
      EXPECT_EQ(t.misorientedEdges, 0u);
      agreeing += static_cast<int>(t.components) == in + out - 1 ? 1 : 0;
      withTunnel += report.tunnels > 0 ? 1 : 0;
    }
    // Sampling cannot resolve the rare near-ties of a saddle: allow one draw in 40.
    EXPECT_GE(agreeing, 39) << "case " << name;
    std::printf("case %-3s %d of 40 draws agree with flood fill, %d with a tunnel\n",
      name,
      agreeing,
      withTunnel);
    tunnels += withTunnel;
  }
  EXPECT_GT(tunnels, 0);
}

TEST(Isosurface, RandomFieldsMatchRefinement)
{
  // Coarse random values: most cells are ambiguous somewhere.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 6; ++trial)
  {
    RegularGrid grid;
    grid.dims = { 7, 6, 5 };
    grid.values.resize(7 * 6 * 5);
    for (float& v : grid.values)
    {
      v = u(rng);
    }
    // Outside on the border, so every surface is closed.
    for (int k = 0; k < 5; ++k)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 7; ++i)
          if (i == 0 || j == 0 || k == 0 || i == 6 || j == 5 || k == 4)
            grid.values[grid.index(i, j, k)] = -1.0f;
    const hair::MeshTopology coarse = topologyOf(grid, 0.05f);
    expectClosedManifold(coarse);
    const hair::MeshTopology fine = topologyOf(refine(grid, 6), 0.05f);
    EXPECT_EQ(coarse.components, fine.components) << "trial " << trial;
    EXPECT_EQ(coarse.eulerCharacteristic, fine.eulerCharacteristic) << "trial " << trial;
  }
}

TEST(Isosurface, ValuesEqualToTheIsovalueStayManifold)
{
  // Integer values with the isovalue among them: ties everywhere, on corners and face saddles.
  std::mt19937 rng(13);
  std::uniform_int_distribution<int> u(0, 2);
  for (int trial = 0; trial < 5; ++trial)
  {
    RegularGrid grid;
    grid.dims = { 9, 8, 7 };
    grid.values.resize(9 * 8 * 7);
    for (int k = 0; k < 7; ++k)
      for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 9; ++i)
        {
          const bool border = i == 0 || j == 0 || k == 0 || i == 8 || j == 7 || k == 6;
          grid.values[grid.index(i, j, k)] = border ? 0.0f : static_cast<float>(u(rng));
        }
    const hair::TriangleMesh mesh = hair::extractIsosurface(grid, 1.0f);
    ASSERT_FALSE(mesh.faces.empty());
    const hair::MeshTopology t = hair::computeMeshTopology(mesh);
    expectClosedManifold(t);
    EXPECT_EQ(t.eulerCharacteristic % 2, 0);
  }
}

TEST(Isosurface, TorusTouchingSpheresAndSaddleGrid)
{
  const RegularGrid torus = sampleGrid(33,
    -1.0,
    1.0,
    [](glm::dvec3 p) { return 0.09 - (std::pow(0.6 - std::hypot(p.x, p.y), 2.0) + p.z * p.z); });
  const hair::MeshTopology t = topologyOf(torus);
  expectClosedManifold(t);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.eulerCharacteristic, 0);

  // Two spheres 0.3 cells apart: the plane between them has only outside samples.
  const double h = 2.0 / 20.0;
  const RegularGrid spheres = sampleGrid(21,
    -1.0,
    1.0,
    [h](glm::dvec3 p)
    {
      const glm::dvec3 c(0.5 * h + 0.45, 0.0, 0.0);
      return 0.45 - std::min(glm::length(p - c), glm::length(p + c)) - 0.15 * h;
    });
  const hair::MeshTopology s = topologyOf(spheres);
  expectClosedManifold(s);
  EXPECT_EQ(s.components, 2u);
  EXPECT_EQ(s.eulerCharacteristic, 4);

  // A saddle lattice sampled 4 times a period: ambiguous faces everywhere.
  RegularGrid saddles = sampleGrid(17,
    0.0,
    4.0 * std::numbers::pi,
    [](glm::dvec3 p) { return std::cos(p.x) + std::cos(p.y) + std::cos(p.z); });
  const hair::MeshTopology coarse = topologyOf(saddles, 0.3f);
  const hair::MeshTopology fine = topologyOf(refine(saddles, 6), 0.3f);
  EXPECT_EQ(coarse.nonManifoldEdges, 0u);
  EXPECT_EQ(coarse.misorientedEdges, 0u);
  EXPECT_EQ(coarse.components, fine.components);
  EXPECT_EQ(coarse.eulerCharacteristic, fine.eulerCharacteristic);
}

TEST(Isosurface, SameResultOnAnyThreadCount)
{
  const RegularGrid grid = sampleGrid(40,
    -1.0,
    1.0,
    [](glm::dvec3 p)
    { return std::sin(5.0 * p.x) * std::cos(4.0 * p.y) + std::sin(3.0 * p.z + p.x); });
  hair::IsosurfaceOptions one;
  one.threads = 1;
  hair::IsosurfaceOptions four;
  four.threads = 4;
  const hair::TriangleMesh a = hair::extractIsosurface(grid, 0.1f, one);
  const hair::TriangleMesh b = hair::extractIsosurface(grid, 0.1f, four);
  ASSERT_GT(a.faces.size(), 1000u);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.faces, b.faces);
  const hair::MeshTopology t = hair::computeMeshTopology(a);
  EXPECT_EQ(t.nonManifoldEdges, 0u);
  EXPECT_EQ(t.misorientedEdges, 0u);
}

TEST(Isosurface, HexahedraOfAGridGiveTheGridsSurface)
{
  const RegularGrid grid = sampleGrid(12,
    -1.0,
    1.0,
    [](glm::dvec3 p) { return std::cos(4.0 * p.x) + std::cos(4.0 * p.y) + std::cos(4.0 * p.z); });
  std::vector<glm::dvec3> points;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = 0; i < 12; ++i)
        points.push_back(grid.point(i, j, k));
  const hair::HexMesh hexes = hair::structuredGridToHexMesh(grid.dims, points, grid.values);
  EXPECT_EQ(hexes.elements.size(), 11u * 11u * 11u);
  const hair::MeshTopology fromGrid = topologyOf(grid, 0.2f);
  const hair::TriangleMesh mesh = hair::extractIsosurface(hexes, 0.2f);
  const hair::MeshTopology fromHexes = hair::computeMeshTopology(mesh);
  // Hexahedra fan every loop of four or more crossings from its centre: more triangles, the same
  // surface.
  EXPECT_GT(fromHexes.faces, fromGrid.faces);
  EXPECT_EQ(fromHexes.components, fromGrid.components);
  EXPECT_EQ(fromHexes.eulerCharacteristic, fromGrid.eulerCharacteristic);
  EXPECT_EQ(fromHexes.boundaryEdges, fromGrid.boundaryEdges);
  EXPECT_EQ(fromHexes.nonManifoldEdges, 0u);
  EXPECT_EQ(fromHexes.misorientedEdges, 0u);

  // Mirrored elements (negative Jacobian) still face the lower values.
  hair::HexMesh mirrored = hexes;
  for (glm::dvec3& p : mirrored.nodes)
  {
    p.x = -p.x;
  }
  const hair::TriangleMesh m = hair::extractIsosurface(mirrored, 0.2f);
  int agreeing = 0;
  for (const auto& f : m.faces)
  {
    const glm::vec3 n =
      glm::cross(m.positions[f[1]] - m.positions[f[0]], m.positions[f[2]] - m.positions[f[0]]);
    agreeing += glm::dot(n, m.normals[f[0]] + m.normals[f[1]] + m.normals[f[2]]) > 0.0f ? 1 : 0;
  }
  EXPECT_GT(agreeing, static_cast<int>(0.98 * static_cast<double>(m.faces.size())));
}

namespace
{
using follicle::test::wallBump;

/// The shared shell (tests/support/ProlateShell.h) with the wall bump, periodic in θ.
hair::HexMesh bumpedShell(int nl, int nm, int nt)
{
  return follicle::test::prolateShellHexMesh(
    nl, nm, nt, [](const follicle::test::ShellNode& n) { return wallBump(n.position); });
}
} // namespace

TEST(Isosurface, CurvilinearShellIsClosedAndOnTheSurface)
{
  const hair::HexMesh mesh = bumpedShell(6, 16, 32);
  hair::IsosurfaceReport report;
  const hair::TriangleMesh surface = hair::extractIsosurface(mesh, 0.5f, {}, &report);
  const hair::MeshTopology t = hair::computeMeshTopology(surface);
  expectClosedManifold(t);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.eulerCharacteristic, 2);
  // The surface lies near the smooth field's isosurface (first-order distance |f − c| / |∇f|),
  // and its normals point down the gradient.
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
  EXPECT_LT(worst, 0.04); // elements are 0.07–0.16 across
}

TEST(Isosurface, VolumeChecksTheIsovalue)
{
  hair::Volume volume;
  volume.source = "blob.vti";
  volume.grid = sampleGrid(9, -1.0, 1.0, [](glm::dvec3 p) { return 1.0 - glm::length(p); });
  EXPECT_GT(hair::extractIsosurface(volume, 0.5f).faces.size(), 10u);
  try
  {
    hair::extractIsosurface(volume, 7.0f);
    FAIL() << "expected hair::Error";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("blob.vti"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("outside the field's range"), std::string::npos);
  }
  hair::RegularGrid flat;
  flat.dims = { 1, 4, 4 };
  flat.values.assign(16, 0.0f);
  EXPECT_THROW(hair::extractIsosurface(flat, 0.0f), hair::Error);
}
