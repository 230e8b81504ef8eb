// Style files: parameter and map round trips, signed comb encodings, and every refusal.
#include "AtlasSupport.h"

#include "hair/core/Error.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/ImageIO.h"
#include "hair/io/StyleIO.h"
#include "hair/mapping/Atlas.h"
#include "hair/style/Style.h"

#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

namespace
{
namespace fs = std::filesystem;

class StyleIOTest : public ::testing::Test
{
protected:
  fs::path writeJson(const std::string& text, const std::string& name = "beard.json") const
  {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  /// The message loadStyle throws for @p text, or "" when it loads.
  std::string loadError(const std::string& text) const
  {
    const fs::path p = writeJson(text);
    try
    {
      (void)hair::loadStyle(p);
    }
    catch (const hair::Error& e)
    {
      return e.what();
    }
    return {};
  }

  follicle::test::TemporaryFolder folder_{ "style_io" };
  const fs::path dir_ = folder_.path();
};

/// A style with every parameter away from its default.
hair::Style fullStyle(int w, int h, hair::PixelEncoding encoding)
{
  hair::Style s;
  s.name = "full beard \"v2\" \xC3\xA9";
  s.mapping.kind = hair::MappingKind::Spherical;
  s.mapping.fitToSurface = false;
  s.mapping.centre = { 0.1f, -2.5f, 3.0f };
  s.mapping.axis = { 0.0f, 0.0f, 1.0f };
  s.mapping.front = { 1.0f / 3.0f, 0.7f, 0.0f };
  s.mapping.heightMin = -0.3f;
  s.mapping.heightMax = 7.25f;
  s.growth.seed = 18446744073709551557ULL; // needs all 64 bits
  s.growth.densityMode = hair::DensityMode::PerArea;
  s.appearance.shading = hair::ShadingModel::Marschner;
  s.appearance.rootToTip = 0.35f;
  s.appearance.colourSource = hair::FibreColourSource::Melanin;
  s.appearance.eumelanin = 4.25f;
  s.appearance.pheomelanin = 0.75f;
  s.appearance.longitudinalRoughness = 0.15f;
  s.appearance.azimuthalRoughness = 0.6f;
  s.appearance.cuticleTilt = 3.5f;
  s.appearance.refractiveIndex = 1.6f;
  s.appearance.shadows = false;
  s.exports.units = hair::LengthUnit::Millimetre;
  s.exports.up = hair::UpAxis::Z;
  s.exports.width = 0.0625f;
  s.exports.tipShare = 0.3f;
  s.growth.maxDensity = 123.456f;
  s.surface = hair::StyleSurface{ "torus", {} };
  s.surface->parameters.majorRadius = 4.5f;
  s.surface->parameters.minorRadius = 1.25f;
  s.growth.maxLength = 0.1f;
  s.growth.maxGrowthRate = 2.5f;
  s.growth.time = 3.75f;
  s.growth.segments = 31;
  s.growth.stiffness = 1e-3f;
  s.growth.gravity = 9.81f;
  s.growth.gravityDirection = { 0.0f, 0.0f, -1.0f };
  s.growth.directionJitter = 0.33f;
  s.growth.lengthJitter = 0.2f;
  s.growth.colourJitter = 0.01f;
  s.growth.combScale = -1.5f;
  s.volume.kind = hair::VolumeKind::Explicit;
  s.volume.fitScale = 1.1f;
  s.volume.volume.centre = { 1.0f, 2.0f, 3.0f };
  s.volume.volume.radii = { 4.0f, 5.0f, 6.5f };
  s.volume.volume.axes = glm::mat3(0.0f, 1.0f, 0.0f, -1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
  s.singleStrands = { { { 0.1f, 0.2f, 0.3f }, { 0.0f, 1.0f, 0.0f }, 0.05f, { 0.9f, 0.8f, 0.7f } },
    { { -1.0f, 0.0f, 2.0f }, { 1.0f, 1.0f, 0.0f }, 2.0f, { 0.0f, 0.0f, 0.0f } } };
  s.placementFile = "maps/placement.png";
  s.colourFile = "colour_map.png";
  s.combFile = "comb.png";
  const float levels = encoding == hair::PixelEncoding::UInt16 ? 65535.0f : 255.0f;
  s.placement.image = hair::Image(w, h, 3, 0.0f, encoding);
  s.colour.image = hair::Image(w / 2 + 1, h / 2 + 1, 3, 0.0f, encoding); // other resolution
  s.comb.image = hair::Image(w, h, 3, 0.0f, encoding);
  int k = 0;
  for (hair::Image* image : { &s.placement.image, &s.colour.image, &s.comb.image })
  {
    for (float& v : image->pixels())
    {
      v = static_cast<float>((k++ * 97) % 256) / 255.0f;
      if (encoding != hair::PixelEncoding::Float)
      {
        v = std::round(v * levels) / levels;
      }
    }
  }
  for (float& v : s.comb.image.pixels())
  {
    v = 2.0f * v - 1.0f; // signed, in [-1, 1]
  }
  return s;
}

void expectSameParameters(const hair::Style& a, const hair::Style& b)
{
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.mapping.kind, b.mapping.kind);
  EXPECT_EQ(a.mapping.fitToSurface, b.mapping.fitToSurface);
  EXPECT_EQ(a.mapping.centre, b.mapping.centre);
  EXPECT_EQ(a.mapping.axis, b.mapping.axis);
  EXPECT_EQ(a.mapping.front, b.mapping.front);
  EXPECT_EQ(a.mapping.heightMin, b.mapping.heightMin);
  EXPECT_EQ(a.mapping.heightMax, b.mapping.heightMax);
  const hair::GrowthParameters& g = a.growth;
  const hair::GrowthParameters& h = b.growth;
  EXPECT_EQ(g.seed, h.seed);
  EXPECT_EQ(g.densityMode, h.densityMode);
  EXPECT_EQ(g.maxDensity, h.maxDensity);
  EXPECT_EQ(g.maxLength, h.maxLength);
  EXPECT_EQ(g.maxGrowthRate, h.maxGrowthRate);
  EXPECT_EQ(g.time, h.time);
  EXPECT_EQ(g.segments, h.segments);
  EXPECT_EQ(g.stiffness, h.stiffness);
  EXPECT_EQ(g.gravity, h.gravity);
  EXPECT_EQ(g.gravityDirection, h.gravityDirection);
  EXPECT_EQ(g.directionJitter, h.directionJitter);
  EXPECT_EQ(g.lengthJitter, h.lengthJitter);
  EXPECT_EQ(g.colourJitter, h.colourJitter);
  EXPECT_EQ(g.combScale, h.combScale);
  EXPECT_EQ(g.maxClumpRadius, h.maxClumpRadius);
  EXPECT_EQ(g.maxCurlRadius, h.maxCurlRadius);
  EXPECT_EQ(g.maxCurlFrequency, h.maxCurlFrequency);
  EXPECT_EQ(g.maxFrizz, h.maxFrizz);
  EXPECT_EQ(a.volume.kind, b.volume.kind);
  EXPECT_EQ(a.volume.fitScale, b.volume.fitScale);
  EXPECT_EQ(a.volume.volume.centre, b.volume.volume.centre);
  EXPECT_EQ(a.volume.volume.radii, b.volume.volume.radii);
  EXPECT_EQ(a.volume.volume.axes, b.volume.volume.axes);
  EXPECT_EQ(a.appearance.shading, b.appearance.shading);
  EXPECT_EQ(a.appearance.rootToTip, b.appearance.rootToTip);
  EXPECT_EQ(a.appearance.colourSource, b.appearance.colourSource);
  EXPECT_EQ(a.appearance.eumelanin, b.appearance.eumelanin);
  EXPECT_EQ(a.appearance.pheomelanin, b.appearance.pheomelanin);
  EXPECT_EQ(a.appearance.longitudinalRoughness, b.appearance.longitudinalRoughness);
  EXPECT_EQ(a.appearance.azimuthalRoughness, b.appearance.azimuthalRoughness);
  EXPECT_EQ(a.appearance.cuticleTilt, b.appearance.cuticleTilt);
  EXPECT_EQ(a.appearance.refractiveIndex, b.appearance.refractiveIndex);
  EXPECT_EQ(a.appearance.shadows, b.appearance.shadows);
  EXPECT_EQ(a.exports.units, b.exports.units);
  EXPECT_EQ(a.exports.up, b.exports.up);
  EXPECT_EQ(a.exports.width, b.exports.width);
  EXPECT_EQ(a.exports.tipShare, b.exports.tipShare);
  EXPECT_EQ(a.singleStrands, b.singleStrands);
  EXPECT_EQ(a.placementFile, b.placementFile);
  EXPECT_EQ(a.colourFile, b.colourFile);
  EXPECT_EQ(a.combFile, b.combFile);
}

void expectNear(const hair::Image& a, const hair::Image& b, float tolerance, const char* what)
{
  ASSERT_EQ(a.width(), b.width()) << what;
  ASSERT_EQ(a.height(), b.height()) << what;
  ASSERT_EQ(a.channels(), b.channels()) << what;
  EXPECT_EQ(a.encoding(), b.encoding()) << what;
  for (std::size_t i = 0; i < a.pixels().size(); ++i)
  {
    ASSERT_NEAR(a.pixels()[i], b.pixels()[i], tolerance) << what << " at index " << i;
  }
}

TEST_F(StyleIOTest, RoundTripsEveryParameterAndStrand)
{
  const hair::Style original = fullStyle(8, 6, hair::PixelEncoding::UInt8);
  const fs::path file = dir_ / "beard.json";
  hair::saveStyle(original, file);
  EXPECT_TRUE(fs::exists(dir_ / "maps" / "placement.png"));
  EXPECT_TRUE(fs::exists(dir_ / "colour_map.png"));
  const hair::Style loaded = hair::loadStyle(file);
  expectSameParameters(original, loaded);
  // The maps hold 8-bit codes (k / 255), so they come back exactly; comb within float
  // rounding of v = 2c - 1.
  expectNear(loaded.placement.image, original.placement.image, 0.0f, "placement");
  expectNear(loaded.colour.image, original.colour.image, 0.0f, "colour");
  expectNear(loaded.comb.image, original.comb.image, 1e-6f, "comb");
}

TEST_F(StyleIOTest, MapsRoundTripExactlyIn16BitAndFloat)
{
  for (const auto encoding : { hair::PixelEncoding::UInt16, hair::PixelEncoding::Float })
  {
    hair::Style original = fullStyle(7, 5, encoding);
    const std::string ext = encoding == hair::PixelEncoding::Float ? ".exr" : ".tif";
    original.placementFile = "placement" + ext;
    original.colourFile = "colour" + ext;
    original.combFile = "comb" + ext;
    const fs::path file = dir_ / ("style" + ext + ".json");
    hair::saveStyle(original, file);
    const hair::Style loaded = hair::loadStyle(file);
    expectSameParameters(original, loaded);
    expectNear(loaded.placement.image, original.placement.image, 0.0f, ext.c_str());
    expectNear(loaded.colour.image, original.colour.image, 0.0f, ext.c_str());
    expectNear(loaded.comb.image, original.comb.image, 0.0f, ext.c_str());
  }
}

TEST_F(StyleIOTest, ShapeMapsRoundTripAndStayAbsentWhenUnused)
{
  hair::Style original = fullStyle(7, 5, hair::PixelEncoding::UInt16);
  original.growth.maxStiffness = 7.5f;
  original.growth.ageingTime = 12.0f;
  // A value 16 bits hold exactly.
  original.stiffnessMap.image =
    hair::Image(9, 4, 3, 16384.0f / 65535.0f, hair::PixelEncoding::UInt16);
  original.stiffnessMap.image.at(3, 2, 0) = 1.0f;
  original.ageingMap.image = hair::Image(3, 6, 3, 0.0f, hair::PixelEncoding::Float);
  original.ageingMap.image.at(1, 5, 2) = 0.75f;
  original.stiffnessFile = "gel.tif";
  original.ageingFile = "grey.exr";
  hair::saveStyle(original, dir_ / "shape.json");
  const hair::Style loaded = hair::loadStyle(dir_ / "shape.json");
  EXPECT_EQ(loaded.growth.maxStiffness, 7.5f);
  EXPECT_EQ(loaded.growth.ageingTime, 12.0f);
  EXPECT_EQ(loaded.stiffnessFile, "gel.tif");
  expectNear(loaded.stiffnessMap.image, original.stiffnessMap.image, 0.0f, "stiffness");
  expectNear(loaded.ageingMap.image, original.ageingMap.image, 0.0f, "ageing");

  // A style without them names none and loads none.
  hair::Style plain = fullStyle(4, 4, hair::PixelEncoding::UInt8);
  hair::saveStyle(plain, dir_ / "plain.json");
  std::ifstream in(dir_ / "plain.json");
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("stiffness.png"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "ageing.png"));
  EXPECT_FALSE(hair::loadStyle(dir_ / "plain.json").stiffnessMap.present());
}

TEST_F(StyleIOTest, ShapeMapsAndTheirScalesRefusedWhenTheyLie)
{
  hair::Style s = fullStyle(4, 4, hair::PixelEncoding::UInt8);
  s.ageingMap.image = hair::Image(4, 4, 3, 0.5f);
  s.ageingFile = s.colourFile;
  try
  {
    hair::saveStyle(s, dir_ / "clash.json");
    FAIL() << "a map sharing the colour map's file was saved";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("maps.ageing"), std::string::npos) << e.what();
  }
  const std::string noMap =
    loadError(R"({"follicle_style": 1, "maps": {"stiffness": "missing.png"}})");
  EXPECT_NE(noMap.find("maps.stiffness"), std::string::npos) << noMap;
  EXPECT_NE(noMap.find("missing.png"), std::string::npos) << noMap;
  const std::string zero = loadError(R"({"follicle_style": 1, "growth": {"max_stiffness": 0}})");
  EXPECT_NE(zero.find("growth.max_stiffness"), std::string::npos) << zero;
  const std::string negative = loadError(R"({"follicle_style": 1, "growth": {"ageing_time": -1}})");
  EXPECT_NE(negative.find("growth.ageing_time"), std::string::npos) << negative;
}

