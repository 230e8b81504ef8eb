// Brushes: footprints measured on the surface, stamps, stroke records, and regrowth after a
// stamp equal to a full regrow.
#include "AtlasSupport.h"
#include "CylinderHair.h"

#include "hair/brush/BrushStroke.h"
#include "hair/brush/SurfaceBrush.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/StyleIO.h"
#include "hair/mapping/Atlas.h"
#include "hair/style/Style.h"

#include "TemporaryFolder.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace
{
/// A cylinder (radius 5, height 10) with the cylindrical mapping: u wraps, so footprints may
/// straddle the seam.
struct Fixture
{
  hair::TriangleMesh mesh = follicle::test::cylinderMesh(96, 24);
  hair::Style style = []
  {
    hair::Style s = hair::makeEmptyStyle(128);
    s.mapping.kind = hair::MappingKind::Cylindrical;
    s.growth.maxDensity = 4.0f;
    return s;
  }();
};

} // namespace

TEST(Brush, FalloffIsOneInsideTheCoreAndZeroAtTheRim)
{
  EXPECT_EQ(hair::brushFalloff(0.0f, 0.5f), 1.0f);
  EXPECT_EQ(hair::brushFalloff(0.49f, 0.5f), 1.0f);
  EXPECT_GT(hair::brushFalloff(0.75f, 0.5f), 0.0f);
  EXPECT_LT(hair::brushFalloff(0.75f, 0.5f), 1.0f);
  EXPECT_EQ(hair::brushFalloff(1.0f, 0.5f), 0.0f);
  EXPECT_EQ(hair::brushFalloff(0.99f, 0.0f), 1.0f); // hard brush
  for (float t = 0.0f; t < 1.0f; t += 0.01f)
  {
    EXPECT_GE(hair::brushFalloff(t, 1.0f), hair::brushFalloff(t + 0.01f, 1.0f));
  }
}

TEST(Brush, FootprintTexelsLieWithinTheRadiusOnTheSurface)
{
  Fixture f;
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  const glm::vec3 centre(-5.0f, 0.0f, 0.0f); // on the surface, facing -X
  const float radius = 1.0f;
  const hair::BrushFootprint fp = brush.footprint(128, 128, centre, radius, 0.0f);
  ASSERT_FALSE(fp.empty());
  // Texel size on this cylinder: 2π·5/128 ≈ 0.245 around, 10/128 ≈ 0.078 along.
  // A hard brush of radius 1 covers about π r² / (0.245 × 0.078) ≈ 164 texels.
  EXPECT_GT(fp.texels.size(), 120u);
  EXPECT_LT(fp.texels.size(), 230u);
  EXPECT_TRUE(std::is_sorted(fp.texels.begin(),
    fp.texels.end(),
    [](const hair::TexelWeight& a, const hair::TexelWeight& b) { return a.texel < b.texel; }));
  for (const hair::TexelWeight& tw : fp.texels)
  {
    EXPECT_GT(tw.weight, 0.0f);
    EXPECT_LE(tw.weight, 1.0f);
  }
  ASSERT_EQ(fp.rects.size(), 1u);
  // Around the brush the map is 2 r / 0.245 ≈ 8 texels wide and 2 r / 0.078 ≈ 26 tall.
  EXPECT_NEAR(fp.rects[0].x1 - fp.rects[0].x0, 8, 3);
  EXPECT_NEAR(fp.rects[0].y1 - fp.rects[0].y0, 26, 3);
}

TEST(Brush, FootprintAcrossTheSeamGivesTwoRects)
{
  Fixture f;
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  // u = 0.5 faces front (-X): the seam u = 0 is at the back, +X.
  const hair::BrushFootprint fp = brush.footprint(128, 128, { 5.0f, 0.0f, 0.0f }, 1.0f, 0.0f);
  ASSERT_EQ(fp.rects.size(), 2u);
  EXPECT_EQ(fp.rects[0].x0, 0);
  EXPECT_EQ(fp.rects[1].x1, 128);
  EXPECT_LT(fp.rects[0].x1, 8);
  EXPECT_GT(fp.rects[1].x0, 120);
}

TEST(Brush, FarFromTheSurfaceTouchesNothing)
{
  Fixture f;
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  EXPECT_TRUE(brush.footprint(128, 128, { 50.0f, 0.0f, 0.0f }, 1.0f, 0.5f).empty());
  EXPECT_TRUE(brush.facesNear({ 50.0f, 0.0f, 0.0f }, 1.0f).empty());
}

TEST(Brush, StampThenRegrowOfItsTilesEqualsAFullRegrow)
{
  Fixture f;
  hair::HairGrower grower(f.mesh, f.style);
  hair::Groom groom = grower.grow(2);
  EXPECT_EQ(groom.strandCount(), 0u);
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Placement;
  settings.strength = 1.0f;
  settings.radius = 1.5f;
  for (const glm::vec3& at : { glm::vec3(-5, 0, 0), glm::vec3(5, 2, 0), glm::vec3(0, -3, 5) })
  {
    const hair::BrushFootprint fp = brush.footprint(128, 128, at, settings.radius, 0.5f);
    const auto rects = hair::applyStamp(f.style, settings, fp);
    ASSERT_FALSE(rects.empty());
    const auto tiles = hair::tilesForMapRects(grower, f.style, hair::MapKind::Placement, rects);
    grower.regrowTiles(groom, tiles, 2);
  }
  EXPECT_GT(groom.strandCount(), 500u);
  EXPECT_TRUE(groom.identical(grower.grow(1)));
}

