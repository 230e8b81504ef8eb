#include "MeshConversion.h"
#include "TestScenes.h"

#include "hair/core/Error.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

TEST(VtkHairMeshConversion, TriangleMeshBecomesPolyData)
{
  const hair::TriangleMesh sphere = follicle::test::makeSphere(2.0f, 6, 8);
  vtkSmartPointer<vtkPolyData> polyData = follicle::toPolyData(sphere);
  ASSERT_EQ(polyData->GetNumberOfPoints(), static_cast<vtkIdType>(sphere.positions.size()));
  ASSERT_EQ(polyData->GetNumberOfPolys(), static_cast<vtkIdType>(sphere.faces.size()));
  ASSERT_NE(polyData->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(polyData->GetPointData()->GetTCoords(), nullptr);
  EXPECT_STREQ(polyData->GetPointData()->GetNormals()->GetName(), "Normals");
  EXPECT_STREQ(polyData->GetPointData()->GetTCoords()->GetName(), "UV");

  vtkNew<vtkIdList> ids;
  for (vtkIdType f = 0; f < polyData->GetNumberOfCells(); ++f)
  {
    polyData->GetCellPoints(f, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(
        ids->GetId(k), sphere.faces[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)]);
    }
  }
  double uv[2];
  polyData->GetPointData()->GetTCoords()->GetTuple(7, uv);
  EXPECT_FLOAT_EQ(static_cast<float>(uv[0]), sphere.uvs[7].x);
  EXPECT_FLOAT_EQ(static_cast<float>(uv[1]), sphere.uvs[7].y);
}

TEST(VtkHairMeshConversion, RoundTripKeepsEverything)
{
  const hair::TriangleMesh sphere = follicle::test::makeSphere(1.5f, 5, 7);
  const hair::PolygonSoup soup = follicle::toPolygonSoup(follicle::toPolyData(sphere), "sphere");
  EXPECT_EQ(soup.source, "sphere");
  ASSERT_EQ(soup.positions.size(), sphere.positions.size());
  ASSERT_EQ(soup.normals.size(), sphere.normals.size());
  ASSERT_EQ(soup.uvs.size(), sphere.uvs.size());
  ASSERT_EQ(soup.polygons.size(), sphere.faces.size());
  for (std::size_t i = 0; i < soup.positions.size(); ++i)
  {
    EXPECT_EQ(soup.positions[i], sphere.positions[i]);
    EXPECT_EQ(soup.normals[i], sphere.normals[i]);
    EXPECT_EQ(soup.uvs[i], sphere.uvs[i]);
  }
  for (std::size_t f = 0; f < soup.polygons.size(); ++f)
  {
    const std::vector<std::uint32_t> expected(sphere.faces[f].begin(), sphere.faces[f].end());
    EXPECT_EQ(soup.polygons[f], expected);
  }
}

TEST(VtkHairMeshConversion, MeshWithoutNormalsOrUVs)
{
  hair::TriangleMesh mesh;
  mesh.positions = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } };
  mesh.faces = { { 0, 1, 2 } };
  vtkSmartPointer<vtkPolyData> polyData = follicle::toPolyData(mesh);
  EXPECT_EQ(polyData->GetPointData()->GetNormals(), nullptr);
  EXPECT_EQ(polyData->GetPointData()->GetTCoords(), nullptr);
  const hair::PolygonSoup soup = follicle::toPolygonSoup(polyData);
  EXPECT_TRUE(soup.normals.empty());
  EXPECT_TRUE(soup.uvs.empty());
  EXPECT_EQ(soup.polygons.size(), 1u);
}

TEST(VtkHairMeshConversion, PolygonsAndStripsBecomePolygons)
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 6; ++i)
  {
    points->InsertNextPoint(i % 2, i / 2, 0.0);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = { 0, 1, 3, 2 };
  polys->InsertNextCell(4, quad);
  vtkNew<vtkCellArray> strips;
  // Points 0..5 zigzag up a ladder: four triangles, all counter-clockwise seen from +Z.
  const vtkIdType strip[6] = { 0, 1, 2, 3, 4, 5 };
  strips->InsertNextCell(6, strip);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 5 };
  lines->InsertNextCell(2, line);
  vtkNew<vtkPolyData> polyData;
  polyData->SetPoints(points);
  polyData->SetPolys(polys);
  polyData->SetStrips(strips);
  polyData->SetLines(lines);

  const hair::PolygonSoup soup = follicle::toPolygonSoup(polyData);
  ASSERT_EQ(soup.polygons.size(), 5u);
  EXPECT_EQ(soup.polygons[0], (std::vector<std::uint32_t>{ 0, 1, 3, 2 }));
  for (std::size_t f = 1; f < 5; ++f)
  {
    const auto& t = soup.polygons[f];
    ASSERT_EQ(t.size(), 3u);
    const glm::vec3 n = glm::cross(
      soup.positions[t[1]] - soup.positions[t[0]], soup.positions[t[2]] - soup.positions[t[0]]);
    EXPECT_GT(n.z, 0.0f) << "strip triangle " << f - 1 << " lost the strip's orientation";
  }
}

TEST(VtkHairMeshConversion, NullPolyDataThrows)
{
  EXPECT_THROW(follicle::toPolygonSoup(nullptr, "nothing"), hair::Error);
}
