#pragma once
/**
 * @file MeshFiles.h
 * @brief Reads a surface mesh file of any format Follicle accepts into a hair::PolygonSoup.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/surface/PolygonSoup.h"

#include <string>

namespace follicle
{
/**
 * Reads @p path, choosing the reader by its extension (case-insensitive):
 * - .obj: vtkOBJReader (keeps texture coordinates and normals),
 * - .ply: vtkPLYReader,
 * - .stl: vtkSTLReader (duplicate points merged),
 * - .vtp: vtkXMLPolyDataReader,
 * - .off: hair::readOff (VTK 9.1 has no OFF reader).
 *
 * The soup's source is @p path. VTK readers report trouble through error events and often
 * carry on with partial output, so any error event on the reader or its executive counts as a
 * failure, and so does a result without points or polygons. VTK 9.1's PLY reader crashes on
 * truncated files and its OBJ reader reads bad numbers as 0, so PLY and OBJ files are checked
 * first. Unlike a bare PolygonSoup, the result has finite positions and every polygon index
 * is < #V.
 * @throws hair::Error "<path>: <problem>" for a missing file, an unknown extension, a reader
 * error, a malformed or truncated file, an out-of-range index or an empty result.
 */
VTKHAIRWIDGETS_EXPORT hair::PolygonSoup readMeshFile(const std::string& path);
} // namespace follicle
