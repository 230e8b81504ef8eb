// Mesh preparation: triangulation, degenerate faces, hole filling, outward orientation, UVs.
#include "hair/core/Error.h"
#include "hair/io/MeshIO.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
const std::filesystem::path meshDir = FOLLICLE_MESH_DIR;

/// Sizes (in edges) of the boundary loops of a manifold triangle mesh.
std::vector<std::size_t> boundaryLoops(const hair::TriangleMesh& m)
{
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (const auto& f : m.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.emplace(f[k], f[(k + 1) % 3]);
    }
  }
  // A border edge a→b has no twin b→a; walk them into loops.
  std::map<std::uint32_t, std::uint32_t> next;
  for (const auto& [a, b] : directed)
  {
    if (!directed.count({ b, a }))
    {
      next[a] = b;
    }
  }
  std::vector<std::size_t> loops;
  while (!next.empty())
  {
    std::size_t length = 0;
    std::uint32_t v = next.begin()->first;
    while (next.count(v))
    {
      const std::uint32_t w = next[v];
      next.erase(v);
      v = w;
      ++length;
    }
    loops.push_back(length);
  }
  std::sort(loops.begin(), loops.end());
  return loops;
}

/// Σ_f dot(centroid_f − c, n_f) area_f: positive when the faces wind outward about c.
double outwardness(const hair::TriangleMesh& m, const glm::vec3& c)
{
  double sum = 0.0;
  for (const auto& f : m.faces)
  {
    const glm::dvec3 a(m.positions[f[0]]), b(m.positions[f[1]]), d(m.positions[f[2]]);
    sum += 0.5 * glm::dot((a + b + d) / 3.0 - glm::dvec3(c), glm::cross(b - a, d - a));
  }
  return sum;
}

glm::vec3 vertexCentroid(const hair::TriangleMesh& m)
{
  glm::dvec3 c(0.0);
  for (const auto& p : m.positions)
  {
    c += glm::dvec3(p);
  }
  return glm::vec3(c / static_cast<double>(m.positions.size()));
}

double meanNormalOutwardness(const hair::TriangleMesh& m)
{
  const glm::vec3 c = vertexCentroid(m);
  double sum = 0.0;
  for (std::size_t i = 0; i < m.positions.size(); ++i)
  {
    sum += glm::dot(m.normals[i], m.positions[i] - c);
  }
  return sum / static_cast<double>(m.positions.size());
}

bool hasDegenerateFace(const hair::TriangleMesh& m)
{
  const auto g = hair::computeFaceGeometry(m);
  for (std::size_t i = 0; i < m.faces.size(); ++i)
  {
    const auto& f = m.faces[i];
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || !(g[i].area > 0.0f))
    {
      return true;
    }
  }
  return false;
}

/// The unit cube as 6 quads, wound inward when @p inward.
hair::PolygonSoup cubeSoup(bool inward)
{
  hair::PolygonSoup s;
  s.source = "cube";
  s.positions = { { 0, 0, 0 },
    { 1, 0, 0 },
    { 1, 1, 0 },
    { 0, 1, 0 },
    { 0, 0, 1 },
    { 1, 0, 1 },
    { 1, 1, 1 },
    { 0, 1, 1 } };
  s.polygons = {
    { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 }, { 1, 2, 6, 5 }, { 0, 4, 7, 3 }
  };
  if (inward)
  {
    for (auto& p : s.polygons)
    {
      std::reverse(p.begin(), p.end());
    }
  }
  return s;
}

/// A tessellated parametric surface as a soup (one vertex per (u, v) grid point).
hair::PolygonSoup soupOf(const hair::TriangleMesh& m, bool keepUVs, bool keepNormals)
{
  hair::PolygonSoup s;
  s.source = "tessellation";
  s.positions = m.positions;
  if (keepUVs)
  {
    s.uvs = m.uvs;
  }
  if (keepNormals)
  {
    s.normals = m.normals;
  }
  for (const auto& f : m.faces)
  {
    s.polygons.push_back({ f[0], f[1], f[2] });
  }
  return s;
}
} // namespace

