#pragma once
/**
 * @file MeshFiles.h
 * @brief Reads a surface mesh file of any format Follicle accepts into a hair::PolygonSoup, for
 * callers that want libhair's types and a thrown hair::Error (the pipeline's way is
 * vtkHairMeshReader).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/surface/PolygonSoup.h"

#include <string>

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
} // namespace follicle
