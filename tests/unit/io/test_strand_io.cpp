#include "hair/core/ColourSpace.h"
#include "hair/core/Error.h"
#include "hair/io/StrandIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::filesystem::path outputPath(const std::string& name)
{
  return std::filesystem::path(FOLLICLE_TEST_OUTPUT_DIR) / name;
}

/// Two map tiles and the single-strand tile, 4 nodes a strand, every coordinate distinct.
hair::Groom sampleGroom()
{
  hair::Groom groom(4, 2, 1, 16);
  int k = 0;
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    hair::StrandTile& tile = groom.tile(t);
    for (int s = 0; s < 2 + static_cast<int>(t); ++s)
    {
      for (int i = 0; i < 4; ++i, ++k)
      {
        tile.nodes.emplace_back(0.5f * k, 0.25f * k - 3.0f, -0.125f * k);
      }
      tile.colours.emplace_back(0.1f * s, 0.2f, 0.3f + 0.1f * static_cast<float>(t));
      tile.texels.push_back(static_cast<std::uint32_t>(s));
      tile.lengths.push_back(1.0f);
      tile.rootUvs.push_back(t == groom.singleStrandTileIndex()
          ? glm::vec2(std::numeric_limits<float>::quiet_NaN())
          : glm::vec2(0.125f * static_cast<float>(k % 7), 0.0625f * static_cast<float>(t + 1)));
    }
  }
  return groom;
}

std::vector<glm::vec3> allNodes(const hair::Groom& groom)
{
  std::vector<glm::vec3> nodes;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    nodes.insert(nodes.end(), tile.nodes.begin(), tile.nodes.end());
  }
  return nodes;
}

std::string slurp(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

template<class T>
T at(const std::string& bytes, std::size_t offset)
{
  T v;
  std::memcpy(&v, bytes.data() + offset, sizeof(T));
  return v;
}

std::vector<glm::vec2> allRootUvs(const hair::Groom& groom)
{
  std::vector<glm::vec2> uvs;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    uvs.insert(uvs.end(), tile.rootUvs.begin(), tile.rootUvs.end());
  }
  return uvs;
}

std::vector<glm::vec3> allColours(const hair::Groom& groom)
{
  std::vector<glm::vec3> colours;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    colours.insert(colours.end(), tile.colours.begin(), tile.colours.end());
  }
  return colours;
}

template<class T>
void put(std::string& out, const T& v)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &v, sizeof(T));
  out.append(bytes, sizeof(T));
}

void writeBytes(const std::filesystem::path& path, const std::string& bytes)
{
  std::ofstream(path, std::ios::binary) << bytes;
}

/// The floats of a USD array attribute `name = [ ... ]` (tuples flattened).
std::vector<float> usdArray(const std::string& text, const std::string& name)
{
  const std::size_t start = text.find(name + " = [");
  EXPECT_NE(start, std::string::npos) << name;
  const std::size_t open = start + name.size() + 3; // the '[' after ' = '
  const std::size_t close = text.find(']', open);
  std::string body = text.substr(open + 1, close - open - 1);
  for (char& c : body)
  {
    if (c == '(' || c == ')' || c == ',')
    {
      c = ' ';
    }
  }
  std::istringstream in(body);
  std::vector<float> values;
  std::string word;
  while (in >> word)
  {
    values.push_back(word == "nan" ? std::numeric_limits<float>::quiet_NaN() : std::stof(word));
  }
  return values;
}
} // namespace

