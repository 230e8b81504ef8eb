#pragma once
/**
 * @class vtkHairStrandActor
 * @brief An actor that draws vtkHairStrandSource's polylines flat or with Kajiya-Kay shading.
 *
 * Give it a vtkPolyDataMapper (the OpenGL one the factory makes) fed by a vtkHairStrandSource;
 * on each render the actor configures the mapper itself: the "Colour" point array as direct
 * scalars, and, when shading, the "Tangent" and "StrandParameter" point arrays as the vertex
 * attributes of its shaders.
 *
 * Modes:
 * - Flat: unlit, each strand in its own colour. With RootToTip 0 no shader is replaced at all,
 *   so the image is exactly VTK's own unlit lines.
 * - KajiyaKay: ambient + Σ over two directional lights of intensity × (diffuse · sin(T, L) ·
 *   colour + specular · sin(T, H)^shininess · (white + colour) / 2), T the view-space tangent
 *   and H the half vector
 *   between L and the view direction. The lights: a headlight at the camera, and a key light
 *   turned from it by KeyLightAzimuth (to the right, about the view-up) and KeyLightElevation
 *   (upwards), in degrees. Both follow the camera, like VTK's headlight. The headlight's
 *   specular is weighted 0.25: every strand seen side on meets it, so it only brightens.
 *   Shading is per vertex (Gouraud along the strand): a segment spans a few pixels and the
 *   tangent is per vertex anyway, and it keeps the cost within 1.3 × VTK's plain lines on
 *   llvmpipe, which shades far fewer vertices than line fragments.
 * - Marschner: Marschner et al. 2003's lobes R, TT and TRT in the real-time form of Karis 2016
 *   (longitudinal Gaussians shifted by the cuticle tilt, −2α / α / 4α, and widened by the
 *   longitudinal roughness as Chiang et al. 2016; fitted azimuthal terms; Schlick's Fresnel for
 *   RefractiveIndex; the fibre's colour as its absorption) plus Karis's soft multiple-scattering
 *   term, for the headlight and the key light, in linear colour; the key light passes through
 *   the hair's own shadow (Shadows, on by default: a vtkHairSelfShadow, the actor's own or one
 *   shared by every actor of a groom, recomputed when the strands, the key light's direction in
 *   the world or the fibre width change; its transmittance goes to the input as the point array
 *   "ShadowTransmittance"). The fibre colour is the strand's, or FibreColour (linear RGB, e.g.
 *   from melanin) when set.
 * RootToTip (0..1, either mode) darkens roots (× 1 − 0.6 f) and lightens tips (towards white
 * by 0.3 f) along the StrandParameter arc length.
 *
 * Width: LineWidth in pixels, or, when WorldWidth > 0, a width in world units converted to
 * pixels at each render from the camera (view angle or parallel scale, distance to the centre
 * of the actor's bounds, viewport height), so strands get thinner as the camera moves away;
 * never below MinimumLineWidth pixels (a line is at least one pixel; coverage below that is
 * not modelled). The width is rounded to 1/8 pixel so that a slow dolly does not modify the
 * property (and rebuild the shader) at every frame.
 *
 * Per-node widths (NodeWidths, on by default): when the input has vtkHairStrandSource's "Width"
 * point array (a thickness map's widths, world units), each node is drawn as wide as it asks,
 * converted to pixels at the node's own depth in the vertex shader, never below
 * MinimumLineWidth: each segment becomes a camera-facing trapezoid, root width to tip width,
 * in either shading mode. The actor then sets the property's line width above the driver's
 * maximum so that VTK 9.1 always inserts its wide-line geometry shader, and scales that
 * shader's quads node by node. Like the path tracer, the widths win over LineWidth and
 * WorldWidth, which then apply only to nodes of width 0. Without the array nothing changes:
 * the plain path is exactly as before.
 *
 * When the width exceeds the driver's maximum line width VTK 9.1 draws quads from a geometry
 * shader; the actor's shaders pass their varyings through it (the .glsl files of
 * vtk_widgets/shaders, compiled into the library).
 *
 * Colours are display values and are shaded as they are (like VTK's own lighting).
 */
#include "vtkHairSelfShadow.h"    // for the shadow
#include "vtkHairWidgetsModule.h" // for export macro

#include <vtkOpenGLActor.h>
#include <vtkSmartPointer.h> // for the shadow
#include <vtkWeakPointer.h>  // for AppliedMapper

class vtkAlgorithm;
class vtkFloatArray;
class vtkPolyDataMapper;

class VTKHAIRWIDGETS_EXPORT vtkHairStrandActor : public vtkOpenGLActor
{
public:
  static vtkHairStrandActor* New();
  // No semicolon: the macro ends in a member definition and -Wpedantic rejects an extra one.
  // clang-format off
  vtkTypeMacro(vtkHairStrandActor, vtkOpenGLActor)
    // clang-format on
    void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShadingModes
  {
    Flat = 0,
    KajiyaKay = 1,
    Marschner = 2
  };

