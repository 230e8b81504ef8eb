#pragma once
/**
 * @file HairGrower.h
 * @brief Grows a Groom from a surface and a style, fully or tile by tile.
 *
 * Per face (mesh) or per texel (parametric surface), each placement texel spawns pores at
 * positions drawn from a counter-based RNG keyed by the seed and the texel (and the face in
 * per-area density mode); pores outside the face are discarded. Each pore becomes a strand:
 * initial direction = interpolated normal + random jitter + comb vector, shaped by the
 * cantilever model, kept out of the bounding volume and off the surface itself (surface
 * collision: the initial direction at least the minimum root angle above the root's face, then
 * every node the style's clearance away). All randomness is keyed, so growing a tile alone gives
 * bit-identical strands to growing everything, for any thread count.
 */
#include "hair/growth/Cantilever.h"
#include "hair/growth/Groom.h"
#include "hair/mapping/Mapping.h"
#include "hair/style/Style.h"
#include "hair/surface/BoundingVolume.h"
#include "hair/surface/CollisionSurface.h"
#include "hair/surface/ParametricSurface.h"
#include "hair/surface/TriangleMesh.h"

#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace hair
{
/// Texels [x0, x1) × [y0, y1) of the placement map; x may run past the edges of a wrapping map.
struct TexelRect
{
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

/**
 * @class HairGrower
 * @brief Holds the precomputed per-face data (texture-space triangles, texel bounding boxes,
 * tile → face lists) and grows tiles from the style it references.
 *
 * The surface and style are referenced, not copied: paint the style's maps, then regrow the
 * tiles of the changed texels. Rebuild the grower when the surface, the mapping or the placement
 * map's resolution changes.
 */
class HairGrower
{
public:
  static constexpr int kTileSize = 16;

  /// Grows on a triangle mesh with the style's mapping (parametric mapping needs UVs = params).
  /// With the atlas mapping it grows on the first of @p atlas and the style's atlas that was
  /// made with the style's atlas parameters for this mesh, else on a new one (atlasComputed()).
  /// With surface collision on, @p collision is what strands collide with: built from this mesh
  /// earlier (CollisionSurface::fromMesh), or null to build it here.
  HairGrower(const TriangleMesh& mesh,
    const Style& style,
    std::shared_ptr<const Atlas> atlas = nullptr,
    std::shared_ptr<const CollisionSurface> collision = nullptr);
  /// Grows on a parametric surface: analytically with its own parameters, else on its
  /// tessellation with the style's mapping (an atlas as for a mesh). @p collision:
  /// CollisionSurface::fromSurface of it.
  HairGrower(const ParametricSurface& surface,
    const Style& style,
    std::shared_ptr<const Atlas> atlas = nullptr,
    std::shared_ptr<const CollisionSurface> collision = nullptr);

  HairGrower(const HairGrower&) = delete;
  HairGrower& operator=(const HairGrower&) = delete;
  HairGrower(HairGrower&&) = default;
  ~HairGrower();

  /// Grows every tile and the single strands. @p threads 0 = all cores.
  Groom grow(int threads = 0) const;
  /// As grow(), adding to @p counts what surface collision did (tests, benchmarks).
  Groom grow(int threads, CollisionCounts& counts) const;
  /// A groom of the right shape with no strands: regrowTiles() over all its tiles, in any
  /// batches, then equals grow() (how long growth reports progress and stops when cancelled).
  Groom emptyGroom() const;
  /// Regrows every tile of @p groom in place, reusing its memory (what an interactive session
  /// does after a global change); same strands as grow().
  void regrowAll(Groom& groom, int threads = 0) const;
  /// Regrows the tiles covering @p rect (and nothing else); returns their indices, ascending.
  std::vector<std::size_t> regrow(Groom& groom, const TexelRect& rect, int threads = 0) const;
  /// Regrows the given tiles (indices from tilesCovering; the single-strand tile allowed).
  void regrowTiles(Groom& groom, const std::vector<std::size_t>& tiles, int threads = 0) const;
  /// The tile indices holding texels of @p rect, ascending, without duplicates.
  std::vector<std::size_t> tilesCovering(const TexelRect& rect) const;
  /// The placement texels whose strands sample the colour/comb map texels of @p rect in a map of
  /// @p width × @p height (a different resolution than placement is allowed).
  TexelRect placementRectForMapRect(const TexelRect& rect, int width, int height) const;

  /// Expected number of map strands for the current maps (integral of the requested density).
  double expectedStrandCount() const;
  /**
   * The unit normal of the surface's tangent plane at each root of tile @p tile, in the tile's
   * strand order: the face the pore lies on (mesh), the surface's own normal (analytic growth),
   * the nearest face for a single strand. Places the pores again, without growing the strands.
   */
  std::vector<glm::vec3> rootNormals(std::size_t tile) const;

  /**
   * Grows from now on on a pose of the surface (issue 20: hair on a moving face): @p positions,
   * one per vertex of the mesh the grower was made with, in its order (the same topology). Texture
   * space stays the rest pose's: every pore keeps its face and barycentric coordinates, so a root
   * rides its face exactly; per-area densities, the mean texel size (clumps) and the mapping are
   * the rest pose's, so each strand keeps its id, length and random draws. What changes is what
   * the pose changes: the root's position and normal, the comb (turned with its face: a comb stays
   * relative to the skin), the bounding volume (a fitted one is fitted again), and collision, with
   * @p collision (CollisionSurface::fromMesh of the pose's displayMesh(); null: built here when
   * the style collides). Gravity stays in world space. The rest positions give back the rest
   * grower bit for bit. Single strands stay at their points. Throws hair::Error for another vertex
   * count, a non-finite position, or a parametric surface (pose its tessellation as a mesh).
   */
  void setPose(std::span<const glm::vec3> positions,
    std::shared_ptr<const CollisionSurface> collision = nullptr);
  /// Whether the grower grows on a pose other than the rest pose.
  bool posed() const { return posed_; }

  /// What strands collide with (null when the style turns surface collision off).
  const std::shared_ptr<const CollisionSurface>& collisionSurface() const { return collision_; }
  /// The clearance surface collision keeps (the style's, or the surface's default); 0 when off.
  float collisionOffset() const { return collider_.offset; }

  /// The mesh hair grows on (the tessellation for a parametric surface) and its mapping.
  const TriangleMesh& displayMesh() const { return mesh_; }
  const std::optional<BoundingVolume>& volume() const { return volume_; }
  const ResolvedMapping& mapping() const { return mapping_; }
  /// The parametric surface grown on (analytically or on its tessellation); null for a mesh.
  const ParametricSurface* parametricSurface() const { return parametric_; }
  bool isAnalytic() const { return parametric_ != nullptr && analytic_; }
  const Style& style() const { return *style_; }
  /// The atlas grown on (mapping kind Atlas), else null. displayMesh() is its growth mesh.
  const std::shared_ptr<const Atlas>& atlas() const { return atlas_; }
  /// True when no atlas given fitted the surface and the style's parameters, so one was made.
  bool atlasComputed() const { return atlasComputed_; }

private:
  /// What the paper pre-generates per face, in placement-texel units (u·width, v·height).
  struct FaceRecord
  {
    std::array<glm::vec2, 3> uv; ///< unwrapped texture-space corners, in texels
    std::array<glm::vec3, 3> position;
    std::array<glm::vec3, 3> normal;
    glm::vec3 faceNormal{ 0.0f };
    float inverseDenominator = 0.0f;      ///< 1 / (2 × signed texture-space area); 0: degenerate
    float areaRatio = 0.0f;               ///< object-space area per unit texel area
    int x0 = 0, x1 = -1, y0 = 0, y1 = -1; ///< texel bounding box, inclusive (x unwrapped)
    std::uint32_t id = 0;                 ///< the face's index in the mesh
    /// Posed: the rotation from the face's rest frame to its pose's (turns the comb).
    glm::mat3 combRotation{ 1.0f };
  };
  /// pointOnFace's test alone, without a branch: whether @p q lies on face @p r, and its
  /// barycentric coordinates @p b (of corners 1 and 2) whether or not.
  static bool onFace(const FaceRecord& r,
    const glm::vec2& e1,
    const glm::vec2& e2,
    const glm::vec2& q,
    glm::vec2& b);
  /// The point of face @p r at barycentric coordinates @p b (onFace's) and its unit interpolated
  /// normal (the face's where that vanishes).
  static void placeOnFace(const FaceRecord& r,
    const glm::vec2& b,
    glm::vec3& position,
    glm::vec3& normal);
  /**
   * Whether texel-space point @p q lies on face @p r (edges @p e1 = uv1 − uv0, @p e2 = uv2 − uv0,
   * hoisted by the caller); if so, its @p position and unit interpolated @p normal (the face's
   * where that vanishes): what places a pore, and a clump's centre.
   */
  static bool pointOnFace(const FaceRecord& r,
    const glm::vec2& e1,
    const glm::vec2& e2,
    const glm::vec2& q,
    glm::vec3& position,
    glm::vec3& normal);
  void prepareMesh();
  void resolveVolume();
  /// With the atlas mapping: picks or makes the atlas and grows on its mesh from then on.
  void useAtlas(std::shared_ptr<const Atlas> candidate);
  void resolveCollision(std::shared_ptr<const CollisionSurface> collision);
  /// Places tile @p tile's pores into the thread's scratch (seeds, colours, texels, normals).
  void placeTile(std::size_t tile) const;
  /// The normal of the face of the display mesh nearest @p p (single strands without collision).
  glm::vec3 nearestFaceNormal(const glm::vec3& p) const;
  /// Grows tile @p tile into @p out; with @p strandThreads > 1 its strands are bent in chunks
  /// that many threads share (for a regrow of a few tiles).
  void growTile(std::size_t tile,
    StrandTile& out,
    CollisionCounts* counts = nullptr,
    int strandThreads = 1) const;
  void growMeshTile(int tileX, int tileY) const;
  void growParametricTile(int tileX, int tileY) const;
  /// The clump of each strand placed in this thread's tile scratch, and the clumps' centre seeds.
  void assignClumps() const;
  /// The centre strand of a clump centred at @p texel (texel coordinates): on the surface point
  /// there, along its normal and comb, as long as its texel's painted length; none off the
  /// surface or where the length is 0.
  std::optional<StrandSeed> clumpCentre(const glm::vec2& texel) const;
  /// Expected strands of texel (x, y) of a parametric surface grown on its own parameters.
  float parametricTexelRate(int x, int y) const;

  const Style* style_ = nullptr;
  const ParametricSurface* parametric_ = nullptr;
  bool analytic_ = false;
  TriangleMesh mesh_;
  ResolvedMapping mapping_;
  std::optional<BoundingVolume> volume_;
  std::shared_ptr<const Atlas> atlas_;
  bool atlasComputed_ = false;
  std::shared_ptr<const CollisionSurface> collision_;
  SurfaceCollider collider_;
  int width_ = 0;
  int height_ = 0;
  int tilesX_ = 0;
  int tilesY_ = 0;
  // The rest pose (setPose): the source mesh's positions, the growth mesh's normals and face
  // normals, and each growth-mesh vertex's source vertex (the atlas splits vertices).
  std::vector<glm::vec3> restPositions_;
  std::vector<glm::vec3> restNormals_;
  std::vector<glm::vec3> restFaceNormals_;
  std::vector<std::uint32_t> sourceVertex_;
  std::vector<std::array<std::uint32_t, 3>> sourceFaces_;
  bool posed_ = false;
  /// The surface's mean texel size (object units per texel side): what the clump map's sizes are
  /// measured in.
  float texelSize_ = 1.0f;
  /// A face and one texel (x unwrapped) of it that may hold its pores.
  struct Fragment
  {
    std::uint32_t face; ///< index into its tile's faces
    std::int32_t x;
    std::int32_t y;
  };
  /// What growing one tile reads, contiguous: copies of the records of the faces over it (in
  /// face order) and its fragments in canonical order (face, row, column). Copies, not indices
  /// into one array: a tile's faces are scattered through a fine mesh (75k faces on the bunny)
  /// and every lookup would miss the cache.
  struct TileMesh
  {
    std::vector<FaceRecord> faces;
    std::vector<Fragment> fragments;
  };
  std::vector<TileMesh> tiles_;
};
} // namespace hair
