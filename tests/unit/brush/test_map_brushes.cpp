// The curl, stiffness, thickness and ageing brushes (issue 15): stamps towards the toolbox's
// values by falloff, only in the footprint; the tiles they report; undo bit for bit; a map
// created with its neutral fill growing what the style grew without it; incremental regrowth
// equal to a full regrow; saved and loaded bit for bit.
#include "CylinderHair.h"

#include "hair/brush/BrushStroke.h"
#include "hair/brush/SurfaceBrush.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "TemporaryFolder.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace
{
constexpr hair::BrushKind kMapBrushes[] = { hair::BrushKind::Curl,
  hair::BrushKind::Clump,
  hair::BrushKind::Stiffness,
  hair::BrushKind::Thickness,
  hair::BrushKind::Ageing };

/// A cylinder (radius 5, height 10), cylindrical mapping, 128² maps with hair everywhere and a
/// colour pattern (so that the ageing map's copy of it is not uniform).
struct Fixture
{
  hair::TriangleMesh mesh = follicle::test::cylinderMesh(96, 24);
  hair::Style style = []
  {
    hair::Style s = hair::makeEmptyStyle(128);
    s.mapping.kind = hair::MappingKind::Cylindrical;
    s.growth.maxDensity = 1.0f;
    s.growth.segments = 8;
    s.growth.maxLength = 2.0f;
    for (int y = 0; y < 128; ++y)
    {
      for (int x = 0; x < 128; ++x)
      {
        // Values an 8-bit file stores exactly, so that a saved style loads the same.
        s.placement.image.at(x, y, 0) = 128.0f / 255.0f;
        s.placement.image.at(x, y, 1) = 153.0f / 255.0f;
      }
    }
    s.colour.image = hair::Image(64, 64, 3, 0.0f);
    for (int y = 0; y < 64; ++y)
    {
      for (int x = 0; x < 64; ++x)
      {
        s.colour.image.at(x, y, 0) = static_cast<float>(x * 4) / 255.0f;
        s.colour.image.at(x, y, 1) = static_cast<float>(y * 4) / 255.0f;
        s.colour.image.at(x, y, 2) = 51.0f / 255.0f;
      }
    }
    return s;
  }();
};

/// Creates @p kind's map in @p style with its neutral fill and the scales it sets.
void createNeutral(hair::Style& style, hair::MapKind kind)
{
  hair::NeutralMap fresh = hair::neutralMap(style, kind, 0.01f);
  ASSERT_FALSE(fresh.image.empty()) << fresh.message;
  style.growth = fresh.growth;
  hair::mapImage(style, kind) = fresh.image;
}

hair::BrushSettings settingsFor(hair::BrushKind kind)
{
  hair::BrushSettings s;
  s.kind = kind;
  s.strength = 0.6f;
  s.radius = 1.5f;
  s.falloff = 0.5f;
  s.curlRadius = 0.8f;
  s.curlFrequency = 0.6f;
  s.frizz = 0.3f;
  s.clumpStrength = 0.8f;
  s.clumpSize = 0.4f;
  s.stiffness = 0.1f;
  s.rootWidth = 0.9f;
  s.tipShare = 0.2f;
  s.ageingColour = { 0.9f, 0.9f, 0.9f };
  return s;
}

glm::vec3 targetOf(const hair::BrushSettings& s)
{
  switch (s.kind)
  {
    case hair::BrushKind::Curl:
      return { s.curlRadius, s.curlFrequency, s.frizz };
    case hair::BrushKind::Clump:
      return { s.clumpStrength, s.clumpSize, 0.0f };
    case hair::BrushKind::Stiffness:
      return glm::vec3(s.stiffness);
    case hair::BrushKind::Thickness:
      return { s.rootWidth, s.tipShare, 0.0f };
    default:
      return s.ageingColour;
  }
}

/// Every strand's nodes, tile by tile, bit for bit (widths and colours aside).
bool sameNodes(const hair::Groom& a, const hair::Groom& b)
{
  if (a.tiles().size() != b.tiles().size())
  {
    return false;
  }
  for (std::size_t i = 0; i < a.tiles().size(); ++i)
  {
    const auto& p = a.tiles()[i].nodes;
    const auto& q = b.tiles()[i].nodes;
    if (p.size() != q.size() ||
      !std::equal(p.begin(),
        p.end(),
        q.begin(),
        [](const glm::vec3& u, const glm::vec3& v)
        { return u.x == v.x && u.y == v.y && u.z == v.z; }))
    {
      return false;
    }
  }
  return true;
}
} // namespace

