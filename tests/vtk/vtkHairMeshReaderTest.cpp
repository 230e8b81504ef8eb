#include "vtkHairMeshReader.h"
#include "MeshConversion.h"
#include "MeshFiles.h"

#include "hair/core/Error.h"

#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace
{
std::filesystem::path outputPath(const std::string& name)
{
  const std::filesystem::path dir = FOLLICLE_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::filesystem::path writeText(const std::string& name, const std::string& text)
{
  const std::filesystem::path path = outputPath(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

/// Expects readMeshFile to throw hair::Error whose message starts with the path.
void expectReadError(const std::filesystem::path& path)
{
  try
  {
    follicle::readMeshFile(path.string());
    ADD_FAILURE() << path << " was read without error";
  }
  catch (const hair::Error& error)
  {
    EXPECT_EQ(std::string(error.what()).rfind(path.string() + ": ", 0), 0u) << error.what();
  }
}

// A unit square as two triangles with per-vertex UVs and normals.
const char* const kSquareObj = R"(# square
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
vn 0 0 1
vn 0 0 1
vn 0 0 1
f 1/1/1 2/2/2 3/3/3
f 1/1/1 3/3/3 4/4/4
)";
} // namespace

TEST(VtkHairMeshReader, ReadsHeadOffThroughLibhair)
{
  const std::filesystem::path head = std::filesystem::path(FOLLICLE_MESH_DIR) / "head.off";
  if (!std::filesystem::exists(head))
  {
    GTEST_SKIP() << head << " missing: install libcgal-demo";
  }
  const hair::PolygonSoup soup = follicle::readMeshFile(head.string());
  EXPECT_EQ(soup.source, head.string());
  EXPECT_EQ(soup.positions.size(), 1487u);
  EXPECT_GT(soup.polygons.size(), 2000u);
}

TEST(VtkHairMeshReader, ObjKeepsTextureCoordinates)
{
  const std::filesystem::path path = writeText("reader_square.obj", kSquareObj);
  const hair::PolygonSoup soup = follicle::readMeshFile(path.string());
  EXPECT_EQ(soup.source, path.string());
  ASSERT_EQ(soup.positions.size(), 4u);
  ASSERT_EQ(soup.polygons.size(), 2u);
  ASSERT_EQ(soup.uvs.size(), 4u);
  ASSERT_EQ(soup.normals.size(), 4u);
  // Every corner's UV equals its position's x and y in this file.
  for (const auto& polygon : soup.polygons)
  {
    for (std::uint32_t v : polygon)
    {
      ASSERT_LT(v, soup.positions.size());
      EXPECT_FLOAT_EQ(soup.uvs[v].x, soup.positions[v].x);
      EXPECT_FLOAT_EQ(soup.uvs[v].y, soup.positions[v].y);
      EXPECT_FLOAT_EQ(soup.normals[v].z, 1.0f);
    }
  }
}

TEST(VtkHairMeshReader, ExtensionIsCaseInsensitive)
{
  const std::filesystem::path path = writeText("reader_square_upper.OBJ", kSquareObj);
  EXPECT_EQ(follicle::readMeshFile(path.string()).polygons.size(), 2u);
}

TEST(VtkHairMeshReader, ReadsStlAndPly)
{
  const std::filesystem::path stl = writeText("reader_square.stl", R"(solid square
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 0 1 0
 endloop
endfacet
endsolid square
)");
  const hair::PolygonSoup fromStl = follicle::readMeshFile(stl.string());
  EXPECT_EQ(fromStl.positions.size(), 4u) << "STL corners are merged";
  EXPECT_EQ(fromStl.polygons.size(), 2u);

  const std::filesystem::path ply = writeText("reader_square.ply", R"(ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 1
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 0
0 1 0
4 0 1 2 3
)");
  const hair::PolygonSoup fromPly = follicle::readMeshFile(ply.string());
  EXPECT_EQ(fromPly.positions.size(), 4u);
  ASSERT_EQ(fromPly.polygons.size(), 1u);
  EXPECT_EQ(fromPly.polygons[0].size(), 4u);
}

TEST(VtkHairMeshReader, MissingFileThrows)
{
  expectReadError(outputPath("no_such_mesh.obj"));
}

TEST(VtkHairMeshReader, UnknownExtensionThrows)
{
  expectReadError(writeText("reader_square.xyz", kSquareObj));
  expectReadError(writeText("reader_no_extension", kSquareObj));
}

TEST(VtkHairMeshReader, DirectoryThrows)
{
  const std::filesystem::path dir = outputPath("reader_dir.obj");
  std::filesystem::create_directories(dir);
  expectReadError(dir);
}

TEST(VtkHairMeshReader, CorruptFilesThrow)
{
  expectReadError(writeText("reader_garbage.obj", "this is not\nan OBJ file at all\n"));
  expectReadError(writeText("reader_empty.obj", ""));
  expectReadError(writeText("reader_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"));
  expectReadError(writeText("reader_bad_number.obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n"));
  expectReadError(writeText("reader_not_ply.ply", "hello world\n"));
  expectReadError(writeText("reader_garbage.off", "OFF\n3 1 0\n0 0 0\n"));
  expectReadError(writeText("reader_bad_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n"));
  expectReadError(writeText("reader_garbage.stl", "solid x\nfacet normal 0 0 1\n"));
  expectReadError(writeText("reader_garbage.vtp", "<VTKFile type=\"PolyData\">"));
}

// Each of these crashes vtkPLYReader 9.1 (segfault or double free) if it gets to read it.
TEST(VtkHairMeshReader, PlyThatCrashesVtkIsRefused)
{
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n";
  const std::string binaryHeader = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                                   "property float x\nproperty float y\nproperty float z\n"
                                   "element face 1\nproperty list uchar int vertex_indices\n"
                                   "end_header\n";
  expectReadError(
    writeText("reader_no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"));
  expectReadError(writeText("reader_truncated_ascii.ply", header + "0 0 0\n1 0 0\n"));
  expectReadError(writeText("reader_truncated_face.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"));
  expectReadError(writeText("reader_truncated_binary.ply", binaryHeader + std::string(20, '\0')));
  expectReadError(writeText("reader_no_vertices.ply",
    "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
    "end_header\n3 0 1 2\n"));
  expectReadError(writeText("reader_bad_index.ply", header + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));

  // A complete binary file still reads.
  std::string body(36, '\0');
  const float coordinates[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
  std::memcpy(body.data(), coordinates, sizeof coordinates);
  body += std::string("\x03", 1);
  const std::int32_t face[3] = { 0, 1, 2 };
  body.append(reinterpret_cast<const char*>(face), sizeof face);
  const hair::PolygonSoup soup =
    follicle::readMeshFile(writeText("reader_binary.ply", binaryHeader + body).string());
  EXPECT_EQ(soup.positions.size(), 3u);
  EXPECT_EQ(soup.polygons.size(), 1u);
}

TEST(VtkHairMeshReader, CanReadFileByExtensionAndMagic)
{
  const std::filesystem::path obj = writeText("reader_can_square.obj", kSquareObj);
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(obj.c_str()), 1);
  const std::filesystem::path upper = writeText("reader_can_square.OBJ", kSquareObj);
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(upper.c_str()), 1);
  const std::filesystem::path ply =
    writeText("reader_can.ply", "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n");
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(ply.c_str()), 1);
  // A .ply or .vtp whose first bytes say otherwise, an unknown extension, a folder, nothing.
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(writeText("reader_can_not.ply", "hello\n").c_str()), 0);
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(writeText("reader_can_not.vtp", "hello\n").c_str()), 0);
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(writeText("reader_can.xyz", kSquareObj).c_str()), 0);
  const std::filesystem::path dir = outputPath("reader_can_dir.obj");
  std::filesystem::create_directories(dir);
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(dir.c_str()), 0);
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(outputPath("reader_can_missing.obj").c_str()), 0);
  EXPECT_EQ(vtkHairMeshReader::CanReadFile(nullptr), 0);
}

