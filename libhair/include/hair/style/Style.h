#pragma once
/**
 * @file Style.h
 * @brief A hairstyle: texture maps plus the parameters that turn texel values into strands.
 *
 * The on-disk form (versioned JSON naming its maps) is documented in doc/STYLE_FORMAT.md.
 */
#include "hair/style/StyleMaps.h"
#include "hair/surface/BoundingVolume.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <filesystem>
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
  Parametric   ///< a parametric surface's own (u, v)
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
};

enum class DensityMode
{
  PerTexel, ///< the paper's: density 1 gives maxDensity strands per texel
  PerArea   ///< density 1 gives maxDensity strands per unit surface area (undoes distortion)
};

/// What the strands grow from and how they bend: every number a texel value is scaled by.
struct GrowthParameters
{
  std::uint64_t seed = 1;
  DensityMode densityMode = DensityMode::PerTexel;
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

/// How the style asks to be shown; renderers use these as defaults the user may override.
struct AppearanceParameters
{
  bool kajiyaKay = false; ///< lit with Kajiya-Kay rather than flat
  float rootToTip = 0.0f; ///< 0..1: darker roots and lighter tips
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
struct Style
{
  std::string name;
  GrowthParameters growth;
  MappingParameters mapping;
  VolumeParameters volume;
  SurfaceCollisionParameters collision;
  AppearanceParameters appearance;
  PlacementMap placement;
  ColourMap colour;
  CombMap comb;
  std::vector<SingleStrand> singleStrands;

  std::string placementFile = "placement.png";
  std::string colourFile = "colour.png";
  std::string combFile = "comb.png";
};

/// A style with uniform maps of @p resolution: no hair, brown colour, no combing.
Style makeEmptyStyle(int resolution = 256);

} // namespace hair