TEST(Brush, ColourStampOnAnotherResolutionRegrowsTheRightTiles)
{
  Fixture f;
  // Fill the placement map so there are strands to recolour; a 64² colour map.
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      f.style.placement.image.at(x, y, 0) = 0.5f;
      f.style.placement.image.at(x, y, 1) = 0.3f;
    }
  }
  f.style.colour.image = hair::Image(64, 64, 3, 0.2f);
  hair::HairGrower grower(f.mesh, f.style);
  hair::Groom groom = grower.grow(2);
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Colour;
  settings.colour = { 1.0f, 0.0f, 0.0f };
  settings.strength = 1.0f;
  const hair::BrushFootprint fp = brush.footprint(64, 64, { -5.0f, 1.0f, 0.0f }, 1.0f, 0.2f);
  const auto rects = hair::applyStamp(f.style, settings, fp);
  const auto tiles = hair::tilesForMapRects(grower, f.style, hair::MapKind::Colour, rects);
  grower.regrowTiles(groom, tiles, 2);
  EXPECT_TRUE(groom.identical(grower.grow(1)));
  std::size_t red = 0;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (const glm::vec3& c : tile.colours)
    {
      red += c.x > 0.6f ? 1 : 0;
    }
  }
  EXPECT_GT(red, 20u);
}

TEST(Brush, StrokeRecordUndoesAndRedoesExactly)
{
  Fixture f;
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  const hair::Image original = f.style.comb.image;
  hair::StrokeRecorder recorder;
  recorder.begin(f.style, hair::MapKind::Comb);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Comb;
  settings.strength = 0.7f;
  for (int i = 0; i < 10; ++i) // overlapping stamps: each texel's first value is kept
  {
    const glm::vec3 at(-5.0f, -2.0f + 0.4f * static_cast<float>(i), 0.0f);
    const hair::BrushFootprint fp = brush.footprint(128, 128, at, 1.0f, 0.5f);
    recorder.touch(fp);
    hair::applyStamp(f.style, settings, fp, { 0.0f, 1.0f, 0.0f }, 20.0f);
  }
  const hair::MapEdit edit = recorder.finish();
  ASSERT_FALSE(edit.empty());
  const hair::Image painted = f.style.comb.image;
  EXPECT_FALSE(painted == original);
  hair::applyEdit(f.style, edit, true);
  EXPECT_TRUE(f.style.comb.image == original);
  hair::applyEdit(f.style, edit, false);
  EXPECT_TRUE(f.style.comb.image == painted);
}

TEST(Brush, CombAmountGrowsWithCursorSpeed)
{
  Fixture f;
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Comb;
  settings.strength = 1.0f;
  settings.combStrength = 0.5f;
  settings.combReferenceSpeed = 10.0f;
  const hair::BrushFootprint fp = brush.footprint(128, 128, { -5.0f, 0.0f, 0.0f }, 0.5f, 0.0f);
  ASSERT_FALSE(fp.empty());
  const std::uint32_t t = fp.texels.front().texel;
  const auto combAt = [&](const hair::Style& s)
  { return s.comb.image.at(static_cast<int>(t % 128), static_cast<int>(t / 128), 1); };
  hair::Style slow = f.style;
  hair::Style fast = f.style;
  hair::applyStamp(slow, settings, fp, { 0.0f, 1.0f, 0.0f }, 4.0f);
  hair::applyStamp(fast, settings, fp, { 0.0f, 1.0f, 0.0f }, 12.0f);
  EXPECT_NEAR(combAt(slow), 0.5f * 4.0f / 10.0f, 0.01f);
  EXPECT_NEAR(combAt(fast), 0.5f * 12.0f / 10.0f, 0.01f);
  // No motion: nothing to comb towards.
  hair::Style still = f.style;
  EXPECT_TRUE(hair::applyStamp(still, settings, fp, glm::vec3(0.0f), 10.0f).empty());
}

TEST(Brush, PaintedValuesAreWhatTheFileStores)
{
  for (float v : { 0.0f, 0.1234f, 0.5f, 0.99f, 1.0f })
  {
    const float stored = hair::storableValue(v, hair::PixelEncoding::UInt8, false);
    EXPECT_EQ(stored, std::round(stored * 255.0f) / 255.0f);
    EXPECT_NEAR(stored, v, 0.5f / 255.0f + 1e-6f);
  }
  const float comb = hair::storableValue(-0.3f, hair::PixelEncoding::UInt8, true);
  const float code = std::round((comb + 1.0f) * 0.5f * 255.0f);
  EXPECT_EQ(comb, 2.0f * (code / 255.0f) - 1.0f);
  EXPECT_EQ(hair::storableValue(0.123456f, hair::PixelEncoding::Float, false), 0.123456f);
  EXPECT_EQ(hair::encodeSignedUnit(-1.0f), 0.0f);
  EXPECT_EQ(hair::encodeSignedUnit(0.0f), 0.5f);
  EXPECT_EQ(hair::encodeSignedUnit(3.0f), 1.0f); // clamped
  EXPECT_EQ(hair::decodeSignedUnit(0.25f), -0.5f);
}