TEST(MapBrushes, EachMovesItsTexelsTowardsItsValuesByFalloffOnlyInTheFootprint)
{
  for (const hair::BrushKind kind : kMapBrushes)
  {
    SCOPED_TRACE(hair::brushName(kind));
    Fixture f;
    const hair::MapKind map = hair::paintedMap(kind);
    ASSERT_TRUE(hair::isOptionalMap(map));
    createNeutral(f.style, map);
    const hair::HairGrower grower(f.mesh, f.style);
    const hair::SurfaceBrush brush(grower);
    const hair::Image before = hair::mapImage(f.style, map);
    const hair::BrushSettings s = settingsFor(kind);
    const hair::BrushFootprint fp =
      brush.footprint(before.width(), before.height(), { -5.0f, 1.0f, 0.0f }, s.radius, s.falloff);
    ASSERT_FALSE(fp.empty());
    hair::StrokeRecorder recorder;
    recorder.begin(f.style, map);
    recorder.touch(fp);
    const std::vector<hair::TexelRect> rects = hair::applyStamp(f.style, s, fp);
    const hair::Image& after = hair::mapImage(f.style, map);
    const glm::vec3 target = targetOf(s);
    std::set<std::uint32_t> inFootprint;
    std::set<std::uint32_t> changed;
    float lightest = 1.0f;
    float heaviest = 0.0f;
    for (const hair::TexelWeight& tw : fp.texels)
    {
      inFootprint.insert(tw.texel);
      const int x = static_cast<int>(tw.texel % static_cast<std::uint32_t>(before.width()));
      const int y = static_cast<int>(tw.texel / static_cast<std::uint32_t>(before.width()));
      const float w = s.strength * tw.weight;
      lightest = std::min(lightest, tw.weight);
      heaviest = std::max(heaviest, tw.weight);
      for (int c = 0; c < 3; ++c)
      {
        const float old = before.at(x, y, c);
        const float expected =
          hair::storableValue(old + w * (target[c] - old), before.encoding(), false);
        EXPECT_EQ(after.at(x, y, c), expected) << "texel " << tw.texel << " channel " << c;
        if (after.at(x, y, c) != old)
        {
          changed.insert(tw.texel);
        }
      }
    }
    EXPECT_LT(lightest, 0.5f); // the falloff is in play: soft edges, a full-weight core
    EXPECT_EQ(heaviest, 1.0f);
    EXPECT_GT(changed.size(), 20u);
    // Nothing outside the footprint moved.
    for (int y = 0; y < before.height(); ++y)
    {
      for (int x = 0; x < before.width(); ++x)
      {
        const auto texel = static_cast<std::uint32_t>(y * before.width() + x);
        if (inFootprint.count(texel) == 0)
        {
          for (int c = 0; c < 3; ++c)
          {
            ASSERT_EQ(after.at(x, y, c), before.at(x, y, c)) << x << ", " << y;
          }
        }
      }
    }
    // The tiles reported hold every changed texel, and only tiles within their bounds.
    const std::vector<std::size_t> tiles = hair::tilesForMapRects(grower, f.style, map, rects);
    std::set<std::size_t> needed;
    int x0 = before.width();
    int y0 = before.height();
    int x1 = 0;
    int y1 = 0;
    for (const std::uint32_t texel : changed)
    {
      const int x = static_cast<int>(texel % static_cast<std::uint32_t>(before.width()));
      const int y = static_cast<int>(texel / static_cast<std::uint32_t>(before.width()));
      x0 = std::min(x0, x);
      y0 = std::min(y0, y);
      x1 = std::max(x1, x + 1);
      y1 = std::max(y1, y + 1);
      for (const std::size_t t : grower.tilesCovering(grower.placementRectForMapRect(
             { x, y, x + 1, y + 1 }, before.width(), before.height())))
      {
        needed.insert(t);
      }
    }
    const std::vector<std::size_t> bounds = grower.tilesCovering(
      grower.placementRectForMapRect({ x0, y0, x1, y1 }, before.width(), before.height()));
    for (const std::size_t t : needed)
    {
      EXPECT_TRUE(std::binary_search(tiles.begin(), tiles.end(), t)) << "tile " << t;
    }
    for (const std::size_t t : tiles)
    {
      EXPECT_TRUE(std::find(bounds.begin(), bounds.end(), t) != bounds.end()) << "tile " << t;
    }
    EXPECT_LT(tiles.size(), grower.tilesCovering({ 0, 0, 128, 128 }).size() / 4);
    // Undo and redo, bit for bit.
    const hair::MapEdit edit = recorder.finish();
    EXPECT_EQ(edit.texels.size(), changed.size());
    const hair::Image painted = after;
    hair::applyEdit(f.style, edit, true);
    EXPECT_TRUE(hair::mapImage(f.style, map) == before);
    hair::applyEdit(f.style, edit, false);
    EXPECT_TRUE(hair::mapImage(f.style, map) == painted);
  }
}