TEST_F(StyleIOTest, ClumpMapAndItsScaleRoundTripAndBadScalesAreRefused)
{
  hair::Style original = fullStyle(6, 5, hair::PixelEncoding::UInt8);
  original.growth.maxClumpRadius = 0.0625f;
  original.clumpMap.image = hair::Image(3, 7, 3, 0.0f, hair::PixelEncoding::UInt8);
  original.clumpMap.image.at(2, 6, 0) = 1.0f;
  original.clumpMap.image.at(0, 3, 1) = 77.0f / 255.0f;
  original.clumpFile = "clumps.png";
  hair::saveStyle(original, dir_ / "clumped.json");
  const hair::Style loaded = hair::loadStyle(dir_ / "clumped.json");
  expectSameParameters(original, loaded);
  EXPECT_EQ(loaded.growth.maxClumpRadius, 0.0625f);
  EXPECT_EQ(loaded.clumpFile, "clumps.png");
  ASSERT_TRUE(loaded.clumpMap.present());
  expectNear(loaded.clumpMap.image, original.clumpMap.image, 0.0f, "clump");

  const hair::Style old = hair::loadStyle(writeJson(R"({"follicle_style": 1})", "old.json"));
  EXPECT_FALSE(old.clumpMap.present());
  EXPECT_EQ(old.growth.maxClumpRadius, 0.0f);

  const std::string negative =
    loadError(R"({"follicle_style": 1, "growth": {"max_clump_radius": -0.5}})");
  EXPECT_NE(negative.find("growth.max_clump_radius"), std::string::npos) << negative;
  hair::Style bad = fullStyle(4, 4, hair::PixelEncoding::UInt8);
  bad.growth.maxClumpRadius = std::nanf("");
  EXPECT_THROW(hair::checkStyleParameters(bad, "panel"), hair::Error);
  // Two maps may not share a file.
  hair::Style twice = original;
  twice.clumpFile = twice.placementFile;
  EXPECT_THROW(hair::saveStyle(twice, dir_ / "twice.json"), hair::Error);
}

