#include "hair/analysis/Statistics.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/MeshIO.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <numeric>

namespace
{
hair::Style sphereStyle()
{
  hair::Style style;
  const int size = 32;
  style.placement.image = hair::Image(size, size, 3, 0.0f);
  for (int y = 0; y < size; ++y)
  {
    for (int x = 0; x < size; ++x)
    {
      style.placement.image.at(x, y, 0) = 1.0f;
      style.placement.image.at(x, y, 1) = static_cast<float>(x) / size; // lengths vary with u
    }
  }
  style.colour.image = hair::Image(size, size, 3, 0.5f);
  style.comb.image = hair::Image(size, size, 3, 0.0f, hair::PixelEncoding::Float);
  style.mapping.kind = hair::MappingKind::Parametric;
  style.growth.maxDensity = 3.0f;
  style.growth.maxLength = 2.0f;
  style.growth.lengthJitter = 0.0f;
  style.volume.kind = hair::VolumeKind::Fitted;
  style.singleStrands.push_back({ glm::vec3(0, 9, 0), glm::vec3(0, 1, 0), 1.0f, glm::vec3(1.0f) });
  return style;
}

TEST(Statistics, CountsLengthsAndHistogramAgreeWithTheGroom)
{
  const hair::Style style = sphereStyle();
  const hair::SphereSurface sphere(8.0f);
  const hair::HairGrower grower(sphere, style);
  const hair::Groom groom = grower.grow();
  const hair::GroomStatistics s = hair::computeStatistics(groom, grower, 10);
  EXPECT_EQ(s.strands, groom.strandCount());
  EXPECT_EQ(s.nodes, groom.strandCount() * 16u);
  EXPECT_EQ(s.singleStrands, 1u);
  ASSERT_EQ(s.length.histogram.size(), 10u);
  EXPECT_EQ(std::accumulate(s.length.histogram.begin(), s.length.histogram.end(), std::size_t{ 0 }),
    s.strands);
  EXPECT_GT(s.length.max, s.length.min);
  EXPECT_GE(s.length.mean, s.length.min);
  EXPECT_LE(s.length.mean, s.length.max);
  EXPECT_NEAR(s.length.max, 2.0f * 31.0f / 32.0f, 1e-5f); // column 31 is the longest
  EXPECT_NEAR(s.expectedStrands, 3.0 * 32 * 31, 1e-6);    // column 0 has length 0: no hair
  EXPECT_EQ(s.penetratingNodes, 0u);
  EXPECT_GT(s.memoryBytes, s.strands * 200u);
  EXPECT_LE(s.memoryBytes, s.strands * 256u + 64u * 1024u);
}

TEST(Statistics, PenetratingNodesAreCounted)
{
  const hair::Style style = sphereStyle();
  const hair::SphereSurface sphere(8.0f);
  const hair::HairGrower grower(sphere, style);
  hair::Groom groom = grower.grow();
  ASSERT_GT(groom.tile(0).strandCount(), 0u);
  groom.tile(0).nodes[3] = glm::vec3(0.0f); // the centre of the sphere and of the volume
  groom.tile(0).nodes[5] = glm::vec3(0.0f, 10.0f, 0.0f) * 0.0f + glm::vec3(0.0f, 0.0f, 7.9f);
  const hair::GroomStatistics s = hair::computeStatistics(groom, grower, 10);
  EXPECT_EQ(s.insideSurfaceNodes, 2u);
  EXPECT_EQ(s.insideVolumeNodes, 2u);
  EXPECT_EQ(s.penetratingNodes, 2u);
}

TEST(Statistics, JsonNamesTheFieldsTheCliPromises)
{
  hair::GroomStatistics s;
  s.strands = 10;
  s.nodes = 160;
  s.length = { 1.0f, 1.5f, 2.0f, { 4, 6 } };
  s.growMilliseconds = 1.5;
  const nlohmann::json json = nlohmann::json::parse(hair::statisticsToJson(s));
  EXPECT_EQ(json.at("strands"), 10);
  EXPECT_EQ(json.at("nodes"), 160);
  EXPECT_EQ(json.at("penetrating_nodes"), 0);
  EXPECT_EQ(json.at("length").at("count"), 10);
  EXPECT_EQ(json.at("length").at("min"), 1.0);
  EXPECT_EQ(json.at("length").at("mean"), 1.5);
  EXPECT_EQ(json.at("length").at("max"), 2.0);
  EXPECT_EQ(json.at("length").at("bin_width"), 0.5);
  EXPECT_EQ(json.at("length").at("histogram"), nlohmann::json::array({ 4, 6 }));
  EXPECT_EQ(json.at("grow_ms"), 1.5);
  EXPECT_TRUE(json.at("density").is_object());
}

// Strands read from a file know no surface: what cannot be measured is null, never 0.
TEST(Statistics, StrandFileStatisticsAreNullWhereUnknown)
{
  const hair::Style style = sphereStyle();
  const hair::SphereSurface sphere(8.0f);
  const hair::HairGrower grower(sphere, style);
  const hair::Groom groom = grower.grow();
  ASSERT_GT(groom.strandCount(), 10u);
  const hair::GroomStatistics s = hair::computeStrandStatistics(groom, 8);
  const nlohmann::json json = nlohmann::json::parse(hair::statisticsToJson(s));
  for (const char* key : { "root_angle_deg",
         "surface_area",
         "strands_per_area",
         "expected_strands",
         "achieved_over_expected",
         "penetrating_nodes",
         "inside_surface_nodes",
         "density",
         "grow_ms" })
  {
    EXPECT_TRUE(json.at(key).is_null()) << key << " = " << json.at(key);
  }
  EXPECT_EQ(json.at("strands"), groom.strandCount());
  EXPECT_GT(json.at("length").at("mean").get<double>(), 0.0);
  EXPECT_GT(json.at("curvature").at("count").get<std::size_t>(), 0u);
  const std::string csv = hair::statisticsToCsv(s);
  EXPECT_EQ(csv.find("root_angle_deg"), std::string::npos);
  EXPECT_EQ(csv.find("surface_area"), std::string::npos);
  EXPECT_NE(csv.find("length,mean,"), std::string::npos);

  // The same groom with its grower: everything is measured.
  const nlohmann::json full =
    nlohmann::json::parse(hair::statisticsToJson(hair::computeStatistics(groom, grower, 8)));
  EXPECT_GT(full.at("root_angle_deg").at("count").get<std::size_t>(), 0u);
  EXPECT_GT(full.at("surface_area").get<double>(), 0.0);
  EXPECT_TRUE(full.at("density").is_object());
}

TEST(Statistics, StrandTableHasARowPerStrandWithRootUvs)
{
  const hair::Style style = sphereStyle();
  const hair::SphereSurface sphere(8.0f);
  const hair::HairGrower grower(sphere, style);
  const hair::Groom groom = grower.grow();
  const hair::StrandTable table = hair::computeStrandTable(groom, &grower);
  ASSERT_EQ(table.length.size(), groom.strandCount());
  ASSERT_EQ(table.rootUv.size(), groom.strandCount());
  std::size_t row = 0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s, ++row)
    {
      EXPECT_EQ(table.length[row], tile.lengths[s]);
      EXPECT_EQ(table.texel[row], tile.texels[s]);
      if (tile.texels[s] == hair::Groom::kSingleStrandTexel)
      {
        EXPECT_TRUE(std::isnan(table.rootUv[row].x)); // at a point, not on the map
        continue;
      }
      // The root UV lies in the texel the strand was grown from (32 × 32 placement map).
      const auto x = static_cast<std::uint32_t>(table.rootUv[row].x * 32.0f);
      const auto y = static_cast<std::uint32_t>(table.rootUv[row].y * 32.0f);
      EXPECT_EQ(std::min(y, 31u) * 32u + std::min(x, 31u), tile.texels[s]) << row;
      EXPECT_FALSE(std::isnan(table.rootAngle[row]));
    }
  }
  const std::string csv = hair::strandTableToCsv(table);
  EXPECT_EQ(csv.rfind("id,length,root_angle_deg,curvature,root_u,root_v,texel,width\n", 0), 0u);
  EXPECT_EQ(
    static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), groom.strandCount() + 1);
}
} // namespace

