#pragma once
/**
 * @file SurfaceTexture.h
 * @brief A style map shown on the surface: its image as a VTK texture image, and the surface's
 * texture coordinates for it.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkSmartPointer.h>

#include <glm/vec2.hpp>

#include <vector>

class vtkImageData;

namespace hair
{
class Image;
struct ResolvedMapping;
struct TriangleMesh;
} // namespace hair

namespace follicle
{
/**
 * Per-vertex texture coordinates of @p mesh under @p mapping, to show a map on the surface:
 * the mesh's own UVs for explicit-UV and parametric mappings (empty if it has none), the
 * mapping's (u, v) for cylindrical and spherical ones. Per vertex, not per face: faces across
 * the u = 0/1 seam of a wrapping mapping interpolate u backwards across the whole map and show
 * a smeared strip there. Acceptable for a preview; growth uses the per-face, unwrapped UVs.
 */
VTKHAIRWIDGETS_EXPORT std::vector<glm::vec2> surfaceTextureCoordinates(
  const hair::TriangleMesh& mesh,
  const hair::ResolvedMapping& mapping);

/// @p image (display values in [0, 1]; one channel is shown grey) as an 8-bit RGB
/// vtkImageData; rows are bottom-up in both, so texture v = 0 is row 0 as in libhair.
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkImageData> toVtkImage(const hair::Image& image);
} // namespace follicle