TEST(Brush, PaintedCombValuesSurviveSaveAndLoadBitForBit)
{
  // The brush and the style files share one signed encoding: what a comb stroke leaves in the
  // map is exactly what saving and loading it gives back, in 8 and 16 bits.
  const follicle::test::TemporaryFolder folder("brush_comb");
  for (const auto encoding : { hair::PixelEncoding::UInt8, hair::PixelEncoding::UInt16 })
  {
    hair::Style style = hair::makeEmptyStyle(16);
    style.comb.image = hair::Image(16, 16, 3, 0.0f, encoding);
    std::vector<float>& pixels = style.comb.image.pixels();
    for (std::size_t i = 0; i < pixels.size(); ++i)
    {
      const float v = -1.25f + 2.5f * static_cast<float>(i) / static_cast<float>(pixels.size());
      pixels[i] = hair::storableValue(v, encoding, true);
    }
    const auto file = folder / ("comb" + std::to_string(static_cast<int>(encoding)) + ".json");
    style.combFile = "comb" + std::to_string(static_cast<int>(encoding)) + ".png";
    hair::saveStyle(style, file);
    const hair::Image loaded = hair::loadStyle(file).comb.image;
    ASSERT_EQ(loaded.pixels().size(), pixels.size());
    for (std::size_t i = 0; i < pixels.size(); ++i)
    {
      ASSERT_EQ(loaded.pixels()[i], pixels[i]) << "pixel value " << i;
    }
  }
}

namespace
{
/// The head on its atlas (256² maps, uniform hair nowhere yet), and a point on one of its seams
/// with the two charts that meet there.
struct SeamFixture
{
  hair::TriangleMesh head;
  hair::Style style;
  glm::vec3 centre{ 0.0f };
  std::uint32_t charts[2] = { 0, 0 };
  float edge = 0.0f; ///< mean edge length
};

std::optional<SeamFixture> seamFixture()
{
  auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    return std::nullopt;
  }
  SeamFixture f;
  f.head = std::move(*head);
  f.style = hair::makeEmptyStyle(256);
  f.style.mapping.kind = hair::MappingKind::Atlas;
  f.style.growth.maxDensity = 4.0f;
  f.style.growth.gravity = 0.0f;
  f.style.growth.directionJitter = 0.0f;
  f.style.growth.segments = 2;
  f.style.atlas = std::make_shared<const hair::Atlas>(hair::computeAtlas(f.head, {}));
  const std::vector<std::uint32_t> chart = hair::atlasChartOfFace(f.style.atlas->mesh);
  std::map<std::uint32_t, std::size_t> size;
  for (const std::uint32_t c : chart)
  {
    ++size[c];
  }
  double edges = 0.0;
  for (const auto& t : f.head.faces)
  {
    edges += glm::length(f.head.positions[t[1]] - f.head.positions[t[0]]);
  }
  f.edge = static_cast<float>(edges / static_cast<double>(f.head.faces.size()));
  // The first edge (in face order) between two charts of at least 100 faces each.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> faceOfEdge;
  for (std::size_t i = 0; i < f.head.faces.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const std::uint32_t a = f.head.faces[i][c];
      const std::uint32_t b = f.head.faces[i][(c + 1) % 3];
      const auto other = faceOfEdge.find({ b, a });
      if (other != faceOfEdge.end() && chart[other->second] != chart[i] && size[chart[i]] >= 100 &&
        size[chart[other->second]] >= 100)
      {
        f.centre = 0.5f * (f.head.positions[a] + f.head.positions[b]);
        f.charts[0] = chart[other->second];
        f.charts[1] = chart[i];
        return f;
      }
      faceOfEdge[{ a, b }] = i;
    }
  }
  return std::nullopt;
}

/// Per chart: the strands whose roots lie on faces entirely within @p radius of @p centre, and the
/// strands the placement map's density there requests.
struct SideCounts
{
  std::map<std::uint32_t, double> achieved;
  std::map<std::uint32_t, double> expected;
  std::map<std::uint32_t, std::vector<std::uint32_t>> texels; ///< root texels, per chart
};

