// The OFF reader and the OBJ/OFF writers.
#include "hair/core/Error.h"
#include "hair/io/MeshIO.h"
#include "hair/surface/MeshPreparation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace
{
const std::filesystem::path meshDir = FOLLICLE_MESH_DIR;
const std::filesystem::path outDir = FOLLICLE_TEST_OUTPUT_DIR;

std::filesystem::path writeText(const std::string& name, const std::string& text)
{
  const std::filesystem::path file = outDir / name;
  std::ofstream(file, std::ios::binary) << text;
  return file;
}

std::string readText(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The hair::Error message readOff throws for @p text, or "" when it reads fine.
std::string offError(const std::string& name, const std::string& text)
{
  try
  {
    hair::readOff(writeText(name, text));
  }
  catch (const hair::Error& e)
  {
    return e.what();
  }
  return "";
}

const char* const tetrahedron = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
} // namespace

TEST(MeshIO, ReadsTheHead)
{
  const hair::PolygonSoup soup = hair::readOff(meshDir / "head.off");
  EXPECT_EQ(soup.positions.size(), 1487u);
  EXPECT_EQ(soup.polygons.size(), 2918u);
  EXPECT_TRUE(soup.uvs.empty());
  EXPECT_TRUE(soup.normals.empty());
  EXPECT_EQ(soup.source, (meshDir / "head.off").string());
  // The first vertex, as in the file.
  EXPECT_FLOAT_EQ(soup.positions[0].x, -0.060950f);
  EXPECT_FLOAT_EQ(soup.positions[0].y, 6.592999f);
  for (const auto& p : soup.polygons)
  {
    ASSERT_EQ(p.size(), 3u);
  }
}

TEST(MeshIO, ReadsHeaderVariantsCommentsAndColours)
{
  const std::string text = "# a comment before the header\n"
                           "NOFF # normals follow\n"
                           "\n"
                           "3 1 0\n"
                           "0 0 0  0 0 1\n"
                           "1 0 0  0 0 1 # trailing comment\n"
                           "+0 1e0 0  0 0 1\n"
                           "3 0 1 2 255 0 0\n"; // a face colour
  const hair::PolygonSoup soup = hair::readOff(writeText("noff.off", text));
  ASSERT_EQ(soup.positions.size(), 3u);
  ASSERT_EQ(soup.normals.size(), 3u);
  EXPECT_FLOAT_EQ(soup.positions[2].y, 1.0f);
  EXPECT_FLOAT_EQ(soup.normals[1].z, 1.0f);
  ASSERT_EQ(soup.polygons.size(), 1u);
  EXPECT_EQ(soup.polygons[0], (std::vector<std::uint32_t>{ 0, 1, 2 }));

  const hair::PolygonSoup colour = hair::readOff(writeText("coff.off",
    "COFF 3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n"
    "0 1 0 0 0 1 1\n3 0 1 2 0.5 0.5 0.5 1\n"));
  // Colours are skipped: 3 positions, one triangle.
  ASSERT_EQ(colour.positions.size(), 3u);
  EXPECT_FLOAT_EQ(colour.positions[1].x, 1.0f);
  ASSERT_EQ(colour.polygons.size(), 1u);
  EXPECT_EQ(colour.polygons[0].size(), 3u);

  const hair::PolygonSoup textured = hair::readOff(writeText("stoff.off",
    "STOFF\n3 1 0\n0 0 0 0.25 0.5\n1 0 0 1 0\n0 1 0 0 1\n"
    "3 0 1 2\n"));
  ASSERT_EQ(textured.uvs.size(), 3u);
  EXPECT_FLOAT_EQ(textured.uvs[0].x, 0.25f);
  EXPECT_FLOAT_EQ(textured.uvs[0].y, 0.5f);
}

TEST(MeshIO, TruncatedFileNamesFileAndLine)
{
  const std::string head = readText(meshDir / "head.off");
  // Cut in the middle of the face list, at a line boundary.
  const std::size_t cut = head.rfind('\n', head.size() / 2);
  const std::string what = offError("truncated_head.off", head.substr(0, cut + 1));
  EXPECT_NE(what.find("truncated_head.off"), std::string::npos) << what;
  EXPECT_NE(what.find("line "), std::string::npos) << what;
  EXPECT_NE(what.find("end of file"), std::string::npos) << what;

  // Padded by a comment, so that the byte-count plausibility check does not catch it first.
  const std::string inVertices =
    offError("short.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n# padding padding padding\n");
  EXPECT_NE(inVertices.find("short.off: line 6: end of file at vertex 2 of 4"), std::string::npos)
    << inVertices;
}

TEST(MeshIO, BadHeaderAndCountsAreRefused)
{
  const std::string notOff = offError("not_off.off", "PLY\n3 1 0\n");
  EXPECT_NE(notOff.find("not_off.off: line 1: not an OFF header"), std::string::npos) << notOff;
  EXPECT_NE(
    offError("four_d.off", "4OFF\n1 0 0\n0 0 0 0\n").find("unsupported"), std::string::npos);
  EXPECT_NE(offError("binary.off", "OFF BINARY\n").find("binary"), std::string::npos);
  EXPECT_NE(offError("empty.off", "").find("empty.off: line 1: empty file"), std::string::npos);
  // An absurd count is refused before anything is allocated.
  const std::string huge = offError("huge.off", "OFF\n2000000000 1 0\n");
  EXPECT_NE(huge.find("huge.off: line 2: vertex count 2000000000 exceeds"), std::string::npos)
    << huge;
  // A plausible count the file cannot hold.
  EXPECT_NE(
    offError("big.off", "OFF\n5000000 1 0\n0 0 0\n").find("bytes can hold"), std::string::npos);
  EXPECT_NE(offError("negative.off", "OFF\n-3 1 0\n").find("negative"), std::string::npos);
  // Data beyond the announced faces means the counts are wrong.
  const std::string extra = offError("extra.off", std::string(tetrahedron) + "3 0 1 2\n");
  EXPECT_NE(extra.find("extra.off: line 11: data after the last"), std::string::npos) << extra;
  EXPECT_NE(
    offError("small_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").find("at least 3"),
    std::string::npos);
  EXPECT_NE(offError("short_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n")
              .find("line 6: face 0 announces 3 vertices"),
    std::string::npos);
  EXPECT_NE(offError("neg_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n")
              .find("vertex index -1"),
    std::string::npos);
  EXPECT_NE(offError("word.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n")
              .find("line 4: 'zero' is not a number"),
    std::string::npos);
  EXPECT_EQ(offError("tetrahedron.off", tetrahedron), "");
}

TEST(MeshIO, NonFiniteCoordinateNamesFile)
{
  const std::string what = offError("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(what.find("nan.off: line 4: non-finite value 'nan'"), std::string::npos) << what;
  EXPECT_NE(offError("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 inf\n0 1 0\n3 0 1 2\n").find("inf.off"),
    std::string::npos);
  // A soup built in code with NaN in it is refused by preparation, naming its source.
  hair::PolygonSoup soup = hair::readOff(writeText("finite.off", tetrahedron));
  soup.positions[2].z = std::nanf("");
  try
  {
    hair::prepareMesh(soup);
    FAIL() << "NaN accepted";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("finite.off: vertex 2 has a non-finite coordinate"),
      std::string::npos)
      << e.what();
  }
}

TEST(MeshIO, IndexOutOfRangeIsRefusedByPreparationNamingTheFile)
{
  // The reader leaves index ranges to preparation (a soup is unchecked by contract).
  const std::filesystem::path file =
    writeText("out_of_range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  const hair::PolygonSoup soup = hair::readOff(file);
  try
  {
    hair::prepareMesh(soup);
    FAIL() << "index out of range accepted";
  }
  catch (const hair::Error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string() + ": face 0 refers to vertex 7 but the mesh has 3 vertices"),
      std::string::npos)
      << what;
  }
}