TEST(StrandIO, CyHairFollowsTheReferenceHeaderAndRoundTrips)
{
  const hair::Groom groom = sampleGroom();
  const auto path = outputPath("strands.hair");
  hair::StrandWriteOptions options;
  options.rootWidth = 0.02f;
  options.tipWidth = 0.005f;
  options.units = hair::LengthUnit::Centimetre;
  hair::writeCyHair(groom, path, options);

  // An independent parse after cyHairFile.h's cyHairFileHeader: signature[4], hair_count,
  // point_count, arrays, d_segments, d_thickness, d_transparency, d_color[3], info[88].
  const std::string bytes = slurp(path);
  ASSERT_GE(bytes.size(), 128u);
  EXPECT_EQ(bytes.substr(0, 4), "HAIR");
  const auto strands = at<std::uint32_t>(bytes, 4);
  const auto points = at<std::uint32_t>(bytes, 8);
  const auto flags = at<std::uint32_t>(bytes, 12);
  EXPECT_EQ(strands, groom.strandCount());
  EXPECT_EQ(points, groom.nodeCount());
  EXPECT_EQ(flags, 0x1u | 0x2u | 0x4u | 0x10u); // segments, points, thickness, colour
  EXPECT_EQ(at<std::uint32_t>(bytes, 16), 3u);  // default segments
  EXPECT_FLOAT_EQ(at<float>(bytes, 20), 0.02f); // default thickness: the root width
  // The reference's default transparency is 0 (opaque): a reader applying it draws the hair.
  EXPECT_EQ(at<float>(bytes, 24), 0.0f);
  for (int c = 0; c < 3; ++c)
  {
    const float d = at<float>(bytes, 28 + 4 * static_cast<std::size_t>(c));
    EXPECT_GE(d, 0.0f);
    EXPECT_LE(d, 1.0f);
  }
  const std::string info(bytes.data() + 40, strnlen(bytes.data() + 40, 88));
  EXPECT_NE(info.find("units cm"), std::string::npos) << info;
  EXPECT_EQ(bytes.size(), 128u + 2u * strands + (12u + 4u + 12u) * points);
  const std::vector<glm::vec3> nodes = allNodes(groom);
  for (std::uint32_t s = 0; s < strands; ++s)
  {
    EXPECT_EQ(at<std::uint16_t>(bytes, 128 + 2 * s), 3u);
  }
  const std::size_t pointsAt = 128 + 2 * strands;
  for (std::uint32_t i = 0; i < points; ++i)
  {
    EXPECT_EQ(at<float>(bytes, pointsAt + 12 * i), nodes[i].x);
    EXPECT_EQ(at<float>(bytes, pointsAt + 12 * i + 8), nodes[i].z);
  }
  const std::size_t thicknessAt = pointsAt + 12 * points;
  EXPECT_FLOAT_EQ(at<float>(bytes, thicknessAt), 0.02f);
  EXPECT_FLOAT_EQ(at<float>(bytes, thicknessAt + 4 * 3), 0.005f);
  const std::size_t colourAt = thicknessAt + 4 * points;
  EXPECT_FLOAT_EQ(at<float>(bytes, colourAt + 8), groom.tile(0).colours[0].z);

  // And through the project's reader.
  const hair::StrandData back = hair::readCyHair(path);
  EXPECT_EQ(back.groom.nodesPerStrand(), 4);
  EXPECT_EQ(back.groom.strandCount(), groom.strandCount());
  EXPECT_EQ(allNodes(back.groom), nodes);
  EXPECT_EQ(allColours(back.groom), allColours(groom));
  ASSERT_EQ(back.widths.size(), nodes.size());
  EXPECT_FLOAT_EQ(back.widths[4], 0.02f);
  EXPECT_FLOAT_EQ(back.widths[7], 0.005f);
  EXPECT_TRUE(back.hasColours);
  EXPECT_EQ(back.units, hair::LengthUnit::Centimetre);
  EXPECT_EQ(back.up, hair::UpAxis::Y);
  EXPECT_NEAR(back.groom.tile(0).lengths[0], 3.0f * std::sqrt(0.25f + 0.0625f + 0.015625f), 1e-5f);
}

