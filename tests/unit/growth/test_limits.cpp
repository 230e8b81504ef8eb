// Limits and reproducibility (doc/LIMITS.md): the strand cap and the memory estimate before
// growing, meshes of a million faces with progress, and strands bit-identical across thread
// counts and save/load cycles.
#include "hair/core/Error.h"
#include "hair/growth/GrowthBudget.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/MeshIO.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;

/// Placement density @p density and length 0.5 everywhere on a @p size² map, parametric mapping.
hair::Style sphereStyle(int size, float density, float maxDensity, int segments = 15)
{
  hair::Style style = hair::makeEmptyStyle(size);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      style.placement.image.at(x, y, 0) = density;
      style.placement.image.at(x, y, 1) = 0.5f;
    }
  }
  style.mapping.kind = hair::MappingKind::Parametric;
  style.growth.maxDensity = maxDensity;
  style.growth.segments = segments;
  return style;
}

} // namespace

TEST(GrowthBudget, EstimateFollowsTheExpectedCountAndNodes)
{
  const hair::SphereSurface sphere;
  hair::Style style = sphereStyle(64, 1.0f, 2.0f, 15);
  style.singleStrands.resize(10);
  const hair::HairGrower grower(sphere, style);
  const hair::GrowthEstimate e = hair::estimateGrowth(grower);
  EXPECT_DOUBLE_EQ(e.expectedStrands, grower.expectedStrandCount() + 10.0);
  EXPECT_EQ(e.nodesPerStrand, 16);
  EXPECT_EQ(hair::groomBytesPerStrand(16), (12u * 16u + 20u) * 5u / 4u);
  // The estimate is an upper bound on what the grown groom holds, and not a loose one.
  const hair::Groom groom = grower.grow();
  const double strands = static_cast<double>(groom.strandCount());
  EXPECT_NEAR(strands, e.expectedStrands, 5.0 * std::sqrt(e.expectedStrands));
  EXPECT_GE(static_cast<double>(e.groomBytes), static_cast<double>(groom.memoryBytes()) * 0.95);
  EXPECT_LE(static_cast<double>(e.groomBytes), static_cast<double>(groom.memoryBytes()) * 2.0);
  EXPECT_GT(e.totalBytes(true, true), e.totalBytes(true, false));
  EXPECT_GT(e.totalBytes(true, false), e.totalBytes(false, false));
}

TEST(GrowthBudget, TooManyStrandsAreCappedWithAWarningNotACrash)
{
  const hair::SphereSurface sphere;
  hair::Style style = sphereStyle(64, 1.0f, 10.0f);
  const hair::HairGrower grower(sphere, style);
  const double asked = grower.expectedStrandCount();
  ASSERT_GT(asked, 30000.0);
  const hair::GrowthBudgetResult result = hair::checkGrowthBudget(
    grower, style, "dense.json", false, false, hair::kDefaultGrowthMemoryLimit, 5000.0);
  EXPECT_TRUE(result.capped);
  EXPECT_EQ(result.originalMaxDensity, 10.0f);
  EXPECT_LT(style.growth.maxDensity, 10.0f * 5000.0f / static_cast<float>(asked) * 1.001f);
  EXPECT_NE(result.warning.find("dense.json: the maps ask for about"), std::string::npos)
    << result.warning;
  EXPECT_NE(result.warning.find("cap of 5000"), std::string::npos) << result.warning;
  // The grower references the style: it now grows about the cap.
  EXPECT_LE(grower.expectedStrandCount(), 5000.0);
  const std::size_t grown = grower.grow().strandCount();
  EXPECT_NEAR(static_cast<double>(grown), 5000.0, 5.0 * std::sqrt(5000.0));

  // Under the cap nothing changes.
  hair::Style sparse = sphereStyle(64, 0.1f, 1.0f);
  const hair::HairGrower sparseGrower(sphere, sparse);
  const hair::GrowthBudgetResult none =
    hair::checkGrowthBudget(sparseGrower, sparse, "s.json", true, true);
  EXPECT_FALSE(none.capped);
  EXPECT_TRUE(none.warning.empty());
  EXPECT_EQ(sparse.growth.maxDensity, 1.0f);
}