  ///@{
  /// Flat (default), KajiyaKay or Marschner.
  vtkSetClampMacro(ShadingMode, int, Flat, Marschner);
  vtkGetMacro(ShadingMode, int);
  void SetShadingModeToFlat() { this->SetShadingMode(Flat); }
  void SetShadingModeToKajiyaKay() { this->SetShadingMode(KajiyaKay); }
  void SetShadingModeToMarschner() { this->SetShadingMode(Marschner); }
  ///@}

  ///@{
  /// Marschner terms: βm (0.01..1, widens the lobes), the cuticle tilt α in degrees (shifts
  /// them), the fibre's index η, and an exposure that scales both lights' lobes (default 2).
  vtkSetClampMacro(LongitudinalRoughness, double, 0.01, 1.0);
  vtkGetMacro(LongitudinalRoughness, double);
  vtkSetClampMacro(CuticleTilt, double, 0.0, 10.0);
  vtkGetMacro(CuticleTilt, double);
  vtkSetClampMacro(RefractiveIndex, double, 1.0, 3.0);
  vtkGetMacro(RefractiveIndex, double);
  vtkSetClampMacro(Exposure, double, 0.0, 16.0);
  vtkGetMacro(Exposure, double);
  /// One fibre colour for every strand (linear RGB in (0, 1]), instead of the strands' own.
  void SetFibreColour(double r, double g, double b);
  const double* GetFibreColour() const { return this->FibreColour; }
  vtkSetMacro(UseFibreColour, bool);
  vtkGetMacro(UseFibreColour, bool);
  vtkBooleanMacro(UseFibreColour, bool);
  ///@}

  ///@{
  /// The opacity strands fade to at their tips, over the last 40 % of their length (1, the
  /// default: opaque). Below 1 the actor is translucent: give its renderer depth peeling
  /// (VTK's dual depth peeling) so that strands blend in any order.
  vtkSetClampMacro(TipAlpha, double, 0.0, 1.0);
  vtkGetMacro(TipAlpha, double);
  ///@}

  ///@{
  /// Self-shadowing from the key light in Marschner mode (on by default).
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  /// The fibre width the shadow assumes, world units; 0 (default): as wide as the strands are
  /// drawn at the centre of the shadow's strands (so hair that covers the screen covers the
  /// light). Nodes with a "Width" of their own use it.
  vtkSetClampMacro(ShadowWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ShadowWidth, double);
  /// The shadow to read (shared by the actors of one groom); none: the actor's own, cast by
  /// its mapper's input alone.
  void SetSelfShadow(vtkHairSelfShadow* shadow);
  vtkHairSelfShadow* GetSelfShadow() const { return this->SelfShadow; }
  /// The key light's direction in @p renderer's world coordinates (towards the light), as its
  /// camera now places it.
  void GetKeyLightDirection(vtkRenderer* renderer, double world[3]) const;
  /// The fibre width the self-shadow assumes for @p shadow in @p renderer (ShadowWidth, or the
  /// drawn width at the centre of @p shadow's strands), in world units.
  double GetShadowFibreWidth(vtkRenderer* renderer, vtkHairSelfShadow* shadow) const;
  /// How many times this actor rewrote its transmittances (tests, timing).
  int GetShadowUpdates() const { return this->ShadowUpdates; }
  ///@}

  ///@{
  /// Root-to-tip variation, 0 (off, the default) to 1.
  vtkSetClampMacro(RootToTip, double, 0.0, 1.0);
  vtkGetMacro(RootToTip, double);
  ///@}

  ///@{
  /// Kajiya-Kay terms: ambient and diffuse weights of the colour, specular weight (of a
  /// highlight half white, half the colour), the specular exponent, the lights' intensities.
  vtkSetClampMacro(Ambient, double, 0.0, 1.0);
  vtkGetMacro(Ambient, double);
  vtkSetClampMacro(Diffuse, double, 0.0, 2.0);
  vtkGetMacro(Diffuse, double);
  vtkSetClampMacro(Specular, double, 0.0, 4.0);
  vtkGetMacro(Specular, double);
  vtkSetClampMacro(Shininess, double, 1.0, 1024.0);
  vtkGetMacro(Shininess, double);
  vtkSetClampMacro(HeadlightIntensity, double, 0.0, 4.0);
  vtkGetMacro(HeadlightIntensity, double);
  vtkSetClampMacro(KeyLightIntensity, double, 0.0, 4.0);
  vtkGetMacro(KeyLightIntensity, double);
  ///@}

  ///@{
  /// The key light's direction from the camera's, in degrees (see the class description).
  vtkSetMacro(KeyLightAzimuth, double);
  vtkGetMacro(KeyLightAzimuth, double);
  vtkSetClampMacro(KeyLightElevation, double, -90.0, 90.0);
  vtkGetMacro(KeyLightElevation, double);
  ///@}

