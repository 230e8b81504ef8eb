// Atlases: the floors on the bunny, the head, the quad torus and the mask; texels never
// shared between charts, a gutter between them, equal texels per unit area, determinism, and
// atlases that know the surface they were made for.
#include "AtlasSupport.h"

#include "hair/core/Error.h"
#include "hair/mapping/Atlas.h"
#include "hair/mapping/Distortion.h"
#include "hair/mapping/Mapping.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <map>
#include <set>
#include <string>

namespace
{
hair::DistortionReport atlasDistortion(const hair::Atlas& atlas)
{
  hair::MappingParameters p;
  p.kind = hair::MappingKind::Atlas;
  return hair::computeDistortion(atlas.mesh, hair::resolveMapping(p, atlas.mesh));
}

double signedArea(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c)
{
  return 0.5 *
    (static_cast<double>(b.x - a.x) * (c.y - a.y) - static_cast<double>(c.x - a.x) * (b.y - a.y));
}
} // namespace

TEST(Atlas, BunnyMeetsTheFloors)
{
  // The whole bunny: its atlas takes about 2 s, less than remeshing it smaller would.
  const auto bunny = follicle::test::loadTestMesh("bunny00.off");
  if (!bunny)
  {
    GTEST_SKIP() << "no bunny00.off (install libcgal-demo)";
  }
  ASSERT_EQ(bunny->faces.size(), 75408u);
  hair::AtlasReport report;
  const hair::Atlas atlas = hair::computeAtlas(*bunny, {}, &report);
  const hair::DistortionReport d = atlasDistortion(atlas);
  EXPECT_LE(d.areaLog2Abs.mean, 0.15);
  EXPECT_LE(d.areaLog2Abs.p95, 0.5);
  EXPECT_EQ(d.flippedFaces, 0u);
  EXPECT_EQ(d.overlappingFaces, 0u);
  EXPECT_EQ(d.degenerateFaces, 0u);
  EXPECT_GE(d.texelCoverage, 0.6);
  EXPECT_LE(d.stretchL2Norm, 1.1);
  // A closed surface is never one chart; nor is it confetti.
  EXPECT_GE(report.charts, 6u);
  EXPECT_LT(report.charts, 400u);
  EXPECT_EQ(atlas.charts, report.charts);
  EXPECT_GT(report.seamEdges, 0u);
  for (const glm::vec2& uv : atlas.mesh.uvs)
  {
    ASSERT_GE(uv.x, 0.0f);
    ASSERT_LE(uv.x, 1.0f);
    ASSERT_GE(uv.y, 0.0f);
    ASSERT_LE(uv.y, 1.0f);
  }
}

TEST(Atlas, HeadTorusAndMaskHaveNoFoldsOrOverlapsAndLowAreaDistortion)
{
  for (const char* name : { "head.off", "torus_quad.off", "nefertiti.off" })
  {
    const auto mesh = follicle::test::loadTestMesh(name);
    if (!mesh)
    {
      GTEST_SKIP() << "no " << name << " (install libcgal-demo)";
    }
    const hair::Atlas atlas = hair::computeAtlas(*mesh, {});
    const hair::DistortionReport d = atlasDistortion(atlas);
    EXPECT_EQ(d.flippedFaces, 0u) << name;
    EXPECT_EQ(d.overlappingFaces, 0u) << name;
    EXPECT_LE(d.areaLog2Abs.mean, 0.2) << name;
    EXPECT_EQ(atlas.mesh.faces.size(), mesh->faces.size()) << name;
  }
}