TEST(GrowthBudget, FiveMillionStrandsFitOrAreRefusedUpFront)
{
  // 5,000,000 strands asked of a 1024² map (density ≈ 4.77 per texel), grown analytically.
  const hair::SphereSurface sphere;
  const int size = 1024;
  const float maxDensity = 5.0e6f / static_cast<float>(size * size);
  {
    hair::Style style = sphereStyle(size, 1.0f, maxDensity, 15);
    const hair::HairGrower grower(sphere, style);
    ASSERT_NEAR(grower.expectedStrandCount(), 5.0e6, 5.0e4);
    // 16 nodes: about 1.2 GiB of strands and 3.1 GiB of polylines: within 24 GiB.
    const hair::GrowthBudgetResult fits =
      hair::checkGrowthBudget(grower, style, "five_million.json", true, false);
    EXPECT_FALSE(fits.capped);
    EXPECT_LT(fits.estimate.totalBytes(true, false), std::uint64_t{ 5 } << 30);
    EXPECT_GT(fits.estimate.groomBytes, std::uint64_t{ 1 } << 30);
  }
  {
    // 256 nodes per strand: about 19 GiB of strands and 48 GiB of polylines: refused, naming the
    // style, the count and the limit, with the style left as it was.
    hair::Style style = sphereStyle(size, 1.0f, maxDensity, 255);
    const hair::HairGrower grower(sphere, style);
    try
    {
      (void)hair::checkGrowthBudget(grower, style, "five_million.json", true, false);
      FAIL() << "5,000,000 strands of 256 nodes were not refused";
    }
    catch (const hair::Error& e)
    {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("five_million.json: growing about 5", 0), 0u) << message;
      EXPECT_NE(message.find("strands of 256 nodes needs about"), std::string::npos) << message;
      EXPECT_NE(message.find(" GiB"), std::string::npos) << message;
    }
    EXPECT_EQ(style.growth.maxDensity, maxDensity);
  }
}

TEST(GrowthBudget, RefusesAStyleTheGrowerDoesNotReference)
{
  const hair::SphereSurface sphere;
  const hair::Style style = sphereStyle(8, 1.0f, 1.0f);
  hair::Style other = style;
  const hair::HairGrower grower(sphere, style);
  EXPECT_THROW((void)hair::checkGrowthBudget(grower, other, "x", false, false), hair::Error);
}

TEST(LargeMesh, AMillionFacesArePreparedWithProgress)
{
#if defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer CGAL takes minutes on a million faces; the release suite runs it.
  GTEST_SKIP() << "too slow under AddressSanitizer";
#endif
  // A 710 × 705 grid of quads on a wavy sheet: 1,000,000+ triangles after triangulation.
  const int nx = 710;
  const int ny = 705;
  hair::PolygonSoup soup;
  soup.source = "grid.off";
  for (int y = 0; y <= ny; ++y)
  {
    for (int x = 0; x <= nx; ++x)
    {
      soup.positions.emplace_back(static_cast<float>(x) * 0.01f,
        static_cast<float>(y) * 0.01f,
        0.05f * std::sin(static_cast<float>(x) * 0.1f) * std::cos(static_cast<float>(y) * 0.1f));
    }
  }
  const auto at = [nx](int x, int y) { return static_cast<std::uint32_t>(y * (nx + 1) + x); };
  for (int y = 0; y < ny; ++y)
  {
    for (int x = 0; x < nx; ++x)
    {
      soup.polygons.push_back({ at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1) });
    }
  }
  std::vector<std::string> steps;
  hair::MeshPreparationOptions options;
  options.progress = [&steps](const std::string& step) { steps.push_back(step); };
  hair::MeshPreparationReport report;
  const hair::TriangleMesh mesh = hair::prepareMesh(soup, options, &report);
  EXPECT_EQ(mesh.faces.size(), 2u * nx * ny);
  EXPECT_GT(mesh.faces.size(), 1000000u);
  EXPECT_EQ(mesh.positions.size(), soup.positions.size());
  EXPECT_EQ(report.triangulatedPolygons, static_cast<std::size_t>(nx) * ny);
  EXPECT_EQ(report.holesLeftOpen, 1u) << "the grid's outline is not a hole";
  ASSERT_GE(steps.size(), 5u);
  EXPECT_NE(steps.front().find("checking 501966 vertices and 500550 polygons"), std::string::npos)
    << steps.front();
  EXPECT_NE(steps.back().find("computing normals of 1001100 faces"), std::string::npos)
    << steps.back();
}