SideCounts countNear(const hair::HairGrower& grower,
  const hair::Groom& groom,
  const glm::vec3& centre,
  float radius)
{
  const hair::TriangleMesh& mesh = grower.displayMesh();
  const hair::Style& style = grower.style();
  const int w = style.placement.width();
  const int h = style.placement.height();
  const std::vector<std::uint32_t> chart = hair::atlasChartOfFace(mesh);
  std::vector<char> inside(mesh.faces.size(), 0);
  SideCounts out;
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const auto& t = mesh.faces[f];
    inside[f] = glm::length(mesh.positions[t[0]] - centre) < radius &&
      glm::length(mesh.positions[t[1]] - centre) < radius &&
      glm::length(mesh.positions[t[2]] - centre) < radius;
    if (!inside[f])
    {
      continue;
    }
    // Expected: the texels' density times the face's share of each texel, sampled finely.
    const glm::vec2 a = mesh.uvs[t[0]] * glm::vec2(w, h);
    const glm::vec2 b = mesh.uvs[t[1]] * glm::vec2(w, h);
    const glm::vec2 c = mesh.uvs[t[2]] * glm::vec2(w, h);
    constexpr int kSteps = 64;
    double sum = 0.0;
    for (int i = 0; i < kSteps; ++i)
    {
      for (int j = 0; i + j < kSteps; ++j)
      {
        const float s = (static_cast<float>(i) + 1.0f / 3.0f) / kSteps;
        const float r = (static_cast<float>(j) + 1.0f / 3.0f) / kSteps;
        const glm::vec2 q = a + s * (b - a) + r * (c - a);
        sum += style.placement.density(static_cast<int>(q.x), static_cast<int>(q.y));
      }
    }
    const double area = 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    out.expected[chart[f]] += style.growth.maxDensity * area * sum / (kSteps * (kSteps + 1) / 2.0);
  }
  const follicle::test::RootLocator locator(mesh, w, h);
  const auto nodes = static_cast<std::size_t>(groom.nodesPerStrand());
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    const hair::StrandTile& tile = groom.tile(t);
    for (std::size_t i = 0; i < tile.strandCount(); ++i)
    {
      const std::int64_t f = locator.locate(tile.nodes[i * nodes], tile.texels[i]);
      if (f >= 0 && inside[static_cast<std::size_t>(f)])
      {
        out.achieved[chart[static_cast<std::size_t>(f)]] += 1.0;
        out.texels[chart[static_cast<std::size_t>(f)]].push_back(tile.texels[i]);
      }
    }
  }
  return out;
}
} // namespace

TEST(Brush, AStrokeAcrossAnAtlasSeamPaintsBothCharts)
{
  auto fixture = seamFixture();
  if (!fixture)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  SeamFixture& f = *fixture;
  const hair::HairGrower grower(f.head, f.style);
  ASSERT_FALSE(grower.atlasComputed());
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Placement;
  settings.strength = 1.0f;
  settings.falloff = 0.0f;
  settings.density = 1.0f;
  settings.length = 0.5f;
  const float radius = 4.0f * f.edge;
  const hair::BrushFootprint fp = brush.footprint(256, 256, f.centre, radius, settings.falloff);
  // The footprint holds texels of both charts (an exact test of which texels their faces touch).
  const std::vector<std::uint32_t> chart = hair::atlasChartOfFace(grower.displayMesh());
  const auto touching = follicle::test::chartsPerTexel(grower.displayMesh(), chart, 256);
  std::set<std::uint32_t> painted;
  for (const hair::TexelWeight& tw : fp.texels)
  {
    for (const std::uint32_t c : touching[tw.texel])
    {
      painted.insert(c);
    }
  }
  EXPECT_TRUE(painted.count(f.charts[0]) && painted.count(f.charts[1]));
  ASSERT_FALSE(hair::applyStamp(f.style, settings, fp).empty());

  // Hair on both sides at the density asked, up to the seam: no bare strip along it.
  const hair::Groom groom = grower.grow();
  const SideCounts near = countNear(grower, groom, f.centre, 0.8f * radius);
  for (const std::uint32_t c : f.charts)
  {
    const double e = near.expected.at(c);
    EXPECT_GT(e, 100.0) << "chart " << c;
    EXPECT_NEAR(near.achieved.at(c), e, 4.0 * std::sqrt(e) + 2.0) << "chart " << c;
  }
}

