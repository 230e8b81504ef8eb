#pragma once
/**
 * @file MeshFiles.h
 * @brief Reads a surface mesh file of any format Follicle accepts into a hair::PolygonSoup, for
 * callers that want libhair's types and a thrown hair::Error (the pipeline's way is
 * vtkHairMeshReader).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/surface/PolygonSoup.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace follicle
{
/**
 * Reads @p path with vtkHairMeshReader (see there: the formats, by extension, and the checks)
 * and returns the mesh as a soup whose source is @p path. Unlike a bare PolygonSoup, the result
 * has finite positions and every polygon index is < #V.
 * @throws hair::Error "<path>: <problem>" (vtkHairMeshReader::GetErrorMessage()) for a missing
 * file, an unknown extension, a reader error, a malformed or truncated file, an out-of-range
 * index or an empty result.
 */
VTKHAIRWIDGETS_EXPORT hair::PolygonSoup readMeshFile(const std::string& path);

/**
 * The point-data array @p array of the VTK XML poly data file @p path (a .vtp, as readMeshFile
 * reads it: the same points in the same order), one 3-vector a point: a blend shape's
 * per-vertex displacement, for instance.
 * @throws hair::Error naming @p path for a file that is not a readable .vtp, no array of that
 * name (the file's point arrays are listed), an array of other than 3 components, or a value
 * that is not finite (naming its point).
 */
VTKHAIRWIDGETS_EXPORT std::vector<glm::vec3> readPointVectors(const std::string& path,
  const std::string& array);
} // namespace follicle
