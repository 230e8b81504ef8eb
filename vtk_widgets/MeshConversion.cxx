#include "MeshConversion.h"

#include "hair/core/Error.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace follicle
{
namespace
{
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "glm::vec3 must be three packed floats");
static_assert(sizeof(glm::vec2) == 2 * sizeof(float), "glm::vec2 must be two packed floats");

/// A float array holding a copy of @p values, @p Components floats per tuple.
template<int Components, typename Vec>
vtkSmartPointer<vtkFloatArray> floatArray(const std::vector<Vec>& values, const char* name)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(Components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  if (!values.empty())
  {
    std::memcpy(array->GetPointer(0), values.data(), values.size() * sizeof(Vec));
  }
  return array;
}
} // namespace

vtkSmartPointer<vtkPolyData> toPolyData(const hair::TriangleMesh& mesh)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(floatArray<3>(mesh.positions, "Points"));

  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfTuples(3 * static_cast<vtkIdType>(mesh.faces.size()));
  vtkIdType* ids = connectivity->GetPointer(0);
  for (const auto& face : mesh.faces)
  {
    *ids++ = face[0];
    *ids++ = face[1];
    *ids++ = face[2];
  }
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  triangles->SetData(3, connectivity);

  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(triangles);
  if (mesh.hasNormals())
  {
    polyData->GetPointData()->SetNormals(floatArray<3>(mesh.normals, "Normals"));
  }
  if (mesh.hasUVs())
  {
    polyData->GetPointData()->SetTCoords(floatArray<2>(mesh.uvs, "UV"));
  }
  return polyData;
}

vtkSmartPointer<vtkPolyData> toPolyData(const hair::PolygonSoup& soup)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(floatArray<3>(soup.positions, "Points"));

  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(soup.polygons.size()) + 1);
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType corners = 0;
  *offset++ = 0;
  for (const auto& polygon : soup.polygons)
  {
    corners += static_cast<vtkIdType>(polygon.size());
    *offset++ = corners;
  }
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfTuples(corners);
  vtkIdType* ids = connectivity->GetPointer(0);
  for (const auto& polygon : soup.polygons)
  {
    ids = std::copy(polygon.begin(), polygon.end(), ids);
  }
  auto polygons = vtkSmartPointer<vtkCellArray>::New();
  polygons->SetData(offsets, connectivity);

  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(polygons);
  if (!soup.normals.empty() && soup.normals.size() == soup.positions.size())
  {
    polyData->GetPointData()->SetNormals(floatArray<3>(soup.normals, "Normals"));
  }
  if (!soup.uvs.empty() && soup.uvs.size() == soup.positions.size())
  {
    polyData->GetPointData()->SetTCoords(floatArray<2>(soup.uvs, "UV"));
  }
  return polyData;
}

hair::PolygonSoup toPolygonSoup(vtkPolyData* polyData, const std::string& source)
{
  const std::string name = source.empty() ? std::string("poly data") : source;
  if (!polyData)
  {
    throw hair::Error(name + ": no poly data");
  }
  const vtkIdType pointCount = polyData->GetNumberOfPoints();
  if (pointCount > static_cast<vtkIdType>(std::numeric_limits<std::uint32_t>::max()))
  {
    throw hair::Error(name + ": too many points for 32-bit indices");
  }

  hair::PolygonSoup soup;
  soup.source = source;
  soup.positions.resize(static_cast<std::size_t>(pointCount));
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    double p[3];
    polyData->GetPoint(i, p);
    soup.positions[static_cast<std::size_t>(i)] = glm::vec3(p[0], p[1], p[2]);
  }

  if (vtkCellArray* polys = polyData->GetPolys())
  {
    soup.polygons.reserve(static_cast<std::size_t>(polys->GetNumberOfCells()));
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size = 0;
      const vtkIdType* cell = nullptr;
      it->GetCurrentCell(size, cell);
      if (size < 3)
      {
        continue;
      }
      soup.polygons.emplace_back(cell, cell + size);
    }
  }
  if (vtkCellArray* strips = polyData->GetStrips())
  {
    auto it = vtk::TakeSmartPointer(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size = 0;
      const vtkIdType* cell = nullptr;
      it->GetCurrentCell(size, cell);
      for (vtkIdType i = 0; i + 2 < size; ++i)
      {
        // Every other strip triangle is wound the other way; swapping its first two corners
        // gives all of them the strip's orientation.
        const bool odd = (i % 2) != 0;
        const vtkIdType a = odd ? cell[i + 1] : cell[i];
        const vtkIdType b = odd ? cell[i] : cell[i + 1];
        const vtkIdType c = cell[i + 2];
        if (a == b || b == c || a == c)
        {
          continue;
        }
        soup.polygons.push_back({ static_cast<std::uint32_t>(a),
          static_cast<std::uint32_t>(b),
          static_cast<std::uint32_t>(c) });
      }
    }
  }

  vtkPointData* pointData = polyData->GetPointData();
  vtkDataArray* normals = pointData->GetNormals();
  if (normals && normals->GetNumberOfComponents() == 3 &&
    normals->GetNumberOfTuples() == pointCount)
  {
    soup.normals.resize(static_cast<std::size_t>(pointCount));
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      double n[3];
      normals->GetTuple(i, n);
      soup.normals[static_cast<std::size_t>(i)] = glm::vec3(n[0], n[1], n[2]);
    }
  }
  vtkDataArray* tcoords = pointData->GetTCoords();
  if (tcoords && tcoords->GetNumberOfComponents() >= 2 &&
    tcoords->GetNumberOfTuples() == pointCount)
  {
    soup.uvs.resize(static_cast<std::size_t>(pointCount));
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      soup.uvs[static_cast<std::size_t>(i)] =
        glm::vec2(tcoords->GetComponent(i, 0), tcoords->GetComponent(i, 1));
    }
  }
  return soup;
}
} // namespace follicle