TEST(Atlas, NoTexelIsTouchedByTwoChartsAndAGutterSeparatesThem)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  for (const int gutter : { 1, 3 })
  {
    hair::AtlasParameters p;
    p.gutter = gutter;
    p.resolution = 128;
    const hair::Atlas atlas = hair::computeAtlas(*head, p);
    ASSERT_GT(atlas.charts, 1u);
    const std::vector<std::uint32_t> chart = hair::atlasChartOfFace(atlas.mesh);
    const auto touching = follicle::test::chartsPerTexel(atlas.mesh, chart, p.resolution);
    std::size_t used = 0;
    for (int y = 0; y < p.resolution; ++y)
    {
      for (int x = 0; x < p.resolution; ++x)
      {
        const auto& here = touching[static_cast<std::size_t>(y) * p.resolution + x];
        ASSERT_LE(here.size(), 1u) << "texel " << x << ", " << y;
        if (here.empty())
        {
          continue;
        }
        ++used;
        // Within the gutter's reach (Chebyshev distance), only the same chart.
        for (int dy = -gutter; dy <= gutter; ++dy)
        {
          for (int dx = -gutter; dx <= gutter; ++dx)
          {
            const int nx = x + dx;
            const int ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= p.resolution || ny >= p.resolution)
            {
              continue;
            }
            const auto& there = touching[static_cast<std::size_t>(ny) * p.resolution + nx];
            ASSERT_TRUE(there.empty() || there == here)
              << "gutter " << gutter << ": texels " << x << "," << y << " and " << nx << "," << ny;
          }
        }
      }
    }
    EXPECT_GT(used, static_cast<std::size_t>(p.resolution * p.resolution) / 3);
  }
}

TEST(Atlas, NoPointOfTheMapLiesOnTwoFaces)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  hair::AtlasParameters p;
  p.resolution = 64;
  const hair::Atlas atlas = hair::computeAtlas(*head, p);
  // 8 × 8 samples a texel of a 64² grid, at offsets no edge passes through exactly.
  constexpr int kSamples = 512;
  std::vector<std::uint8_t> count(static_cast<std::size_t>(kSamples) * kSamples, 0);
  for (const auto& f : atlas.mesh.faces)
  {
    const glm::dvec2 a = glm::dvec2(atlas.mesh.uvs[f[0]]) * double{ kSamples };
    const glm::dvec2 b = glm::dvec2(atlas.mesh.uvs[f[1]]) * double{ kSamples };
    const glm::dvec2 c = glm::dvec2(atlas.mesh.uvs[f[2]]) * double{ kSamples };
    const glm::dvec2 lo = glm::min(a, glm::min(b, c));
    const glm::dvec2 hi = glm::max(a, glm::max(b, c));
    const double twice = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    ASSERT_GT(twice, 0.0); // counter-clockwise, never mirrored
    for (int y = std::max(0, static_cast<int>(lo.y));
         y <= std::min(kSamples - 1, static_cast<int>(hi.y));
         ++y)
    {
      for (int x = std::max(0, static_cast<int>(lo.x));
           x <= std::min(kSamples - 1, static_cast<int>(hi.x));
           ++x)
      {
        const glm::dvec2 q(x + 0.5 + 1e-7 * std::sqrt(2.0), y + 0.5 + 1e-7 * std::sqrt(3.0));
        const double w0 = (b.x - q.x) * (c.y - q.y) - (c.x - q.x) * (b.y - q.y);
        const double w1 = (c.x - q.x) * (a.y - q.y) - (a.x - q.x) * (c.y - q.y);
        const double w2 = (a.x - q.x) * (b.y - q.y) - (b.x - q.x) * (a.y - q.y);
        if (w0 > 0.0 && w1 > 0.0 && w2 > 0.0)
        {
          ++count[static_cast<std::size_t>(y) * kSamples + x];
        }
      }
    }
  }
  std::size_t covered = 0;
  for (const std::uint8_t n : count)
  {
    ASSERT_LE(n, 1);
    covered += n;
  }
  EXPECT_GT(covered, count.size() / 3);
}

