#include "hair/HairGrower.h"
#include "hair/ParametricSurface.h"
#include "hair/Statistics.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(std::accumulate(s.length.histogram.begin(), s.length.histogram.end(), std::size_t{ 0 }), s.strands);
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
  groom.tile(0).nodes[3] = glm::vec3(0.0f); // the centre of the volume
  EXPECT_EQ(grower.countPenetratingNodes(groom), 1u);
}

TEST(Statistics, JsonNamesTheFieldsTheCliPromises)
{
  hair::GroomStatistics s;
  s.strands = 10;
  s.nodes = 160;
  s.length.histogram = { 4, 6 };
  s.growMilliseconds = 1.5;
  const std::string json = hair::statisticsToJson(s);
  for (const char* key : { "\"strands\": 10", "\"nodes\": 160", "\"penetrating_nodes\"", "\"length\"",
         "\"min\"", "\"mean\"", "\"max\"", "\"histogram\": [4, 6]", "\"grow_ms\": 1.5" })
  {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
}
} // namespace
