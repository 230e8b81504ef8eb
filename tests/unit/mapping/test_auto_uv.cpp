#include "hair/core/Error.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/MeshIO.h"
#include "hair/mapping/AutoUv.h"
#include "hair/mapping/Distortion.h"
#include "hair/mapping/Mapping.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <filesystem>

namespace
{
hair::DistortionReport uvDistortion(const hair::TriangleMesh& mesh)
{
  hair::MappingParameters p;
  p.kind = hair::MappingKind::ExplicitUV;
  return hair::computeDistortion(mesh, hair::resolveMapping(p, mesh));
}

/// A closed unit sphere (genus 0): a tessellation with its seam and poles welded.
hair::TriangleMesh closedSphere()
{
  hair::SphereSurface sphere(1.0f);
  hair::TriangleMesh open = sphere.tessellate(24, 12);
  // Weld the tessellation's seam column and pole rows into a closed mesh.
  hair::PolygonSoup soup;
  soup.source = "sphere";
  soup.positions = open.positions;
  for (const auto& f : open.faces)
  {
    soup.polygons.push_back({ f[0], f[1], f[2] });
  }
  std::vector<std::uint32_t> weld(soup.positions.size());
  std::vector<glm::vec3> unique;
  for (std::size_t v = 0; v < soup.positions.size(); ++v)
  {
    std::size_t k = 0;
    while (k < unique.size() && glm::length(unique[k] - soup.positions[v]) > 1e-5f)
    {
      ++k;
    }
    if (k == unique.size())
    {
      unique.push_back(soup.positions[v]);
    }
    weld[v] = static_cast<std::uint32_t>(k);
  }
  soup.positions = unique;
  for (auto& polygon : soup.polygons)
  {
    for (auto& i : polygon)
    {
      i = weld[i];
    }
  }
  return hair::prepareMesh(soup);
}
} // namespace

TEST(AutoUv, ParsesMethodNames)
{
  EXPECT_EQ(hair::parseAutoUvMethod("lscm"), hair::AutoUvMethod::Lscm);
  EXPECT_EQ(hair::parseAutoUvMethod("arap"), hair::AutoUvMethod::Arap);
  EXPECT_FALSE(hair::parseAutoUvMethod("mvc"));
}

TEST(AutoUv, DiskGetsValidUvsWithoutFolds)
{
  // A curved strip (a third of a cylinder) is a disk: no seam needed.
  const hair::CylinderSurface cylinder(2.0f, 3.0f);
  hair::TriangleMesh mesh = cylinder.tessellate(24, 6);
  std::erase_if(mesh.faces,
    [&](const std::array<std::uint32_t, 3>& f)
    { return mesh.uvs[f[0]].x > 0.34f || mesh.uvs[f[1]].x > 0.34f || mesh.uvs[f[2]].x > 0.34f; });
  for (const hair::AutoUvMethod method : { hair::AutoUvMethod::Lscm, hair::AutoUvMethod::Arap })
  {
    hair::AutoUvReport report;
    const hair::TriangleMesh out = hair::computeAutoUvs(mesh, method, &report);
    EXPECT_EQ(report.seamEdges, 0u);
    ASSERT_EQ(out.faces.size(), mesh.faces.size());
    ASSERT_TRUE(out.hasUVs());
    EXPECT_LT(out.positions.size(), mesh.positions.size()); // unused vertices are not kept
    for (std::size_t f = 0; f < out.faces.size(); ++f)
    {
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_EQ(out.positions[out.faces[f][c]], mesh.positions[mesh.faces[f][c]]);
        EXPECT_GE(out.uvs[out.faces[f][c]].x, 0.0f);
        EXPECT_LE(out.uvs[out.faces[f][c]].x, 1.0f);
      }
    }
    const hair::DistortionReport r = uvDistortion(out);
    EXPECT_EQ(r.flippedFaces, 0u) << hair::autoUvMethodName(method);
    EXPECT_EQ(r.overlappingFaces, 0u) << hair::autoUvMethodName(method);
    // A cylinder develops onto the plane: LSCM finds a nearly conformal map, ARAP (a few
    // iterations) one of little stretch.
    if (method == hair::AutoUvMethod::Lscm)
    {
      EXPECT_LT(r.angleSummary.p95, 1.1);
    }
    else
    {
      EXPECT_LT(r.stretchL2Norm, 1.1);
    }
  }
}

TEST(AutoUv, TubeIsCutBetweenItsBorders)
{
  // The cylinder's tessellation is welded at u = 0 = 1 into a tube with two borders.
  const hair::CylinderSurface cylinder(2.0f, 3.0f);
  hair::AutoUvReport report;
  const hair::TriangleMesh out =
    hair::computeAutoUvs(cylinder.tessellate(24, 6), hair::AutoUvMethod::Lscm, &report);
  EXPECT_EQ(report.seamEdges, 6u); // one column of edges from bottom to top
  const hair::DistortionReport r = uvDistortion(out);
  EXPECT_EQ(r.flippedFaces, 0u);
  EXPECT_EQ(r.overlappingFaces, 0u);
  EXPECT_LT(r.angleSummary.p95, 1.1);
}

