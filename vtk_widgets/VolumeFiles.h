#pragma once
/**
 * @file VolumeFiles.h
 * @brief Reads and writes the scalar volumes Follicle extracts isosurfaces from.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/iso/ScalarField.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkDataSet;
class vtkImageData;

namespace follicle
{
/**
 * Reads @p path with vtkHairVolumeReader (.vti, .mha / .mhd, .vts: see there) and turns the data
 * set into a volume with toVolume(): image data → a regular grid (an image whose direction
 * matrix is not the identity becomes hexahedra, so it keeps its placement); a structured grid →
 * a curvilinear grid as hexahedra, nodes closer than 1e-9 of the grid's size merged (the seam
 * of a periodic grid). `.vtu` and legacy `.vtk` are unstructured finite elements
 * (readUnstructuredVolume, UnstructuredGrids.h).
 *
 * The field is the point array named @p array, else the point scalars, else the only
 * one-component point array (pointField); it is read as float. Before any reader allocates,
 * the header's claimed size is checked against the file and the memory (hair::checkVolumeFile);
 * any error event of the reader counts as a failure.
 * @throws hair::Error "<path>: <problem>" for a missing file, an unknown extension, a header
 * claiming more than the file holds or the machine has, a reader error, no point scalars (or
 * only cell data, or several arrays and none named, or no array of that name), a field with
 * more than one component, fewer than 2 points along an axis (not a 3D volume), a bad or
 * degenerate cell, or non-finite values.
 */
VTKHAIRWIDGETS_EXPORT hair::Volume readVolumeFile(const std::string& path,
  const std::string& array = {});

/// The same as readVolumeFile, for a data set already in memory; @p source names it in errors.
VTKHAIRWIDGETS_EXPORT hair::Volume toVolume(vtkDataSet* data,
  const std::string& source,
  const std::string& array = {});

/// The regular grid as VTK image data with its values as the point scalars "values".
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkImageData> toImageData(const hair::RegularGrid& grid);

/// Writes @p grid as .vti (binary XML) or .mha (MetaImage), by the extension, atomically.
/// @throws hair::Error naming @p path when it cannot be written or the extension is unknown.
VTKHAIRWIDGETS_EXPORT void writeVolumeFile(const hair::RegularGrid& grid, const std::string& path);
} // namespace follicle