TEST(MapBrushes, AnAbsentMapPaintsNothing)
{
  Fixture f;
  const hair::HairGrower grower(f.mesh, f.style);
  const hair::SurfaceBrush brush(grower);
  const hair::BrushFootprint fp = brush.footprint(128, 128, { -5.0f, 1.0f, 0.0f }, 1.5f, 0.5f);
  for (const hair::BrushKind kind : kMapBrushes)
  {
    EXPECT_TRUE(hair::applyStamp(f.style, settingsFor(kind), fp).empty());
    EXPECT_TRUE(hair::mapImage(f.style, hair::paintedMap(kind)).empty());
  }
}

TEST(MapBrushes, ANeutralMapGrowsTheStrandsOfTheStyleWithoutIt)
{
  for (const hair::MapKind map : hair::kOptionalMaps)
  {
    SCOPED_TRACE(hair::mapName(map));
    Fixture f;
    f.style.growth.time = 0.5f;
    f.style.growth.ageingTime = 1.0f;
    const hair::Groom without = hair::HairGrower(f.mesh, f.style).grow(2);
    ASSERT_GT(without.strandCount(), 1000u);
    createNeutral(f.style, map);
    const hair::Groom with = hair::HairGrower(f.mesh, f.style).grow(2);
    EXPECT_TRUE(sameNodes(with, without));
    if (map == hair::MapKind::Clump)
    {
      // The same nodes and colours; each strand now carries its clump key: 0, none.
      for (std::size_t t = 0; t < with.tiles().size(); ++t)
      {
        EXPECT_TRUE(with.tiles()[t].colours == without.tiles()[t].colours);
        EXPECT_EQ(with.tiles()[t].clumps.size(), with.tiles()[t].strandCount());
        EXPECT_TRUE(std::all_of(with.tiles()[t].clumps.begin(),
          with.tiles()[t].clumps.end(),
          [](std::uint64_t key) { return key == 0; }));
      }
    }
    if (map == hair::MapKind::Curl || map == hair::MapKind::Stiffness)
    {
      EXPECT_TRUE(with.identical(without)); // bit for bit, colours and all
    }
    if (map == hair::MapKind::Thickness)
    {
      // The width exports wrote, now the strands' own: 0.01 within an 8-bit code, tip 1.
      for (const hair::StrandTile& tile : with.tiles())
      {
        for (const auto& w : tile.widths)
        {
          EXPECT_NEAR(w.x, 0.01f, 0.02f / 255.0f); // max_width 0.02: within one code
          EXPECT_EQ(w.y, 1.0f);
        }
      }
    }
    if (map == hair::MapKind::Ageing)
    {
      // At time 0 and from ageing_time on the blend is exact; between, within a rounding.
      for (const float time : { 0.0f, 1.0f, 2.0f })
      {
        hair::Style a = f.style;
        a.growth.time = time;
        hair::Style b = a;
        b.ageingMap.image = hair::Image();
        EXPECT_TRUE(
          hair::HairGrower(f.mesh, a).grow(2).identical(hair::HairGrower(f.mesh, b).grow(2)))
          << "time " << time;
      }
      for (std::size_t t = 0; t < with.tiles().size(); ++t)
      {
        for (std::size_t i = 0; i < with.tiles()[t].colours.size(); ++i)
        {
          const glm::vec3 d = with.tiles()[t].colours[i] - without.tiles()[t].colours[i];
          EXPECT_LE(glm::length(d), 1e-6f);
        }
      }
    }
  }
}