TEST(Brush, ACombStrokeAcrossAnAtlasSeamCombsBothSidesAlike)
{
  auto fixture = seamFixture();
  if (!fixture)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  SeamFixture& f = *fixture;
  for (int y = 0; y < 256; ++y)
  {
    for (int x = 0; x < 256; ++x)
    {
      f.style.placement.image.at(x, y, 0) = 1.0f;
      f.style.placement.image.at(x, y, 1) = 1.0f;
    }
  }
  f.style.growth.maxLength = f.edge;
  const hair::HairGrower grower(f.head, f.style);
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Comb;
  settings.strength = 1.0f;
  settings.falloff = 0.0f;
  settings.combStrength = 1.0f;
  settings.combReferenceSpeed = 1.0f;
  const float radius = 4.0f * f.edge;
  // Combed along the surface: any tangent will do; take one across the head (Z), made tangent.
  const hair::TriangleMesh& mesh = grower.displayMesh();
  glm::vec3 normal(0.0f);
  for (std::size_t i = 0; i < mesh.faces.size(); ++i)
  {
    const auto& t = mesh.faces[i];
    if (glm::length((mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0f -
          f.centre) < radius)
    {
      normal += mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]];
    }
  }
  normal = glm::normalize(normal);
  glm::vec3 along = glm::vec3(0.0f, 0.0f, 1.0f) - normal.z * normal;
  if (glm::length(along) < 0.3f)
  {
    along = glm::vec3(1.0f, 0.0f, 0.0f) - normal.x * normal;
  }
  along = glm::normalize(along);
  const hair::BrushFootprint fp = brush.footprint(256, 256, f.centre, radius, 0.0f);
  ASSERT_FALSE(hair::applyStamp(f.style, settings, fp, along, 1.0f).empty());

  const hair::Groom groom = grower.grow();
  const SideCounts near = countNear(grower, groom, f.centre, 0.8f * radius);
  // Both charts' texels under the roots hold the very same comb vector: the stroke's.
  const glm::vec3 written = f.style.comb.vector(static_cast<int>(fp.texels.front().texel % 256),
    static_cast<int>(fp.texels.front().texel / 256));
  EXPECT_GT(glm::dot(written, along), 0.9f);
  for (const std::uint32_t c : f.charts)
  {
    ASSERT_GT(near.texels.count(c), 0u) << "no strands on chart " << c;
    EXPECT_GT(near.texels.at(c).size(), 50u);
    for (const std::uint32_t texel : near.texels.at(c))
    {
      ASSERT_EQ(
        f.style.comb.vector(static_cast<int>(texel % 256), static_cast<int>(texel / 256)), written)
        << "chart " << c;
    }
  }
  // And the strands there lean the same way on both sides.
  std::map<std::uint32_t, std::pair<double, double>> lean; // sum of dot(direction, along), count
  const follicle::test::RootLocator locator(mesh, 256, 256);
  const std::vector<std::uint32_t> chart = hair::atlasChartOfFace(mesh);
  for (std::size_t t = 0; t + 1 < groom.tileCount(); ++t)
  {
    const hair::StrandTile& tile = groom.tile(t);
    for (std::size_t i = 0; i < tile.strandCount(); ++i)
    {
      const glm::vec3 root = tile.nodes[i * 3];
      if (glm::length(root - f.centre) > 0.5f * radius)
      {
        continue;
      }
      const std::int64_t face = locator.locate(root, tile.texels[i]);
      ASSERT_GE(face, 0);
      const glm::vec3 direction = glm::normalize(tile.nodes[i * 3 + 1] - root);
      auto& [sum, count] = lean[chart[static_cast<std::size_t>(face)]];
      sum += glm::dot(direction, along);
      count += 1.0;
    }
  }
  const double a = lean[f.charts[0]].first / lean[f.charts[0]].second;
  const double b = lean[f.charts[1]].first / lean[f.charts[1]].second;
  EXPECT_GT(a, 0.5); // combed: about 45° towards the stroke
  EXPECT_GT(b, 0.5);
  EXPECT_NEAR(a, b, 0.05);
}

TEST(Brush, SlowCombStrokeAfterAFastOneNeverUncombs)
{
  Fixture f;
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Comb;
  settings.strength = 0.8f;
  const hair::BrushFootprint fp = brush.footprint(128, 128, { -5.0f, 0.0f, 0.0f }, 0.6f, 0.0f);
  ASSERT_FALSE(fp.empty());
  const std::uint32_t t = fp.texels.front().texel;
  const auto comb = [&]
  {
    const int x = static_cast<int>(t % 128);
    const int y = static_cast<int>(t / 128);
    return glm::vec3(f.style.comb.image.at(x, y, 0),
      f.style.comb.image.at(x, y, 1),
      f.style.comb.image.at(x, y, 2));
  };
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  // Fast stamps comb the texel nearly all the way (the 0.98) ...
  for (int i = 0; i < 6; ++i)
  {
    hair::applyStamp(f.style, settings, fp, up, 4.0f * settings.combReferenceSpeed);
  }
  const float combed = comb().y;
  EXPECT_GT(combed, 0.97f);
  EXPECT_LE(glm::length(comb()), 1.0f + 1e-2f);
  // ... and six slow stamps the same way never take any of it back.
  float before = combed;
  for (int i = 0; i < 6; ++i)
  {
    hair::applyStamp(f.style, settings, fp, up, 0.05f * settings.combReferenceSpeed);
    EXPECT_GE(comb().y, before) << "slow stamp " << i;
    before = comb().y;
  }
  // A slow stamp adds a little, where the texel has room for it.
  hair::Style fresh = f.style;
  fresh.comb.image = hair::Image(128, 128, 3, 0.0f, hair::PixelEncoding::Float);
  hair::applyStamp(fresh, settings, fp, up, 0.2f * settings.combReferenceSpeed);
  const int x = static_cast<int>(t % 128);
  const int y = static_cast<int>(t / 128);
  EXPECT_NEAR(fresh.comb.image.at(x, y, 1), 0.8f * settings.combStrength * 0.2f, 1e-4f);
  // The other way round, a fast stroke does turn the comb back: it still responds.
  hair::applyStamp(f.style, settings, fp, -up, 4.0f * settings.combReferenceSpeed);
  EXPECT_LT(comb().y, combed);
}