TEST(StrandIO, CyHairOfMixedSegmentCountsIsResampledKeepingLengths)
{
  // Two strands, 2 and 4 segments, straight along x; no thickness, transparency or colour
  // arrays, so the header's defaults apply.
  std::string bytes = "HAIR";
  put(bytes, std::uint32_t{ 2 });
  put(bytes, std::uint32_t{ 8 });
  put(bytes, std::uint32_t{ 0x1u | 0x2u });
  put(bytes, std::uint32_t{ 0 });
  put(bytes, 0.25f); // thickness
  put(bytes, 0.0f);
  put(bytes, 0.1f);
  put(bytes, 0.2f);
  put(bytes, 0.3f);
  bytes.append(88, '\0');
  put(bytes, std::uint16_t{ 2 });
  put(bytes, std::uint16_t{ 4 });
  for (int i = 0; i < 3; ++i)
  {
    put(bytes, glm::vec3(static_cast<float>(i), 0.0f, 0.0f));
  }
  for (int i = 0; i < 5; ++i)
  {
    put(bytes, glm::vec3(0.0f, 0.5f * static_cast<float>(i), 1.0f));
  }
  const auto path = outputPath("mixed.hair");
  writeBytes(path, bytes);
  const hair::StrandData data = hair::readCyHair(path);
  ASSERT_EQ(data.groom.strandCount(), 2u);
  EXPECT_EQ(data.groom.nodesPerStrand(), 5);
  EXPECT_EQ(data.resampledStrands, 1u);
  EXPECT_FALSE(data.hasColours);
  EXPECT_EQ(data.groom.tile(0).colours[0], glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_NEAR(data.groom.tile(0).lengths[0], 2.0f, 1e-6f);
  EXPECT_NEAR(data.groom.tile(0).lengths[1], 2.0f, 1e-6f);
  EXPECT_EQ(data.groom.tile(0).nodes[2], glm::vec3(1.0f, 0.0f, 0.0f));
  ASSERT_EQ(data.widths.size(), 10u);
  EXPECT_EQ(data.widths[3], 0.25f);
}

TEST(StrandIO, CoordinatesWhoseLengthsOverflowAreRefused)
{
  // Finite floats, but a strand between them is longer than a float holds (fuzz_strands).
  const std::vector<glm::vec3> points{ { -3e38f, 0.0f, 0.0f }, { 3e38f, 0.0f, 0.0f } };
  try
  {
    hair::importPolylines("huge.hair", { 2 }, points, {}, {});
    ADD_FAILURE() << "overflowing coordinates were read";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("huge.hair: point 0"), std::string::npos) << e.what();
  }
}

TEST(StrandIO, CyHairReaderRejectsBrokenFiles)
{
  const auto path = outputPath("broken.hair");
  hair::writeCyHair(sampleGroom(), path);
  std::string bytes = slurp(path);
  writeBytes(outputPath("truncated.hair"), bytes.substr(0, bytes.size() - 5));
  EXPECT_THROW(hair::readCyHair(outputPath("truncated.hair")), hair::Error);
  bytes[0] = 'X';
  writeBytes(outputPath("signature.hair"), bytes);
  EXPECT_THROW(hair::readCyHair(outputPath("signature.hair")), hair::Error);
  EXPECT_THROW(hair::readCyHair(outputPath("no_such_file.hair")), hair::Error);
  try
  {
    hair::readCyHair(outputPath("truncated.hair"));
    ADD_FAILURE() << "a truncated file was read";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("truncated.hair"), std::string::npos);
  }
}

/// The v and l records of an OBJ file, parsed independently.
struct ObjLines
{
  std::vector<glm::vec3> vertices;
  std::vector<std::vector<int>> lines;
};

ObjLines parseObj(const std::filesystem::path& path)
{
  ObjLines obj;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v")
    {
      glm::vec3 v;
      words >> v.x >> v.y >> v.z;
      obj.vertices.push_back(v);
    }
    else if (tag == "l")
    {
      obj.lines.emplace_back();
      int i = 0;
      while (words >> i)
      {
        obj.lines.back().push_back(i);
      }
    }
  }
  return obj;
}