TEST(MapBrushes, ANeutralStiffnessMapKeepsTheStiffnessExactlyWhateverItsScale)
{
  struct Case
  {
    float stiffness;
    float maxStiffness;
  };
  for (const Case c : {
         Case{ 1.0f, 1.0f },
         Case{ 0.3f, 1.0f },
         Case{ 0.37f, 0.9f },
         Case{ 2.0f, 1.0f },   // max below the stiffness: raised
         Case{ 1.0f, 0.0f },   // none yet
         Case{ 0.7f, 1000.0f } // so large that no code is near: about twice the stiffness
       })
  {
    SCOPED_TRACE(std::to_string(c.stiffness) + " of " + std::to_string(c.maxStiffness));
    Fixture f;
    f.style.growth.stiffness = c.stiffness;
    f.style.growth.maxStiffness = c.maxStiffness;
    const hair::Groom without = hair::HairGrower(f.mesh, f.style).grow(2);
    const hair::NeutralMap fresh = hair::neutralMap(f.style, hair::MapKind::Stiffness, 0.01f);
    ASSERT_FALSE(fresh.image.empty()) << fresh.message;
    const float share = fresh.image.at(0, 0, 0);
    EXPECT_EQ(std::max(share, hair::kMinStiffnessShare) * fresh.growth.maxStiffness, c.stiffness);
    EXPECT_EQ(share, hair::storableValue(share, hair::PixelEncoding::UInt8, false));
    EXPECT_GE(fresh.growth.maxStiffness, c.stiffness); // room to paint stiffer and softer
    EXPECT_EQ(fresh.message.empty(), fresh.growth.maxStiffness == c.maxStiffness);
    f.style.growth = fresh.growth;
    f.style.stiffnessMap.image = fresh.image;
    EXPECT_TRUE(hair::HairGrower(f.mesh, f.style).grow(2).identical(without));
  }
  // Stiffness 0 never bends; a map cannot keep that, so it is refused with a reason.
  Fixture f;
  f.style.growth.stiffness = 0.0f;
  const hair::NeutralMap refused = hair::neutralMap(f.style, hair::MapKind::Stiffness, 0.01f);
  EXPECT_TRUE(refused.image.empty());
  EXPECT_NE(refused.message.find("stiffness is 0"), std::string::npos);
}

TEST(MapBrushes, ZeroScalesGetDefaultsFromTheStyleAndSayWhichWereSet)
{
  Fixture f;
  const hair::NeutralMap curl = hair::neutralMap(f.style, hair::MapKind::Curl, 0.01f);
  EXPECT_GT(curl.growth.maxCurlRadius, 0.0f);
  EXPECT_GT(curl.growth.maxCurlFrequency, 0.0f);
  EXPECT_GT(curl.growth.maxFrizz, 0.0f);
  EXPECT_NE(curl.message.find("max curl radius"), std::string::npos);
  const hair::NeutralMap clump = hair::neutralMap(f.style, hair::MapKind::Clump, 0.01f);
  EXPECT_GT(clump.growth.maxClumpRadius, 0.0f);
  EXPECT_NE(clump.message.find("max clump radius"), std::string::npos);
  const hair::NeutralMap thick = hair::neutralMap(f.style, hair::MapKind::Thickness, 0.01f);
  EXPECT_FLOAT_EQ(thick.growth.maxWidth, 0.02f);
  EXPECT_NE(thick.message.find("max width"), std::string::npos);
  // Scales already set are kept, and nothing is said.
  f.style.growth.maxCurlRadius = 0.3f;
  f.style.growth.maxCurlFrequency = 2.0f;
  f.style.growth.maxFrizz = 0.05f;
  const hair::NeutralMap kept = hair::neutralMap(f.style, hair::MapKind::Curl, 0.01f);
  EXPECT_EQ(kept.growth.maxCurlRadius, 0.3f);
  EXPECT_TRUE(kept.message.empty());
  // Ageing copies the colour map, resolution and all.
  const hair::NeutralMap ageing = hair::neutralMap(f.style, hair::MapKind::Ageing, 0.01f);
  EXPECT_TRUE(ageing.image == f.style.colour.image);
}