namespace
{
/// The cylinder fixture with a float comb map (no 8-bit rounding in the arithmetic tests).
Fixture floatCombFixture()
{
  Fixture f;
  f.style.comb.image = hair::Image(128, 128, 3, 0.0f, hair::PixelEncoding::Float);
  return f;
}

glm::vec3 combOf(const hair::Style& s, std::uint32_t texel)
{
  const int x = static_cast<int>(texel % 128);
  const int y = static_cast<int>(texel / 128);
  return { s.comb.image.at(x, y, 0), s.comb.image.at(x, y, 1), s.comb.image.at(x, y, 2) };
}

glm::vec3 tangentialPart(const glm::vec3& v, const glm::vec3& n)
{
  return v - glm::dot(v, n) * n;
}

/// Falloff-weighted mean squared distance of the footprint's tangential comb vectors from their
/// weighted mean (the rim's texels, which a stamp barely moves, count for little).
double combSpread(const hair::Style& s, const hair::BrushFootprint& fp)
{
  glm::dvec3 mean(0.0);
  double weights = 0.0;
  for (const hair::TexelWeight& tw : fp.texels)
  {
    mean +=
      static_cast<double>(tw.weight) * glm::dvec3(tangentialPart(combOf(s, tw.texel), tw.normal));
    weights += tw.weight;
  }
  mean /= weights;
  double spread = 0.0;
  for (const hair::TexelWeight& tw : fp.texels)
  {
    const glm::dvec3 d = glm::dvec3(tangentialPart(combOf(s, tw.texel), tw.normal)) - mean;
    spread += static_cast<double>(tw.weight) * glm::dot(d, d);
  }
  return spread / weights;
}

/// The falloff-weighted mean of the footprint's comb vectors.
glm::vec3 combMean(const hair::Style& s, const hair::BrushFootprint& fp)
{
  glm::dvec3 mean(0.0);
  double weights = 0.0;
  for (const hair::TexelWeight& tw : fp.texels)
  {
    mean += static_cast<double>(tw.weight) * glm::dvec3(combOf(s, tw.texel));
    weights += tw.weight;
  }
  return glm::vec3(mean / weights);
}

/// Combs every texel of the map with a pattern of directions along the skin of the cylinder
/// (axis Y): up, down, sideways, varying from texel to texel.
void combInAPattern(hair::Style& s)
{
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      const float a = 0.7f * static_cast<float>((x * 7 + y * 13) % 11);
      s.comb.image.at(x, y, 0) = 0.0f;
      s.comb.image.at(x, y, 1) = 0.8f * std::cos(a);
      s.comb.image.at(x, y, 2) = 0.3f * std::sin(a);
    }
  }
}

/// The largest distance of a strand tip from the axis of the cylinder minus its radius: the
/// height above the skin, averaged over strands whose roots lie within @p radius of @p centre.
double meanTipHeightNear(const hair::Groom& groom, const glm::vec3& centre, float radius)
{
  double sum = 0.0;
  std::size_t n = 0;
  const int nodes = groom.nodesPerStrand();
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (std::size_t i = 0; i < tile.strandCount(); ++i)
    {
      const glm::vec3 root = tile.nodes[i * static_cast<std::size_t>(nodes)];
      const glm::vec3 tip = tile.nodes[(i + 1) * static_cast<std::size_t>(nodes) - 1];
      if (glm::length(root - centre) < radius)
      {
        sum += std::hypot(tip.x, tip.z) - 5.0;
        ++n;
      }
    }
  }
  return n > 0 ? sum / static_cast<double>(n) : -1.0;
}
} // namespace

TEST(Brush, SmoothReducesTheSpreadOfCombDirectionsAndConvergesToTheirMean)
{
  Fixture f = floatCombFixture();
  combInAPattern(f.style);
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  const glm::vec3 centre(-5.0f, 0.0f, 0.0f);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Smooth;
  settings.strength = 0.5f;
  // A hard brush: every texel moves by the same share, so the mean stays where it was.
  const hair::BrushFootprint fp = brush.footprint(128, 128, centre, 1.0f, 0.0f);
  ASSERT_GT(fp.texels.size(), 50u);
  for (const hair::TexelWeight& tw : fp.texels)
  {
    ASSERT_NEAR(glm::length(tw.normal), 1.0f, 1e-5f);
    ASSERT_GT(-tw.normal.x, 0.9f); // the face normals point out of the cylinder, towards -X
  }
  glm::dvec3 mean(0.0);
  for (const hair::TexelWeight& tw : fp.texels)
  {
    mean += glm::dvec3(combOf(f.style, tw.texel));
  }
  mean /= static_cast<double>(fp.texels.size());
  const double initial = combSpread(f.style, fp);
  ASSERT_GT(initial, 0.05);
  double spread = initial;
  for (int i = 0; i < 30; ++i)
  {
    const hair::Style before = f.style;
    ASSERT_FALSE(hair::applyStamp(f.style, settings, fp).empty()) << "stamp " << i;
    const double next = combSpread(f.style, fp);
    EXPECT_LT(next, spread) << "stamp " << i;
    spread = next;
    // Never past the mean: each vector comes nearer the stamp's mean, never overshoots.
    const glm::vec3 stampMean = combMean(before, fp);
    for (const hair::TexelWeight& tw : fp.texels)
    {
      const glm::vec3 target = tangentialPart(stampMean, tw.normal);
      EXPECT_LE(glm::length(tangentialPart(combOf(f.style, tw.texel), tw.normal) - target),
        glm::length(tangentialPart(combOf(before, tw.texel), tw.normal) - target) + 1e-5f);
    }
  }
  // Not to zero: the faces under the brush tilt a little, each texel keeps its own tangent plane.
  EXPECT_LT(spread, 1e-4 * initial);
  for (const hair::TexelWeight& tw : fp.texels)
  {
    const glm::vec3 c = combOf(f.style, tw.texel);
    const glm::vec3 target = tangentialPart(glm::vec3(mean), tw.normal);
    EXPECT_NEAR(glm::length(tangentialPart(c, tw.normal) - target), 0.0f, 2e-3f);
  }
  // Outside the brush nothing moved.
  Fixture g = floatCombFixture();
  combInAPattern(g.style);
  std::set<std::uint32_t> under;
  for (const hair::TexelWeight& tw : fp.texels)
  {
    under.insert(tw.texel);
  }
  for (std::uint32_t t = 0; t < 128u * 128u; ++t)
  {
    if (!under.count(t))
    {
      ASSERT_EQ(combOf(f.style, t), combOf(g.style, t)) << "texel " << t;
    }
  }
}