TEST(Atlas, EveryChartHasTheSameTexelsPerUnitArea)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  const hair::Atlas atlas = hair::computeAtlas(*head, {});
  const std::vector<std::uint32_t> chart = hair::atlasChartOfFace(atlas.mesh);
  std::map<std::uint32_t, std::pair<double, double>> areas; // texture, surface
  for (std::size_t f = 0; f < atlas.mesh.faces.size(); ++f)
  {
    const auto& t = atlas.mesh.faces[f];
    const auto& s = head->faces[f];
    areas[chart[f]].first +=
      signedArea(atlas.mesh.uvs[t[0]], atlas.mesh.uvs[t[1]], atlas.mesh.uvs[t[2]]);
    areas[chart[f]].second += 0.5 *
      glm::length(glm::cross(glm::dvec3(head->positions[s[1]] - head->positions[s[0]]),
        glm::dvec3(head->positions[s[2]] - head->positions[s[0]])));
  }
  ASSERT_EQ(areas.size(), atlas.charts);
  double lo = 1e300;
  double hi = 0.0;
  for (const auto& [c, a] : areas)
  {
    lo = std::min(lo, a.first / a.second);
    hi = std::max(hi, a.first / a.second);
  }
  // Equal up to the float rounding of the uvs (charts of a few faces round most).
  EXPECT_LT(hi / lo, 1.001);
}

TEST(Atlas, SameAtlasOnAnyThreadCount)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  for (const hair::AtlasFlattening flattening :
    { hair::AtlasFlattening::Lscm, hair::AtlasFlattening::Arap })
  {
    hair::AtlasParameters p;
    p.flattening = flattening;
    const hair::Atlas one = hair::computeAtlas(*head, p, nullptr, 1);
    const hair::Atlas four = hair::computeAtlas(*head, p, nullptr, 4);
    EXPECT_EQ(one.mesh.faces, four.mesh.faces);
    EXPECT_EQ(one.mesh.uvs, four.mesh.uvs);
    EXPECT_EQ(one.mesh.positions, four.mesh.positions);
    EXPECT_EQ(one.charts, four.charts);
  }
}

TEST(Atlas, ArapKeepsAreasBetterThanLscm)
{
  const auto mask = follicle::test::loadTestMesh("nefertiti.off");
  if (!mask)
  {
    GTEST_SKIP() << "no nefertiti.off (install libcgal-demo)";
  }
  // One chart each (a loose bound): the flattenings themselves compared.
  hair::AtlasParameters p;
  p.maxStretch = 2.0f;
  p.maxNormalAngle = 180.0f;
  const hair::Atlas lscm = hair::computeAtlas(*mask, p);
  p.flattening = hair::AtlasFlattening::Arap;
  const hair::Atlas arap = hair::computeAtlas(*mask, p);
  ASSERT_EQ(lscm.charts, 1u);
  ASSERT_EQ(arap.charts, 1u);
  const hair::DistortionReport l = atlasDistortion(lscm);
  const hair::DistortionReport a = atlasDistortion(arap);
  EXPECT_LT(a.areaLog2Abs.mean, 0.75 * l.areaLog2Abs.mean);
  EXPECT_LT(l.angleSummary.mean, a.angleSummary.mean); // LSCM is the conformal one
}

TEST(Atlas, TighterStretchBoundGivesMoreChartsAndLessDistortion)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  hair::AtlasParameters loose;
  loose.maxStretch = 1.1f;
  loose.maxNormalAngle = 180.0f;
  hair::AtlasParameters tight = loose;
  tight.maxStretch = 1.002f;
  const hair::Atlas a = hair::computeAtlas(*head, loose);
  const hair::Atlas b = hair::computeAtlas(*head, tight);
  EXPECT_GT(b.charts, a.charts);
  EXPECT_LT(atlasDistortion(b).stretchL2Norm, atlasDistortion(a).stretchL2Norm);
  EXPECT_LE(atlasDistortion(b).stretchL2Norm, 1.002 + 1e-3);
}

