#pragma once
/**
 * @file CameraViews.h
 * @brief The named views of Follicle's off-screen renders ("front", "back", "left", "right",
 * "top") and a camera framing a box from one of them.
 *
 * Views, for a model with Y up facing −X (as Follicle's default head does):
 * - "front": the camera on the −X side looking along +X, at the face;
 * - "back":  on the +X side looking along −X;
 * - "left":  on the +Z side looking along −Z, at the subject's left side;
 * - "right": on the −Z side looking along +Z, at the subject's right side;
 * - "top":   above (+Y) looking down −Y, with the face (−X) at the top of the image;
 * - "oblique": from the front and 35° above, looking down at the model (the torus's and the
 *   cylinder's default view: their ring or opening shows).
 * Y is up in every view but "top" (in "oblique", Y tilted towards the camera's forward).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include <array>
#include <string>

class vtkRenderer;

namespace follicle
{
/// A view: where the camera is seen from the focal point, and which way is up.
struct ViewDirection
{
  std::array<double, 3> towardsCamera; ///< from the focal point to the camera
  std::array<double, 3> up;
};

/// The view called @p view.
/// @throws hair::Error "unknown view '<view>' (expected front, back, left, right, top or
/// oblique)".
VTKHAIRWIDGETS_EXPORT ViewDirection viewDirection(const std::string& view);

/**
 * Aims @p renderer's active camera at the centre of @p bounds (xmin, xmax, ymin, ymax, zmin,
 * zmax) from @p view, moves it back until the bounds fit (vtkRenderer::ResetCamera, which keeps
 * the direction), zooms by @p zoom (vtkCamera::Zoom: > 1 moves in) and sets the clipping range
 * from the bounds.
 */
VTKHAIRWIDGETS_EXPORT void frameBounds(vtkRenderer* renderer,
  const double bounds[6],
  const ViewDirection& view,
  double zoom);
} // namespace follicle