TEST(Brush, SmoothWithASoftBrushConvergesAndLeavesAUniformCombBitForBit)
{
  Fixture f = floatCombFixture();
  combInAPattern(f.style);
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Smooth;
  settings.strength = 1.0f;
  const hair::BrushFootprint fp = brush.footprint(128, 128, { -5.0f, 1.0f, 0.0f }, 1.0f, 0.6f);
  const double initial = combSpread(f.style, fp);
  for (int i = 0; i < 60; ++i)
  {
    hair::applyStamp(f.style, settings, fp);
  }
  // The soft rim moves slowly, but it moves: the spread falls by orders of magnitude.
  EXPECT_LT(combSpread(f.style, fp), 1e-3 * initial);
  EXPECT_GT(initial, 0.05);

  // A uniformly combed patch (an 8-bit comb, as files store it) is left exactly as it was.
  Fixture u;
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      u.style.comb.image.at(x, y, 1) = hair::storableValue(0.4f, hair::PixelEncoding::UInt8, true);
      u.style.comb.image.at(x, y, 2) = hair::storableValue(0.2f, hair::PixelEncoding::UInt8, true);
    }
  }
  const hair::Image original = u.style.comb.image;
  const hair::HairGrower uGrower(u.mesh, u.style);
  const hair::SurfaceBrush uBrush(uGrower);
  const hair::BrushFootprint ufp = uBrush.footprint(128, 128, { -5.0f, 1.0f, 0.0f }, 1.0f, 0.6f);
  EXPECT_TRUE(hair::applyStamp(u.style, settings, ufp).empty());
  EXPECT_TRUE(u.style.comb.image == original);
}

TEST(Brush, PuffRaisesTheTipsOffTheSkinAndNeverIntoIt)
{
  Fixture f;
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      f.style.placement.image.at(x, y, 0) = 1.0f;
      f.style.placement.image.at(x, y, 1) = 1.0f;
      // Combed down along the skin (as a beard lies), with gravity.
      f.style.comb.image.at(x, y, 1) = hair::storableValue(-1.0f, hair::PixelEncoding::UInt8, true);
    }
  }
  f.style.growth.maxLength = 2.0f;
  hair::HairGrower grower(f.mesh, f.style);
  hair::Groom groom = grower.grow(2);
  const glm::vec3 centre(-5.0f, 0.0f, 0.0f);
  const double flat = meanTipHeightNear(groom, centre, 0.5f);
  const double flatFar = meanTipHeightNear(groom, { 5.0f, 0.0f, 0.0f }, 0.5f);
  ASSERT_GT(flat, 0.0);
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Puff;
  settings.strength = 0.5f;
  hair::StrokeRecorder recorder;
  recorder.begin(f.style, hair::MapKind::Comb);
  const hair::Image original = f.style.comb.image;
  double previous = flat;
  for (int i = 0; i < 3; ++i)
  {
    const hair::BrushFootprint fp = brush.footprint(128, 128, centre, 1.5f, 0.5f);
    recorder.touch(fp);
    const auto rects = hair::applyStamp(f.style, settings, fp);
    ASSERT_FALSE(rects.empty());
    grower.regrowTiles(
      groom, hair::tilesForMapRects(grower, f.style, hair::MapKind::Comb, rects), 2);
    const double height = meanTipHeightNear(groom, centre, 0.5f);
    EXPECT_GT(height, previous + 0.05) << "stamp " << i;
    previous = height;
  }
  EXPECT_GT(previous, flat + 0.5);
  EXPECT_TRUE(groom.identical(grower.grow(1))); // regrowing the changed tiles is a full regrow
  // Far from the brush the strands lie as they did.
  EXPECT_EQ(meanTipHeightNear(groom, { 5.0f, 0.0f, 0.0f }, 0.5f), flatFar);
  // No node of any strand inside the cylinder (its flat faces lie within 5 cos(π/96) ≈ 4.997).
  for (const hair::StrandTile& tile : groom.tiles())
  {
    for (const glm::vec3& p : tile.nodes)
    {
      ASSERT_GE(std::hypot(p.x, p.z), 4.99);
    }
  }
  // Undoable like every stroke.
  const hair::MapEdit edit = recorder.finish();
  ASSERT_FALSE(edit.empty());
  hair::applyEdit(f.style, edit, true);
  EXPECT_TRUE(f.style.comb.image == original);

  // Bare, uncombed skin stays as it was (an 8-bit comb cannot store 0: nothing re-quantised).
  Fixture bare;
  const hair::Image uncombed = bare.style.comb.image;
  const hair::HairGrower bareGrower(bare.mesh, bare.style);
  const hair::SurfaceBrush bareBrush(bareGrower);
  EXPECT_TRUE(
    hair::applyStamp(bare.style, settings, bareBrush.footprint(128, 128, centre, 1.5f, 0.5f))
      .empty());
  EXPECT_TRUE(bare.style.comb.image == uncombed);
}