TEST(Reproducibility, StrandsAreBitIdenticalAcrossThreadsAndSaveLoadCycles)
{
  const hair::SphereSurface sphere;
  hair::Style style = sphereStyle(48, 0.7f, 3.0f, 9);
  style.growth.seed = 0xfeedfacecafebeefull; // beyond a double's 53 bits
  style.growth.directionJitter = 0.3f;
  style.growth.lengthJitter = 0.2f;
  style.growth.colourJitter = 0.1f;
  style.growth.gravity = 2.5f;
  style.volume.kind = hair::VolumeKind::Explicit;
  style.volume.volume = hair::BoundingVolume::sphere(glm::vec3(0.0f), 8.5f);
  // Maps with values a float or a 16-bit file keeps but an 8-bit file cannot: the placement map
  // in 16-bit codes, the colour and comb maps as float files.
  style.placement.image.setEncoding(hair::PixelEncoding::UInt16);
  for (float& v : style.placement.image.pixels())
  {
    v = std::round(v * 65535.0f) / 65535.0f;
  }
  style.placement.image.at(5, 7, 1) = 1234.0f / 65535.0f;
  style.comb.image = hair::Image(48, 48, 3, 0.0f, hair::PixelEncoding::Float);
  style.comb.image.at(3, 3, 0) = 0.123456f;
  style.colour.image.setEncoding(hair::PixelEncoding::Float);
  style.combFile = "comb.exr";
  style.colourFile = "colour.exr";
  style.singleStrands.push_back(
    { glm::vec3(0.1f, 8.0f, 0.2f), glm::vec3(0, 1, 0), 0.3f, glm::vec3(0.1f) });

  const hair::Groom reference = hair::HairGrower(sphere, style).grow(1);
  ASSERT_GT(reference.strandCount(), 4000u);
  for (const int threads : { 2, 3, 8 })
  {
    EXPECT_TRUE(reference.identical(hair::HairGrower(sphere, style).grow(threads))) << threads;
  }

  const follicle::test::TemporaryFolder dir("limits_cycles");
  hair::Style current = style;
  for (int cycle = 0; cycle < 3; ++cycle)
  {
    const fs::path file = dir / ("cycle" + std::to_string(cycle)) / "style.json";
    hair::saveStyle(current, file);
    current = hair::loadStyle(file);
    const hair::Groom again = hair::HairGrower(sphere, current).grow(cycle + 1);
    EXPECT_TRUE(reference.identical(again)) << "after save/load cycle " << cycle;
  }
}

TEST(DensityLimits, AHeadInMetresGrowsAHundredThousandStrandsPerArea)
{
  // The default head scaled to metres (0.25 m tall; with its neck about 0.11 m²): 100,000 hairs
  // in per_area mode ask for about 880,000 per square metre, which a ceiling in strands per unit
  // area (10,000 once) refused. The style goes through its file, where that ceiling was.
  const fs::path file = fs::path(FOLLICLE_MESH_DIR) / "head.off";
  if (!fs::exists(file))
  {
    GTEST_SKIP() << "no " << file << " (install libcgal-demo)";
  }
  hair::PolygonSoup soup = hair::readOff(file);
  float low = soup.positions.front().y;
  float high = low;
  for (const glm::vec3& p : soup.positions)
  {
    low = std::min(low, p.y);
    high = std::max(high, p.y);
  }
  const float metres = 0.25f / (high - low);
  for (glm::vec3& p : soup.positions)
  {
    p *= metres;
  }
  const hair::TriangleMesh head = hair::prepareMesh(soup);
  const double area = hair::surfaceArea(head);
  EXPECT_GT(area, 0.02);
  EXPECT_LT(area, 0.2);

  hair::Style style = hair::makeEmptyStyle(256);
  for (int y = 0; y < 256; ++y)
  {
    for (int x = 0; x < 256; ++x)
    {
      style.placement.image.at(x, y, 0) = 1.0f;
      style.placement.image.at(x, y, 1) = 1.0f;
    }
  }
  style.mapping.kind = hair::MappingKind::Cylindrical;
  style.growth.densityMode = hair::DensityMode::PerArea;
  style.growth.maxDensity = static_cast<float>(100000.0 / area);
  style.growth.maxLength = 0.005f; // 5 mm
  style.growth.segments = 3;
  EXPECT_GT(style.growth.maxDensity, 1.0e5f);
  const follicle::test::TemporaryFolder folder("metres");
  hair::saveStyle(style, folder.path() / "style.json");
  hair::Style loaded = hair::loadStyle(folder.path() / "style.json");
  EXPECT_EQ(loaded.growth.maxDensity, style.growth.maxDensity);

  const hair::HairGrower grower(head, loaded);
  const hair::GrowthBudgetResult budget = hair::checkGrowthBudget(grower,
    loaded,
    "style.json",
    false,
    false,
    std::uint64_t{ 4 } << 30,
    static_cast<double>(hair::kMaxStrandsPerStyle));
  EXPECT_FALSE(budget.capped);
  const hair::Groom groom = grower.grow();
  EXPECT_NEAR(static_cast<double>(groom.strandCount()), 100000.0, 2000.0) << "area " << area;
}
