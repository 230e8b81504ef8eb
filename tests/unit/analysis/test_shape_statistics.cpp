// Statistics of the shape maps (issue 15): curl radius and pitch measured from the nodes
// (analysis/HelixMeasure), clump counts and widths from the strands' clump keys; null where
// nothing carries them, never 0 by construction.
#include "CylinderHair.h"

#include "hair/analysis/HelixMeasure.h"
#include "hair/analysis/Statistics.h"
#include "hair/growth/HairGrower.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <vector>

namespace
{
constexpr float kPi = 3.14159265358979323846f;

std::vector<glm::vec3> helix(float radius, float pitch, float turnPerNode, int nodes)
{
  std::vector<glm::vec3> points;
  for (int k = 0; k < nodes; ++k)
  {
    const float angle = turnPerNode * static_cast<float>(k);
    points.emplace_back(radius * std::cos(angle) + 3.0f,
      pitch * angle / (2.0f * kPi) - 1.0f,
      radius * std::sin(angle));
  }
  return points;
}

TEST(HelixMeasure, AnExactHelixGivesItsRadiusAndPitchAndABendNone)
{
  for (const float turn : { 0.4f, 1.2f, 2.2f })
  {
    const auto h = hair::measureHelix(helix(0.3f, 0.7f, turn, 16));
    ASSERT_TRUE(h.has_value()) << turn;
    EXPECT_NEAR(h->radius, 0.3f, 1e-4f) << turn;
    EXPECT_NEAR(h->pitch, 0.7f, 1e-4f) << turn;
  }
  // A planar arc (a gravity bend) and a straight line are not helices.
  std::vector<glm::vec3> arc;
  std::vector<glm::vec3> line;
  for (int k = 0; k < 16; ++k)
  {
    const float a = 0.1f * static_cast<float>(k);
    arc.emplace_back(std::sin(a), std::cos(a), 0.0f);
    line.emplace_back(0.0f, static_cast<float>(k), 0.0f);
  }
  EXPECT_FALSE(hair::measureHelix(arc).has_value());
  EXPECT_FALSE(hair::measureHelix(line).has_value());
  EXPECT_FALSE(hair::measureHelix(std::vector<glm::vec3>(3, glm::vec3(0.0f))).has_value());
}

hair::Style cylinderStyle()
{
  hair::Style style = follicle::test::uniformCylinderStyle(32, 1.0f, 1.0f);
  style.growth.maxDensity = 2.0f;
  style.growth.segments = 40;
  return style;
}

TEST(ShapeStatistics, CurlRadiusAndPitchAreMeasuredFromTheNodes)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = cylinderStyle();
  style.growth.gravity = 0.0f;
  style.growth.maxCurlRadius = 0.1f;
  style.growth.maxCurlFrequency = 8.0f;
  style.curlMap.image = hair::Image(4, 4, 3, 0.5f, hair::PixelEncoding::Float);
  for (int y = 0; y < 4; ++y)
  {
    for (int x = 0; x < 4; ++x)
    {
      style.curlMap.image.at(x, y, 2) = 0.0f; // no frizz
    }
  }
  const hair::HairGrower grower(mesh, style);
  const hair::Groom groom = grower.grow(2);
  const hair::GroomStatistics s = hair::computeStatistics(groom, grower, 8);
  // Radius 0.05, 4 turns per unit length: a pitch of 0.25.
  EXPECT_GT(s.curledStrands, groom.strandCount() * 9 / 10);
  EXPECT_NEAR(s.curlRadius.mean, 0.05f, 0.0025f);
  EXPECT_NEAR(s.curlPitch.mean, 0.25f, 0.0125f);
  const nlohmann::json json = nlohmann::json::parse(hair::statisticsToJson(s));
  EXPECT_EQ(json.at("curled_strands"), s.curledStrands);
  EXPECT_NEAR(json.at("curl_radius").at("mean").get<double>(), 0.05, 0.0025);
  EXPECT_NE(hair::statisticsToCsv(s).find("curl_pitch,mean,"), std::string::npos);

  // Gravity-bent and straight strands are not curled: none measured, radius null.
  hair::Style bent = cylinderStyle();
  bent.growth.gravity = 1.0f;
  bent.growth.directionJitter = 0.2f;
  const hair::HairGrower bentGrower(mesh, bent);
  const hair::GroomStatistics b = hair::computeStatistics(bentGrower.grow(2), bentGrower, 8);
  EXPECT_LT(b.curledStrands, b.strands / 100);
  const nlohmann::json straight = nlohmann::json::parse(hair::statisticsToJson(
    hair::computeStatistics(hair::HairGrower(mesh, cylinderStyle()).grow(2), grower, 8)));
  EXPECT_EQ(straight.at("curled_strands"), 0);
  EXPECT_TRUE(straight.at("curl_radius").is_null());
}

TEST(ShapeStatistics, ClumpCountsAndWidthsComeFromTheClumpKeys)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = cylinderStyle();
  style.growth.segments = 15;
  style.growth.directionJitter = 0.3f;
  style.growth.maxClumpRadius = 1.0f;
  style.clumpMap.image = hair::Image(4, 4, 3, 1.0f, hair::PixelEncoding::Float);
  const hair::HairGrower grower(mesh, style);
  const hair::Groom groom = grower.grow(2);
  const hair::GroomStatistics s = hair::computeStatistics(groom, grower, 8);
  ASSERT_TRUE(s.hasClumps);
  EXPECT_GT(s.clumps, 40u);
  EXPECT_LT(s.clumps, 200u);
  EXPECT_NEAR(s.clumpMembers.mean * static_cast<float>(s.clumps),
    static_cast<float>(groom.strandCount()),
    0.05f * static_cast<float>(groom.strandCount()));
  // Roots spread over about the clump's radius, tips at one point.
  EXPECT_GT(s.clumpRootRadius.mean, 0.3f);
  EXPECT_LT(s.clumpRootRadius.mean, 1.5f);
  EXPECT_LT(s.clumpTipRadius.max, 1e-3f);

  // Half strength: tips halfway in.
  style.clumpMap.image = hair::Image(4, 4, 3, 0.5f, hair::PixelEncoding::Float);
  for (int y = 0; y < 4; ++y)
  {
    for (int x = 0; x < 4; ++x)
    {
      style.clumpMap.image.at(x, y, 1) = 1.0f;
    }
  }
  const hair::HairGrower halfGrower(mesh, style);
  const hair::GroomStatistics half = hair::computeStatistics(halfGrower.grow(2), halfGrower, 8);
  EXPECT_GT(half.clumpTipRadius.mean, 0.2f * half.clumpRootRadius.mean);
  EXPECT_LT(half.clumpTipRadius.mean, 0.8f * half.clumpRootRadius.mean);
  const nlohmann::json json = nlohmann::json::parse(hair::statisticsToJson(half));
  EXPECT_EQ(json.at("clumps"), half.clumps);
  EXPECT_TRUE(json.at("clump_tip_radius").is_object());

  // No clump map: unknown, not 0.
  const hair::Style plain = cylinderStyle(); // the grower keeps it
  const hair::HairGrower free(mesh, plain);
  const nlohmann::json none =
    nlohmann::json::parse(hair::statisticsToJson(hair::computeStatistics(free.grow(2), free, 8)));
  EXPECT_TRUE(none.at("clumps").is_null());
  EXPECT_TRUE(none.at("clump_members").is_null());
}
} // namespace
