// Smooth strands (growth/SmoothStrands): the Catmull-Rom curve passes through every node, its
// tangent is continuous across nodes, a straight strand stays straight, a bent one is smoother
// than its polyline, and a smoothed groom keeps every per-strand value.
#include "hair/core/Error.h"
#include "hair/growth/Groom.h"
#include "hair/growth/SmoothStrands.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
/// A quarter circle of radius 1 through @p n equidistant nodes.
std::vector<glm::vec3> arc(int n)
{
  std::vector<glm::vec3> nodes;
  for (int i = 0; i < n; ++i)
  {
    const float a = 1.5707963f * static_cast<float>(i) / static_cast<float>(n - 1);
    nodes.emplace_back(std::cos(a), std::sin(a), 0.0f);
  }
  return nodes;
}

TEST(SmoothStrandsTest, PassesThroughEveryNodeExactly)
{
  const std::vector<glm::vec3> nodes = arc(8);
  for (const int s : { 1, 2, 8, 64 })
  {
    std::vector<glm::vec3> out((nodes.size() - 1) * static_cast<std::size_t>(s) + 1);
    hair::sampleCatmullRom(nodes, s, out);
    for (std::size_t k = 0; k < nodes.size(); ++k)
    {
      EXPECT_EQ(out[k * static_cast<std::size_t>(s)], nodes[k]) << "node " << k << ", " << s;
    }
  }
}

TEST(SmoothStrandsTest, FollowsTheCurveTheNodesSample)
{
  // Eight nodes on a circle: the polyline's chords sag up to 1 - cos(π/28) = 0.63 % of the
  // radius inside. Between interior nodes the spline stays within a tenth of that of the
  // circle; in the end segments (phantom nodes on the straight extension) within the sag.
  const std::vector<glm::vec3> nodes = arc(8);
  const std::size_t s = 8;
  std::vector<glm::vec3> out((nodes.size() - 1) * s + 1);
  hair::sampleCatmullRom(nodes, static_cast<int>(s), out);
  const double chordSag = 1.0 - std::cos(3.14159265 / 28.0);
  double interior = 0.0;
  double ends = 0.0;
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    const double error = std::abs(static_cast<double>(glm::length(out[k])) - 1.0);
    const bool end = k < s || k > out.size() - 1 - s;
    (end ? ends : interior) = std::max(end ? ends : interior, error);
  }
  EXPECT_LT(interior, 0.1 * chordSag);
  EXPECT_LT(ends, chordSag);
  // The polyline's own midpoints are that far inside: the test can tell the two apart.
  EXPECT_GT(1.0 - glm::length(0.5f * (nodes[3] + nodes[4])), 0.9 * chordSag);
}

TEST(SmoothStrandsTest, TangentIsContinuousAcrossNodes)
{
  const std::vector<glm::vec3> nodes = arc(6);
  const int s = 64;
  std::vector<glm::vec3> out((nodes.size() - 1) * s + 1);
  hair::sampleCatmullRom(nodes, s, out);
  for (std::size_t k = 1; k + 1 < nodes.size(); ++k)
  {
    const std::size_t at = k * s;
    const glm::vec3 before = glm::normalize(out[at] - out[at - 1]);
    const glm::vec3 after = glm::normalize(out[at + 1] - out[at]);
    EXPECT_GT(glm::dot(before, after), 0.9999f) << "node " << k;
  }
}

TEST(SmoothStrandsTest, StraightStrandStaysStraightAndEvenlySampled)
{
  std::vector<glm::vec3> nodes;
  for (int i = 0; i < 5; ++i)
  {
    nodes.emplace_back(0.0f, -0.25f * static_cast<float>(i), 0.0f);
  }
  std::vector<glm::vec3> out(4 * 4 + 1);
  hair::sampleCatmullRom(nodes, 4, out);
  for (std::size_t k = 0; k < out.size(); ++k)
  {
    EXPECT_NEAR(out[k].x, 0.0f, 1e-6f);
    EXPECT_NEAR(out[k].y, -0.0625f * static_cast<float>(k), 1e-6f) << k;
  }
}

TEST(SmoothStrandsTest, SmoothedGroomKeepsEveryStrandValue)
{
  hair::Groom groom(4, 1, 1, 16);
  hair::StrandTile& tile = groom.tile(0);
  for (int strand = 0; strand < 3; ++strand)
  {
    for (int i = 0; i < 4; ++i)
    {
      tile.nodes.emplace_back(static_cast<float>(strand), -static_cast<float>(i), 0.1f * i * i);
    }
    tile.colours.emplace_back(0.1f * strand, 0.2f, 0.3f);
    tile.texels.push_back(static_cast<std::uint32_t>(strand));
    tile.lengths.push_back(3.0f);
    tile.rootUvs.emplace_back(0.5f, 0.25f * strand);
    tile.widths.emplace_back(0.01f, 0.5f);
  }
  const hair::Groom smooth = hair::smoothGroom(groom, 5);
  ASSERT_EQ(smooth.nodesPerStrand(), 16);
  ASSERT_EQ(smooth.tileCount(), groom.tileCount());
  const hair::StrandTile& out = smooth.tile(0);
  ASSERT_EQ(out.strandCount(), 3u);
  ASSERT_EQ(out.nodes.size(), 3u * 16u);
  EXPECT_EQ(out.colours, tile.colours);
  EXPECT_EQ(out.texels, tile.texels);
  EXPECT_EQ(out.lengths, tile.lengths);
  EXPECT_EQ(out.rootUvs, tile.rootUvs);
  EXPECT_EQ(out.widths, tile.widths);
  for (int strand = 0; strand < 3; ++strand)
  {
    EXPECT_EQ(out.nodes[static_cast<std::size_t>(strand) * 16], tile.nodes[strand * 4u]);
    EXPECT_EQ(out.nodes[static_cast<std::size_t>(strand) * 16 + 15], tile.nodes[strand * 4u + 3]);
  }
  EXPECT_THROW(hair::smoothGroom(groom, 0), hair::Error);
  EXPECT_THROW(hair::smoothGroom(groom, hair::kMaxCurveSamples + 1), hair::Error);
}
} // namespace
