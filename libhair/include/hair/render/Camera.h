#pragma once
/**
 * @file Camera.h
 * @brief The named views of Follicle's renders and the camera that frames a box in one, the
 * same for the VTK renderer and the path tracer.
 *
 * Views, for a model with Y up facing −X (as Follicle's default head does):
 * - "front": the camera on the −X side looking along +X, at the face;
 * - "back":  on the +X side looking along −X;
 * - "left":  on the +Z side looking along −Z, at the subject's left side;
 * - "right": on the −Z side looking along +Z, at the subject's right side;
 * - "top":   above (+Y) looking down −Y, with the face (−X) at the top of the image;
 * - "oblique": from the front and kObliqueElevationDegrees (35°) above, looking down at the
 *   model (the torus's and the cylinder's default view: their ring or opening shows).
 * Y is up in every view but "top" (in "oblique", Y tilted towards the camera's forward).
 * vtk_widgets/CameraViews.h holds the same views for VTK: keep the two the same.
 */
#include <glm/vec3.hpp>

#include <string>

namespace hair
{
/// A named view: where the camera is seen from the focal point, and which way is up.
struct ViewDirection
{
  glm::vec3 towardsCamera{ -1.0f, 0.0f, 0.0f }; ///< unit, from the focal point to the camera
  glm::vec3 up{ 0.0f, 1.0f, 0.0f };
};

/// How far above the horizon the "oblique" view looks from, in degrees.
inline constexpr float kObliqueElevationDegrees = 35.0f;

/// The view called @p name. @throws hair::Error for any other name.
ViewDirection viewDirection(const std::string& name);

/// A perspective pinhole camera; the view angle is vertical, as VTK's.
struct PinholeCamera
{
  glm::vec3 position{ 0.0f, 0.0f, 1.0f };
  glm::vec3 focalPoint{ 0.0f };
  glm::vec3 up{ 0.0f, 1.0f, 0.0f };
  float viewAngleDegrees = 30.0f;
};

/**
 * The camera VTK's vtkRenderer::ResetCamera(bounds) and vtkCamera::Zoom(zoom) give for @p view:
 * focal point at the box's centre, backed off along the view until the box's bounding sphere
 * fits the view angle of 30° (the narrower of the two angles of a @p width × @p height image),
 * then the angle divided by @p zoom. An empty box (min > max) frames the unit sphere.
 */
PinholeCamera frameBox(const glm::vec3& boxMin,
  const glm::vec3& boxMax,
  const ViewDirection& view,
  double zoom,
  int width,
  int height);
} // namespace hair
