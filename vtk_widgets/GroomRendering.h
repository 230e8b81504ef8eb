#pragma once
/**
 * @file GroomRendering.h
 * @brief Off-screen rendering of a groom on its surface, for the command-line tool and tests.
 *
 * Debian's VTK 9.1 is built for X only: even off-screen rendering needs an X server, so run
 * under `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"` where there is no display. Without
 * DISPLAY these functions throw instead of letting VTK abort (OffscreenRender.h).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/style/Style.h"
#include "hair/surface/BoundingVolume.h"

#include <vtkSmartPointer.h>

#include <glm/vec2.hpp> // for RenderExtras::surfaceUVs

#include <array>
#include <optional>
#include <string>
#include <vector>

class vtkImageData;

namespace hair
{
class Groom;
class Image;
struct TriangleMesh;
} // namespace hair

class vtkHairStrandActor;

namespace follicle
{
/// How strands are shaded.
enum class StrandShading
{
  Flat,      ///< unlit, each strand in its colour (VTK's own lines)
  KajiyaKay, ///< Kajiya-Kay lit by a headlight and a key light (vtkHairStrandActor)
  Marschner  ///< Marschner's lobes, the key light through the hair's own shadow (the same)
};

/// "flat", "kajiya-kay" or "marschner"; nothing for anything else.
VTKHAIRWIDGETS_EXPORT std::optional<StrandShading> parseStrandShading(const std::string& name);

/**
 * @brief What renderToImage() and renderToPng() draw, and how.
 *
 * The view is one of CameraViews.h's ("front", "back", "left", "right", "top"). The camera
 * frames the bounding box of everything drawn, centred on its centre; zoom > 1 then moves in
 * (VTK's vtkCamera::Zoom).
 */
struct RenderOptions
{
  int width = 800;
  int height = 800;
  std::string view = "front";
  double zoom = 1.0;
  std::array<double, 3> background{ 0.1, 0.1, 0.12 };   ///< RGB in [0, 1]
  std::array<double, 3> skinColour{ 0.87, 0.72, 0.63 }; ///< RGB in [0, 1]
  double lineWidth = 1.0;                               ///< strand width in pixels
  bool showSurface = true;                              ///< draw the surface under the strands
  StrandShading shading = StrandShading::Flat;
  double rootToTip = 0.0;       ///< 0..1: darker roots, lighter tips (vtkHairStrandActor)
  double worldWidth = 0.0;      ///< > 0: strand width in world units, replaces lineWidth
  double lightAzimuth = 40.0;   ///< key light, degrees right of the camera (Kajiya-Kay)
  double lightElevation = 35.0; ///< key light, degrees above the camera (Kajiya-Kay)
  bool showVolume = false;      ///< draw RenderExtras::volume as a translucent wireframe
  bool textureSurface = false;  ///< draw RenderExtras::surfaceTexture on the surface
  /// The fibre for Marschner shading: roughness, tilt, index, melanin or the colour map, and
  /// whether the hair shadows itself.
  hair::AppearanceParameters fibre;
  /// Below 1: strand tips fade to this opacity, blended in any order by dual depth peeling.
  double tipAlpha = 1.0;
};

/// The shading a style's appearance asks for.
VTKHAIRWIDGETS_EXPORT StrandShading shadingOf(const hair::AppearanceParameters& appearance);

/// The actor's shading for @p shading, and, for Marschner, the fibre of @p appearance
/// (longitudinal roughness, cuticle tilt, index, shadows; a melanin fibre's colour).
VTKHAIRWIDGETS_EXPORT void applyShading(vtkHairStrandActor* actor,
  StrandShading shading,
  const hair::AppearanceParameters& appearance);

/**
 * @brief What a render may show besides the surface and the strands.
 *
 * The texture is drawn only with RenderOptions::textureSurface, the volume only with
 * RenderOptions::showVolume; either missing then draws nothing extra.
 */
struct RenderExtras
{
  std::optional<hair::BoundingVolume> volume; ///< the style's collision ellipsoid
  /// A map to paint on the surface (the colour map: display RGB in [0, 1], row 0 at v = 0).
  /// Not owned; must outlive the call.
  const hair::Image* surfaceTexture = nullptr;
  /// Its texture coordinates, one per surface vertex (surfaceTextureCoordinates() of
  /// SurfaceTexture.h).
  std::vector<glm::vec2> surfaceUVs;
};

/**
 * Renders @p surface (smooth shaded, skin coloured, or textured) and @p groom (lines in their
 * own colours, flat or Kajiya-Kay: vtkHairStrandActor) off-screen and returns the RGB image,
 * options.width × options.height, rows bottom-up as VTK stores them. Colours in the options are
 * display values, written to the image as they are, and so are flat strand colours (see
 * vtkHairStrandSource). The camera frames everything drawn, the volume included. An empty
 * scene gives a background-only image.
 * @throws hair::Error for bad options (size ≤ 0, unknown view, zoom ≤ 0, line width ≤ 0,
 * world width < 0, root-to-tip outside [0, 1], surface UVs not one per vertex) or no X
 * display.
 */
VTKHAIRWIDGETS_EXPORT vtkSmartPointer<vtkImageData> renderToImage(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options,
  const RenderExtras& extras = {});

/**
 * renderToImage(), written to @p pngPath as an 8-bit RGB PNG. The image goes to a temporary
 * sibling first and is then renamed over @p pngPath (hair/io/AtomicFile.h), so a reader never
 * sees a half-written file.
 * @throws hair::Error as renderToImage(), or when the file cannot be written.
 */
VTKHAIRWIDGETS_EXPORT void renderToPng(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options,
  const std::string& pngPath,
  const RenderExtras& extras = {});
} // namespace follicle
