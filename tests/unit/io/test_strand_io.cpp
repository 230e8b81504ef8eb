#include "hair/core/Error.h"
#include "hair/io/StrandIO.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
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
  float v = 0.0f;
  while (in >> v)
  {
    values.push_back(v);
  }
  return values;
}
} // namespace

TEST(StrandIO, CyHairRoundTripsThroughItsReaderAndARawParse)
{
  const hair::Groom groom = sampleGroom();
  const auto path = outputPath("strands.hair");
  hair::StrandWriteOptions options;
  options.rootWidth = 0.02f;
  options.tipWidth = 0.005f;
  hair::writeCyHair(groom, path, options);

  // Independent parse of the bytes, after Cem Yuksel's format description.
  const std::string bytes = slurp(path);
  ASSERT_GE(bytes.size(), 128u);
  EXPECT_EQ(bytes.substr(0, 4), "HAIR");
  const auto strands = at<std::uint32_t>(bytes, 4);
  const auto points = at<std::uint32_t>(bytes, 8);
  const auto flags = at<std::uint32_t>(bytes, 12);
  EXPECT_EQ(strands, groom.strandCount());
  EXPECT_EQ(points, groom.nodeCount());
  EXPECT_EQ(flags, 0x1u | 0x2u | 0x4u | 0x10u); // segments, points, thickness, colour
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

  // And through readCyHair.
  const hair::Groom back = hair::readCyHair(path);
  EXPECT_EQ(back.nodesPerStrand(), 4);
  EXPECT_EQ(back.strandCount(), groom.strandCount());
  EXPECT_EQ(allNodes(back), nodes);
  EXPECT_EQ(back.tile(0).colours.back(), groom.tile(groom.singleStrandTileIndex()).colours.back());
  EXPECT_NEAR(back.tile(0).lengths[0], 3.0f * std::sqrt(0.25f + 0.0625f + 0.015625f), 1e-5f);
}

TEST(StrandIO, CyHairReaderRejectsBrokenFiles)
{
  const auto path = outputPath("broken.hair");
  hair::writeCyHair(sampleGroom(), path);
  std::string bytes = slurp(path);
  {
    std::ofstream(outputPath("truncated.hair"), std::ios::binary)
      << bytes.substr(0, bytes.size() - 5);
  }
  EXPECT_THROW(hair::readCyHair(outputPath("truncated.hair")), hair::Error);
  bytes[0] = 'X';
  {
    std::ofstream(outputPath("signature.hair"), std::ios::binary) << bytes;
  }
  EXPECT_THROW(hair::readCyHair(outputPath("signature.hair")), hair::Error);
  EXPECT_THROW(hair::readCyHair(outputPath("no_such_file.hair")), hair::Error);
  try
  {
    hair::readCyHair(outputPath("truncated.hair"));
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("truncated.hair"), std::string::npos);
  }
}

TEST(StrandIO, ObjPolylinesRoundTrip)
{
  const hair::Groom groom = sampleGroom();
  const auto path = outputPath("strands.obj");
  hair::writeObjPolylines(groom, path);
  std::ifstream in(path);
  std::string line;
  std::vector<glm::vec3> vertices;
  std::vector<std::vector<int>> lines;
  while (std::getline(in, line))
  {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "v")
    {
      glm::vec3 v;
      words >> v.x >> v.y >> v.z;
      vertices.push_back(v);
    }
    else if (tag == "l")
    {
      lines.emplace_back();
      int i = 0;
      while (words >> i)
      {
        lines.back().push_back(i);
      }
    }
  }
  ASSERT_EQ(lines.size(), groom.strandCount());
  const std::vector<glm::vec3> nodes = allNodes(groom);
  ASSERT_EQ(vertices, nodes);
  for (std::size_t s = 0; s < lines.size(); ++s)
  {
    ASSERT_EQ(lines[s].size(), 4u);
    EXPECT_EQ(lines[s][0], static_cast<int>(4 * s + 1));
  }
}

TEST(StrandIO, UsdaBasisCurvesRoundTrip)
{
  const hair::Groom groom = sampleGroom();
  const auto path = outputPath("strands.usda");
  hair::StrandWriteOptions options;
  options.rootWidth = 0.03f;
  options.tipWidth = 0.01f;
  hair::writeUsda(groom, path, options);
  const std::string text = slurp(path);
  EXPECT_EQ(text.rfind("#usda 1.0", 0), 0u);
  EXPECT_NE(text.find("def BasisCurves"), std::string::npos);
  EXPECT_NE(text.find("uniform token type = \"linear\""), std::string::npos);
  const std::vector<float> counts = usdArray(text, "int[] curveVertexCounts");
  ASSERT_EQ(counts.size(), groom.strandCount());
  EXPECT_EQ(counts[0], 4.0f);
  const std::vector<float> points = usdArray(text, "point3f[] points");
  const std::vector<glm::vec3> nodes = allNodes(groom);
  ASSERT_EQ(points.size(), 3 * nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
  {
    EXPECT_EQ(points[3 * i + 1], nodes[i].y);
  }
  const std::vector<float> widths = usdArray(text, "float[] widths");
  ASSERT_EQ(widths.size(), nodes.size());
  EXPECT_FLOAT_EQ(widths[0], 0.03f);
  EXPECT_FLOAT_EQ(widths[3], 0.01f);
  const std::vector<float> colours = usdArray(text, "color3f[] primvars:displayColor");
  ASSERT_EQ(colours.size(), 3 * groom.strandCount());
  EXPECT_FLOAT_EQ(colours[2], groom.tile(0).colours[0].z);
}
