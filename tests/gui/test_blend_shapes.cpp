// app/core's blend shapes (issue 20) given as per-vertex displacement arrays of a .vtp, beside
// target meshes: each frame moves every vertex by its shapes' weighted displacements, and a
// missing, misshapen or non-finite array is refused naming the file and the array.
#include "BlendShapes.h"

#include "hair/core/Error.h"

#include "../support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace
{
/// An octahedron's six corners.
const std::vector<glm::vec3> kCorners = { { 1, 0, 0 },
  { -1, 0, 0 },
  { 0, 1, 0 },
  { 0, -1, 0 },
  { 0, 0, 1 },
  { 0, 0, -1 } };

/// Writes the octahedron with @p corners (any count: fewer make a mesh of another size) and the
/// point arrays @p arrays (name → vectors, of @p components each) to @p file.
void writeOctahedron(const std::filesystem::path& file,
  const std::vector<glm::vec3>& corners,
  const std::map<std::string, std::vector<float>>& arrays,
  int components = 3)
{
  vtkNew<vtkPoints> points;
  for (const glm::vec3& c : corners)
  {
    points->InsertNextPoint(c.x, c.y, c.z);
  }
  vtkNew<vtkCellArray> faces;
  const int triangles[8][3] = { { 0, 2, 4 },
    { 2, 1, 4 },
    { 1, 3, 4 },
    { 3, 0, 4 },
    { 2, 0, 5 },
    { 1, 2, 5 },
    { 3, 1, 5 },
    { 0, 3, 5 } };
  for (const auto& t : triangles)
  {
    if (t[0] < static_cast<int>(corners.size()) && t[1] < static_cast<int>(corners.size()) &&
      t[2] < static_cast<int>(corners.size()))
    {
      const vtkIdType ids[3] = { t[0], t[1], t[2] };
      faces->InsertNextCell(3, ids);
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(faces);
  for (const auto& [name, values] : arrays)
  {
    vtkNew<vtkFloatArray> array;
    array->SetName(name.c_str());
    array->SetNumberOfComponents(components);
    for (const float v : values)
    {
      array->InsertNextValue(v);
    }
    mesh->GetPointData()->AddArray(array);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(file.string().c_str());
  writer->SetInputData(mesh);
  ASSERT_EQ(writer->Write(), 1) << file;
}

std::vector<float> flatten(const std::vector<glm::vec3>& vectors)
{
  std::vector<float> values;
  for (const glm::vec3& v : vectors)
  {
    values.insert(values.end(), { v.x, v.y, v.z });
  }
  return values;
}

void writeText(const std::filesystem::path& file, const std::string& text)
{
  std::ofstream(file) << text;
}

/// The message hair::Error carries when reading @p file, or "" when it reads.
std::string refusal(const std::filesystem::path& file)
{
  try
  {
    follicle::BlendShapeAnimation::read(file);
  }
  catch (const hair::Error& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(BlendShapes, DisplacementArraysMoveTheVerticesByTheirWeights)
{
  follicle::test::TemporaryFolder folder("blend_arrays");
  std::vector<glm::vec3> up(kCorners.size(), glm::vec3(0.0f, 0.0f, 0.25f));
  std::vector<glm::vec3> spread;
  std::vector<glm::vec3> target;
  for (const glm::vec3& c : kCorners)
  {
    spread.push_back(0.5f * c);
    target.push_back(c + glm::vec3(0.125f, 0.0f, 0.0f));
  }
  writeOctahedron(folder.path() / "rest.vtp", kCorners, { { "up", flatten(up) } });
  writeOctahedron(folder.path() / "shapes.vtp", kCorners, { { "spread", flatten(spread) } });
  writeOctahedron(folder.path() / "shifted.vtp", target, {});
  writeText(folder.path() / "blend.json",
    R"({ "rest": "rest.vtp",
         "shapes": { "up": { "displacement": "up" },
                     "spread": { "displacement": "spread", "file": "shapes.vtp" },
                     "shift": "shifted.vtp" },
         "frames": [ {}, { "up": 2 }, { "up": 0.5, "spread": -1, "shift": 2 } ] })");
  const auto animation = follicle::BlendShapeAnimation::read(folder.path() / "blend.json");
  ASSERT_EQ(animation.frameCount(), 3u);
  EXPECT_EQ(animation.shapeNames().size(), 3u);
  const hair::PolygonSoup rest = animation.frame(0);
  ASSERT_EQ(rest.positions.size(), kCorners.size());
  EXPECT_EQ(rest.polygons.size(), 8u);
  for (std::size_t v = 0; v < kCorners.size(); ++v)
  {
    EXPECT_EQ(rest.positions[v], kCorners[v]) << "vertex " << v; // weights 0: the rest, exactly
    const glm::vec3 lifted = animation.frame(1).positions[v];
    EXPECT_NEAR(lifted.z, kCorners[v].z + 0.5f, 1e-6f) << "vertex " << v;
    EXPECT_EQ(lifted.x, kCorners[v].x);
    const glm::vec3 mixed = animation.frame(2).positions[v];
    const glm::vec3 expected =
      kCorners[v] + 0.5f * up[v] - spread[v] + 2.0f * (target[v] - kCorners[v]);
    EXPECT_NEAR(mixed.x, expected.x, 1e-6f) << "vertex " << v;
    EXPECT_NEAR(mixed.y, expected.y, 1e-6f) << "vertex " << v;
    EXPECT_NEAR(mixed.z, expected.z, 1e-6f) << "vertex " << v;
  }
}

TEST(BlendShapes, BadDisplacementArraysAreRefusedNamingTheFileAndTheArray)
{
  follicle::test::TemporaryFolder folder("blend_bad_arrays");
  const std::vector<float> flat(3 * kCorners.size(), 0.1f);
  std::vector<float> notFinite = flat;
  notFinite[7] = std::numeric_limits<float>::quiet_NaN();
  writeOctahedron(
    folder.path() / "rest.vtp", kCorners, { { "smile", flat }, { "nan", notFinite } });
  writeOctahedron(folder.path() / "pairs.vtp",
    kCorners,
    { { "flat", std::vector<float>(2 * kCorners.size(), 0.0f) } },
    2);
  const std::vector<glm::vec3> fewer(kCorners.begin(), kCorners.begin() + 5);
  writeOctahedron(folder.path() / "fewer.vtp", fewer, { { "smile", flatten(fewer) } });
  {
    std::ofstream off(folder.path() / "rest.off");
    off << "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
        << "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n";
  }
  const auto animation =
    [&](const std::string& name, const std::string& rest, const std::string& shape)
  {
    const std::filesystem::path file = folder.path() / name;
    writeText(file,
      R"({ "rest": ")" + rest + R"(", "shapes": { "s": )" + shape +
        R"( }, "frames": [ { "s": 1 } ] })");
    return refusal(file);
  };
  EXPECT_EQ(animation("good.json", "rest.vtp", R"({ "displacement": "smile" })"), "");
  const std::string missing =
    animation("missing.json", "rest.vtp", R"({ "displacement": "frown" })");
  EXPECT_NE(
    missing.find("rest.vtp: no point array \"frown\" (its point arrays: "), std::string::npos)
    << missing;
  EXPECT_NE(missing.find("smile"), std::string::npos) << missing;
  const std::string pairs =
    animation("pairs.json", "rest.vtp", R"({ "displacement": "flat", "file": "pairs.vtp" })");
  EXPECT_NE(
    pairs.find("pairs.vtp: point array \"flat\" has 2 components, not 3"), std::string::npos)
    << pairs;
  const std::string nan = animation("nan.json", "rest.vtp", R"({ "displacement": "nan" })");
  EXPECT_NE(nan.find("rest.vtp: point array \"nan\" is not finite at point 2"), std::string::npos)
    << nan;
  const std::string short_ =
    animation("fewer.json", "rest.vtp", R"({ "displacement": "smile", "file": "fewer.vtp" })");
  EXPECT_NE(short_.find("fewer.vtp (shape \"s\" of "), std::string::npos) << short_;
  EXPECT_NE(
    short_.find("has 5 vectors, not one for each of the rest mesh's 6 vertices"), std::string::npos)
    << short_;
  const std::string off = animation("off.json", "rest.off", R"({ "displacement": "smile" })");
  EXPECT_NE(
    off.find("rest.off: point arrays (\"smile\") are read from .vtp files only"), std::string::npos)
    << off;
  const std::string untyped = animation("untyped.json", "rest.vtp", "3");
  EXPECT_NE(
    untyped.find("shape \"s\" must name a mesh file or be {\"displacement\""), std::string::npos)
    << untyped;
  const std::string unnamed = animation("unnamed.json", "rest.vtp", R"({ "file": "rest.vtp" })");
  EXPECT_NE(unnamed.find("shape \"s\": no \"displacement\""), std::string::npos) << unnamed;
}