// The reader as a pipeline source: its output feeds a VTK filter, and is the mesh
// readMeshFile returns (points, polygons, UVs, normals).
TEST(VtkHairMeshReader, FeedsAPipelineWithWhatReadMeshFileReturns)
{
  const std::filesystem::path path = writeText("reader_pipeline_square.obj", kSquareObj);
  vtkNew<vtkHairMeshReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(reader->GetOutputPort());
  normals->Update();
  EXPECT_TRUE(reader->GetErrorMessage().empty()) << reader->GetErrorMessage();
  EXPECT_EQ(normals->GetOutput()->GetNumberOfPolys(), 2);

  vtkPolyData* output = reader->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), 4);
  EXPECT_EQ(output->GetNumberOfPolys(), 2);
  EXPECT_EQ(output->GetNumberOfLines(), 0);
  ASSERT_NE(output->GetPointData()->GetTCoords(), nullptr);
  ASSERT_NE(output->GetPointData()->GetNormals(), nullptr);

  const hair::PolygonSoup soup = follicle::readMeshFile(path.string());
  const hair::PolygonSoup fromOutput = follicle::toPolygonSoup(output, path.string());
  EXPECT_EQ(fromOutput.positions, soup.positions);
  EXPECT_EQ(fromOutput.polygons, soup.polygons);
  EXPECT_EQ(fromOutput.uvs, soup.uvs);
  EXPECT_EQ(fromOutput.normals, soup.normals);
}

