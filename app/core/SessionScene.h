#pragma once
/**
 * @file SessionScene.h
 * @brief The VTK side of a styling session: surface, strand chunks, collision volume and brush
 * circle in one renderer, and picking. No Qt: the app's view and the benchmarks share it.
 */
#include "StylingSession.h"

#include "GroomRendering.h"

#include <vtkSmartPointer.h>

#include <optional>
#include <vector>

class vtkActor;
class vtkCallbackCommand;
class vtkHairBrushPicker;
class vtkHairTiledStrands;
class vtkPolyData;
class vtkProp;
class vtkRegularPolygonSource;
class vtkRenderer;
class vtkTexture;

namespace follicle
{
/// What the surface shows.
enum class SurfaceLayer
{
  Skin,              ///< plain skin colour
  Placement,         ///< the placement map (density red, length green, growth rate blue)
  Colour,            ///< the colour map
  Comb,              ///< the comb map in normal-map colours
  AreaDistortion,    ///< heat map: the mapping's area distortion (log2), with a legend
  StretchDistortion, ///< heat map: Sander's L2 stretch
  AngleDistortion,   ///< heat map: angle distortion σ1 / σ2
  Hidden             ///< no surface
};

/**
 * @class SessionScene
 * @brief Builds and updates the actors of a StylingSession in a renderer.
 */
class SessionScene
{
public:
  explicit SessionScene(vtkRenderer* renderer);
  ~SessionScene();
  SessionScene(const SessionScene&) = delete;
  SessionScene& operator=(const SessionScene&) = delete;

  /// The session's surface or grower changed: rebuild every actor (and the picker's locator).
  void rebuild(const StylingSession& session);
  /// The grower was posed (an animation's frame, or the rest pose again) and the groom regrown:
  /// the surface shows the pose (picking meets it), the strand chunks are relaid.
  void poseChanged(const StylingSession& session);
  /// The groom changed everywhere (same tiles): relayout the strand chunks.
  void groomChanged();
  /// These tiles were regrown: only their chunks are rebuilt.
  void tilesChanged(const std::vector<std::size_t>& tiles);
  /// A map changed: refresh the surface texture if it shows that map.
  void mapsChanged(const StylingSession& session);

  /// Where the ray through display pixel (x, y) (origin bottom left) meets the surface.
  std::optional<SurfaceHit> pick(double x, double y) const;

  /// The brush circle at @p hit of @p radius, and its mirror image at @p mirrored (if any), or
  /// hidden.
  void showBrush(const SurfaceHit& hit,
    float radius,
    const std::optional<SurfaceHit>& mirrored = std::nullopt);
  void hideBrush();
  bool brushShown() const;
  /// Where the brush circle is (its centre, lifted a little off the surface), while shown; and
  /// its mirror image's.
  std::optional<glm::vec3> brushCentre() const;
  std::optional<glm::vec3> mirrorBrushCentre() const;
  /// The brush circle's colour (each tool has its own look), RGB in [0, 1].
  void setBrushColour(const glm::vec3& colour);
  /// Object units per display pixel at @p point (what a screen-space brush radius is).
  double worldPerPixel(const glm::vec3& point) const;

  /// Highlights single strand @p index of @p session (or none): a bright, wide line over it and
  /// a dot at its root.
  void setHighlightedStrand(const StylingSession& session, std::optional<std::size_t> index);
  std::optional<std::size_t> highlightedStrand() const { return highlighted_; }

  /// The strands' shading, with @p appearance's root-to-tip variation and Marschner fibre.
  void setShading(StrandShading shading, const hair::AppearanceParameters& appearance);
  void setSurfaceLayer(SurfaceLayer layer, const StylingSession& session);
  SurfaceLayer surfaceLayer() const { return layer_; }
  void setShowVolume(bool show);
  void setShowStrands(bool show);
  /// Strands the preview draws, about: every n-th strand, n chosen at rebuild(). 15,000 on
  /// llvmpipe under load: a preview frame of the 107k-strand beard in ~50 ms plus the window's
  /// composition (~45 ms), so a camera drag keeps 10 fps (25,000 gave 7).
  static constexpr std::size_t kPreviewStrands = 15000;
  /// Draw the lighter preview while painting or moving the camera.
  void setPreview(bool preview);
  void resetCamera();

  vtkRenderer* renderer() const { return renderer_; }
  vtkHairTiledStrands* strands() const;
  vtkActor* surfaceActor() const;

private:
  /// The surface, its picking, the volume, its texture and heat map, from the grower's pose.
  void rebuildSurface(const StylingSession& session);
  void updateTexture(const StylingSession& session);
  void updateHeatMap(const StylingSession& session);
  /// Marschner with shadows: the hair's shadow on the plain skin, as vertex colours, whenever
  /// the strands' self-shadow was rebuilt (before every render); otherwise the plain skin.
  void updateSkinShadow();

  vtkRenderer* renderer_;
  vtkSmartPointer<vtkHairTiledStrands> strands_;
  vtkSmartPointer<vtkActor> surface_;
  vtkSmartPointer<vtkPolyData> surfaceData_;
  vtkSmartPointer<vtkTexture> texture_;
  vtkSmartPointer<vtkActor> volume_;
  vtkSmartPointer<vtkActor> heatMap_;
  vtkSmartPointer<vtkProp> legend_;
  vtkSmartPointer<vtkActor> brushCircle_;
  vtkSmartPointer<vtkRegularPolygonSource> brushSource_;
  vtkSmartPointer<vtkActor> mirrorCircle_;
  vtkSmartPointer<vtkRegularPolygonSource> mirrorSource_;
  vtkSmartPointer<vtkActor> highlight_;
  vtkSmartPointer<vtkPolyData> highlightData_;
  std::optional<std::size_t> highlighted_;
  vtkSmartPointer<vtkHairBrushPicker> picker_;
  vtkSmartPointer<vtkCallbackCommand> beforeRender_;
  int skinShadowBuild_ = -1;              ///< the self-shadow build the skin's colours come from
  vtkPolyData* skinShadowData_ = nullptr; ///< and the surface they were given to (compared only)
  SurfaceLayer layer_ = SurfaceLayer::Skin;
  bool showVolume_ = false;
  bool hasVolume_ = false;
};

/// A map as an image to look at: placement as (density, length, growth) RGB, colour as it is,
/// comb vectors in normal-map colours (0.5 + 0.5 v).
hair::Image displayImage(const hair::Style& style, SurfaceLayer layer);
} // namespace follicle
