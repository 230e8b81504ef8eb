// The optional shape maps of issue 15 that growth reads per strand: stiffness ("gel": the beam
// law, per strand) and ageing (colour over growth time); regrowing a painted texel of either
// equals a full regrow.
#include "CylinderHair.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Rng.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/StrandIO.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <unistd.h>

namespace
{
/// Uniform hair on a cylinder about Y: every strand starts horizontal (its root's normal), so
/// gravity (-Y) bends each as a horizontal cantilever.
hair::Style cylinderStyle(int size)
{
  hair::Style style = follicle::test::uniformCylinderStyle(size, 0.5f, 0.5f);
  style.growth.gravity = 0.05f; // small load: the linear beam regime
  return style;
}

/// Mean drop of the tips below their roots (along -Y), over every strand.
double meanTipDrop(const hair::Groom& groom)
{
  double drop = 0.0;
  std::size_t strands = 0;
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      drop += static_cast<double>(tile.nodes[s * n].y - tile.nodes[s * n + n - 1].y);
      ++strands;
    }
  }
  return strands > 0 ? drop / static_cast<double>(strands) : 0.0;
}

TEST(ShapeMaps, UniformStiffnessMapEqualsTheSameStiffnessBitForBit)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style plain = cylinderStyle(32);
  plain.growth.stiffness = 3.0f;
  hair::Style mapped = cylinderStyle(32);
  mapped.growth.stiffness = 99.0f; // replaced by the map wherever it exists
  mapped.growth.maxStiffness = 6.0f;
  mapped.stiffnessMap.image = hair::Image(20, 24, 3, 0.5f, hair::PixelEncoding::Float);
  const hair::Groom a = hair::HairGrower(mesh, plain).grow(2);
  const hair::Groom b = hair::HairGrower(mesh, mapped).grow(2);
  ASSERT_GT(a.strandCount(), 500u);
  EXPECT_TRUE(a.identical(b));
}

TEST(ShapeMaps, TwiceTheStiffnessHalvesTheTipDeflection)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style soft = cylinderStyle(32);
  soft.growth.maxStiffness = 4.0f;
  soft.stiffnessMap.image = hair::Image(32, 32, 3, 0.25f); // EI 1
  hair::Style stiff = soft;
  stiff.stiffnessMap.image = hair::Image(32, 32, 3, 0.5f); // EI 2
  const double softDrop = meanTipDrop(hair::HairGrower(mesh, soft).grow(2));
  const double stiffDrop = meanTipDrop(hair::HairGrower(mesh, stiff).grow(2));
  ASSERT_GT(softDrop, 1e-4); // it bends at all
  // δ = w L⁴ / (8 EI) for a horizontal cantilever under its own weight: δ ∝ 1 / EI.
  EXPECT_NEAR(softDrop / stiffDrop, 2.0, 0.02);
  // And the size of it: L = 0.5, w = 0.05, EI = 1.
  EXPECT_NEAR(softDrop, 0.05 * std::pow(0.5, 4) / 8.0, 0.1 * 0.05 * std::pow(0.5, 4) / 8.0);
}

TEST(ShapeMaps, StiffnessMapPaintedLocallyActsOnlyThere)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = cylinderStyle(32);
  style.growth.stiffness = 1.0f;
  style.growth.maxStiffness = 1.0f;
  style.stiffnessMap.image = hair::Image(32, 32, 3, 1.0f);
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 0; x < 16; ++x)
    {
      style.stiffnessMap.image.at(x, y, 0) = 0.0f; // as soft as can be: it hangs
    }
  }
  const hair::Groom groom = hair::HairGrower(mesh, style).grow(1);
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  int hanging = 0;
  int level = 0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t s = 0; s < tile.strandCount(); ++s)
    {
      const glm::vec3 last = glm::normalize(tile.nodes[s * n + n - 1] - tile.nodes[s * n + n - 2]);
      hanging += last.y < -0.99f ? 1 : 0;
      level += std::abs(last.y) < 0.05f ? 1 : 0;
    }
  }
  const auto strands = static_cast<int>(groom.strandCount());
  EXPECT_GT(hanging, strands / 3);
  EXPECT_GT(level, strands / 3);
  EXPECT_EQ(hanging + level, strands);
}