TEST(VtkHairMeshReader, OffMeshesComeOutAsPolygons)
{
  const std::filesystem::path path = writeText("reader_quad_and_triangle.off",
    "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3\n3 1 4 2\n");
  vtkNew<vtkHairMeshReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* output = reader->GetOutput();
  ASSERT_EQ(output->GetNumberOfPoints(), 5);
  ASSERT_EQ(output->GetNumberOfPolys(), 2);
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  output->GetPolys()->GetCellAtId(0, size, ids);
  ASSERT_EQ(size, 4);
  EXPECT_EQ(ids[3], 3);
  output->GetPolys()->GetCellAtId(1, size, ids);
  ASSERT_EQ(size, 3);
  EXPECT_EQ(ids[1], 4);
  double p[3];
  output->GetPoint(4, p);
  EXPECT_EQ(p[0], 2.0);
}

// Failure the VTK way: an error event, an empty output and the line readMeshFile throws.
TEST(VtkHairMeshReader, ReportsTheFileAndTheProblem)
{
  const std::filesystem::path path =
    writeText("reader_report_bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  vtkNew<vtkHairMeshReader> reader;
  int errorEvents = 0;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errorEvents);
  onError->SetCallback(
    [](vtkObject*, unsigned long, void* count, void*) { ++*static_cast<int*>(count); });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, onError);
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_GE(errorEvents, 1);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  const std::string message = reader->GetErrorMessage();
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  try
  {
    follicle::readMeshFile(path.string());
    ADD_FAILURE() << "no error";
  }
  catch (const hair::Error& error)
  {
    EXPECT_EQ(std::string(error.what()), message);
  }

  // The same reader then reads a good file, and forgets the failure.
  const std::filesystem::path good = writeText("reader_report_good.obj", kSquareObj);
  reader->SetFileName(good.c_str());
  reader->Update();
  EXPECT_TRUE(reader->GetErrorMessage().empty()) << reader->GetErrorMessage();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPolys(), 2);

  std::ostringstream printed;
  reader->Print(printed);
  EXPECT_NE(printed.str().find("FileName: " + good.string()), std::string::npos) << printed.str();
}