TEST_F(StyleIOTest, CurlMapAndItsScalesRoundTripAndBadScalesAreRefused)
{
  hair::Style original = fullStyle(6, 5, hair::PixelEncoding::UInt8);
  original.growth.maxCurlRadius = 0.125f;
  original.growth.maxCurlFrequency = 3.3f;
  original.growth.maxFrizz = 0.0071f;
  original.curlMap.image = hair::Image(5, 3, 3, 0.0f, hair::PixelEncoding::UInt16);
  original.curlMap.image.at(4, 2, 0) = 1.0f;
  original.curlMap.image.at(1, 0, 1) = 32768.0f / 65535.0f;
  original.curlMap.image.at(2, 1, 2) = 1.0f / 65535.0f;
  original.curlFile = "curly.tif";
  hair::saveStyle(original, dir_ / "curly.json");
  const hair::Style loaded = hair::loadStyle(dir_ / "curly.json");
  expectSameParameters(original, loaded);
  EXPECT_EQ(loaded.growth.maxCurlRadius, 0.125f);
  EXPECT_EQ(loaded.growth.maxCurlFrequency, 3.3f);
  EXPECT_EQ(loaded.growth.maxFrizz, 0.0071f);
  EXPECT_EQ(loaded.curlFile, "curly.tif");
  ASSERT_TRUE(loaded.curlMap.present());
  expectNear(loaded.curlMap.image, original.curlMap.image, 0.0f, "curl");
  // Float (EXR) too.
  original.curlMap.image = hair::Image(2, 2, 3, 0.3f, hair::PixelEncoding::Float);
  original.curlFile = "curl.exr";
  hair::saveStyle(original, dir_ / "curly.json");
  expectNear(
    hair::loadStyle(dir_ / "curly.json").curlMap.image, original.curlMap.image, 0.0f, "curl exr");

  // A style written before the curl map reads with the defaults: no map, zero scales.
  const hair::Style old = hair::loadStyle(writeJson(R"({"follicle_style": 1})", "old.json"));
  EXPECT_FALSE(old.curlMap.present());
  EXPECT_EQ(old.growth.maxCurlRadius, 0.0f);
  EXPECT_EQ(old.growth.maxCurlFrequency, 0.0f);
  EXPECT_EQ(old.growth.maxFrizz, 0.0f);
  // Without a map the file names none.
  hair::saveStyle(fullStyle(4, 4, hair::PixelEncoding::UInt8), dir_ / "straight.json");
  std::ifstream in(dir_ / "straight.json");
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("curl.png"), std::string::npos);

  for (const char* field : { "max_curl_radius", "max_curl_frequency", "max_frizz" })
  {
    const std::string negative =
      loadError(std::string(R"({"follicle_style": 1, "growth": {")") + field + R"(": -0.5}})");
    EXPECT_NE(negative.find(std::string("growth.") + field), std::string::npos) << negative;
    EXPECT_NE(negative.find("must not be negative"), std::string::npos) << negative;
  }
  for (int field = 0; field < 3; ++field)
  {
    hair::Style bad = fullStyle(4, 4, hair::PixelEncoding::UInt8);
    float& value = field == 0 ? bad.growth.maxCurlRadius
      : field == 1            ? bad.growth.maxCurlFrequency
                              : bad.growth.maxFrizz;
    const std::string name = field == 0 ? "growth.max_curl_radius"
      : field == 1                      ? "growth.max_curl_frequency"
                                        : "growth.max_frizz";
    for (const float v : { std::nanf(""), -1.0f })
    {
      value = v;
      try
      {
        hair::checkStyleParameters(bad, "panel");
        FAIL() << name << " = " << v << " accepted";
      }
      catch (const hair::Error& e)
      {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      }
      EXPECT_THROW(hair::saveStyle(bad, dir_ / "bad.json"), hair::Error);
    }
  }
  const std::string missing =
    loadError(R"({"follicle_style": 1, "maps": {"curl": "nowhere.png"}})");
  EXPECT_NE(missing.find("maps.curl"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.png"), std::string::npos) << missing;
}

TEST_F(StyleIOTest, SphereAndFittedVolumesRoundTrip)
{
  hair::Style s = hair::makeEmptyStyle(4);
  s.volume.kind = hair::VolumeKind::Explicit;
  s.volume.volume.radii = glm::vec3(2.5f);
  hair::saveStyle(s, dir_ / "sphere.json");
  std::ifstream in(dir_ / "sphere.json");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  EXPECT_NE(text.find("\"kind\": \"sphere\""), std::string::npos) << text;
  expectSameParameters(s, hair::loadStyle(dir_ / "sphere.json"));

  s.volume.kind = hair::VolumeKind::Fitted;
  s.volume.fitScale = 0.75f;
  hair::saveStyle(s, dir_ / "fitted.json");
  expectSameParameters(s, hair::loadStyle(dir_ / "fitted.json"));
}

TEST_F(StyleIOTest, SignedCombRoundTripsIn8Bit16BitAndFloat)
{
  struct Case
  {
    hair::PixelEncoding encoding;
    const char* comb;
    float firstTripTolerance;
  };
  // A comb step is 2 / (2^bits - 1) (v = 2c - 1), so quantisation errs by up to half of it.
  for (const Case& c : { Case{ hair::PixelEncoding::UInt8, "comb.png", 1.0f / 255.0f + 1e-6f },
         Case{ hair::PixelEncoding::UInt16, "comb.png", 1.0f / 65535.0f + 1e-7f },
         Case{ hair::PixelEncoding::UInt16, "comb.tif", 1.0f / 65535.0f + 1e-7f },
         Case{ hair::PixelEncoding::Float, "comb.exr", 0.0f } })
  {
    hair::Style s = hair::makeEmptyStyle(5);
    s.combFile = c.comb;
    s.comb.image = hair::Image(5, 3, 3, 0.0f, c.encoding);
    const float values[] = { -1.0f, -0.5f, 0.0f, 0.25f, 1.0f, -0.999f, 0.75f };
    for (std::size_t i = 0; i < s.comb.image.pixels().size(); ++i)
    {
      s.comb.image.pixels()[i] = values[i % 7];
    }
    if (c.encoding == hair::PixelEncoding::Float)
    {
      s.comb.image.pixels()[0] = -7.5f; // float combs are not limited to [-1, 1]
    }
    const std::string label =
      std::string(c.comb) + " " + std::to_string(static_cast<int>(c.encoding));
    const fs::path file = dir_ / ("comb" + std::to_string(static_cast<int>(c.encoding)) + ".json");
    hair::saveStyle(s, file);
    const hair::Style once = hair::loadStyle(file);
    expectNear(once.comb.image, s.comb.image, c.firstTripTolerance, label.c_str());
    // -1 and 1 are exact codes in every encoding.
    EXPECT_EQ(once.comb.image.pixels()[7], -1.0f) << label;
    EXPECT_EQ(once.comb.image.pixels()[4], 1.0f) << label;
    // Once quantised, saving and loading again is exact.
    hair::saveStyle(once, file);
    expectNear(hair::loadStyle(file).comb.image, once.comb.image, 0.0f, label.c_str());
  }
}

TEST_F(StyleIOTest, CombDecodesNormalMapEncoding)
{
  hair::Image encoded(1, 1, 3, 0.0f, hair::PixelEncoding::UInt8);
  encoded.at(0, 0, 0) = 0.0f;
  encoded.at(0, 0, 1) = 128.0f / 255.0f;
  encoded.at(0, 0, 2) = 1.0f;
  hair::writeImage(encoded, dir_ / "c.png", hair::PixelEncoding::UInt8);
  const hair::Style s =
    hair::loadStyle(writeJson(R"({"follicle_style": 1, "maps": {"comb": "c.png"}})"));
  EXPECT_EQ(s.comb.image.at(0, 0, 0), -1.0f);
  EXPECT_NEAR(s.comb.image.at(0, 0, 1), 0.0f, 1.0f / 255.0f + 1e-6f); // 2 * 128/255 - 1
  EXPECT_EQ(s.comb.image.at(0, 0, 2), 1.0f);
}

TEST_F(StyleIOTest, MissingFieldsTakeDefaults)
{
  const hair::Style s =
    hair::loadStyle(writeJson(R"({"follicle_style": 1, "unknown_key": [1, {}]})"));
  const hair::Style defaults;
  expectSameParameters(s, defaults);
  EXPECT_EQ(s.placement.image.width(), 256);
  EXPECT_EQ(s.placement.image.height(), 256);
  EXPECT_EQ(s.placement.image.at(10, 20, 0), 0.0f);
  EXPECT_EQ(s.colour.image.width(), 256);
  EXPECT_EQ(s.colour.image.at(3, 4, 0), 0.25f);
  EXPECT_EQ(s.colour.image.at(3, 4, 1), 0.15f);
  EXPECT_EQ(s.colour.image.at(3, 4, 2), 0.08f);
  EXPECT_EQ(s.comb.image.at(255, 255, 2), 0.0f);

  // Partly given sections keep the defaults of the rest, and unknown keys are ignored.
  const hair::Style partial = hair::loadStyle(writeJson(
    R"({"follicle_style": 1, "growth": {"segments": 7, "future": true}, "mapping": {"kind": "uv"}})"));
  EXPECT_EQ(partial.growth.segments, 7);
  EXPECT_EQ(partial.growth.maxDensity, defaults.growth.maxDensity);
  EXPECT_EQ(partial.mapping.kind, hair::MappingKind::ExplicitUV);
  EXPECT_EQ(partial.mapping.axis, defaults.mapping.axis);
}

TEST_F(StyleIOTest, MissingMapsTakeThePlacementResolution)
{
  hair::writeImage(hair::Image(32, 16, 3, 0.5f), dir_ / "p.png", hair::PixelEncoding::UInt8);
  const hair::Style s =
    hair::loadStyle(writeJson(R"({"follicle_style": 1, "maps": {"placement": "p.png"}})"));
  EXPECT_EQ(s.placement.image.width(), 32);
  EXPECT_EQ(s.colour.image.width(), 32);
  EXPECT_EQ(s.colour.image.height(), 16);
  EXPECT_EQ(s.comb.image.width(), 32);
  EXPECT_EQ(s.comb.image.height(), 16);
  EXPECT_EQ(s.colour.image.at(31, 15, 0), 0.25f);
}

TEST_F(StyleIOTest, MakeEmptyStyle)
{
  const hair::Style s = hair::makeEmptyStyle(16);
  EXPECT_EQ(s.placement.width(), 16);
  EXPECT_EQ(s.placement.density(15, 15), 0.0f);
  EXPECT_EQ(s.colour.colour(7, 7), glm::vec3(0.25f, 0.15f, 0.08f));
  EXPECT_EQ(s.comb.vector(0, 0), glm::vec3(0.0f));
  EXPECT_THROW((void)hair::makeEmptyStyle(0), hair::Error);
}

TEST_F(StyleIOTest, FourChannelMapsAcceptedAlphaIgnored)
{
  hair::writeImage(hair::Image(4, 4, 4, 0.5f), dir_ / "rgba.png", hair::PixelEncoding::UInt8);
  const hair::Style s =
    hair::loadStyle(writeJson(R"({"follicle_style": 1, "maps": {"colour": "rgba.png"}})"));
  EXPECT_EQ(s.colour.image.channels(), 3);
  EXPECT_EQ(s.colour.image.at(1, 1, 0), 128.0f / 255.0f);
}

TEST_F(StyleIOTest, OneAndTwoChannelMapsRefused)
{
  hair::writeImage(hair::Image(4, 4, 1, 0.5f), dir_ / "grey.png", hair::PixelEncoding::UInt8);
  hair::writeImage(hair::Image(4, 4, 2, 0.5f), dir_ / "ga.png", hair::PixelEncoding::UInt8);
  std::string message = loadError(R"({"follicle_style": 1, "maps": {"placement": "grey.png"}})");
  EXPECT_NE(message.find("maps.placement: \"grey.png\" has 1 channel;"), std::string::npos)
    << message;
  message = loadError(R"({"follicle_style": 1, "maps": {"comb": "ga.png"}})");
  EXPECT_NE(message.find("maps.comb: \"ga.png\" has 2 channels;"), std::string::npos) << message;
}

TEST_F(StyleIOTest, BadFieldsNameTheFileAndField)
{
  struct Case
  {
    const char* json;
    const char* expected; // after "<file>: "
  };
  const Case cases[] = {
    { R"("growth": {"max_length": "1"})", "growth.max_length: expected a number, got a string" },
    { R"("growth": {"max_length": -1})", "growth.max_length: -1 must not be negative" },
    { R"("growth": {"max_density": -0.5})", "growth.max_density: -0.5 must not be negative" },
    { R"("growth": {"max_density": 1e39})",
      "growth.max_density: number 1e39 is out of range (not finite as a float)" },
    { R"("surface": {"major_radius": 8})", "surface.kind: missing; expected one of \"sphere\"" },
    { R"("surface": {"kind": "teapot"})", "surface.kind: unknown value \"teapot\"" },
    { R"("surface": {"kind": "torus", "major_radius": 4, "minor_radius": 5})",
      "surface.minor_radius: 5 must be below major_radius 4" },
    { R"("surface": {"kind": "torus", "minor_radius": 8})",
      "surface.minor_radius: 8 must be below major_radius 8" },
    { R"("surface": {"kind": "torus", "major_radius": 0})",
      "surface.major_radius: 0 must be positive" },
    { R"("surface": {"kind": "sphere", "radius": -2})", "surface.radius: -2 must be positive" },
    { R"("surface": {"kind": "cylinder", "height": "tall"})",
      "surface.height: expected a number, got a string" },
    { R"("surface": {"kind": "ellipsoid", "radii": [1, 0, 2]})",
      "surface.radii[1]: 0 must be finite and positive" },
    { R"("surface": {"kind": "sphere", "height": 3})",
      "surface.height: a sphere has no height (its fields: radius)" },
    { R"("surface": "torus")", "surface: expected an object, got a string" },
    { R"("growth": {"max_growth_rate": -2})", "growth.max_growth_rate: -2 must not be negative" },
    { R"("growth": {"segments": 0})", "growth.segments: 0 is outside [1, 255]" },
    { R"("growth": {"segments": 256})", "growth.segments: 256 is outside [1, 255]" },
    { R"("growth": {"segments": 2.5})", "growth.segments: expected an integer, got 2.5" },
    { R"("growth": {"stiffness": 0})", "growth.stiffness: 0 must be positive" },
    { R"("growth": {"seed": -1})", "growth.seed: expected an integer in [0, 2^64), got -1" },
    { R"("growth": {"gravity": 1e39})",
      "growth.gravity: number 1e39 is out of range (not finite as a float)" },
    { R"("growth": {"gravity_direction": [0, 0, 0]})",
      "growth.gravity_direction: must not be the zero vector" },
    { R"("growth": {"density_mode": "lots"})",
      "growth.density_mode: unknown value \"lots\"; expected one of \"per_texel\", \"per_area\"" },
    { R"("growth": 3)", "growth: expected an object, got a number" },
    { R"("appearance": {"shading": "phong"})",
      "appearance.shading: expected \"flat\", \"kajiya-kay\" or \"marschner\", got \"phong\"" },
    { R"("appearance": {"colour_source": "dye"})",
      "appearance.colour_source: expected \"map\" or \"melanin\", got \"dye\"" },
    { R"("appearance": {"longitudinal_roughness": 0})",
      "appearance.longitudinal_roughness: 0 is below the minimum 0.01" },
    { R"("appearance": {"eumelanin": -1})", "appearance.eumelanin: -1 must not be negative" },
    { R"("appearance": {"cuticle_tilt": 12})",
      "appearance.cuticle_tilt: 12 is above the maximum 10" },
    { R"("appearance": {"shadows": 1})", "appearance.shadows: expected a boolean, got a number" },
    { R"("export": {"units": "inch"})",
      "export.units: unknown value \"inch\"; expected one of \"unit\", \"m\", \"cm\", \"mm\"" },
    { R"("export": {"up": "x"})", "export.up: unknown value \"x\"; expected one of \"y\", \"z\"" },
    { R"("export": {"width": -1})", "export.width: -1 must not be negative" },
    { R"("export": {"tip_share": 2})", "export.tip_share: 2 is above the maximum 1" },
    { R"("appearance": {"root_to_tip": 1.5})",
      "appearance.root_to_tip: 1.5 is above the maximum 1" },
    { R"("mapping": {"axis": [0, 0, 0]})", "mapping.axis: must not be the zero vector" },
    { R"("mapping": {"axis": [0, 1]})",
      "mapping.axis: expected an array of 3 numbers, got 2 elements" },
    { R"("mapping": {"centre": [0, "x", 0]})",
      "mapping.centre[1]: expected a number, got a string" },
    { R"("mapping": {"front": [0, 2, 0]})", "mapping.front: must not be parallel to mapping.axis" },
    { R"("mapping": {"kind": "conical"})", "mapping.kind: unknown value \"conical\"" },
    { R"("mapping": {"fit_to_surface": 1})",
      "mapping.fit_to_surface: expected a boolean, got a number" },
    { R"("mapping": {"height_range": [1, 1]})", "mapping.height_range: min 1 must be below max 1" },
    { R"("bounding_volume": {"fit_scale": 0})", "bounding_volume.fit_scale: 0 must be positive" },
    { R"("bounding_volume": {"fit_scale": 4.5})",
      "bounding_volume.fit_scale: 4.5 is above the maximum 4" },
    { R"("bounding_volume": {"kind": "ellipsoid", "radii": [1, 0, 1]})",
      "bounding_volume.radii[1]: 0 must be positive" },
    { R"("bounding_volume": {"kind": "sphere", "radius": -1})",
      "bounding_volume.radius: -1 must be positive" },
    { R"("bounding_volume": {"axes": [[1, 0, 0], [1, 0, 0], [0, 0, 1]]})",
      "bounding_volume.axes: the axes must be orthonormal" },
    { R"("single_strands": [{"length": 1}, {"length": -1}])",
      "single_strands[1].length: -1 must not be negative" },
    { R"("single_strands": [{"direction": [0, 0, 0]}])",
      "single_strands[0].direction: must not be the zero vector" },
    { R"("single_strands": [5])", "single_strands[0]: expected an object, got a number" },
    { R"("name": 5)", "name: expected a string, got a number" },
    { R"("maps": {"colour": true})", "maps.colour: expected a string, got a boolean" },
    { R"("mapping": {"atlas": {"max_stretch": 0.5}})",
      "mapping.atlas.max_stretch: 0.5 is below the minimum 1" },
    { R"("mapping": {"atlas": {"max_normal_angle": 0}})",
      "mapping.atlas.max_normal_angle: 0 must be positive" },
    { R"("mapping": {"atlas": {"gutter": 0}})", "mapping.atlas.gutter: 0 is outside [1, 64]" },
    { R"("mapping": {"atlas": {"gutter": 1.5}})",
      "mapping.atlas.gutter: expected an integer, got 1.5" },
    { R"("mapping": {"atlas": {"resolution": 8}})",
      "mapping.atlas.resolution: 8 is outside [16, 16384]" },
    { R"("mapping": {"atlas": {"resolution": 32, "gutter": 8}})",
      "mapping.atlas.gutter: must be below a quarter of the resolution" },
    { R"("mapping": {"atlas": {"flattening": "mvc"}})",
      "mapping.atlas.flattening: unknown value \"mvc\"" },
    { R"("mapping": {"atlas": {"file": "../atlas.off"}})",
      "mapping.atlas.file: \"../atlas.off\" leaves the style's folder" },
    { R"("mapping": {"atlas": 2})", "mapping.atlas: expected an object, got a number" },
  };
  for (const Case& c : cases)
  {
    const std::string json = std::string(R"({"follicle_style": 1, )") + c.json + "}";
    const std::string message = loadError(json);
    const std::string prefix = (dir_ / "beard.json").string() + ": " + c.expected;
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << "for " << json;
  }
}

TEST_F(StyleIOTest, DensityHasNoCeilingThatDependsOnUnits)
{
  // A head in metres has an area of about 0.06: 100,000 hairs per_area is max_density ~1.7e6.
  // What bounds the work is the strand cap and the memory estimate, not strands per unit area.
  const fs::path file = dir_ / "metres.json";
  std::ofstream(file) << R"({"follicle_style": 1, "growth": {"density_mode": "per_area", )"
                      << R"("max_density": 1.7e6}})";
  const hair::Style loaded = hair::loadStyle(file);
  EXPECT_EQ(loaded.growth.maxDensity, 1.7e6f);
  hair::Style s = hair::makeEmptyStyle(8);
  s.growth.maxDensity = 3.0e7f;
  hair::saveStyle(s, dir_ / "dense.json");
  EXPECT_EQ(hair::loadStyle(dir_ / "dense.json").growth.maxDensity, 3.0e7f);
}

TEST_F(StyleIOTest, SurfaceObjectRoundTripsForEachKind)
{
  hair::Style s = hair::makeEmptyStyle(8);
  hair::saveStyle(s, dir_ / "none.json");
  EXPECT_FALSE(hair::loadStyle(dir_ / "none.json").surface.has_value());
  hair::ParametricParameters sphere;
  sphere.radius = 2.5f;
  hair::ParametricParameters ellipsoid;
  ellipsoid.radii = glm::vec3(1.0f, 2.0f, 3.5f);
  hair::ParametricParameters cylinder;
  cylinder.radius = 0.5f;
  cylinder.height = 40.0f;
  hair::ParametricParameters partial; // only one dimension: the other stays unset
  partial.minorRadius = 1.0f;
  for (const auto& [kind, p] : { std::pair{ std::string("sphere"), sphere },
         std::pair{ std::string("ellipsoid"), ellipsoid },
         std::pair{ std::string("cylinder"), cylinder },
         std::pair{ std::string("torus"), partial } })
  {
    s.surface = hair::StyleSurface{ kind, p };
    hair::saveStyle(s, dir_ / "surface.json");
    const hair::Style loaded = hair::loadStyle(dir_ / "surface.json");
    EXPECT_EQ(loaded.surface, s.surface) << kind;
  }
}

TEST_F(StyleIOTest, FloatsAreReadFromTheirTextNotThroughADouble)
{
  // 1.0000000596046447755 as a double is 1 + 2^-24, halfway between two floats, which rounds
  // (to even) to 1; read as a float it is 1 + 2^-23. "-0" must keep its sign.
  const hair::Style s = hair::loadStyle(writeJson(R"({"follicle_style": 1,
    "growth": {"max_length": 1.0000000596046447755, "comb_scale": -0}})"));
  EXPECT_EQ(s.growth.maxLength, std::nextafter(1.0f, 2.0f));
  EXPECT_EQ(s.growth.combScale, 0.0f);
  EXPECT_TRUE(std::signbit(s.growth.combScale));
  // A saved -0 comes back as -0 (it is written "-0", which JSON readers take for an integer).
  hair::saveStyle(s, dir_ / "again.json");
  EXPECT_TRUE(std::signbit(hair::loadStyle(dir_ / "again.json").growth.combScale));
}

TEST_F(StyleIOTest, InvalidJsonGivesLineAndColumn)
{
  const std::string message = loadError("{\n  \"follicle_style\": 1,\n  \"name\": oops\n}");
  EXPECT_EQ(
    message, (dir_ / "beard.json").string() + ": invalid JSON at 3:11: invalid literal, got 'o'");
  EXPECT_EQ(loadError("[]"), (dir_ / "beard.json").string() + ": expected an object, got an array");
}

TEST_F(StyleIOTest, VersionIsRequiredAndFutureVersionsRefused)
{
  const std::string file = (dir_ / "beard.json").string();
  EXPECT_EQ(loadError(R"({"follicle_style": 2})"),
    file + ": written by a newer Follicle (version 2); this build reads up to 1");
  EXPECT_EQ(loadError(R"({"name": "x"})"),
    file + ": not a Follicle style: the \"follicle_style\" version field is missing");
  EXPECT_EQ(
    loadError(R"({"follicle_style": 0})"), file + ": follicle_style: 0 is outside [1, 2147483647]");
  EXPECT_EQ(loadError(R"({"follicle_style": "1"})"),
    file + ": follicle_style: expected a number, got a string");
  EXPECT_EQ(loadError(R"({"follicle_style": 1})"), "");
}

TEST_F(StyleIOTest, MapPathsEscapingTheFolderRefused)
{
  fs::create_directories(dir_ / "sub");
  hair::writeImage(hair::Image(2, 2, 3), dir_ / "outside.png", hair::PixelEncoding::UInt8);
  const std::string style = (dir_ / "sub" / "beard.json").string();
  const auto errorFor = [&](const std::string& mapPath)
  {
    std::ofstream(style) << R"({"follicle_style": 1, "maps": {"placement": ")" + mapPath + R"("}})";
    try
    {
      (void)hair::loadStyle(style);
    }
    catch (const hair::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(errorFor("../outside.png")
              .rfind(style + ": maps.placement: \"../outside.png\" leaves the style's folder", 0),
    0u);
  EXPECT_NE(errorFor("a/../../outside.png").find("leaves the style's folder"), std::string::npos);
  const std::string absolute = (dir_ / "outside.png").string();
  EXPECT_NE(errorFor(absolute).find("is an absolute path"), std::string::npos);
  EXPECT_NE(errorFor("").find("the map file name is empty"), std::string::npos);

  // Saving refuses the same names rather than writing outside the folder.
  hair::Style s = hair::makeEmptyStyle(2);
  s.colourFile = "../evil.png";
  EXPECT_THROW(hair::saveStyle(s, dir_ / "sub" / "out.json"), hair::Error);
  EXPECT_FALSE(fs::exists(dir_ / "evil.png"));
  EXPECT_FALSE(fs::exists(dir_ / "sub" / "out.json"));
}

TEST_F(StyleIOTest, MissingMapIsNamed)
{
  const std::string message =
    loadError(R"({"follicle_style": 1, "maps": {"colour": "nothere.png"}})");
  EXPECT_EQ(
    message.rfind(
      (dir_ / "beard.json").string() + ": maps.colour: map file \"nothere.png\" not found", 0),
    0u)
    << message;
}

TEST_F(StyleIOTest, CorruptMapNamesStyleAndMap)
{
  std::ofstream(dir_ / "bad.png") << "not a png at all";
  const std::string message = loadError(R"({"follicle_style": 1, "maps": {"comb": "bad.png"}})");
  EXPECT_EQ(
    message.rfind(
      (dir_ / "beard.json").string() + ": maps.comb: " + (dir_ / "bad.png").string() + ": ", 0),
    0u)
    << message;
}

TEST_F(StyleIOTest, MissingStyleFileIsNamed)
{
  const fs::path p = dir_ / "nope.json";
  try
  {
    (void)hair::loadStyle(p);
    FAIL() << "expected hair::Error";
  }
  catch (const hair::Error& e)
  {
    EXPECT_EQ(std::string(e.what()), p.string() + ": no such file");
  }
}

TEST_F(StyleIOTest, SaveRefusesWhatLoadWouldRefuse)
{
  hair::Style s = hair::makeEmptyStyle(2);
  s.growth.segments = 0;
  const fs::path file = dir_ / "bad.json";
  try
  {
    hair::saveStyle(s, file);
    FAIL() << "expected hair::Error";
  }
  catch (const hair::Error& e)
  {
    EXPECT_EQ(std::string(e.what()), file.string() + ": growth.segments: 0 is outside [1, 255]");
  }
  s = hair::makeEmptyStyle(2);
  s.growth.maxLength = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(hair::saveStyle(s, file), hair::Error);
  s = hair::makeEmptyStyle(2);
  s.combFile = s.colourFile;
  EXPECT_THROW(hair::saveStyle(s, file), hair::Error);
  // A name that is not UTF-8 cannot be JSON text: refused before any file is written.
  s = hair::makeEmptyStyle(2);
  s.name = "beard \xFF";
  try
  {
    hair::saveStyle(s, file);
    FAIL() << "expected hair::Error";
  }
  catch (const hair::Error& e)
  {
    const std::string message = e.what();
    EXPECT_EQ(message.substr(0, file.string().size() + 2), file.string() + ": ");
    EXPECT_NE(message.find("not valid UTF-8"), std::string::npos) << message;
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir_ / s.placementFile));
}

TEST_F(StyleIOTest, SaveOverwritesAtomicallyWithoutLeftovers)
{
  hair::Style s = hair::makeEmptyStyle(4);
  hair::saveStyle(s, dir_ / "style.json");
  s.name = "second";
  hair::saveStyle(s, dir_ / "style.json");
  EXPECT_EQ(hair::loadStyle(dir_ / "style.json").name, "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_))
  {
    ++entries;
  }
  EXPECT_EQ(entries, 4); // style.json + three maps, no temporaries
}
} // namespace

TEST_F(StyleIOTest, AtlasParametersRoundTrip)
{
  hair::Style s = fullStyle(16, 16, hair::PixelEncoding::UInt8);
  s.mapping.kind = hair::MappingKind::Atlas;
  s.mapping.atlas.maxStretch = 1.0625f;
  s.mapping.atlas.maxNormalAngle = 72.5f;
  s.mapping.atlas.gutter = 3;
  s.mapping.atlas.resolution = 512;
  s.mapping.atlas.flattening = hair::AtlasFlattening::Arap;
  s.atlasFile = "charts/atlas.off";
  const fs::path p = dir_ / "atlas_style.json";
  hair::saveStyle(s, p);
  EXPECT_FALSE(fs::exists(dir_ / "charts/atlas.off")); // no atlas made yet: nothing to save
  const hair::Style back = hair::loadStyle(p);
  expectSameParameters(s, back);
  EXPECT_EQ(back.mapping.atlas, s.mapping.atlas);
  EXPECT_EQ(back.atlasFile, s.atlasFile);
  EXPECT_FALSE(back.atlas);
}

TEST_F(StyleIOTest, AtlasIsSavedBesideTheStyleAndReloadsToIdenticalStrands)
{
  const auto head = follicle::test::loadTestMesh("head.off");
  if (!head)
  {
    GTEST_SKIP() << "no head.off (install libcgal-demo)";
  }
  hair::Style style = hair::makeEmptyStyle(128);
  // Painted: density and length vary over the map, the colour too.
  for (int y = 0; y < 128; ++y)
  {
    for (int x = 0; x < 128; ++x)
    {
      style.placement.image.at(x, y, 0) = static_cast<float>((x * 7 + y * 3) % 256) / 255.0f;
      style.placement.image.at(x, y, 1) = static_cast<float>((x + 2 * y) % 256) / 255.0f;
      style.colour.image.at(x, y, 0) = static_cast<float>(x) / 255.0f;
      style.colour.image.at(x, y, 1) = static_cast<float>(y) / 255.0f;
      style.colour.image.at(x, y, 2) = 40.0f / 255.0f;
    }
  }
  // Every map in an encoding that stores its values exactly (8-bit codes, a float comb: an 8-bit
  // comb cannot store 0), so that only the atlas could change a strand.
  style.comb.image = hair::Image(128, 128, 3, 0.0f, hair::PixelEncoding::Float);
  style.combFile = "comb.exr";
  style.mapping.kind = hair::MappingKind::Atlas;
  style.mapping.atlas.resolution = 128;
  style.growth.maxDensity = 3.0f;
  style.growth.maxLength = 0.5f;
  style.growth.segments = 4;
  const hair::HairGrower before(*head, style);
  ASSERT_TRUE(before.atlasComputed());
  style.atlas = before.atlas();
  const hair::Groom grown = before.grow();
  ASSERT_GT(grown.strandCount(), 1000u);

  const fs::path p = dir_ / "atlas_style.json";
  hair::saveStyle(style, p);
  ASSERT_TRUE(fs::exists(dir_ / "atlas.off"));
  const auto sameStrands = [&](const hair::Groom& g)
  {
    ASSERT_EQ(g.tileCount(), grown.tileCount());
    for (std::size_t t = 0; t < g.tileCount(); ++t)
    {
      ASSERT_EQ(g.tile(t).nodes, grown.tile(t).nodes) << "tile " << t;
      ASSERT_EQ(g.tile(t).colours, grown.tile(t).colours) << "tile " << t;
    }
  };

  // Read back: the very atlas (floats written exactly), grown on without being made again.
  const hair::Style loaded = hair::loadStyle(p);
  ASSERT_TRUE(loaded.atlas);
  EXPECT_EQ(loaded.atlas->mesh.uvs, style.atlas->mesh.uvs);
  EXPECT_EQ(loaded.atlas->mesh.faces, style.atlas->mesh.faces);
  EXPECT_EQ(loaded.atlas->mesh.positions, style.atlas->mesh.positions);
  EXPECT_EQ(loaded.atlas->charts, style.atlas->charts);
  EXPECT_EQ(loaded.atlas->parameters, style.mapping.atlas);
  const hair::HairGrower after(*head, loaded);
  EXPECT_FALSE(after.atlasComputed());
  sameStrands(after.grow());

  // The atlas file lost: made again, the same, since it is deterministic.
  fs::remove(dir_ / "atlas.off");
  const hair::Style lost = hair::loadStyle(p);
  EXPECT_FALSE(lost.atlas);
  const hair::HairGrower again(*head, lost);
  EXPECT_TRUE(again.atlasComputed());
  sameStrands(again.grow());

  // A corrupt atlas, or a mesh without uvs, is named.
  const auto loadMessage = [&]
  {
    try
    {
      (void)hair::loadStyle(p);
    }
    catch (const hair::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  std::ofstream(dir_ / "atlas.off") << "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0\n3 0 1 2\n";
  EXPECT_NE(loadMessage().find("mapping.atlas.file: " + (dir_ / "atlas.off").string() + ": line"),
    std::string::npos)
    << loadMessage();
  std::ofstream(dir_ / "atlas.off", std::ios::trunc)
    << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_NE(loadMessage().find("\"atlas.off\" has no texture coordinates"), std::string::npos)
    << loadMessage();
  std::ofstream(dir_ / "atlas.off", std::ios::trunc)
    << "STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 9\n";
  EXPECT_NE(loadMessage().find("vertex 9"), std::string::npos) << loadMessage();
}

TEST(StyleParameterCheck, RefusesWhatAFileWouldBeRefusedForAndNamesTheField)
{
  hair::Style style = hair::makeEmptyStyle(16);
  EXPECT_NO_THROW(hair::checkStyleParameters(style, "the Style panel"));
  const auto refused = [](const hair::Style& s, const std::string& field)
  {
    try
    {
      hair::checkStyleParameters(s, "the Style panel");
    }
    catch (const hair::Error& e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find("the Style panel: " + field), std::string::npos) << message;
      return true;
    }
    return false;
  };
  hair::Style s = style;
  s.growth.stiffness = 0.0f;
  EXPECT_TRUE(refused(s, "growth.stiffness"));
  s = style;
  s.growth.gravityDirection = glm::vec3(0.0f);
  EXPECT_TRUE(refused(s, "growth.gravity_direction"));
  s = style;
  s.growth.lengthJitter = 1.5f;
  EXPECT_TRUE(refused(s, "growth.length_jitter"));
  s = style;
  s.mapping.axis = glm::vec3(0.0f);
  EXPECT_TRUE(refused(s, "mapping.axis"));
  s = style;
  s.volume.kind = hair::VolumeKind::Explicit;
  s.volume.volume.axes[0] = glm::vec3(2.0f, 0.0f, 0.0f);
  EXPECT_TRUE(refused(s, "bounding_volume.axes"));
}