namespace
{
/// Uniform density and length everywhere, cylindrical mapping, short strands (fast).
hair::Style uniformStyle(hair::DensityMode mode, float maxDensity)
{
  hair::Style style = hair::makeEmptyStyle(64);
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      style.placement.image.at(x, y, 0) = 1.0f;
      style.placement.image.at(x, y, 1) = 1.0f;
    }
  }
  style.mapping.kind = hair::MappingKind::Cylindrical;
  style.growth.densityMode = mode;
  style.growth.maxDensity = maxDensity;
  style.growth.maxLength = 0.02f;
  style.growth.segments = 3;
  return style;
}
} // namespace

TEST(Statistics, RootAnglesAndCurvatureFollowTheStrands)
{
  hair::Style style = sphereStyle();
  style.growth.directionJitter = 0.0f;
  style.growth.gravity = 0.0f; // straight strands along the normal
  const hair::SphereSurface sphere(8.0f);
  const hair::HairGrower grower(sphere, style);
  const hair::Groom groom = grower.grow();
  const hair::GroomStatistics straight = hair::computeStatistics(groom, grower, 10);
  EXPECT_LT(straight.rootAngle.max, 3.0f); // the tessellation's face normals, not the sphere's
  EXPECT_LT(straight.curvature.max, 1e-3f);
  EXPECT_EQ(
    std::accumulate(
      straight.rootAngle.histogram.begin(), straight.rootAngle.histogram.end(), std::size_t{ 0 }),
    straight.strands);

  style.growth.gravity = 5.0f;
  style.growth.stiffness = 0.2f;
  const hair::HairGrower bent(sphere, style);
  const hair::GroomStatistics drooping = hair::computeStatistics(bent.grow(), bent, 10);
  EXPECT_GT(drooping.curvature.mean, 10.0f * std::max(straight.curvature.mean, 1e-4f));
}

