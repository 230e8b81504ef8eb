#include "CameraViews.h"

#include "hair/core/Error.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <cmath>
#include <numbers>

namespace follicle
{
ViewDirection viewDirection(const std::string& view)
{
  if (view == "front")
  {
    return { { -1, 0, 0 }, { 0, 1, 0 } };
  }
  if (view == "back")
  {
    return { { 1, 0, 0 }, { 0, 1, 0 } };
  }
  if (view == "left")
  {
    return { { 0, 0, 1 }, { 0, 1, 0 } };
  }
  if (view == "right")
  {
    return { { 0, 0, -1 }, { 0, 1, 0 } };
  }
  if (view == "top")
  {
    return { { 0, 1, 0 }, { -1, 0, 0 } };
  }
  if (view == "oblique")
  {
    // As hair::viewDirection("oblique") (hair/render/Camera.h, which this module does not
    // link): from the front (−X) and kObliqueElevationDegrees (35°) above.
    const double elevation = 35.0 * std::numbers::pi / 180.0;
    const double c = std::cos(elevation);
    const double s = std::sin(elevation);
    return { { -c, s, 0 }, { s, c, 0 } };
  }
  throw hair::Error(
    "unknown view '" + view + "' (expected front, back, left, right, top or oblique)");
}

void frameBounds(vtkRenderer* renderer,
  const double bounds[6],
  const ViewDirection& view,
  double zoom)
{
  const double centre[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + view.towardsCamera[0],
    centre[1] + view.towardsCamera[1],
    centre[2] + view.towardsCamera[2]);
  camera->SetViewUp(view.up[0], view.up[1], view.up[2]);
  // ResetCamera keeps the view direction and moves back until the bounds fit.
  renderer->ResetCamera(bounds);
  camera->Zoom(zoom);
  renderer->ResetCameraClippingRange(bounds);
}
} // namespace follicle
