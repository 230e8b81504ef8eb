#include "UnstructuredGrids.h"
#include "FileExtension.h"
#include "VolumeFiles.h"
#include "VtkErrorCollector.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataSetReader.h>
#include <vtkExecutive.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <filesystem>
#include <new>

namespace follicle
{
namespace
{

std::string arrayNames(vtkFieldData* data)
{
  std::string names;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    const char* name = data->GetArrayName(a);
    names += (names.empty() ? "" : ", ") + std::string(name != nullptr ? name : "(unnamed)");
  }
  return names;
}

const char* kReadableCells =
  "Follicle reads tetrahedra, pyramids, wedges, hexahedra, quadratic tetrahedra and "
  "hexahedra, triquadratic hexahedra, and Lagrange tetrahedra and hexahedra of order 1 to 3";
} // namespace

vtkDataArray* pointField(vtkDataSet* data, const std::string& source, const std::string& array)
{
  vtkPointData* points = data->GetPointData();
  vtkCellData* cells = data->GetCellData();
  vtkDataArray* field = nullptr;
  if (!array.empty())
  {
    field = points->GetArray(array.c_str());
    if (field == nullptr)
    {
      if (cells->GetArray(array.c_str()) != nullptr)
      {
        throw hair::Error(source + ": '" + array +
          "' is cell data (one value per cell); Follicle needs a field on the points (nodes)");
      }
      throw hair::Error(source + ": has no point array '" + array + "'" +
        (points->GetNumberOfArrays() > 0 ? " (its point arrays: " + arrayNames(points) + ")"
                                         : " (it has no point arrays)"));
    }
  }
  else
  {
    field = points->GetScalars();
    if (field == nullptr)
    {
      vtkDataArray* only = nullptr;
      int candidates = 0;
      for (int a = 0; a < points->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* candidate = points->GetArray(a);
        if (candidate != nullptr && candidate->GetNumberOfComponents() == 1)
        {
          only = candidate;
          ++candidates;
        }
      }
      if (candidates > 1)
      {
        throw hair::Error(source + ": " + std::to_string(candidates) + " point arrays (" +
          arrayNames(points) +
          ") and none marked as the scalars: cannot tell which field to use (name one with "
          "--array NAME)");
      }
      if (candidates == 0)
      {
        throw hair::Error(source +
          (cells->GetNumberOfArrays() > 0
              ? ": has cell data only (" + arrayNames(cells) +
                "); Follicle needs a scalar field on the points"
              : std::string(": has no point scalars (no field to extract an isosurface from)")));
      }
      field = only;
    }
  }
  if (field->GetNumberOfComponents() != 1)
  {
    throw hair::Error(source + ": the point field '" +
      std::string(field->GetName() != nullptr ? field->GetName() : "") + "' has " +
      std::to_string(field->GetNumberOfComponents()) + " components; an isosurface needs one");
  }
  return field;
}

hair::ElementMesh toElementMesh(vtkUnstructuredGrid* grid,
  const std::string& source,
  const std::string& array)
{
  vtkDataArray* field = pointField(grid, source, array);
  const vtkIdType pointCount = grid->GetNumberOfPoints();
  if (pointCount > vtkIdType{ 0x7fffffff })
  {
    throw hair::Error(source + ": more than 2^31 points");
  }
  hair::ElementMesh mesh;
  mesh.nodes.resize(static_cast<std::size_t>(pointCount));
  mesh.values.resize(static_cast<std::size_t>(pointCount));
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    mesh.nodes[static_cast<std::size_t>(i)] = glm::dvec3(p[0], p[1], p[2]);
    mesh.values[static_cast<std::size_t>(i)] = static_cast<float>(field->GetComponent(i, 0));
  }
  vtkCellArray* cells = grid->GetCells();
  vtkDataArray* degrees = grid->GetCellData()->GetHigherOrderDegrees();
  const vtkIdType cellCount = grid->GetNumberOfCells();
  mesh.types.reserve(static_cast<std::size_t>(cellCount));
  mesh.offsets.reserve(static_cast<std::size_t>(cellCount) + 1);
  if (cells != nullptr)
  {
    mesh.connectivity.reserve(static_cast<std::size_t>(cells->GetNumberOfConnectivityIds()));
  }
  std::vector<std::uint32_t> nodes;
  const auto iterator = vtk::TakeSmartPointer(cells != nullptr ? cells->NewIterator() : nullptr);
  vtkIdType c = 0;
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell(), ++c)
  {
    const int type = grid->GetCellType(c);
    if (!hair::isSupportedCellType(type))
    {
      throw hair::Error(source + ": cell " + std::to_string(c) + " is a " +
        (type == VTK_EMPTY_CELL ? std::string("empty cell")
                                : "cell of VTK type " + std::to_string(type)) +
        "; " + kReadableCells);
    }
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    iterator->GetCurrentCell(count, ids);
    if (type == VTK_LAGRANGE_HEXAHEDRON && degrees != nullptr &&
      degrees->GetNumberOfComponents() == 3)
    {
      double d[3];
      degrees->GetTuple(c, d);
      if (d[0] != d[1] || d[1] != d[2])
      {
        throw hair::Error(source + ": cell " + std::to_string(c) +
          " is a Lagrange hexahedron of orders " + std::to_string(static_cast<int>(d[0])) + " x " +
          std::to_string(static_cast<int>(d[1])) + " x " + std::to_string(static_cast<int>(d[2])) +
          "; Follicle reads the same order along each axis");
      }
    }
    nodes.resize(static_cast<std::size_t>(count));
    for (vtkIdType k = 0; k < count; ++k)
    {
      if (ids[k] < 0 || ids[k] >= pointCount)
      {
        throw hair::Error(source + ": cell " + std::to_string(c) + " refers to point " +
          std::to_string(ids[k]) + " of " + std::to_string(pointCount));
      }
      nodes[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(ids[k]);
    }
    mesh.addCell(static_cast<hair::CellType>(type), nodes);
  }
  if (mesh.cellCount() == 0)
  {
    throw hair::Error(source + ": the grid has no cells");
  }
  hair::validateField(mesh, source);
  return mesh;
}