TEST(Statistics, PerAreaDensityMeetsTheRequestOnTheCylindricalBunny)
{
  const std::filesystem::path file = std::filesystem::path(FOLLICLE_MESH_DIR) / "bunny00.off";
  if (!std::filesystem::exists(file))
  {
    GTEST_SKIP() << "no " << file << " (install libcgal-demo)";
  }
  const hair::TriangleMesh bunny = hair::prepareMesh(hair::readOff(file));
  const double area = hair::surfaceArea(bunny);
  double rmse[2] = { 0.0, 0.0 };
  for (const hair::DensityMode mode : { hair::DensityMode::PerTexel, hair::DensityMode::PerArea })
  {
    // About 60,000 strands either way.
    const bool perArea = mode == hair::DensityMode::PerArea;
    const hair::Style style =
      uniformStyle(mode, perArea ? static_cast<float>(60000.0 / area) : 15.0f);
    const hair::HairGrower grower(bunny, style);
    const hair::Groom groom = grower.grow();
    hair::StatisticsOptions options;
    options.faceDensity = true;
    const hair::GroomStatistics s = hair::computeStatistics(groom, grower, options);
    EXPECT_EQ(s.density.perAreaMode, perArea);
    EXPECT_GT(s.density.blocks, 20u);
    EXPECT_NEAR(s.density.achievedPerArea / s.density.requestedPerArea, 1.0, 0.05);
    ASSERT_EQ(s.density.faceRatio.size(), bunny.faces.size());
    rmse[perArea ? 1 : 0] = s.density.rmseRelative;
  }
  EXPECT_GT(rmse[0], 0.10) << "per texel";
  EXPECT_LT(rmse[1], 0.10) << "per area";
}

TEST(Statistics, CsvAndJsonCarryTheNewQuantities)
{
  hair::GroomStatistics s;
  s.strands = 3;
  s.rootAngle.histogram = { 1, 2 };
  s.density.rmseRelative = 0.25;
  s.density.perAreaMode = true;
  const std::string json = hair::statisticsToJson(s);
  for (const char* key :
    { "\"root_angle_deg\"", "\"curvature\"", "\"rmse_relative\": 0.25", "\"mode\": \"per_area\"" })
  {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  const std::string csv = hair::statisticsToCsv(s);
  EXPECT_EQ(csv.rfind("quantity,statistic,value\n", 0), 0u);
  EXPECT_NE(csv.find("root_angle_deg,bin_1,2\n"), std::string::npos);
  EXPECT_NE(csv.find("density,rmse_relative,0.25\n"), std::string::npos);
}
