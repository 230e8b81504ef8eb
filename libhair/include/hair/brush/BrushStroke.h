#pragma once
/**
 * @file BrushStroke.h
 * @brief What the placement, colour, comb, eraser, smooth, puff, cut and length brushes write
 * into a style's maps, and
 * the per-stroke record that undoes and redoes it exactly.
 */
#include "hair/brush/SurfaceBrush.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"

#include <glm/vec3.hpp>

#include <cstdint>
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
  Length     ///< painted length times lengthFactor (shorter below 1, longer above)
};

/// Which of a style's maps a brush writes.
enum class MapKind
{
  Placement,
  Colour,
  Comb
};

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

/// The map of @p style that @p kind names.
Image& mapImage(Style& style, MapKind kind);
const Image& mapImage(const Style& style, MapKind kind);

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