vtkSmartPointer<vtkUnstructuredGrid> toUnstructuredGrid(const hair::ElementMesh& mesh,
  const std::string& name,
  const std::vector<std::pair<std::string, const std::vector<float>*>>& extra)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.nodes.size()));
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
  {
    const glm::dvec3& p = mesh.nodes[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  grid->SetPoints(points);
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  offsets->SetNumberOfTuples(static_cast<vtkIdType>(mesh.offsets.size()));
  for (std::size_t i = 0; i < mesh.offsets.size(); ++i)
  {
    offsets->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(mesh.offsets[i]));
  }
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(mesh.connectivity.size()));
  for (std::size_t i = 0; i < mesh.connectivity.size(); ++i)
  {
    connectivity->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(mesh.connectivity[i]));
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfTuples(static_cast<vtkIdType>(mesh.types.size()));
  for (std::size_t i = 0; i < mesh.types.size(); ++i)
  {
    types->SetValue(static_cast<vtkIdType>(i), static_cast<unsigned char>(mesh.types[i]));
  }
  grid->SetCells(types, cells);
  const auto addArray =
    [&](const std::string& arrayName, const std::vector<float>& values, bool scalars)
  {
    vtkNew<vtkFloatArray> a;
    a->SetName(arrayName.c_str());
    a->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
    std::copy(values.begin(), values.end(), a->GetPointer(0));
    if (scalars)
    {
      grid->GetPointData()->SetScalars(a);
    }
    else
    {
      grid->GetPointData()->AddArray(a);
    }
  };
  addArray(name, mesh.values, true);
  for (const auto& [arrayName, values] : extra)
  {
    if (values == nullptr || values->size() != mesh.nodes.size())
    {
      throw hair::Error("unstructured grid: the point array '" + arrayName + "' has " +
        std::to_string(values != nullptr ? values->size() : 0) + " values for " +
        std::to_string(mesh.nodes.size()) + " nodes");
    }
    addArray(arrayName, *values, false);
  }
  return grid;
}

void writeUnstructuredGrid(const hair::ElementMesh& mesh,
  const std::string& path,
  const std::string& name,
  const std::vector<std::pair<std::string, const std::vector<float>*>>& extra)
{
  const vtkSmartPointer<vtkUnstructuredGrid> grid = toUnstructuredGrid(mesh, name, extra);
  const std::filesystem::path temporary = hair::temporarySiblingPath(path);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(temporary.string().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToBinary();
  VtkErrorCollector errors;
  errors.observe(writer);
  if (writer->Write() == 0 || errors.failed())
  {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw hair::Error(path + ": cannot write the unstructured grid");
  }
  hair::replaceWithTemporary(temporary, path);
}

hair::Volume readUnstructuredVolume(const std::string& path, const std::string& array)
{
  const std::string extension = lowerExtension(path);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtu")
  {
    auto xml = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkDataSetReader>::New();
    legacy->SetFileName(path.c_str());
    // Every array, not only the first SCALARS: --array may name any.
    legacy->ReadAllScalarsOn();
    legacy->ReadAllVectorsOn();
    legacy->ReadAllFieldsOn();
    reader = legacy;
  }
  else
  {
    throw hair::Error(path + ": not an unstructured grid (.vtu or .vtk)");
  }
  VtkErrorCollector errors;
  errors.observe(reader);
  errors.observe(reader->GetExecutive());
  try
  {
    reader->Update();
  }
  catch (const std::bad_alloc&)
  {
    throw hair::Error(path + ": too large to read into this machine's memory");
  }
  if (errors.failed())
  {
    throw hair::Error(path + ": cannot read: " + errors.message());
  }
  vtkDataObject* output = reader->GetOutputDataObject(0);
  auto* data = vtkDataSet::SafeDownCast(output);
  if (data == nullptr || data->GetNumberOfPoints() == 0)
  {
    throw hair::Error(path + ": the file holds no points");
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    hair::Volume volume;
    volume.source = path;
    volume.elements = toElementMesh(grid, path, array);
    return volume;
  }
  if (vtkImageData::SafeDownCast(data) != nullptr ||
    vtkStructuredGrid::SafeDownCast(data) != nullptr)
  {
    return toVolume(data, path, array);
  }
  throw hair::Error(path + ": holds a " + std::string(data->GetClassName()) +
    ", not a volume (Follicle reads unstructured grids, structured grids and images)");
}
} // namespace follicle
