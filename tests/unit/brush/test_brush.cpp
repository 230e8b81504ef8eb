// Brushes: footprints measured on the surface, stamps, stroke records, and regrowth after a
// stamp equal to a full regrow.
#include "hair/brush/BrushStroke.h"
#include "hair/brush/SurfaceBrush.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
/// A cylinder (radius 5, height 10) with the cylindrical mapping: u wraps, so footprints may
/// straddle the seam.
struct Fixture
{
  hair::TriangleMesh mesh = []
  {
    hair::TriangleMesh m = hair::CylinderSurface(5.0f, 10.0f).tessellate(96, 24);
    m.uvs.clear();
    return m;
  }();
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