TEST(Atlas, FitsItsSurfaceOnlyAndGrowsWithTheSurfacesNormals)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  const hair::Atlas atlas = hair::computeAtlas(*head, {});
  EXPECT_TRUE(hair::atlasFits(atlas, *head));
  // The vertices are split along seams: more of them, each on its surface vertex.
  EXPECT_GT(atlas.mesh.positions.size(), head->positions.size());
  const hair::TriangleMesh grow = hair::atlasGrowthMesh(atlas, *head);
  for (std::size_t f = 0; f < head->faces.size(); ++f)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::uint32_t v = grow.faces[f][c];
      const std::uint32_t w = head->faces[f][c];
      ASSERT_EQ(grow.positions[v], head->positions[w]);
      // Both sides of a seam take the surface's own normal: no crease in the strands.
      ASSERT_EQ(grow.normals[v], head->normals[w]);
    }
  }
  // Another surface with as many faces, or a moved one, does not fit.
  hair::TriangleMesh moved = *head;
  moved.positions[head->faces[7][1]] += glm::vec3(0.5f);
  EXPECT_FALSE(hair::atlasFits(atlas, moved));
  EXPECT_THROW((void)hair::atlasGrowthMesh(atlas, moved), hair::Error);
  const hair::TriangleMesh sphere = hair::SphereSurface(1.0f).tessellate(32, 16);
  EXPECT_FALSE(hair::atlasFits(atlas, sphere));
}

TEST(Atlas, BordersAreTheEdgesOfOneFace)
{
  const auto mask = follicle::test::loadTestMesh("nefertiti.off");
  if (!mask)
  {
    GTEST_SKIP() << "no nefertiti.off (install libcgal-demo)";
  }
  const hair::Atlas atlas = hair::computeAtlas(*mask, {});
  const auto borders = hair::atlasBorderSegments(atlas.mesh);
  // Every chart border, including the mask's own border: at least the mask's border edges.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& f : mask->faces)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++edges[{ std::min(f[c], f[(c + 1) % 3]), std::max(f[c], f[(c + 1) % 3]) }];
    }
  }
  std::size_t meshBorder = 0;
  for (const auto& [e, n] : edges)
  {
    meshBorder += n == 1 ? 1 : 0;
  }
  EXPECT_GE(borders.size(), meshBorder);
  EXPECT_EQ(borders.size() > meshBorder, atlas.charts > 1);
}

TEST(Atlas, BadParametersAreRefusedByName)
{
  const hair::TriangleMesh sphere = hair::SphereSurface(1.0f).tessellate(16, 8);
  const auto message = [&](const hair::AtlasParameters& p)
  {
    try
    {
      (void)hair::computeAtlas(sphere, p);
    }
    catch (const hair::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  hair::AtlasParameters p;
  p.maxStretch = 0.9f;
  EXPECT_NE(message(p).find("max_stretch"), std::string::npos);
  p = {};
  p.gutter = 0;
  EXPECT_NE(message(p).find("gutter"), std::string::npos);
  p = {};
  p.resolution = 8;
  EXPECT_NE(message(p).find("resolution"), std::string::npos);
  p = {};
  p.maxNormalAngle = 0.0f;
  EXPECT_NE(message(p).find("max_normal_angle"), std::string::npos);
  EXPECT_THROW((void)hair::computeAtlas(hair::TriangleMesh{}, {}), hair::Error);
}

TEST(Atlas, ParsesFlatteningNames)
{
  EXPECT_EQ(hair::parseAtlasFlattening("lscm"), hair::AtlasFlattening::Lscm);
  EXPECT_EQ(hair::parseAtlasFlattening("arap"), hair::AtlasFlattening::Arap);
  EXPECT_FALSE(hair::parseAtlasFlattening("mvc"));
  EXPECT_STREQ(hair::atlasFlatteningName(hair::AtlasFlattening::Arap), "arap");
}
