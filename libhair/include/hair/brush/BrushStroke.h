#pragma once
/**
 * @file BrushStroke.h
 * @brief What the placement, colour, comb, eraser, smooth, puff, cut and length brushes and the
 * curl, clump, stiffness, thickness and ageing brushes write into a style's maps, and
 * the per-stroke record that undoes and redoes it exactly.
 */
#include "hair/brush/SurfaceBrush.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hair
{
enum class BrushKind
{
  Placement, ///< density, length and growth rate towards the brush's values
  Colour,    ///< colour towards the brush's colour (strands are recoloured, not moved)
  Comb,      ///< comb vector towards the stroke direction, by the cursor's speed
  Eraser,    ///< density towards zero
  Smooth,    ///< comb vectors' tangential parts towards their falloff-weighted mean
  Puff,      ///< comb vectors' tangential parts shrink: strands stand up off the skin
  Cut,       ///< painted length down to at most cutLength (never up)
  Length,    ///< painted length times lengthFactor (shorter below 1, longer above)
  Curl,      ///< curl map towards (curlRadius, curlFrequency, frizz)
  Clump,     ///< clump map towards (clumpStrength, clumpSize, 0)
  Stiffness, ///< stiffness map towards stiffness (all three channels: a grey preview)
  Thickness, ///< thickness map towards (rootWidth, tipShare, 0)
  Ageing     ///< ageing map towards ageingColour
};

/// Which of a style's maps a brush writes.
enum class MapKind
{
  Placement,
  Colour,
  Comb,
  Curl,      ///< Style::curlMap (optional)
  Clump,     ///< Style::clumpMap (optional)
  Stiffness, ///< Style::stiffnessMap (optional)
  Thickness, ///< Style::thicknessMap (optional)
  Ageing     ///< Style::ageingMap (optional)
};

/// Every optional map a brush paints, in the order the Maps dock shows them. A map kind added
/// here (and to mapImage, neutralMap and BrushKind) gets its brush everywhere else.
inline constexpr MapKind kOptionalMaps[] = { MapKind::Curl,
  MapKind::Clump,
  MapKind::Stiffness,
  MapKind::Thickness,
  MapKind::Ageing };

/// Whether @p kind is one of the maps a style may leave out (kOptionalMaps).
bool isOptionalMap(MapKind kind);
/// The map's name as the style file's `maps` object names it ("curl").
const char* mapName(MapKind kind);

MapKind paintedMap(BrushKind kind);
const char* brushName(BrushKind kind);

/// Everything a user sets in the toolbox.
struct BrushSettings
{
  BrushKind kind = BrushKind::Placement;
  float radius = 0.8f;   ///< object-space radius of the brush ball
  float strength = 0.5f; ///< 0..1: how far one stamp moves a texel towards the brush's value
  float falloff = 0.5f;  ///< 0 hard edge .. 1 soft from the centre (brushFalloff)
  float density = 1.0f;  ///< placement brush values, 0..1 (scaled by the style's maxima)
  float length = 0.5f;
  float growthRate = 0.0f;
  glm::vec3 colour{ 0.25f, 0.17f, 0.1f }; ///< colour brush, display RGB 0..1
  float combStrength = 0.6f; ///< comb brush: what a stamp adds at the reference cursor speed
  /// Cursor speed (object-space units per second) at which a comb stamp adds combStrength;
  /// slower strokes add less, faster ones more. Stamps add up, to a comb vector of length 1 at
  /// most: a slow stroke never takes away what a fast one combed.
  float combReferenceSpeed = 10.0f;
  /// Cut brush: the painted length (0..1 of the style's maximum length) a texel is cut down
  /// to, at most; a shorter texel is left as it is.
  float cutLength = 0.25f;
  /// Length brush: what one full-weight stamp multiplies the painted length by (0.5..2); a
  /// stamp of weight w = strength × falloff multiplies by 1 + w (lengthFactor − 1).
  float lengthFactor = 1.25f;
  /// Curl brush, each 0..1 of the style's growth maxima: helix radius (× max_curl_radius),
  /// turns per unit length (× max_curl_frequency) and frizz (× max_frizz).
  float curlRadius = 0.5f;
  float curlFrequency = 0.5f;
  float frizz = 0.0f;
  /// Clump brush: strength 0..1 (1: tips meet their clump's centre strand) and size, 0..1 of
  /// growth.max_clump_radius.
  float clumpStrength = 0.5f;
  float clumpSize = 0.5f;
  /// Stiffness brush: EI as a share of growth.max_stiffness, 0..1.
  float stiffness = 0.75f;
  /// Thickness brush: root width (× growth.max_width) and tip width as a share of it, 0..1.
  float rootWidth = 0.5f;
  float tipShare = 0.5f;
  /// Ageing brush: the colour strands turn to by growth.ageing_time, display RGB 0..1.
  glm::vec3 ageingColour{ 0.85f, 0.85f, 0.82f };
};

/// A map's texel values before and after a stroke: what undo and redo write back.
struct MapEdit
{
  MapKind map = MapKind::Placement;
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> texels; ///< ascending texel indices y * width + x
  std::vector<float> before;         ///< 3 per texel
  std::vector<float> after;          ///< 3 per texel
  bool empty() const { return texels.empty(); }
};

/// The map of @p style that @p kind names (an optional map's image is empty when absent).
Image& mapImage(Style& style, MapKind kind);
const Image& mapImage(const Style& style, MapKind kind);

/**
 * @class NeutralMap
 * @brief What painting an absent optional map first creates: the map, filled so that the style
 * grows what it grew without it, and the growth scales the map needs to mean anything.
 */
struct NeutralMap
{
  Image image;             ///< empty when refused (see message)
  GrowthParameters growth; ///< the style's growth, with the scales the map needs set
  /// Why it was refused, or which scales were set (for the status bar); empty otherwise.
  std::string message;
};

/**
 * The neutral fill of optional map @p kind for @p style; @p rootWidth is the root width (object
 * units) its strands are exported and rendered with while they carry none of their own
 * (export.width, or io/StrandIO.h's kDefaultWidthFraction of the model's diagonal). 8-bit, at the
 * placement map's resolution, except ageing: a copy of the colour map (its resolution and
 * encoding), so each strand turns to exactly its own colour.
 * - curl: 0 (no helix, no frizz: bit-identical strands). Zero scales become defaults from
 *   growth.max_length: radius 0.1 ×, 4 turns over it, frizz 0.02 ×.
 * - stiffness: k / 255 with growth.max_stiffness chosen so that (k / 255) × max_stiffness is
 *   growth.stiffness exactly in float (bit-identical strands); a max_stiffness below
 *   growth.stiffness (or 0) becomes about twice it. Refused when growth.stiffness is 0 (such
 *   strands never bend; any map value would bend them).
 * - thickness: R = 128 / 255 with growth.max_width = twice @p rootWidth (a max_width already
 *   set at least @p rootWidth is kept, R = the nearest k / 255 to @p rootWidth / max_width),
 *   G = export.tip_share: about the widths every export already wrote, now carried per strand
 *   (the nodes do not change).
 * - ageing: the colour map (strands keep their colour at every growth time, within one rounding
 *   of the blend at times strictly between 0 and ageing_time).
 * - clump: 0 (strength 0: free strands, the same nodes; each now carries clump key 0). A zero
 *   growth.max_clump_radius becomes 0.1 × growth.max_length.
 */
NeutralMap neutralMap(const Style& style, MapKind kind, float rootWidth);

/**
 * @class StrokeRecorder
 * @brief Collects the first value of every texel a stroke touches, then the last.
 */
class StrokeRecorder
{
public:
  /// Starts a stroke on @p map of @p style (which must stay alive and the same size).
  void begin(const Style& style, MapKind map);
  bool active() const { return active_; }
  /// Remembers the current values of these texels unless the stroke already touched them.
  void touch(const BrushFootprint& footprint);
  /// The stroke's record (empty if it changed nothing), and the recorder is idle again.
  MapEdit finish();

private:
  const Style* style_ = nullptr;
  bool active_ = false;
  MapEdit edit_;
  std::vector<std::uint8_t> touched_; ///< one flag per texel of the map
};

/**
 * @p value as a map of @p encoding stores it in its file and reads it back (8-bit: k / 255;
 * @p signedVector: comb maps' (v + 1) / 2 encoding; float: unchanged). Brushes write only such
 * values, so a painted style saved and loaded again grows exactly the same strands.
 */
float storableValue(float value, PixelEncoding encoding, bool signedVector);

/**
 * Applies one stamp of @p settings over @p footprint to its map of @p style. @p combDirection
 * (unit, tangent to the surface; comb brush only) and @p cursorSpeed (object units per second)
 * give what a comb stamp adds, times strength and falloff: direction × min(1, combStrength ×
 * speed / reference speed); the texel's comb vector is then cut to length 1 if longer.
 *
 * With w = strength × falloff weight of a texel, c its comb vector, n its face normal
 * (TexelWeight::normal; a zero normal makes all of c tangential) and T(v) = v − (v·n) n:
 * - smooth: m = the falloff-weighted mean of the footprint's comb vectors (taken before the
 *   stamp); c += w (T(m) − T(c)). The normal part stays; w ≤ 1 never overshoots, repeated
 *   stamps converge; a footprint whose vectors are all equal is left bit for bit.
 * - puff: c −= w T(c), and a normal part pointing into the skin (c·n < 0) shrinks by w too.
 *   It adds no normal component: hair grows along normal + comb, so with less of the comb
 *   along the skin the strands stand up, and nothing points further into the skin.
 * - cut: length += w (min(length, cutLength) − length): down to cutLength at most, never up.
 * - length: length ×= 1 + w (lengthFactor − 1), kept in [0, 1] (the channel's range; the
 *   style's max_length scales it).
 * @return the rects of texels that changed, in the painted map's texels (for regrowth).
 */
std::vector<TexelRect> applyStamp(Style& style,
  const BrushSettings& settings,
  const BrushFootprint& footprint,
  const glm::vec3& combDirection = glm::vec3(0.0f),
  float cursorSpeed = 0.0f);

/// Writes @p edit's before (undo) or after (redo) values back; returns the rects it covers.
std::vector<TexelRect> applyEdit(Style& style, const MapEdit& edit, bool undo);

/**
 * The tiles of @p grower to regrow after texels of @p rects changed in map @p map (whose
 * resolution may differ from the placement map's), ascending, without duplicates.
 */
std::vector<std::size_t> tilesForMapRects(const HairGrower& grower,
  const Style& style,
  MapKind map,
  const std::vector<TexelRect>& rects);
} // namespace hair