TEST(ShapeMaps, ThicknessMapSetsEveryStrandsRootAndTipWidthInTheExports)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = cylinderStyle(32);
  style.growth.maxWidth = 0.02f;
  style.thicknessMap.image = hair::Image(8, 8, 3, 0.0f);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 0; x < 8; ++x)
    {
      style.thicknessMap.image.at(x, y, 0) = x < 4 ? 0.5f : 1.0f;  // root 0.01 or 0.02
      style.thicknessMap.image.at(x, y, 1) = y < 4 ? 0.25f : 1.0f; // tapered or not
    }
  }
  const hair::Groom groom = hair::HairGrower(mesh, style).grow(2);
  ASSERT_GT(groom.strandCount(), 500u);
  // Through a writer and a reader of the file: the widths a DCC would see.
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
    ("follicle_thickness_" + std::to_string(::getpid()) + ".hair");
  hair::StrandWriteOptions options; // the defaults must not be what is written
  options.rootWidth = 0.5f;
  options.tipWidth = 0.5f;
  hair::writeCyHair(groom, file, options);
  const hair::StrandData read = hair::readCyHair(file);
  std::filesystem::remove(file);
  const auto n = static_cast<std::size_t>(groom.nodesPerStrand());
  ASSERT_EQ(read.widths.size(), groom.strandCount() * n);
  int combinations[2][2] = { { 0, 0 }, { 0, 0 } };
  for (std::size_t s = 0; s < groom.strandCount(); ++s)
  {
    const float root = read.widths[s * n];
    const float tip = read.widths[s * n + n - 1];
    const bool thick = std::abs(root - 0.02f) < 1e-6f;
    ASSERT_TRUE(thick || std::abs(root - 0.01f) < 1e-6f) << "root width " << root;
    const float share = tip / root;
    const bool tapered = std::abs(share - 0.25f) < 1e-5f;
    ASSERT_TRUE(tapered || std::abs(share - 1.0f) < 1e-5f) << "tip share " << share;
    ++combinations[thick ? 1 : 0][tapered ? 1 : 0];
  }
  for (const auto& row : combinations)
  {
    EXPECT_GT(row[0], 50);
    EXPECT_GT(row[1], 50);
  }

  // The statistics report the same widths: roots 0.01 to 0.02, tips 0.0025 to 0.02, both kinds
  // counted; without the map there is nothing to report (null, not 0).
  hair::StatisticsOptions quick;
  quick.density = false;
  quick.penetration = false;
  const hair::GroomStatistics stats =
    hair::computeStatistics(groom, hair::HairGrower(mesh, style), quick);
  ASSERT_TRUE(stats.hasWidths);
  EXPECT_NEAR(stats.rootWidth.min, 0.01f, 1e-6f);
  EXPECT_NEAR(stats.rootWidth.max, 0.02f, 1e-6f);
  EXPECT_NEAR(stats.tipWidth.min, 0.0025f, 1e-6f);
  EXPECT_NEAR(stats.tipWidth.max, 0.02f, 1e-6f);
  EXPECT_GT(stats.rootWidth.mean, 0.012f);
  EXPECT_LT(stats.rootWidth.mean, 0.018f);
  const std::string json = hair::statisticsToJson(stats);
  EXPECT_NE(json.find("\"root_width\": {"), std::string::npos) << json.substr(0, 400);
  hair::Style plain = style;
  plain.thicknessMap = {};
  const hair::HairGrower plainGrower(mesh, plain);
  const hair::GroomStatistics none =
    hair::computeStatistics(plainGrower.grow(2), plainGrower, quick);
  EXPECT_FALSE(none.hasWidths);
  EXPECT_NE(hair::statisticsToJson(none).find("\"root_width\": null"), std::string::npos);
}

/// Every strand's colour, in groom order.
std::vector<glm::vec3> colours(const hair::Groom& groom)
{
  std::vector<glm::vec3> out;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    out.insert(out.end(), tile.colours.begin(), tile.colours.end());
  }
  return out;
}

TEST(ShapeMaps, AgeingBlendsTheColourOverGrowthTime)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = cylinderStyle(32);
  style.colour.image = hair::Image(32, 32, 3, 0.0f);
  for (int y = 0; y < 32; ++y)
  {
    for (int x = 0; x < 32; ++x)
    {
      style.colour.image.at(x, y, 0) = 0.3f; // dark brown
      style.colour.image.at(x, y, 1) = 0.2f;
      style.colour.image.at(x, y, 2) = 0.1f;
    }
  }
  style.ageingMap.image = hair::Image(16, 16, 3, 0.9f); // grey-white
  style.growth.ageingTime = 10.0f;
  const glm::vec3 young(0.3f, 0.2f, 0.1f);
  const glm::vec3 old(0.9f);
  for (const float time : { 0.0f, 5.0f, 10.0f, 20.0f })
  {
    style.growth.time = time;
    const std::vector<glm::vec3> c = colours(hair::HairGrower(mesh, style).grow(2));
    ASSERT_GT(c.size(), 500u);
    const glm::vec3 expected = glm::mix(young, old, std::min(1.0f, time / 10.0f));
    for (const glm::vec3& colour : c)
    {
      ASSERT_NEAR(colour.x, expected.x, 1e-5f) << "time " << time;
      ASSERT_NEAR(colour.y, expected.y, 1e-5f) << "time " << time;
      ASSERT_NEAR(colour.z, expected.z, 1e-5f) << "time " << time;
    }
  }
}

TEST(ShapeMaps, IncrementalRegrowEqualsFullRegrowWithStiffnessAndAgeingPainted)
{
  const hair::TriangleMesh mesh = follicle::test::cylinderMesh();
  hair::Style style = cylinderStyle(64);
  style.growth.gravity = 1.0f;
  style.growth.time = 3.0f;
  style.growth.ageingTime = 6.0f;
  style.growth.colourJitter = 0.1f;
  style.stiffnessMap.image = hair::Image(40, 56, 3, 0.5f); // other resolutions than placement
  style.ageingMap.image = hair::Image(72, 24, 3, 0.8f);
  const hair::HairGrower grower(mesh, style);
  hair::Groom incremental = grower.grow(2);
  hair::KeyedRandom rng(5);
  for (int edit = 0; edit < 40; ++edit)
  {
    hair::Image& image = edit % 2 == 0 ? style.stiffnessMap.image : style.ageingMap.image;
    const int x = static_cast<int>(rng.uniform() * static_cast<float>(image.width()));
    const int y = static_cast<int>(rng.uniform() * static_cast<float>(image.height()));
    for (int c = 0; c < 3; ++c)
    {
      image.at(x, y, c) = rng.uniform();
    }
    const hair::TexelRect rect =
      grower.placementRectForMapRect({ x, y, x + 1, y + 1 }, image.width(), image.height());
    EXPECT_FALSE(grower.regrow(incremental, rect, 1 + edit % 2).empty());
  }
  EXPECT_TRUE(incremental.identical(grower.grow(2)));
  EXPECT_TRUE(incremental.identical(grower.grow(1)));
}
} // namespace
