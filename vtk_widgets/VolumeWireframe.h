#pragma once
/**
 * @file VolumeWireframe.h
 * @brief The style's collision ellipsoid (hair::BoundingVolume) as polygons to draw.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace hair
{
struct BoundingVolume;
}

namespace follicle
{
/// The unit sphere mapped onto @p volume (x → centre + axes · (radii ∘ x)), 32 × 16 facets.
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkPolyData> volumeWireframe(
  const hair::BoundingVolume& volume);
} // namespace follicle