TEST(MeshPreparation, HeadBecomesOutwardWithEyesFilledAndNeckOpen)
{
  const hair::PolygonSoup soup = hair::readOff(meshDir / "head.off");
  // As shipped the head winds inward: its face normals point into the skull.
  hair::TriangleMesh raw;
  raw.positions = soup.positions;
  for (const auto& p : soup.polygons)
  {
    raw.faces.push_back({ p[0], p[1], p[2] });
  }
  raw.normals = hair::computeVertexNormals(raw);
  ASSERT_LT(meanNormalOutwardness(raw), 0.0);
  const std::vector<std::size_t> rawLoops = boundaryLoops(raw);
  // Two eyes of 10 edges and the neck of 38: the default limit lies between.
  ASSERT_EQ(rawLoops, (std::vector<std::size_t>{ 10, 10, 38 }));
  ASSERT_LE(rawLoops[1], hair::MeshPreparationOptions{}.maxHoleEdges);
  ASSERT_GT(rawLoops[2], hair::MeshPreparationOptions{}.maxHoleEdges);

  hair::MeshPreparationReport report;
  const hair::TriangleMesh head = hair::prepareMesh(soup, {}, &report);
  EXPECT_TRUE(report.flipped);
  EXPECT_EQ(report.holesFilled, 2u);
  EXPECT_EQ(report.holesLeftOpen, 1u);
  EXPECT_EQ(report.components, 1u);
  EXPECT_EQ(report.degenerateFacesDropped, 0u);
  EXPECT_EQ(report.triangulatedPolygons, 0u);
  EXPECT_EQ(head.positions.size(), 1487u); // hole filling adds no vertices

  ASSERT_TRUE(head.hasNormals());
  EXPECT_GT(meanNormalOutwardness(head), 0.0);
  EXPECT_GT(outwardness(head, vertexCentroid(head)), 0.0);
  // Only the neck stays open, with the same border as before.
  EXPECT_EQ(boundaryLoops(head), std::vector<std::size_t>{ rawLoops[2] });
  EXPECT_EQ(head.faces.size(), soup.polygons.size() + (rawLoops[0] - 2) + (rawLoops[1] - 2));
  EXPECT_FALSE(hasDegenerateFace(head));
  // The crown's normal points up (+Y).
  const auto top = std::max_element(head.positions.begin(),
    head.positions.end(),
    [](const glm::vec3& a, const glm::vec3& b) { return a.y < b.y; });
  const glm::vec3 crown = head.normals[std::size_t(top - head.positions.begin())];
  EXPECT_GT(crown.y, 0.8f) << crown.x << " " << crown.y << " " << crown.z;
  for (const auto& n : head.normals)
  {
    ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
  }

  // Without orientOutward the winding stays as read (consistent, but inward).
  hair::MeshPreparationOptions keep;
  keep.orientOutward = false;
  EXPECT_LT(meanNormalOutwardness(hair::prepareMesh(soup, keep)), 0.0);
}

TEST(MeshPreparation, HoleLimitDecidesWhatIsFilled)
{
  const hair::PolygonSoup soup = hair::readOff(meshDir / "head.off");
  hair::MeshPreparationOptions none;
  none.maxHoleEdges = 0;
  hair::MeshPreparationReport report;
  const hair::TriangleMesh head = hair::prepareMesh(soup, none, &report);
  EXPECT_EQ(report.holesFilled, 0u);
  EXPECT_EQ(report.holesLeftOpen, 3u);
  EXPECT_EQ(boundaryLoops(head).size(), 3u);
  // Open at the eyes too, the head is still found to wind inward and flipped.
  EXPECT_TRUE(report.flipped);
  EXPECT_GT(meanNormalOutwardness(head), 0.0);
}

