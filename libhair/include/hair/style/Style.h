#pragma once
/**
 * @file Style.h
 * @brief A hairstyle: texture maps plus the parameters that turn texel values into strands.
 *
 * The on-disk form (versioned JSON naming its maps) is documented in doc/STYLE_FORMAT.md.
 */
#include "hair/style/StyleMaps.h"
#include "hair/surface/BoundingVolume.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace hair
{
/// The current style file version; files with a higher version are refused.
inline constexpr int kStyleVersion = 1;

enum class MappingKind
{
  Cylindrical, ///< u = angle around the axis, v = height along it
  Spherical,   ///< u = longitude around the axis, v = latitude from pole to pole
  ExplicitUV,  ///< the mesh's own per-vertex texture coordinates
  Parametric,  ///< a parametric surface's own (u, v)
  Atlas        ///< charts cut, flattened and packed for the surface (hair/mapping/Atlas.h)
};

/// How an atlas flattens its charts (CGAL's parameterizers, free border).
enum class AtlasFlattening
{
  Lscm, ///< least-squares conformal: keeps angles, fast (the default)
  Arap  ///< as-rigid-as-possible, started from LSCM: keeps areas better, about twice as slow
};

/**
 * What an atlas is made with. Charts are split until their normals deviate at most maxNormalAngle
 * from their mean and each flattens within maxStretch (Sander's L2 stretch); all get
 * the same texels per unit area and are packed on a resolution × resolution grid with at least
 * gutter empty texels between any two, so maps of that resolution (or a multiple) never share a
 * texel between charts.
 */
struct AtlasParameters
{
  float maxStretch = 1.01f;                           ///< L2 stretch bound per chart, ≥ 1
  float maxNormalAngle = 80.0f;                       ///< degrees a chart's normals may deviate
  int gutter = 1;                                     ///< texels between charts, ≥ 1
  int resolution = 256;                               ///< the packing grid, texels per side
  AtlasFlattening flattening = AtlasFlattening::Lscm; ///< how charts are flattened

  bool operator==(const AtlasParameters&) const = default;
};

/**
 * Cylindrical and spherical mappings are placed by centre, axis and a reference direction
 * (u = 0.5 faces `front`). With `fitToSurface` the centre and height range come from the
 * surface's bounding box along the axis.
 */
struct MappingParameters
{
  MappingKind kind = MappingKind::Cylindrical;
  bool fitToSurface = true;
  glm::vec3 centre{ 0.0f };
  glm::vec3 axis{ 0.0f, 1.0f, 0.0f };
  glm::vec3 front{ -1.0f, 0.0f, 0.0f };
  float heightMin = -1.0f; ///< cylindrical: v = 0 at this height along the axis
  float heightMax = 1.0f;  ///< cylindrical: v = 1 at this height
  AtlasParameters atlas;   ///< atlas: how its charts are made
};

/**
 * @class Atlas
 * @brief An atlas as a style keeps it: the surface's faces, in the surface's order, on vertices
 * split along chart borders, each with its uv in [0, 1]². Made by hair::computeAtlas, saved
 * beside the style so that painted maps keep their meaning.
 */
struct Atlas
{
  AtlasParameters parameters; ///< what it was made with
  TriangleMesh mesh;          ///< positions and normals of the surface, uvs of the charts
  std::uint32_t charts = 0;
};

enum class DensityMode
{
  PerTexel, ///< the paper's: density 1 gives maxDensity strands per texel
  PerArea   ///< density 1 gives maxDensity strands per unit surface area (undoes distortion)
};

/// How a strand bends under its weight (growth.bend_model).
enum class BendModel
{
  Discrete,  ///< the paper's: each half segment turns by the moment of the hair beyond it
  Continuous ///< the beam equation integrated along the strand (the discrete model's limit)
};

/// The smallest stiffness-map value growth uses (a value of 0 means "as soft as can be").
inline constexpr float kMinStiffnessShare = 1e-4f;

/// What the strands grow from and how they bend: every number a texel value is scaled by.
struct GrowthParameters
{
  std::uint64_t seed = 1;
  DensityMode densityMode = DensityMode::PerTexel;
  BendModel bendModel = BendModel::Discrete;
  float maxDensity = 4.0f;    ///< strands per texel, or per unit area, at density 1
  float maxLength = 1.0f;     ///< object-space length at length 1
  float maxGrowthRate = 0.0f; ///< length per unit time at growth rate 1
  float time = 0.0f;          ///< growth time: length += growthRate * maxGrowthRate * time
  int segments = 15;          ///< segments per strand (nodes = segments + 1)
  float stiffness = 1.0f;     ///< bending stiffness EI per unit weight (larger bends less)
  float gravity = 1.0f;       ///< weight per unit length
  glm::vec3 gravityDirection{ 0.0f, -1.0f, 0.0f };
  float directionJitter = 0.1f; ///< magnitude of the random perturbation of the normal
  float lengthJitter = 0.1f;    ///< relative random variation of length
  float colourJitter = 0.05f;   ///< random variation of colour per strand
  float combScale = 1.0f;       ///< comb vectors are multiplied by this
  /// EI at stiffness-map value 1 (where the style has a stiffness map, it replaces `stiffness`).
  float maxStiffness = 1.0f;
  /// Growth time at which a strand has turned fully to its ageing-map colour.
  float ageingTime = 1.0f;
  /// Root width (object units) at thickness-map value 1; must be positive with a thickness map.
  float maxWidth = 0.0f;
  /// Helix radius (object units) at curl-map R = 1.
  float maxCurlRadius = 0.0f;
  /// Turns per unit length of the centre line at curl-map G = 1.
  float maxCurlFrequency = 0.0f;
  /// Random deviation per node (object units) at curl-map B = 1.
  float maxFrizz = 0.0f;
  /// Clump radius (object units, in the placement map's mean texel size) at clump-map G = 1.
  float maxClumpRadius = 0.0f;
};

enum class VolumeKind
{
  None,    ///< no collision
  Fitted,  ///< CGAL's enclosing ellipsoid of the surface, scaled by fitScale
  Explicit ///< the ellipsoid given in the style
};

struct VolumeParameters
{
  VolumeKind kind = VolumeKind::None;
  float fitScale = 0.9f;
  BoundingVolume volume;
};

/// Collision with the growth surface itself (doc/STYLE_FORMAT.md, `surface_collision`).
struct SurfaceCollisionParameters
{
  bool enabled = true;
  /// Clearance kept between the strands and the surface, world units; below 0: the default,
  /// kDefaultCollisionOffset (surface/CollisionSurface.h) times the bounding-box diagonal.
  float offset = -1.0f;
  /// The initial direction is at least this many degrees above the root's tangent plane, and a
  /// strand nears the surface no faster than at this slope until it is `offset` away.
  float minRootAngle = 5.0f;
};

/// How strands are lit on screen.
enum class ShadingModel
{
  Flat,      ///< unlit, each strand in its colour
  KajiyaKay, ///< Kajiya-Kay diffuse and highlight
  Marschner  ///< R, TT and TRT lobes of a fibre (Chiang et al. 2016), with self-shadowing
};

/// Where a fibre's colour (its absorption) comes from, for Marschner shading and path tracing.
enum class FibreColourSource
{
  ColourMap, ///< the colour map's value, converted to the absorption that gives that colour
  Melanin    ///< the eumelanin and pheomelanin concentrations below, for every strand
};

/**
 * How the style asks to be shown; renderers use these as defaults the user may override. The
 * fibre terms are Chiang et al. 2016's (hair/render/HairBsdf.h), used by Marschner shading and
 * by the path tracer.
 */
struct AppearanceParameters
{
  ShadingModel shading = ShadingModel::Flat;
  float rootToTip = 0.0f; ///< 0..1: darker roots and lighter tips
  FibreColourSource colourSource = FibreColourSource::ColourMap;
  float eumelanin = 1.3f;             ///< concentration, 0..50 (brown-black hair is 1..8)
  float pheomelanin = 0.2f;           ///< concentration, 0..50 (red hair)
  float longitudinalRoughness = 0.3f; ///< βm in [0.01, 1]: width of the lobes along the fibre
  float azimuthalRoughness = 0.3f;    ///< βn in [0.01, 1]: width of the lobes around it
  float cuticleTilt = 2.0f;           ///< α in degrees, 0..10: shifts the lobes along the fibre
  float refractiveIndex = 1.55f;      ///< η, 1..3
  bool shadows = true;                ///< self-shadowing from the key light (Marschner)
};

/// The length unit a model is in: what exports claim (USD `metersPerUnit`), never a rescaling.
enum class LengthUnit
{
  Unit,       ///< no claim: a reader applies its own default
  Metre,      ///< m
  Centimetre, ///< cm
  Millimetre  ///< mm
};

/// The up axis of exported files: Y (Follicle's own frame) or Z (points turned +90° about X, so
/// the model's +Y becomes +Z).
enum class UpAxis
{
  Y,
  Z
};

/// How strand files are written (follicle-cli `grow --out`, `stats --export`, the app's Export).
struct ExportParameters
{
  LengthUnit units = LengthUnit::Unit;
  UpAxis up = UpAxis::Y;
  float width = 0.0f;    ///< root width, object units; 0: a fraction of the model's size
  float tipShare = 1.0f; ///< tip width as a share of the root width, 0..1 (linear taper)
};

/// A strand placed at an exact object-space point (eyelashes), kept beside the maps.
struct SingleStrand
{
  glm::vec3 root{ 0.0f };
  glm::vec3 direction{ 0.0f, 0.0f, 1.0f };
  float length = 1.0f;
  glm::vec3 colour{ 0.2f, 0.15f, 0.1f };

  bool operator==(const SingleStrand&) const = default;
};

/// A whole style. Map file names are kept so a saved style names the same files.
/// The parametric surface a style is made for (a style file's "surface" object): a command
/// line's --surface of the same kind takes these dimensions unless it sets its own.
struct StyleSurface
{
  std::string kind; ///< "sphere", "ellipsoid", "cylinder" or "torus"
  ParametricParameters parameters;

  bool operator==(const StyleSurface&) const = default;
};

struct Style
{
  std::string name;
  GrowthParameters growth;
  MappingParameters mapping;
  VolumeParameters volume;
  SurfaceCollisionParameters collision;
  AppearanceParameters appearance;
  ExportParameters exports;
  PlacementMap placement;
  ColourMap colour;
  CombMap comb;
  /// Optional maps (the paper's future work), each at its own resolution; empty when absent.
  OptionalMap stiffnessMap; ///< R × growth.maxStiffness = the strand's EI ("gel")
  OptionalMap ageingMap;    ///< RGB: the colour a strand turns to by growth.ageingTime
  OptionalMap thicknessMap; ///< R × growth.maxWidth = root width, G = tip width / root width
  /// R × growth.maxCurlRadius = helix radius, G × growth.maxCurlFrequency = turns per unit
  /// length, B × growth.maxFrizz = random deviation per node
  OptionalMap curlMap;
  /// R = clump strength (0 free, 1 the tip meets its clump's centre strand), G ×
  /// growth.maxClumpRadius = clump radius
  OptionalMap clumpMap;
  std::vector<SingleStrand> singleStrands;
  std::optional<StyleSurface> surface; ///< none: the style names no parametric surface
  /// The atlas the maps were painted on (mapping kind Atlas); null until made or loaded.
  std::shared_ptr<const Atlas> atlas;

  std::string placementFile = "placement.png";
  std::string colourFile = "colour.png";
  std::string combFile = "comb.png";
  std::string stiffnessFile = "stiffness.png";
  std::string ageingFile = "ageing.png";
  std::string thicknessFile = "thickness.png";
  std::string curlFile = "curl.png";
  std::string clumpFile = "clump.png";
  std::string atlasFile = "atlas.off"; ///< the atlas mesh (STOFF: positions and uvs)
};

/// A style with uniform maps of @p resolution: no hair, brown colour, no combing.
Style makeEmptyStyle(int resolution = 256);

} // namespace hair
