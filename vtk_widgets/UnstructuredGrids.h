#pragma once
/**
 * @file UnstructuredGrids.h
 * @brief Finite-element volumes as VTK holds them: unstructured grids (.vtu, legacy .vtk) to and
 * from hair::ElementMesh, and the choice of the point field a volume's isosurface is taken of.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/iso/ElementMesh.h"
#include "hair/iso/ScalarField.h"

#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkUnstructuredGrid;

namespace follicle
{
/**
 * @brief The point field of @p data an isosurface is taken of: the point array named @p array,
 * or (empty name) the point scalars, else the only one-component point array.
 * @throws hair::Error naming @p source: no such point array (the arrays there are named), the
 * array is cell data (Follicle needs values on the points), several candidate arrays and none
 * named, no point data at all, or more than one component.
 */
VTKHAIRWIDGETS_EXPORT vtkDataArray* pointField(vtkDataSet* data,
  const std::string& source,
  const std::string& array = {});

/**
 * @brief An unstructured grid as an element mesh, its field pointField(grid, source, array).
 *
 * Cells must be 3D cells of the types ElementMesh.h lists (linear tetrahedra, pyramids, wedges,
 * hexahedra; quadratic tetrahedra and hexahedra, triquadratic hexahedra; Lagrange tetrahedra
 * and hexahedra of order 1 to 3, isotropic): node order is VTK's, kept as is.
 * @throws hair::Error naming @p source and the cell: another cell type (its name and VTK
 * number), a node count that fits no such cell, a Lagrange hexahedron of different orders
 * along its axes, or the checks of hair::validateField (degenerate elements).
 */
VTKHAIRWIDGETS_EXPORT hair::ElementMesh toElementMesh(vtkUnstructuredGrid* grid,
  const std::string& source,
  const std::string& array = {});

/// An element mesh as an unstructured grid: its values as the point scalars @p name, and each
/// of @p extra (one value per node) as a further point array.
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkUnstructuredGrid> toUnstructuredGrid(
  const hair::ElementMesh& mesh,
  const std::string& name = "values",
  const std::vector<std::pair<std::string, const std::vector<float>*>>& extra = {});

/// Writes toUnstructuredGrid(mesh, name, extra) as a binary, compressed .vtu, atomically.
/// @throws hair::Error naming @p path when it cannot be written.
VTKHAIRWIDGETS_EXPORT void writeUnstructuredGrid(const hair::ElementMesh& mesh,
  const std::string& path,
  const std::string& name = "values",
  const std::vector<std::pair<std::string, const std::vector<float>*>>& extra = {});

/**
 * @brief Reads a .vtu (vtkXMLUnstructuredGridReader) or a legacy .vtk (vtkDataSetReader:
 * unstructured grid, structured grid or structured points) into a volume; @p array names the
 * point field (pointField). Called by readVolumeFile.
 * @throws hair::Error naming @p path: a reader error, a data set of another kind, an empty
 * grid, and what toElementMesh and pointField refuse.
 */
VTKHAIRWIDGETS_EXPORT hair::Volume readUnstructuredVolume(const std::string& path,
  const std::string& array = {});
} // namespace follicle