TEST(Brush, CutLowersTheLongestStrandUnderTheBrushAndNowhereElse)
{
  Fixture f;
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      f.style.placement.image.at(x, y, 0) = 1.0f;
      f.style.placement.image.at(x, y, 1) = 0.8f;
    }
  }
  f.style.growth.maxLength = 2.0f;
  hair::HairGrower grower(f.mesh, f.style);
  hair::Groom groom = grower.grow(2);
  const hair::Groom uncut = groom;
  const glm::vec3 centre(-5.0f, 0.0f, 0.0f);
  const float radius = 1.5f;
  const auto longest = [&](const hair::Groom& g, bool inside)
  {
    float most = 0.0f;
    for (const hair::StrandTile& tile : g.tiles())
    {
      for (std::size_t i = 0; i < tile.strandCount(); ++i)
      {
        const glm::vec3 root = tile.nodes[i * static_cast<std::size_t>(g.nodesPerStrand())];
        const float d = glm::length(root - centre);
        if ((inside && d < 0.4f * radius) || (!inside && d > 1.2f * radius))
        {
          most = std::max(most, tile.lengths[i]);
        }
      }
    }
    return most;
  };
  const hair::SurfaceBrush brush(grower);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Cut;
  settings.strength = 1.0f;
  settings.cutLength = 0.25f;
  const hair::BrushFootprint fp = brush.footprint(128, 128, centre, radius, 0.5f);
  const auto rects = hair::applyStamp(f.style, settings, fp);
  ASSERT_FALSE(rects.empty());
  grower.regrowTiles(
    groom, hair::tilesForMapRects(grower, f.style, hair::MapKind::Placement, rects), 2);
  EXPECT_TRUE(groom.identical(grower.grow(1)));
  const float jitter = 1.0f + f.style.growth.lengthJitter;
  EXPECT_GT(longest(uncut, true), 0.8f * 2.0f * 0.9f);
  // In the brush's hard core (falloff 0.5: t < 0.5) every strand is cut to 0.25 × max length.
  const float cutTo = hair::storableValue(0.25f, hair::PixelEncoding::UInt8, false);
  EXPECT_LE(longest(groom, true), cutTo * 2.0f * jitter + 1e-4f);
  EXPECT_LT(longest(groom, true), 0.5f * longest(uncut, true));
  EXPECT_EQ(longest(groom, false), longest(uncut, false)); // outside the brush: untouched
  // Cutting again to a longer length never lengthens a texel.
  const hair::Image cut = f.style.placement.image;
  settings.cutLength = 0.6f;
  hair::applyStamp(f.style, settings, fp);
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      ASSERT_LE(f.style.placement.image.at(x, y, 1), cut.at(x, y, 1));
      ASSERT_GE(f.style.placement.image.at(x, y, 1), std::min(cut.at(x, y, 1), cutTo));
    }
  }
}

TEST(Brush, LengthBrushScalesThePaintedLengthWithinTheChannel)
{
  Fixture f;
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      f.style.placement.image.at(x, y, 0) = 1.0f;
      f.style.placement.image.at(x, y, 1) =
        hair::storableValue(0.4f, hair::PixelEncoding::UInt8, false);
    }
  }
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  const hair::BrushFootprint fp = brush.footprint(128, 128, { -5.0f, 0.0f, 0.0f }, 1.0f, 0.0f);
  ASSERT_FALSE(fp.empty());
  const std::uint32_t t = fp.texels.front().texel;
  const auto lengthAt = [&]
  { return f.style.placement.image.at(static_cast<int>(t % 128), static_cast<int>(t / 128), 1); };
  const float density =
    f.style.placement.image.at(static_cast<int>(t % 128), static_cast<int>(t / 128), 0);
  hair::BrushSettings settings;
  settings.kind = hair::BrushKind::Length;
  settings.strength = 1.0f;
  settings.lengthFactor = 1.5f;
  const float before = lengthAt();
  ASSERT_FALSE(hair::applyStamp(f.style, settings, fp).empty());
  EXPECT_NEAR(lengthAt(), before * 1.5f, 0.5f / 255.0f);
  for (int i = 0; i < 10; ++i)
  {
    hair::applyStamp(f.style, settings, fp);
  }
  EXPECT_EQ(lengthAt(), 1.0f); // the channel's top, not above
  settings.lengthFactor = 0.5f;
  for (int i = 0; i < 20; ++i)
  {
    hair::applyStamp(f.style, settings, fp);
  }
  EXPECT_GE(lengthAt(), 0.0f);
  EXPECT_LT(lengthAt(), 0.01f);
  // Only the length channel: density as it was.
  EXPECT_EQ(
    f.style.placement.image.at(static_cast<int>(t % 128), static_cast<int>(t / 128), 0), density);
}