TEST(StrandIO, ObjPolylinesAndSegmentsRoundTrip)
{
  const hair::Groom groom = sampleGroom();
  const std::vector<glm::vec3> nodes = allNodes(groom);
  const auto path = outputPath("strands.obj");
  hair::writeObjPolylines(groom, path);
  const ObjLines polylines = parseObj(path);
  ASSERT_EQ(polylines.lines.size(), groom.strandCount());
  ASSERT_EQ(polylines.vertices, nodes);
  for (std::size_t s = 0; s < polylines.lines.size(); ++s)
  {
    ASSERT_EQ(polylines.lines[s].size(), 4u);
    EXPECT_EQ(polylines.lines[s][0], static_cast<int>(4 * s + 1));
  }

  // 2-index segments, for importers that keep only the first segment of a polyline.
  hair::StrandWriteOptions options;
  options.objSegments = true;
  const auto segmentsPath = outputPath("segments.obj");
  hair::writeObjPolylines(groom, segmentsPath, options);
  const ObjLines segments = parseObj(segmentsPath);
  ASSERT_EQ(segments.lines.size(), 3 * groom.strandCount());
  for (std::size_t k = 0; k < segments.lines.size(); ++k)
  {
    ASSERT_EQ(segments.lines[k].size(), 2u);
    EXPECT_EQ(segments.lines[k][1], segments.lines[k][0] + 1);
  }

  // The project's reader joins the segments up again: both files give the same strands.
  for (const auto& file : { path, segmentsPath })
  {
    const hair::StrandData back = hair::readObjPolylines(file);
    EXPECT_EQ(back.groom.nodesPerStrand(), 4) << file;
    EXPECT_EQ(back.groom.strandCount(), groom.strandCount()) << file;
    EXPECT_EQ(allNodes(back.groom), nodes) << file;
    EXPECT_EQ(back.resampledStrands, 0u);
  }
}

TEST(StrandIO, ObjReaderNamesTheLineOfABadIndex)
{
  const auto path = outputPath("bad_index.obj");
  writeBytes(path, "v 0 0 0\nv 1 0 0\nl 1 2\nl 2 7\n");
  try
  {
    hair::readObjPolylines(path);
    ADD_FAILURE() << "an index past the vertices was read";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("bad_index.obj:4"), std::string::npos) << e.what();
  }
}