TEST(MeshIO, WriteOffReadsBackExactly)
{
  hair::TriangleMesh mesh;
  mesh.positions = { { 0.1f, 0.2f, 0.3f }, { 1.0f / 3.0f, 0.0f, -2.5e-7f }, { 0, 1, 1e6f } };
  mesh.faces = { { 0, 1, 2 } };
  const std::filesystem::path file = outDir / "written.off";
  hair::writeOff(mesh, file);
  const hair::PolygonSoup soup = hair::readOff(file);
  ASSERT_EQ(soup.positions.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_EQ(soup.positions[i], mesh.positions[i]); // shortest round-trip text: bit-exact
  }
  EXPECT_EQ(soup.polygons[0], (std::vector<std::uint32_t>{ 0, 1, 2 }));
  // The atomic write leaves no temporary sibling behind.
  for (const auto& entry : std::filesystem::directory_iterator(outDir))
  {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "written.off" || !name.starts_with("written.") || name.ends_with(".obj"))
      << name;
  }
}

TEST(MeshIO, WriteOffWithUvsIsStoffAndReadsBackExactly)
{
  hair::TriangleMesh mesh;
  mesh.positions = { { 0.1f, 0.2f, 0.3f }, { 1.0f / 3.0f, 0.0f, -2.5e-7f }, { 0, 1, 1e6f } };
  mesh.uvs = { { 0.0f, 1.0f / 7.0f }, { 0.999999f, 3e-8f }, { 0.5f, 0.25f } };
  mesh.faces = { { 0, 1, 2 } };
  EXPECT_EQ(hair::offText(mesh).substr(0, 6), "STOFF\n");
  const std::filesystem::path file = outDir / "written_uv.off";
  hair::writeOff(mesh, file);
  const hair::PolygonSoup soup = hair::readOff(file);
  ASSERT_EQ(soup.uvs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
  {
    EXPECT_EQ(soup.positions[i], mesh.positions[i]);
    EXPECT_EQ(soup.uvs[i], mesh.uvs[i]); // the atlas a style keeps, bit for bit
  }
  mesh.uvs.clear();
  EXPECT_EQ(hair::offText(mesh).substr(0, 4), "OFF\n");
}

TEST(MeshIO, WriteObjWritesVerticesUVsNormalsAndFaces)
{
  hair::TriangleMesh mesh;
  mesh.positions = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  mesh.uvs = { { 0, 0 }, { 1, 0 }, { 0, 0.5f } };
  mesh.normals = { { 0, 0, 1 }, { 0, 0, 1 }, { 0, 0, 1 } };
  mesh.faces = { { 0, 1, 2 } };
  const std::filesystem::path file = outDir / "written.obj";
  hair::writeObj(mesh, file);
  const std::string text = readText(file);
  EXPECT_NE(text.find("v 1 0 0\n"), std::string::npos) << text;
  EXPECT_NE(text.find("vt 0 0.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("vn 0 0 1\n"), std::string::npos) << text;
  EXPECT_NE(text.find("f 1/1/1 2/2/2 3/3/3\n"), std::string::npos) << text;

  mesh.uvs.clear();
  hair::writeObj(mesh, file); // replaces the file
  const std::string noUVs = readText(file);
  EXPECT_EQ(noUVs.find("vt "), std::string::npos);
  EXPECT_NE(noUVs.find("f 1//1 2//2 3//3\n"), std::string::npos) << noUVs;

  // An invalid mesh is refused before anything is written.
  mesh.faces = { { 0, 1, 9 } };
  EXPECT_THROW(hair::writeObj(mesh, outDir / "never.obj"), hair::Error);
  EXPECT_FALSE(std::filesystem::exists(outDir / "never.obj"));
  EXPECT_THROW(hair::writeObj(mesh, outDir / "no_such_dir" / "x.obj"), hair::Error);
}