  ///@{
  /// Strand width in pixels, used when WorldWidth is 0 (the default).
  vtkSetClampMacro(LineWidth, double, 0.01, 1024.0);
  vtkGetMacro(LineWidth, double);
  /// Strand width in world units; 0 to use LineWidth.
  vtkSetClampMacro(WorldWidth, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(WorldWidth, double);
  /// The narrowest a world-width strand is drawn, in pixels (default 1).
  vtkSetClampMacro(MinimumLineWidth, double, 0.01, 1024.0);
  vtkGetMacro(MinimumLineWidth, double);
  ///@}

  ///@{
  /// Draw each node as wide as the input's "Width" point array asks (world units, a thickness
  /// map's: vtkHairStrandSource), where the input has one (on by default). Nodes of width 0
  /// (strands without widths of their own) take LineWidth / WorldWidth, as does every node
  /// when this is off or the input has no widths.
  vtkSetMacro(NodeWidths, bool);
  vtkGetMacro(NodeWidths, bool);
  vtkBooleanMacro(NodeWidths, bool);
  ///@}

  /// The width in pixels of the last render (LineWidth or WorldWidth converted; with per-node
  /// widths, that of the strands without widths of their own).
  double GetRenderedLineWidth() const { return this->RenderedLineWidth; }

  /// Pixels per world unit at view-space @p depth in front of @p renderer's active camera:
  /// what WorldWidth is multiplied by.
  static double PixelsPerWorldUnit(vtkRenderer* renderer, double depth);

  /// Takes every shading and width setting of @p other (not its mapper, transform or
  /// visibility): how a view made of many strand actors keeps them alike.
  void CopyAppearance(vtkHairStrandActor* other);

  void Render(vtkRenderer* renderer, vtkMapper* mapper) override;
  /// Translucent while TipAlpha is below 1 (drawn in VTK's translucent pass).
  vtkTypeBool HasTranslucentPolygonalGeometry() override;
  vtkTypeBool HasOpaqueGeometry() override;

protected:
  vtkHairStrandActor();
  ~vtkHairStrandActor() override;

private:
  vtkHairStrandActor(const vtkHairStrandActor&) = delete;
  void operator=(const vtkHairStrandActor&) = delete;

  void UpdateLineWidth(vtkRenderer* renderer);
  bool InputHasNodeWidths(vtkPolyDataMapper* mapper) const;
  void UpdateShaders(vtkPolyDataMapper* mapper);
  void UpdateUniforms(vtkRenderer* renderer);
  void UpdateShadow(vtkRenderer* renderer, vtkPolyDataMapper* mapper);
  double CentreDepth(vtkRenderer* renderer);
  static double DepthOf(vtkRenderer* renderer, const double bounds[6]);
  /// The key light in view coordinates (x right, y up, z towards the viewer).
  void KeyLightInView(double key[3]) const;

  int ShadingMode = Flat;
  double RootToTip = 0.0;
  double Ambient = 0.3;
  double Diffuse = 0.7;
  double Specular = 0.35;
  double Shininess = 80.0;
  double HeadlightIntensity = 0.5;
  double KeyLightIntensity = 0.8;
  double KeyLightAzimuth = 40.0;
  double KeyLightElevation = 35.0;
  double LineWidth = 1.0;
  double WorldWidth = 0.0;
  double MinimumLineWidth = 1.0;
  double RenderedLineWidth = 1.0;
  bool NodeWidths = true;
  double ForcedLineWidth = 2.0; ///< the property's line width while drawing per-node widths
  double LongitudinalRoughness = 0.3;
  double CuticleTilt = 2.0;
  double RefractiveIndex = 1.55;
  double Exposure = 2.0;
  double TipAlpha = 1.0;
  double FibreColour[3] = { 0.05, 0.03, 0.02 };
  bool UseFibreColour = false;
  bool Shadows = true;
  double ShadowWidth = 0.0;
  vtkSmartPointer<vtkHairSelfShadow> SelfShadow;
  vtkSmartPointer<vtkHairSelfShadow> OwnShadow; ///< cast by AppliedMapper's input alone
  vtkAlgorithm* OwnCaster = nullptr;            ///< OwnShadow's caster (compared, not used)
  vtkSmartPointer<vtkFloatArray> ShadowArray;
  int ShadowUpdates = 0;
  int ShadowBuildsRead = -1;
  vtkMTimeType ShadowPointsTime = 0;
  vtkHairSelfShadow* ShadowRead = nullptr;
  bool ShadowsRead = false;

  // What the shader property and the mapper were last set up for: they are only touched when
  // this changes, because every change makes VTK rebuild the shader (and remapping attributes
  // re-uploads the buffers).
  enum class ShaderState
  {
    Unset,
    Plain,
    Custom,
    Widths ///< Custom, with per-node widths
  };
  ShaderState AppliedState = ShaderState::Unset;
  bool AppliedMarschner = false; ///< the shaders hold the Marschner lobes and the shadow input
  vtkWeakPointer<vtkPolyDataMapper> AppliedMapper;
  double AppliedUniforms[26] = {};
  bool UniformsSet = false;
};