TEST(StrandIO, UsdaBasisCurvesCarryUnitsUpExtentLinearColourAndRootUvs)
{
  const hair::Groom groom = sampleGroom();
  const auto path = outputPath("strands.usda");
  hair::StrandWriteOptions options;
  options.rootWidth = 0.03f;
  options.tipWidth = 0.01f;
  options.units = hair::LengthUnit::Centimetre;
  hair::writeUsda(groom, path, options);
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("#usda 1.0", 0), 0u);
  EXPECT_NE(text.find("metersPerUnit = 0.01"), std::string::npos);
  EXPECT_NE(text.find("upAxis = \"Y\""), std::string::npos);
  EXPECT_NE(text.find("def BasisCurves"), std::string::npos);
  EXPECT_NE(text.find("uniform token type = \"linear\""), std::string::npos);
  const std::vector<float> counts = usdArray(text, "int[] curveVertexCounts");
  ASSERT_EQ(counts.size(), groom.strandCount());
  EXPECT_EQ(counts[0], 4.0f);
  const std::vector<float> points = usdArray(text, "point3f[] points");
  const std::vector<glm::vec3> nodes = allNodes(groom);
  ASSERT_EQ(points.size(), 3 * nodes.size());
  const std::vector<float> extent = usdArray(text, "float3[] extent");
  ASSERT_EQ(extent.size(), 6u);
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    EXPECT_EQ(points[3 * i + 1], nodes[i].y);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_LE(extent[static_cast<std::size_t>(c)], nodes[i][c]);
      EXPECT_GE(extent[3 + static_cast<std::size_t>(c)], nodes[i][c]);
    }
  }
  const std::vector<float> widths = usdArray(text, "float[] widths");
  ASSERT_EQ(widths.size(), nodes.size());
  EXPECT_FLOAT_EQ(widths[0], 0.03f);
  EXPECT_FLOAT_EQ(widths[3], 0.01f);
  // displayColor is linear: the sRGB curve undone, by its IEC 61966-2-1 formula here.
  const std::vector<float> colours = usdArray(text, "color3f[] primvars:displayColor");
  ASSERT_EQ(colours.size(), 3 * groom.strandCount());
  const float srgb = groom.tile(0).colours[0].z;
  EXPECT_NEAR(colours[2], std::pow((srgb + 0.055f) / 1.055f, 2.4f), 1e-6f);
  const std::vector<float> st = usdArray(text, "texCoord2f[] primvars:st");
  ASSERT_EQ(st.size(), 2 * groom.strandCount());
  EXPECT_EQ(st[0], groom.tile(0).rootUvs[0].x);
  EXPECT_EQ(st[1], groom.tile(0).rootUvs[0].y);

  // Back through the project's reader.
  const hair::StrandData back = hair::readUsda(path);
  EXPECT_EQ(allNodes(back.groom), nodes);
  ASSERT_EQ(back.widths.size(), nodes.size());
  EXPECT_FLOAT_EQ(back.widths[0], 0.03f);
  EXPECT_EQ(back.units, hair::LengthUnit::Centimetre);
  EXPECT_EQ(back.up, hair::UpAxis::Y);
  ASSERT_TRUE(back.hasRootUvs);
  const std::vector<glm::vec2> uvs = allRootUvs(groom);
  const std::vector<glm::vec2> uvsBack = allRootUvs(back.groom);
  ASSERT_EQ(uvsBack.size(), uvs.size());
  for (std::size_t s = 0; s < uvs.size(); ++s)
  {
    if (std::isnan(uvs[s].x))
    {
      EXPECT_TRUE(std::isnan(uvsBack[s].x)) << "single strand " << s;
    }
    else
    {
      EXPECT_EQ(uvsBack[s], uvs[s]);
    }
  }
  const std::vector<glm::vec3> coloursBack = allColours(back.groom);
  const std::vector<glm::vec3> coloursIn = allColours(groom);
  for (std::size_t s = 0; s < coloursIn.size(); ++s)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(coloursBack[s][c], coloursIn[s][c], 1e-5f);
    }
  }
}

TEST(StrandIO, UsdaAnimationTimeSamplesEachFramesPointsAndRefusesOtherCurves)
{
  // Three frames, each moved up by its number: sample k holds frame k's points, read back with
  // the test's own array parser; the static attributes are the single-frame layer's.
  const hair::Groom rest = sampleGroom();
  const auto path = outputPath("animation.usda");
  std::filesystem::remove(path);
  {
    hair::UsdaAnimationWriter writer(path, 3, 12.0);
    for (int frame = 0; frame < 3; ++frame)
    {
      hair::Groom moved = rest;
      for (std::size_t t = 0; t < moved.tileCount(); ++t)
      {
        for (glm::vec3& node : moved.tile(t).nodes)
        {
          node.y += static_cast<float>(frame);
        }
      }
      writer.addFrame(moved);
    }
    writer.finish();
  }
  const std::string text = slurp(path);
  EXPECT_NE(text.find("startTimeCode = 0"), std::string::npos);
  EXPECT_NE(text.find("endTimeCode = 2"), std::string::npos);
  EXPECT_NE(text.find("timeCodesPerSecond = 12"), std::string::npos);
  EXPECT_EQ(usdArray(text, "int[] curveVertexCounts").size(), rest.strandCount());
  const std::vector<glm::vec3> nodes = allNodes(rest);
  for (int frame = 0; frame < 3; ++frame)
  {
    const std::size_t at = text.find("\n        " + std::to_string(frame) + ": [");
    ASSERT_NE(at, std::string::npos) << "frame " << frame;
    const std::size_t open = text.find('[', at);
    const std::vector<float> points = usdArray("sample = " + text.substr(open), "sample");
    ASSERT_EQ(points.size(), 3 * nodes.size()) << "frame " << frame;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      EXPECT_EQ(points[3 * i + 1], nodes[i].y + static_cast<float>(frame));
    }
  }
  EXPECT_NE(text.find("float3[] extent.timeSamples"), std::string::npos);
  // The project's reader takes the first sample: the rest pose.
  EXPECT_EQ(allNodes(hair::readUsda(path).groom), nodes);

  // Another strand count, or an unfinished layer: an error naming the file, the target kept.
  const std::string before = slurp(path);
  {
    hair::UsdaAnimationWriter writer(path, 2, 24.0);
    writer.addFrame(rest);
    hair::Groom fewer(4, 2, 1, 16);
    try
    {
      writer.addFrame(fewer);
      ADD_FAILURE() << "a frame of other curves was accepted";
    }
    catch (const hair::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find("animation.usda"), std::string::npos) << e.what();
    }
    EXPECT_THROW(writer.finish(), hair::Error);
  }
  EXPECT_EQ(slurp(path), before);
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path()))
  {
    EXPECT_EQ(entry.path().filename().string().find("animation.tmp"), std::string::npos)
      << entry.path();
  }
}

