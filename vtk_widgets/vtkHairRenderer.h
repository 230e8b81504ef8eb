#pragma once
/**
 * @file vtkHairRenderer.h
 * @brief Off-screen rendering of a groom on its surface, for the command-line tool and tests.
 *
 * Debian's VTK 9.1 is built for X only: even off-screen rendering needs an X server, so run
 * under `xvfb-run -a -s "-screen 0 1280x1024x24"` where there is no display. Without DISPLAY
 * these functions throw instead of letting VTK abort.
 */
#include <vtkSmartPointer.h>

#include <array>
#include <string>

class vtkImageData;

namespace hair
{
class Groom;
struct TriangleMesh;
} // namespace hair

namespace follicle
{
/**
 * @brief What renderToImage() and renderToPng() draw, and how.
 *
 * Views, for a model with Y up facing −X (as Follicle's default head does):
 * - "front": the camera on the −X side looking along +X, at the face;
 * - "back":  on the +X side looking along −X;
 * - "left":  on the +Z side looking along −Z, at the subject's left side;
 * - "right": on the −Z side looking along +Z, at the subject's right side;
 * - "top":   above (+Y) looking down −Y, with the face (−X) at the top of the image.
 * Y is up in every view but "top". The camera frames the bounding box of everything drawn,
 * centred on its centre; zoom > 1 then moves in (VTK's vtkCamera::Zoom).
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
};

/**
 * Renders @p surface (smooth shaded, skin coloured) and @p groom (lines in their own colours,
 * unlit) off-screen and returns the RGB image, options.width × options.height, rows bottom-up
 * as VTK stores them. Colours in the options are display values, written to the image as they
 * are, and so are strand colours (see vtkHairStrandSource). An empty
 * scene gives a background-only image.
 * @throws hair::Error for bad options (size ≤ 0, unknown view, zoom ≤ 0, line width ≤ 0) or
 * no X display.
 */
vtkSmartPointer<vtkImageData> renderToImage(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options);

/**
 * renderToImage(), written to @p pngPath as an 8-bit RGB PNG. The image goes to a temporary
 * sibling first and is then renamed over @p pngPath (hair/AtomicFile.h), so a reader never sees
 * a half-written file.
 * @throws hair::Error as renderToImage(), or when the file cannot be written.
 */
void renderToPng(const hair::TriangleMesh& surface,
  const hair::Groom& groom,
  const RenderOptions& options,
  const std::string& pngPath);
} // namespace follicle