TEST(MeshPreparation, QuadTorusIsTriangulated)
{
  const hair::PolygonSoup soup = hair::readOff(meshDir / "torus_quad.off");
  std::size_t quads = 0;
  std::size_t triangles = 0;
  for (const auto& p : soup.polygons)
  {
    quads += p.size() == 4 ? 1 : 0;
    triangles += p.size() - 2;
  }
  ASSERT_GT(quads, 0u);
  hair::MeshPreparationReport report;
  const hair::TriangleMesh torus = hair::prepareMesh(soup, {}, &report);
  EXPECT_EQ(report.triangulatedPolygons, quads);
  EXPECT_EQ(torus.faces.size(), triangles - report.degenerateFacesDropped);
  EXPECT_TRUE(boundaryLoops(torus).empty());
  EXPECT_GT(outwardness(torus, glm::vec3(0.0f)), 0.0); // closed: 3 × its volume, > 0
}

TEST(MeshPreparation, DegenerateFacesAreDroppedWithAWarning)
{
  hair::PolygonSoup s = cubeSoup(false);
  s.positions.push_back({ 0.5f, 0.0f, 0.0f }); // on the edge 0–1
  s.polygons.push_back({ 0, 0, 1 });           // repeated index
  s.polygons.push_back({ 0, 8, 1 });           // zero area
  hair::MeshPreparationReport report;
  const hair::TriangleMesh m = hair::prepareMesh(s, {}, &report);
  EXPECT_EQ(report.degenerateFacesDropped, 2u);
  EXPECT_EQ(m.faces.size(), 12u);
  EXPECT_EQ(m.positions.size(), 8u); // the vertex only the dropped face used is gone
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("degenerate"), std::string::npos) << report.warnings[0];
  EXPECT_FALSE(hasDegenerateFace(m));

  hair::PolygonSoup allBad;
  allBad.source = "flat.off";
  allBad.positions = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 } };
  allBad.polygons = { { 0, 1, 2 } };
  EXPECT_THROW(hair::prepareMesh(allBad), hair::Error);
}

TEST(MeshPreparation, InvalidSoupsAreRefusedNamingTheSource)
{
  hair::PolygonSoup s = cubeSoup(false);
  s.source = "bad.off";
  s.polygons[2] = { 0, 1 };
  try
  {
    hair::prepareMesh(s);
    FAIL();
  }
  catch (const hair::Error& e)
  {
    EXPECT_EQ(std::string(e.what()), "bad.off: face 2 has 2 vertices, at least 3 needed");
  }
  s.polygons.clear();
  try
  {
    hair::prepareMesh(s);
    FAIL();
  }
  catch (const hair::Error& e)
  {
    EXPECT_EQ(std::string(e.what()), "bad.off: no faces");
  }
}

TEST(MeshPreparation, InwardCubeIsFlippedAndOutwardCubeIsNot)
{
  hair::MeshPreparationReport report;
  const hair::TriangleMesh in = hair::prepareMesh(cubeSoup(true), {}, &report);
  EXPECT_TRUE(report.flipped);
  EXPECT_EQ(report.triangulatedPolygons, 6u);
  EXPECT_EQ(in.faces.size(), 12u);
  EXPECT_NEAR(outwardness(in, glm::vec3(0.0f)), 3.0, 1e-6); // 3 × volume 1
  EXPECT_GT(meanNormalOutwardness(in), 0.0);

  hair::MeshPreparationReport outReport;
  const hair::TriangleMesh out = hair::prepareMesh(cubeSoup(false), {}, &outReport);
  EXPECT_FALSE(outReport.flipped);
  EXPECT_NEAR(outwardness(out, glm::vec3(0.0f)), 3.0, 1e-6);
}

TEST(MeshPreparation, BunnyStaysClosedAndOutward)
{
  const hair::PolygonSoup soup = hair::readOff(meshDir / "bunny00.off");
  hair::MeshPreparationReport report;
  const hair::TriangleMesh bunny = hair::prepareMesh(soup, {}, &report);
  EXPECT_TRUE(boundaryLoops(bunny).empty());
  EXPECT_EQ(report.holesFilled, 0u);
  EXPECT_EQ(report.holesLeftOpen, 0u);
  EXPECT_EQ(report.components, 1u);
  EXPECT_EQ(bunny.positions.size(), soup.positions.size());
  EXPECT_GT(outwardness(bunny, vertexCentroid(bunny)), 0.0);
  EXPECT_GT(meanNormalOutwardness(bunny), 0.0);
  EXPECT_FALSE(hasDegenerateFace(bunny));
}

