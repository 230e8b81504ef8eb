#pragma once
/**
 * @file StylingSession.h
 * @brief What the styling app edits: a surface, a style, the grower and the groom, the brush
 * and the per-stroke edits that undo and redo — without Qt and without VTK, so that tests and
 * benchmarks drive exactly what the app runs.
 */
#include "Animation.h"
#include "StyleParameters.h"

#include "hair/brush/BrushStroke.h"
#include "hair/brush/SurfaceBrush.h"
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"
#include "hair/style/Style.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <deque>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace follicle
{
/// The surface a session grows on: a prepared mesh, or a parametric surface, and what strands
/// collide with on it, built once (with the first style that asks for surface collision) and
/// kept while styles change.
struct SessionSurface
{
  std::shared_ptr<const hair::ParametricSurface> parametric; ///< null for a mesh
  hair::TriangleMesh mesh; ///< the prepared mesh (empty if parametric)
  std::string description; ///< file path or surface name
  std::string source;      ///< what it was opened from, as LoadRequest::surfaceKey() writes it
  /// The last atlas made for this surface, so that a style switched back to it, or a parameter
  /// edit that rebuilds the grower, does not make it again (makeGrower keeps it).
  std::shared_ptr<const hair::Atlas> atlas;
  std::shared_ptr<const hair::CollisionSurface> collision; ///< null until a style needs it

  /// The same surface, sharing the parametric surface, the atlas and the collision surface (not
  /// rebuilt).
  SessionSurface share() const;
};

/// A point where the ray through the cursor met the surface (object space).
struct SurfaceHit
{
  std::size_t face = 0;
  glm::vec3 position{ 0.0f };
  glm::vec3 normal{ 0.0f, 0.0f, 1.0f };
};

/// One stamp of a stroke, as StrokeSampler spaces them along its path.
struct StrokeStamp
{
  SurfaceHit hit;
  double seconds = 0.0;
  glm::vec3 direction{ 0.0f }; ///< unit, along the path on the surface; zero where it has none
  float speed = 0.0f;          ///< object units per second, measured over the path
};

/// One undoable change: a stroke's map texels, the list of single strands, or the style's
/// parameters.
struct SessionEdit
{
  std::string label;
  std::optional<hair::MapEdit> map;
  std::optional<std::vector<hair::SingleStrand>> strandsBefore;
  std::optional<std::vector<hair::SingleStrand>> strandsAfter;
  std::optional<StyleParameters> parametersBefore;
  std::optional<StyleParameters> parametersAfter;
  /// The optional map the stroke created where the style had none, and the neutral fill it was
  /// created with (the stroke's `map` record is relative to it): undo removes the map again and
  /// restores parametersBefore (the scales it set), redo creates it again and repaints.
  std::optional<hair::MapKind> createdMap;
  hair::Image createdFill;
  bool empty() const { return !map && !strandsBefore && !parametersBefore && !createdMap; }
};

/// What beginStroke() did before the stroke's first stamp.
struct StrokeStart
{
  bool painting = true; ///< false: the brush's map could not be created, the stroke paints none
  /// The brush's optional map was absent and was created with its neutral fill.
  bool createdMap = false;
  /// Every tile was regrown (a new thickness, clump or ageing map gives every strand its own
  /// values).
  bool regrewAll = false;
  std::string message; ///< for the status bar: what was created or set, or why not
};

/// What undoing or redoing an edit regrew: tiles, and for parameters how much.
struct EditResult
{
  std::vector<std::size_t> tiles;                   ///< tiles regrown in place
  ParameterScope scope = ParameterScope::Unchanged; ///< Growth: all tiles; Grower: rebuilt
};

/// What one stamp (or one event's stamps) did, for the status bar and the benchmark.
struct StampResult
{
  std::vector<std::size_t> tiles; ///< tiles regrown (ascending)
  std::size_t texels = 0;         ///< texels under the brush (mirrored stamps included)
  std::size_t stamps = 0;         ///< stamps applied (mirrored stamps included)
};

/// Where a brush's mirror image goes: none, across the plane of the mapping's axis and front
/// (through its centre), or across a plane normal to X, Y or Z through the surface's centre.
enum class MirrorMode
{
  Off,
  Mapping,
  X,
  Y,
  Z
};

/// A plane: points p with dot(p - origin, normal) = 0 (normal unit).
struct MirrorPlane
{
  glm::vec3 origin{ 0.0f };
  glm::vec3 normal{ 0.0f, 0.0f, 1.0f };
  glm::vec3 point(const glm::vec3& p) const;
  glm::vec3 vector(const glm::vec3& v) const;
};

/**
 * @class StylingSession
 * @brief Owns the surface, the style (at a stable address: the grower refers to it), the
 * grower, the groom and the brush; paints, regrows only what changed, undoes and redoes.
 */
class StylingSession
{
public:
  StylingSession();
  ~StylingSession();
  StylingSession(const StylingSession&) = delete;
  StylingSession& operator=(const StylingSession&) = delete;

  /// Replaces surface and style and grows everything (@p threads 0 = all cores).
  void reset(SessionSurface surface, hair::Style style, int threads = 0);
  /// Replaces the style on the same surface (a new mapping or map size rebuilds the grower).
  void setStyle(hair::Style style);
  /// Takes a grower and groom grown elsewhere (a worker thread) for this surface and style.
  void adopt(SessionSurface surface,
    std::unique_ptr<hair::Style> style,
    std::unique_ptr<hair::HairGrower> grower,
    hair::Groom groom);
  /// Rebuilds grower and brush after a change of mapping or growth parameters, regrows all.
  void rebuild();
  /// Regrows every tile in place (after a global parameter such as the growth time changed).
  void regrowAll();

  bool ready() const { return grower_ != nullptr; }
  const SessionSurface& surface() const { return surface_; }
  const hair::Style& style() const { return *style_; }
  /// Direct access for parameter edits; call rebuild() or regrowAll() afterwards.
  hair::Style& mutableStyle() { return *style_; }
  const hair::HairGrower& grower() const { return *grower_; }
  const hair::Groom& groom() const { return groom_; }
  const hair::SurfaceBrush& brush() const { return *brush_; }
  hair::BrushSettings& brushSettings() { return settings_; }
  const hair::BrushSettings& brushSettings() const { return settings_; }

  /// Path the style was loaded from or saved to (empty for a new style).
  const std::filesystem::path& stylePath() const { return stylePath_; }
  void setStylePath(std::filesystem::path path) { stylePath_ = std::move(path); }
  /// True when the style changed since it was loaded or saved.
  bool modified() const { return modified_; }
  void setModified(bool modified) { modified_ = modified; }
  /// Bumped by every change of the style: what autosave compares.
  std::uint64_t changeCount() const { return changeCount_; }

  /**
   * Starts a stroke with the current brush settings and mirror. A brush whose optional map the
   * style lacks creates it first (hair::neutralMap: strands grow as before), with the growth
   * scales it needs; both are part of the stroke's edit, and a stroke that paints nothing
   * removes them again.
   */
  StrokeStart beginStroke();
  bool inStroke() const { return recorder_.active(); }
  /**
   * Paints @p stamps (one event's, spaced along the stroke by StrokeSampler) into the brush's
   * map, each mirrored too when a mirror is on, then regrows the tiles of every changed texel
   * once. The comb takes each stamp's direction projected onto the tangent plane and its amount
   * from the stamp's speed; a stamp without a direction does not comb.
   */
  StampResult stamps(const std::vector<StrokeStamp>& stamps);
  /// One stamp (stamps() of one).
  StampResult stamp(const StrokeStamp& stamp);
  /// Ends the stroke: its edit (empty if it changed nothing), to push on an undo stack.
  SessionEdit endStroke();
  /// The root width strands are exported and rendered with while they carry none of their own
  /// (export.width, or kDefaultWidthFraction of the surface's diagonal).
  float defaultRootWidth() const;

  /// The mirror every brush stroke is painted with (taken at beginStroke()).
  void setMirror(MirrorMode mode) { mirror_ = mode; }
  MirrorMode mirror() const { return mirror_; }
  /// The plane of @p mode for this surface and mapping (none for Off, or a mapping without an
  /// axis and front).
  std::optional<MirrorPlane> mirrorPlane(MirrorMode mode) const;
  /// @p hit mirrored by @p plane and moved onto the surface (the closest point within
  /// @p reach of the mirrored point), or none when the surface is not that near.
  std::optional<SurfaceHit> mirrored(const SurfaceHit& hit,
    const MirrorPlane& plane,
    float reach) const;

  /// The diagonal of the surface's bounding box: what brush sizes are relative to.
  float surfaceSize() const { return surfaceSize_; }
  /// The centre of the surface's bounding box.
  glm::vec3 surfaceCentre() const { return surfaceCentre_; }

  /**
   * Sets the style's parameters (the Style panel): what changed is regrown — all tiles for
   * growth parameters, a new grower for the mapping or the bounding volume, nothing for the
   * appearance. A mapping the surface cannot take throws hair::Error and changes nothing.
   */
  ParameterScope setParameters(const StyleParameters& parameters);
  /// The edit that setParameters(@p after) makes, applied (empty if nothing changes).
  SessionEdit editParameters(const StyleParameters& after, const std::string& label);

  /// Places a single strand at @p hit along the normal, of the brush's length and colour.
  SessionEdit addSingleStrand(const SurfaceHit& hit);
  /// Removes single strand @p index.
  SessionEdit removeSingleStrand(std::size_t index);
  /// The single strand whose root is nearest @p shown, a point of the shown pose, within
  /// @p maxDistance, if any (the roots are the rest pose's: compared at restHit(shown)).
  std::optional<std::size_t> nearestSingleStrand(const SurfaceHit& shown, float maxDistance) const;

  /// Undoes (@p undo) or redoes @p edit; returns what was regrown.
  EditResult apply(const SessionEdit& edit, bool undo);

  /// Sets the growth time and regrows every tile.
  void setGrowthTime(float time);

  /// The frame that stands for the rest pose (no frame of the animation).
  static constexpr int kRestFrame = -1;
  /// What the frames' collision surfaces, kept so that a frame shown again need not build its
  /// own, hold at most together (the head's take about 25 MB each: the talking head's 24 fit).
  static constexpr std::size_t kFrameCollisionBytes = std::size_t(768) << 20;
  /**
   * Takes an animation of this session's mesh (Animation::load; null: none) and shows the rest
   * pose. A new surface (reset(), adopt()) drops it; a new style or grower keeps it and its frame.
   */
  void setAnimation(std::shared_ptr<const Animation> animation);
  const std::shared_ptr<const Animation>& animation() const { return animation_; }
  /**
   * Grows frame @p frame of the animation (kRestFrame: the rest pose, the static groom bit for
   * bit): the grower is posed (HairGrower::setPose, with collision as the style says) and every
   * tile regrows. The maps stay the rest pose's: strokes made on any frame paint them through
   * restHit(). Throws hair::Error for a frame out of range.
   */
  void setFrame(int frame);
  /// The frame shown (kRestFrame without an animation).
  int frame() const { return frame_; }
  /// What the frames' kept collision surfaces hold (at most kFrameCollisionBytes).
  std::size_t frameCollisionBytes() const;
  /**
   * @p hit, a point of the shown pose (SessionScene picks the posed surface: the same faces), as
   * the same point of the rest pose: its face, the same barycentric coordinates on the rest face,
   * the rest face's normal. On the rest pose, @p hit itself.
   */
  SurfaceHit restHit(const SurfaceHit& hit) const;
  /// restHit() undone: @p rest, a point of the rest pose, where the shown pose has it (its face,
  /// the same barycentric coordinates on the posed face, that face's normal).
  SurfaceHit shownHit(const SurfaceHit& rest) const;
  /// @p direction, a vector of the shown pose on face @p face, carried to the rest face (the
  /// face's affine map from its pose back to rest); on the rest pose, @p direction itself.
  glm::vec3 restDirection(std::size_t face, const glm::vec3& direction) const;

private:
  /// Poses the grower for frame_ (nothing on the rest pose, which a new grower is in).
  void poseGrower();
  std::vector<std::size_t> regrowForRects(hair::MapKind map,
    const std::vector<hair::TexelRect>& rects);
  void touch();
  void measureSurface();
  /// Removes optional map @p map that a stroke created and restores the parameters before it.
  void removeCreatedMap(hair::MapKind map, const StyleParameters& before);
  /// Paints one stamp of the stroke (no regrowth); adds its changed rects to @p rects.
  void paint(const SurfaceHit& hit,
    const glm::vec3& direction,
    float speed,
    std::vector<hair::TexelRect>& rects,
    StampResult& result);

  SessionSurface surface_;
  std::unique_ptr<hair::Style> style_;
  std::unique_ptr<hair::HairGrower> grower_;
  std::unique_ptr<hair::SurfaceBrush> brush_;
  hair::Groom groom_;
  hair::BrushSettings settings_;
  hair::BrushSettings strokeSettings_;
  hair::StrokeRecorder recorder_;
  MirrorMode mirror_ = MirrorMode::Off;
  std::optional<MirrorPlane> strokeMirror_;
  /// The map this stroke created, the fill and the parameters before it (see SessionEdit).
  std::optional<hair::MapKind> strokeCreated_;
  hair::Image strokeFill_;
  std::optional<StyleParameters> strokeParametersBefore_;
  float surfaceSize_ = 1.0f;
  glm::vec3 surfaceCentre_{ 0.0f };
  std::filesystem::path stylePath_;
  bool modified_ = false;
  std::uint64_t changeCount_ = 0;
  int threads_ = 0;
  std::shared_ptr<const Animation> animation_;
  int frame_ = kRestFrame;
  /// Each frame's collision surface, built the first time the frame is shown, in the order built.
  std::vector<std::shared_ptr<const hair::CollisionSurface>> frameCollision_;
  std::deque<int> frameCollisionOrder_;
};

/**
 * A grower for @p style on @p surface (both must outlive it). With the atlas mapping it grows on
 * the surface's cached atlas when that was made with the style's parameters (else on the style's,
 * else on a new one), and leaves the atlas it grew on in the surface's cache. Builds the
 * surface's collision surface when the style asks for surface collision and it has none that
 * serves the style's clearance yet, and keeps it in @p surface for the next style.
 */
std::unique_ptr<hair::HairGrower> makeGrower(SessionSurface& surface, const hair::Style& style);
/// The same without caching: the surface's cached atlas and collision surface are used if they
/// fit, never replaced.
std::unique_ptr<hair::HairGrower> makeGrower(const SessionSurface& surface,
  const hair::Style& style);
/// Reads and prepares a mesh file (OBJ, PLY, STL, VTP, OFF).
SessionSurface loadMeshSurface(const std::string& path);
/// The isosurface at @p iso of the scalar volume in @p path (.vti, .mha, .vts), prepared as a
/// mesh file is (the same path as `follicle-cli grow --volume`).
SessionSurface loadVolumeSurface(const std::string& path, float iso);
/// A parametric surface by name (sphere, ellipsoid, cylinder, torus) with @p parameters'
/// dimensions (unset ones: the defaults); throws hair::Error for a bad one.
SessionSurface parametricSurface(const std::string& name,
  const hair::ParametricParameters& parameters = {});
} // namespace follicle