TEST(MapBrushes, IncrementalRegrowAfterAStampEqualsAFullRegrow)
{
  for (const hair::BrushKind kind : kMapBrushes)
  {
    SCOPED_TRACE(hair::brushName(kind));
    Fixture f;
    f.style.growth.time = 1.0f; // fully aged: the ageing map's colours show
    const hair::MapKind map = hair::paintedMap(kind);
    createNeutral(f.style, map);
    hair::HairGrower grower(f.mesh, f.style);
    hair::Groom groom = grower.grow(2);
    const hair::Groom original = groom;
    const hair::SurfaceBrush brush(grower);
    const hair::Image& image = hair::mapImage(f.style, map);
    const hair::BrushSettings s = settingsFor(kind);
    for (const glm::vec3& at : { glm::vec3(-5, 0, 0), glm::vec3(5, 2, 0), glm::vec3(0, -3, 5) })
    {
      const hair::BrushFootprint fp =
        brush.footprint(image.width(), image.height(), at, s.radius, s.falloff);
      const auto rects = hair::applyStamp(f.style, s, fp);
      ASSERT_FALSE(rects.empty());
      grower.regrowTiles(groom, hair::tilesForMapRects(grower, f.style, map, rects), 2);
    }
    EXPECT_FALSE(groom.identical(original));      // the strands changed...
    EXPECT_TRUE(groom.identical(grower.grow(1))); // ...as a full regrow changes them
  }
}

TEST(MapBrushes, ACreatedAndPaintedMapIsSavedAndLoadsToTheSameStrands)
{
  // What the app's Save and its autosave write (saveStyle writes every present map, under its
  // file name field): a created map and the scales it set come back, and grow the same strands.
  const follicle::test::TemporaryFolder folder("map_brushes_save");
  for (const hair::BrushKind kind : kMapBrushes)
  {
    SCOPED_TRACE(hair::brushName(kind));
    Fixture f;
    f.style.growth.time = 1.0f;
    // The style as its files hold it first (an 8-bit comb cannot store 0 itself).
    const auto first = folder / (std::string(hair::brushName(kind)) + "-before/style.json");
    hair::saveStyle(f.style, first);
    f.style = hair::loadStyle(first);
    const hair::MapKind map = hair::paintedMap(kind);
    createNeutral(f.style, map);
    {
      const hair::HairGrower grower(f.mesh, f.style);
      const hair::SurfaceBrush brush(grower);
      const hair::Image& image = hair::mapImage(f.style, map);
      const hair::BrushSettings s = settingsFor(kind);
      ASSERT_FALSE(hair::applyStamp(f.style,
        s,
        brush.footprint(image.width(), image.height(), { -5.0f, 1.0f, 0.0f }, s.radius, s.falloff))
                     .empty());
    }
    const auto file = folder / (std::string(hair::mapName(map)) + "/style.json");
    hair::saveStyle(f.style, file);
    const hair::Style loaded = hair::loadStyle(file);
    EXPECT_TRUE(hair::mapImage(loaded, map) == hair::mapImage(f.style, map));
    EXPECT_EQ(loaded.growth.maxCurlRadius, f.style.growth.maxCurlRadius);
    EXPECT_EQ(loaded.growth.maxClumpRadius, f.style.growth.maxClumpRadius);
    EXPECT_EQ(loaded.growth.maxStiffness, f.style.growth.maxStiffness);
    EXPECT_EQ(loaded.growth.maxWidth, f.style.growth.maxWidth);
    EXPECT_TRUE(hair::HairGrower(f.mesh, loaded)
                  .grow(2)
                  .identical(hair::HairGrower(f.mesh, f.style).grow(2)));
  }
}