TEST(AutoUv, ClosedMeshIsCutAlongASeam)
{
  const hair::TriangleMesh mesh = closedSphere();
  hair::AutoUvReport report;
  const hair::TriangleMesh out = hair::computeAutoUvs(mesh, hair::AutoUvMethod::Lscm, &report);
  EXPECT_GT(report.seamEdges, 0u);
  EXPECT_EQ(out.positions.size(), mesh.positions.size() + report.splitVertices);
  EXPECT_GT(report.splitVertices, 0u);
  const hair::DistortionReport r = uvDistortion(out);
  EXPECT_EQ(r.flippedFaces, 0u);
  EXPECT_EQ(r.degenerateFaces, 0u);
  // LSCM is conformal up to discretisation, unlike the spherical mapping's poles.
  EXPECT_LT(r.angleSummary.mean, 1.3);
}

TEST(AutoUv, TorusNeedsTwoSeamLoops)
{
  // The torus tessellation welded into a closed genus-1 mesh.
  const hair::TorusSurface torus(3.0f, 1.0f);
  const hair::TriangleMesh open = torus.tessellate(32, 16);
  hair::TriangleMesh closed;
  closed.positions.reserve(32 * 16);
  for (std::uint32_t j = 0; j < 16; ++j)
  {
    for (std::uint32_t i = 0; i < 32; ++i)
    {
      closed.positions.push_back(open.positions[j * 33 + i]);
    }
  }
  for (const auto& f : open.faces)
  {
    std::array<std::uint32_t, 3> g{};
    for (int c = 0; c < 3; ++c)
    {
      const std::uint32_t i = (f[c] % 33) % 32;
      const std::uint32_t j = (f[c] / 33) % 16;
      g[c] = j * 32 + i;
    }
    closed.faces.push_back(g);
  }
  hair::AutoUvReport report;
  const hair::TriangleMesh out = hair::computeAutoUvs(closed, hair::AutoUvMethod::Lscm, &report);
  EXPECT_GE(report.seamEdges, 2u);
  const hair::DistortionReport r = uvDistortion(out);
  EXPECT_EQ(r.degenerateFaces, 0u);
  EXPECT_LT(r.flippedFaces, out.faces.size() / 100 + 1);
}

TEST(AutoUv, SavedObjGrowsWithTheUvMapping)
{
  const hair::CylinderSurface cylinder(2.0f, 3.0f);
  const hair::TriangleMesh out =
    hair::computeAutoUvs(cylinder.tessellate(24, 6), hair::AutoUvMethod::Lscm);
  const std::filesystem::path path =
    std::filesystem::path(FOLLICLE_TEST_OUTPUT_DIR) / "auto_uv_cylinder.obj";
  hair::writeObj(out, path);
  ASSERT_TRUE(std::filesystem::exists(path));
  hair::Style style = hair::makeEmptyStyle(64);
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      style.placement.image.at(x, y, 0) = 1.0f;
      style.placement.image.at(x, y, 1) = 0.5f;
    }
  }
  style.mapping.kind = hair::MappingKind::ExplicitUV;
  style.growth.maxDensity = 1.0f;
  const hair::HairGrower grower(out, style);
  const hair::Groom groom = grower.grow(1);
  EXPECT_GT(groom.strandCount(), 0u);
  EXPECT_NEAR(static_cast<double>(groom.strandCount()),
    grower.expectedStrandCount(),
    5.0 * std::sqrt(grower.expectedStrandCount()) + 1.0);
}

TEST(AutoUv, RejectsSeveralComponents)
{
  const hair::CylinderSurface cylinder(2.0f, 3.0f);
  hair::TriangleMesh mesh = cylinder.tessellate(8, 2);
  const hair::TriangleMesh copy = mesh;
  const auto offset = static_cast<std::uint32_t>(mesh.positions.size());
  for (const glm::vec3& p : copy.positions)
  {
    mesh.positions.push_back(p + glm::vec3(10.0f, 0.0f, 0.0f));
    mesh.normals.push_back(glm::vec3(0.0f, 1.0f, 0.0f));
    mesh.uvs.emplace_back(0.0f, 0.0f);
  }
  for (const auto& f : copy.faces)
  {
    mesh.faces.push_back({ f[0] + offset, f[1] + offset, f[2] + offset });
  }
  EXPECT_THROW(hair::computeAutoUvs(mesh, hair::AutoUvMethod::Lscm), hair::Error);
}