TEST(StrandIO, UsdaOfUnknownUnitsMakesNoClaimAndZUpTurnsThePoints)
{
  const hair::Groom groom = sampleGroom();
  const auto path = outputPath("zup.usda");
  hair::StrandWriteOptions options;
  options.up = hair::UpAxis::Z;
  hair::writeUsda(groom, path, options);
  const std::string text = slurp(path);
  // USD's own default is centimetres: writing nothing is the only honest "unknown".
  EXPECT_EQ(text.find("metersPerUnit"), std::string::npos);
  EXPECT_NE(text.find("upAxis = \"Z\""), std::string::npos);
  const std::vector<float> points = usdArray(text, "point3f[] points");
  const std::vector<glm::vec3> nodes = allNodes(groom);
  ASSERT_EQ(points.size(), 3 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    // +Y (Follicle's up) becomes +Z; a right-handed turn about X.
    EXPECT_EQ(points[3 * i], nodes[i].x);
    EXPECT_EQ(points[3 * i + 1], -nodes[i].z);
    EXPECT_EQ(points[3 * i + 2], nodes[i].y);
  }
  const hair::StrandData back = hair::readUsda(path);
  EXPECT_EQ(back.up, hair::UpAxis::Z);
  EXPECT_FALSE(back.units.has_value());
}

TEST(StrandIO, HairSalonDataIsReadWithItsEmptyStrandsLeftOut)
{
  // USC-HairSalon: int32 strand count; per strand int32 point count, float3 points.
  std::string bytes;
  put(bytes, std::int32_t{ 3 });
  put(bytes, std::int32_t{ 4 });
  for (int i = 0; i < 4; ++i)
  {
    put(bytes, glm::vec3(0.1f * static_cast<float>(i), 1.0f, 0.0f));
  }
  put(bytes, std::int32_t{ 1 }); // the format's "no hair here"
  put(bytes, glm::vec3(5.0f));
  put(bytes, std::int32_t{ 4 });
  for (int i = 0; i < 4; ++i)
  {
    put(bytes, glm::vec3(0.0f, 1.0f, -0.2f * static_cast<float>(i)));
  }
  const auto path = outputPath("salon.data");
  writeBytes(path, bytes);
  const hair::StrandData data = hair::readHairSalonData(path);
  EXPECT_EQ(data.groom.strandCount(), 2u);
  EXPECT_EQ(data.droppedStrands, 1u);
  EXPECT_EQ(data.groom.nodesPerStrand(), 4);
  EXPECT_NEAR(data.groom.tile(0).lengths[0], 0.3f, 1e-6f);
  EXPECT_NEAR(data.groom.tile(0).lengths[1], 0.6f, 1e-6f);
  EXPECT_EQ(data.groom.tile(0).nodes[7], glm::vec3(0.0f, 1.0f, -0.6f));

  // A count past the end of the file is refused before anything is allocated.
  std::string lying = bytes;
  const std::int32_t huge = 1 << 28;
  std::memcpy(lying.data() + 4, &huge, 4);
  writeBytes(outputPath("lying.data"), lying);
  try
  {
    hair::readHairSalonData(outputPath("lying.data"));
    ADD_FAILURE() << "a lying point count was read";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("lying.data"), std::string::npos);
  }
}