TEST(MeshPreparation, SoupWithUVsKeepsThemAttached)
{
  // A coarse lat-long sphere: its seam and poles are borders along coincident vertices, short
  // enough (40 edges) to be mistaken for a hole. Wound inward, to exercise the flip.
  const hair::SphereSurface sphere(2.0f);
  hair::PolygonSoup s = soupOf(sphere.tessellate(8, 4), true, false);
  for (auto& p : s.polygons)
  {
    std::swap(p[1], p[2]);
  }
  hair::MeshPreparationOptions options;
  options.remeshEdgeLength = 0.1; // must be skipped: it would lose the UVs
  hair::MeshPreparationReport report;
  const hair::TriangleMesh m = hair::prepareMesh(s, options, &report);
  ASSERT_TRUE(m.hasUVs());
  EXPECT_FALSE(report.remeshed);
  EXPECT_TRUE(report.flipped);
  EXPECT_EQ(report.holesFilled, 0u); // the seam is not a hole
  EXPECT_EQ(m.faces.size(), s.polygons.size());
  bool warnedRemesh = false;
  for (const auto& w : report.warnings)
  {
    warnedRemesh = warnedRemesh || w.find("remeshing skipped") != std::string::npos;
  }
  EXPECT_TRUE(warnedRemesh);
  // Every vertex still carries its own (u, v): the surface at that uv is the vertex.
  for (std::size_t i = 0; i < m.positions.size(); ++i)
  {
    const glm::vec3 p = sphere.evaluate(m.uvs[i].x, m.uvs[i].y).position;
    EXPECT_LT(glm::length(p - m.positions[i]), 1e-5f) << i;
  }
  EXPECT_GT(meanNormalOutwardness(m), 0.0);
  EXPECT_GT(outwardness(m, glm::vec3(0.0f)), 0.0);
}

TEST(MeshPreparation, SoupNormalsSurviveMergingWhenTheyAgree)
{
  // Without UVs CGAL merges the seam and pole duplicates into a closed sphere; the analytic
  // normals of the soup must follow their vertices through the renumbering.
  const hair::SphereSurface sphere(2.0f);
  const int nu = 16;
  const int nv = 8;
  const hair::PolygonSoup s = soupOf(sphere.tessellate(nu, nv), false, true);
  const hair::TriangleMesh m = hair::prepareMesh(s);
  EXPECT_EQ(m.positions.size(), std::size_t(nu * (nv - 1) + 2));
  EXPECT_TRUE(boundaryLoops(m).empty());
  for (std::size_t i = 0; i < m.positions.size(); ++i)
  {
    EXPECT_LT(glm::length(m.normals[i] - m.positions[i] / 2.0f), 1e-5f) << i;
  }
  // Normals that point inward are replaced by computed ones, with a warning.
  hair::PolygonSoup inward = s;
  for (auto& n : inward.normals)
  {
    n = -n;
  }
  hair::MeshPreparationReport report;
  const hair::TriangleMesh fixed = hair::prepareMesh(inward, {}, &report);
  EXPECT_GT(meanNormalOutwardness(fixed), 0.0);
  EXPECT_FALSE(report.warnings.empty());
}

TEST(MeshPreparation, RemeshingReachesTheTargetEdgeLength)
{
  hair::MeshPreparationOptions options;
  options.remeshEdgeLength = 0.25;
  hair::MeshPreparationReport report;
  const hair::TriangleMesh m = hair::prepareMesh(cubeSoup(true), options, &report);
  EXPECT_TRUE(report.remeshed);
  EXPECT_GT(m.faces.size(), 50u);
  EXPECT_TRUE(boundaryLoops(m).empty());
  EXPECT_NEAR(outwardness(m, glm::vec3(0.0f)), 3.0, 0.3);
  double total = 0.0;
  std::size_t count = 0;
  for (const auto& f : m.faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      total += glm::length(m.positions[f[k]] - m.positions[f[(k + 1) % 3]]);
      ++count;
    }
  }
  EXPECT_NEAR(total / double(count), 0.25, 0.1);
}
