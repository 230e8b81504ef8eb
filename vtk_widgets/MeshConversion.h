#pragma once
/**
 * @file MeshConversion.h
 * @brief Conversions between libhair's meshes and vtkPolyData.
 *
 * libhair knows nothing of VTK; these are the only places where its meshes cross over.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/surface/PolygonSoup.h"
#include "hair/surface/TriangleMesh.h"

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace follicle
{
/**
 * A new vtkPolyData holding @p mesh: float points, one triangle cell per face, and, where the
 * mesh has them, point normals ("Normals", set as the active normals) and UVs ("UV", set as the
 * active texture coordinates). Face indices are not checked: validate the mesh first.
 */
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkPolyData> toPolyData(const hair::TriangleMesh& mesh);

/**
 * A new vtkPolyData holding @p soup: float points, one polygon cell per polygon (in order), and
 * point normals ("Normals") and UVs ("UV") as the active normals and texture coordinates where
 * the soup has one per point. Indices are not checked. toPolygonSoup() of the result gives
 * @p soup back exactly (but its source).
 */
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkPolyData> toPolyData(const hair::PolygonSoup& soup);

/**
 * A polygon soup from @p polyData: its points, its polygons, and its triangle strips split into
 * triangles (keeping their orientation; degenerate strip triangles dropped). Vertices and lines
 * are ignored. Active point normals (3 components) and texture coordinates (first 2
 * components) are copied if present. @p source names the soup in later error messages.
 * @throws hair::Error for a null input or one with more points than 32-bit indices address.
 */
VTKHAIRWIDGETS_EXPORT hair::PolygonSoup toPolygonSoup(vtkPolyData* polyData,
  const std::string& source = {});
} // namespace follicle