TEST(StrandIO, DefaultWidthIsAShareOfTheModelSize)
{
  hair::ExportParameters parameters;
  const hair::StrandWriteOptions small = hair::strandWriteOptions(parameters, 0.3f);
  const hair::StrandWriteOptions large = hair::strandWriteOptions(parameters, 30.0f);
  EXPECT_FLOAT_EQ(small.rootWidth, hair::kDefaultWidthFraction * 0.3f);
  EXPECT_FLOAT_EQ(large.rootWidth / small.rootWidth, 100.0f);
  parameters.width = 0.5f;
  parameters.tipShare = 0.25f;
  const hair::StrandWriteOptions given = hair::strandWriteOptions(parameters, 30.0f);
  EXPECT_EQ(given.rootWidth, 0.5f);
  EXPECT_EQ(given.tipWidth, 0.125f);
}

namespace
{
TEST(StrandIO, SmoothCurvesAreCubicCatmullRomInUsdAndSampledInPolylineFiles)
{
  // A bent sample: the smooth curve differs from its polyline between the nodes.
  hair::Groom groom = sampleGroom();
  for (std::size_t t = 0; t < groom.tileCount(); ++t)
  {
    hair::StrandTile& tile = groom.tile(t);
    for (std::size_t i = 0; i < tile.nodes.size(); ++i)
    {
      tile.nodes[i].z += (i % 4 == 1 || i % 4 == 2) ? 0.75f : 0.0f;
    }
  }
  hair::StrandWriteOptions options;
  options.curveSamples = 6;

  // USD: the nodes themselves as cubic Catmull-Rom control points, pinned to the ends.
  const std::filesystem::path usd = outputPath("smooth.usda");
  hair::writeUsda(groom, usd, options);
  const std::string text = slurp(usd);
  EXPECT_NE(text.find("uniform token type = \"cubic\""), std::string::npos);
  EXPECT_NE(text.find("uniform token basis = \"catmullRom\""), std::string::npos);
  EXPECT_NE(text.find("uniform token wrap = \"pinned\""), std::string::npos);
  EXPECT_NE(text.find("interpolation = \"vertex\""), std::string::npos);
  EXPECT_EQ(allNodes(hair::readUsda(usd).groom), allNodes(groom));

  // cyHair: the curve sampled, 6 points a segment, through every node.
  const std::filesystem::path hairFile = outputPath("smooth.hair");
  hair::writeCyHair(groom, hairFile, options);
  const hair::StrandData back = hair::readCyHair(hairFile);
  ASSERT_EQ(back.groom.nodesPerStrand(), 3 * 6 + 1);
  const std::vector<glm::vec3> nodes = allNodes(groom);
  const std::vector<glm::vec3> sampled = allNodes(back.groom);
  ASSERT_EQ(sampled.size(), groom.strandCount() * 19);
  float offPolyline = 0.0f;
  for (std::size_t s = 0; s < groom.strandCount(); ++s)
  {
    for (std::size_t k = 0; k < 4; ++k)
    {
      EXPECT_EQ(sampled[s * 19 + k * 6], nodes[s * 4 + k]) << "strand " << s << " node " << k;
    }
    // Between nodes 1 and 2 (equal z) the polyline is flat; the curve is not.
    offPolyline = std::max(offPolyline, std::abs(sampled[s * 19 + 9].z - nodes[s * 4 + 1].z));
  }
  EXPECT_GT(offPolyline, 0.01f);
}
} // namespace
