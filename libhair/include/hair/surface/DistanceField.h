#pragma once
/**
 * @file DistanceField.h
 * @brief A narrow-band signed distance field on a dense grid, sampled trilinearly: what surface
 * collision asks for every node of every strand.
 *
 * Grid points hold the exact signed distance to the surface, clamped to the band
 * [-bandInside, bandOutside]; the sign is exact too (a mesh: the winding count of the closed mesh
 * along each grid column; a parametric surface: its own distance). The signed distance d is
 * 1-Lipschitz and trilinear weights are a convex combination of the corners, so the sampled value
 * φ satisfies |φ(p) - d(p)| ≤ √3 / 2 × voxelSize wherever |d| stays inside the band
 * (errorBound()): a node with φ above that is outside, certainly.
 */
#include "hair/surface/TriangleMesh.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace hair
{
class ParametricSurface;

/// What the growth kernel reads: the raw grid, by value.
struct DistanceFieldView
{
  const float* values = nullptr; ///< nx × ny × nz, x fastest
  int nx = 0;
  int ny = 0;
  int nz = 0;
  glm::vec3 origin{ 0.0f }; ///< position of grid point (0, 0, 0)
  float voxel = 1.0f;
  float inverseVoxel = 1.0f;
  float bandOutside = 0.0f;
  float bandInside = 0.0f;
  /// Beyond the band: per block of kFarBlock³ voxels, a lower bound of the distance of any of its
  /// points to the surface (0 for blocks the band reaches and for blocks inside the body).
  const float* far = nullptr;
  /// Per block, a lower bound of the distance of its points to any thin part of the body (one
  /// a long segment could pass through with both ends outside).
  const float* thin = nullptr;
  /// Per block, the same for a root's first segment (DistanceField::rootThinBound): at least
  /// thin's value.
  const float* rootThin = nullptr;
  int fx = 0;
  int fy = 0;
  int fz = 0;
  float inverseBlock = 1.0f;
  /// A bit per cell (by its lowest corner (i, j, k); cellMasked): 1 where a corner's value is not
  /// bandOutside. Where it is 0 the trilinear sample is bandOutside exactly, without reading it.
  /// One 64-bit word per block of the far bound (its 4³ cells), so nearby cells share a word.
  const std::uint64_t* bandCells = nullptr;
  /// A bit per cell, laid out alike: 1 where a corner's value is negative. Where it is 0 no
  /// sample is negative.
  const std::uint64_t* insideCells = nullptr;
  /// A byte per group of kRingGroup³ cells (by its cells' lowest corners, x fastest over rx × ry
  /// × rz groups, and 3 bytes of padding). A group without a cell in the band (bandCells) holds
  /// its chessboard distance in groups to the nearest group with one, 1 to kRingCap: its points
  /// lie at least ringBound(r) from the surface, the bound that settles most nodes a few voxels
  /// out, where the block bound (far) is still 0. A group with a cell in the band holds
  /// kBandGroupCode or more: a floor of the lowest value at its grid points (groupFloor), which no
  /// sample in it goes below.
  const std::uint8_t* rings = nullptr;
  int rx = 0;
  int ry = 0;
  int rz = 0;
  /// The floor of a band group's code c: (c - kBandGroupCode) × groupStep + groupFloor.
  float groupStep = 0.0f;
  float groupFloor = 0.0f;
  /// bandOutside minus the field's error bound: how far a point of the first ring is, at least.
  float ringBase = 0.0f;
  /// The width of a ring: kRingGroup voxels.
  float ringStep = 0.0f;
  bool valid() const { return values != nullptr; }
};

/// How far a trilinear sample of a field of @p voxel size may be from the true signed distance:
/// √3 / 2 voxels, and a little more for rounding.
inline float fieldErrorBound(float voxel)
{
  return 0.8660254f * voxel * 1.0001f;
}

/// Voxels per side of the blocks of the far-field bound.
inline constexpr int kFarBlock = 4;
/// Cells per block.
inline constexpr int kFarBlockCells = kFarBlock * kFarBlock * kFarBlock;

static_assert(kFarBlockCells == 64, "a cell mask word holds one block's cells");

/// Cells per side of the groups DistanceFieldView::rings counts rings of.
inline constexpr int kRingGroup = 2;
/// The farthest ring DistanceFieldView::rings counts; a group that far or farther holds it.
inline constexpr int kRingCap = 32;
/// The first code of a group with a cell in the band, in DistanceFieldView::rings.
inline constexpr int kBandGroupCode = 64;
/// Codes from kBandGroupCode up: the floors a band group's lowest value is rounded down to.
inline constexpr int kBandGroupFloors = 256 - kBandGroupCode;

/// The ring of @p code in DistanceFieldView::rings: 0 for a group with a cell in the band.
inline int ringOfCode(int code)
{
  return code >= kBandGroupCode ? 0 : code;
}

/// The floor of band group code @p code: no grid point of the group holds less.
inline float groupFloorDistanceField(const DistanceFieldView& v, int code)
{
  return static_cast<float>(code - kBandGroupCode) * v.groupStep + v.groupFloor;
}

/**
 * The lower bound of the distance to the surface of any point in a group @p ring rings out (0 for
 * a group with a cell in the band). Every corner of a cell outside the band is at least
 * bandOutside from the surface, so every point outside the band's cells is at least ringBase from
 * it (the field's error bound is the farthest a point lies from a corner); a group r rings out is
 * at least kRingGroup (r - 1) voxels from the band's cells along some axis, so its points are at
 * least (r - 1) × ringStep + ringBase from the surface, a little less for rounding. A point off
 * the grid maps to the cell nearest it; offGridBoundDistanceField grows its bound.
 */
inline float ringBoundDistanceField(const DistanceFieldView& v, int ring)
{
  return ring == 0 ? 0.0f
                   : (static_cast<float>(ring - 1) * v.ringStep + v.ringBase) * (1.0f - 1e-6f);
}

/// The word of cell (@p i, @p j, @p k) (its lowest corner) in DistanceFieldView's cell masks.
inline std::size_t cellMaskWord(const DistanceFieldView& v, int i, int j, int k)
{
  const auto z = static_cast<std::size_t>(k >> 2);
  const auto y = static_cast<std::size_t>(j >> 2);
  const auto x = static_cast<std::size_t>(i >> 2);
  return (z * static_cast<std::size_t>(v.fy) + y) * static_cast<std::size_t>(v.fx) + x;
}

/// The bit of that cell in its word.
inline int cellMaskBit(int i, int j, int k)
{
  return (k & 3) * 16 + (j & 3) * 4 + (i & 3);
}

/// Whether @p mask (DistanceFieldView::bandCells or ::insideCells) holds cell (i, j, k).
inline bool cellMasked(const DistanceFieldView& v, const std::uint64_t* mask, int i, int j, int k)
{
  return ((mask[cellMaskWord(v, i, j, k)] >> cellMaskBit(i, j, k)) & 1u) != 0;
}

/// How fine and how wide the field is.
struct DistanceFieldOptions
{
  std::size_t maxVoxels = 6000000; ///< the grid's size (4 bytes a voxel) is at most this
  float bandOutside = 0.0f;        ///< world units; 0: 1.5 voxels
  float bandInside = 0.0f;         ///< world units; 0: 1.5 voxels
  int threads = 0;                 ///< 0 = all cores
};

/**
 * @class DistanceField
 * @brief The grid covers the surface's bounding box grown by the outer band and a voxel, so a
 * point outside the grid is farther than the band: sample() gives bandOutside there.
 */
class DistanceField
{
public:
  DistanceField() = default;
  /// The field of a closed mesh wound outward (capOpenBorders closes an open one).
  static DistanceField fromClosedMesh(const TriangleMesh& closed,
    const DistanceFieldOptions& options = {});
  /// The field of a parametric surface from its exact signed distance.
  static DistanceField fromSurface(const ParametricSurface& surface,
    const DistanceFieldOptions& options = {});

  bool empty() const { return values_.empty(); }
  DistanceFieldView view() const;
  float voxelSize() const { return voxel_; }
  float bandOutside() const { return bandOutside_; }
  float bandInside() const { return bandInside_; }
  /// How far the sampled value may be from the true signed distance: √3 / 2 voxels.
  float errorBound() const { return fieldErrorBound(voxel_); }
  /// Grid points per axis.
  int size(int axis) const { return dims_[static_cast<std::size_t>(axis)]; }

  /// The trilinear sample at @p p (bandOutside outside the grid).
  float sample(const glm::vec3& p) const;
  /// The gradient of the trilinear interpolant at @p p (not normalised; zero where flat).
  glm::vec3 gradient(const glm::vec3& p) const;
  /// The value stored at grid point (i, j, k).
  float at(int i, int j, int k) const;

  /// A lower bound of the distance to the surface at @p p, also far beyond the band, where @p p
  /// is outside the body (0 inside it).
  float farBound(const glm::vec3& p) const;
  /**
   * A lower bound of the distance from @p p to the thin parts of the body: blocks of the surface
   * with no block at least two blocks deep inside within two blocks of them (parts thinner than
   * about (4 × kFarBlock + 3) voxels, which a segment longer than them could cross with both
   * its ends outside: an ear). Where the body is thicker, a segment crossing it leaves a node
   * inside, and collision sees that.
   */
  float thinBound(const glm::vec3& p) const;
  /**
   * thinBound for a root's first segment, which leaves the skin at the root: the thin parts are
   * the blocks of the surface with no block wholly inside within two blocks of them (parts
   * thinner than about (2 × kFarBlock + 3) voxels). Where the skin crosses two blocks of the
   * band, the outer one is three blocks from any block two deep, so thinBound is 0 beside almost
   * every root of a smooth body; this one is not. Growth walks a first segment that leaves the
   * skin at a low angle whatever this says (Cantilever's kLowFirstSegment).
   */
  float rootThinBound(const glm::vec3& p) const;
  /// Blocks flagged thin (for tests and the report).
  std::size_t thinBlocks() const { return thinBlocks_; }
  /// Blocks flagged thin for roots (a subset of the thin ones).
  std::size_t rootThinBlocks() const { return rootThinBlocks_; }

  std::size_t memoryBytes() const
  {
    return (values_.capacity() + far_.capacity() + thin_.capacity() + rootThin_.capacity()) *
      sizeof(float) +
      (bandCells_.capacity() + insideCells_.capacity()) * sizeof(std::uint64_t) + rings_.capacity();
  }

private:
  /// Sizes the grid for the box [lo, hi] and sets every value to @p fill.
  void allocate(const glm::vec3& lo,
    const glm::vec3& hi,
    const DistanceFieldOptions& options,
    float fill);
  /// What a block of the far bound holds: a value in the band, or only outer or inner band values.
  enum class BlockKind : std::uint8_t
  {
    Outside,
    Band,
    Inside
  };
  /// Marks the blocks the band reaches and counts, block by block, how far the others are;
  /// returns each block's kind.
  std::vector<BlockKind> buildFarBound();
  /// Sets the cell masks (DistanceFieldView::bandCells, ::insideCells) from the values, reading
  /// only the blocks of @p kinds (buildFarBound's) that hold a value in the band.
  void buildCellMasks(const std::vector<BlockKind>& kinds, int threads);
  /// Sets DistanceFieldView::rings from the band's cell mask.
  void buildRings(int threads);

  std::vector<float> values_;
  std::vector<float> far_;
  std::vector<float> thin_;
  std::vector<float> rootThin_;
  std::vector<std::uint64_t> bandCells_;
  std::vector<std::uint64_t> insideCells_;
  std::vector<std::uint8_t> rings_;
  std::array<int, 3> ringDims_{ 0, 0, 0 };
  std::size_t thinBlocks_ = 0;
  std::size_t rootThinBlocks_ = 0;
  std::array<int, 3> farDims_{ 0, 0, 0 };
  std::array<int, 3> dims_{ 0, 0, 0 };
  glm::vec3 origin_{ 0.0f };
  float voxel_ = 1.0f;
  float bandOutside_ = 0.0f;
  float bandInside_ = 0.0f;
};

/// The gradient of @p v's trilinear interpolant at @p p (DistanceField::gradient).
glm::vec3 distanceFieldGradient(const DistanceFieldView& v, const glm::vec3& p);

/**
 * @p bound, a lower bound of the distance to the surface at the point of the grid's box nearest
 * @p p, grown with p's distance to the box: the surface lies inside the box, and for a point c of
 * a convex box nearest p and any s in it, |p - s|² ≥ |p - c|² + |c - s|².
 */
inline float offGridBoundDistanceField(const DistanceFieldView& v,
  float bound,
  float px,
  float py,
  float pz)
{
  // Written as the vectorised probe computes it (growth/SurfaceProbe), so both agree bit for bit.
  const auto beyond = [&v](float p, float o, int n)
  {
    const float hi = o + v.voxel * static_cast<float>(n - 1);
    const float below = o - p > 0.0f ? o - p : 0.0f;
    const float above = p - hi > 0.0f ? p - hi : 0.0f;
    return below + above;
  };
  const float bx = beyond(px, v.origin.x, v.nx);
  const float by = beyond(py, v.origin.y, v.ny);
  const float bz = beyond(pz, v.origin.z, v.nz);
  const float outside = bx * bx + by * by + bz * bz;
  // A little below the exact value: the square root rounds.
  return outside > 0.0f ? std::sqrt(outside + bound * bound) * (1.0f - 1e-6f) : bound;
}

/// A block bound of @p table (DistanceFieldView::far or ::thin) at @p p, off the grid too.
inline float blockBoundDistanceField(const DistanceFieldView& v,
  const float* table,
  float px,
  float py,
  float pz)
{
  const auto cell = [&v](float p, float o, int n)
  {
    const float g = (p - o) * v.inverseBlock;
    const auto top = static_cast<float>(n - 1);
    return static_cast<int>(g < 0.0f ? 0.0f : (g > top ? top : g));
  };
  const int x = cell(px, v.origin.x, v.fx);
  const int y = cell(py, v.origin.y, v.fy);
  const int z = cell(pz, v.origin.z, v.fz);
  return offGridBoundDistanceField(v, table[(z * v.fy + y) * v.fx + x], px, py, pz);
}

/// DistanceField::farBound of @p v at @p p, the same arithmetic as the growth kernel's.
inline float farBoundDistanceField(const DistanceFieldView& v, float px, float py, float pz)
{
  return blockBoundDistanceField(v, v.far, px, py, pz);
}

/// DistanceField::thinBound of @p v at @p p.
inline float thinBoundDistanceField(const DistanceFieldView& v, float px, float py, float pz)
{
  return blockBoundDistanceField(v, v.thin, px, py, pz);
}

/// DistanceField::rootThinBound of @p v at @p p.
inline float rootThinBoundDistanceField(const DistanceFieldView& v, float px, float py, float pz)
{
  return blockBoundDistanceField(v, v.rootThin, px, py, pz);
}

/// The index in @p v's rings of the group of the cell sampleDistanceField reads at @p p (off the
/// grid: the cell nearest p), the same arithmetic.
inline int ringIndexDistanceField(const DistanceFieldView& v, float px, float py, float pz)
{
  const auto axis = [&v](float p, float o, int n)
  {
    float g = (p - o) * v.inverseVoxel;
    const auto top = static_cast<float>(n - 1);
    g = g < 0.0f ? 0.0f : (g > top ? top : g);
    const int k = static_cast<int>(g);
    return (k > n - 2 ? n - 2 : k) / kRingGroup;
  };
  const int ix = axis(px, v.origin.x, v.nx);
  const int iy = axis(py, v.origin.y, v.ny);
  const int iz = axis(pz, v.origin.z, v.nz);
  return (iz * v.ry + iy) * v.rx + ix;
}

/// Trilinear sample of @p v at @p p, the same arithmetic as the growth kernel's.
inline float sampleDistanceField(const DistanceFieldView& v, float px, float py, float pz)
{
  const auto axis = [&v](float p, float o, int n, int& i, float& f)
  {
    float g = (p - o) * v.inverseVoxel;
    const auto top = static_cast<float>(n - 1);
    g = g < 0.0f ? 0.0f : (g > top ? top : g);
    int k = static_cast<int>(g);
    k = k > n - 2 ? n - 2 : k;
    i = k;
    f = g - static_cast<float>(k);
  };
  int ix = 0;
  int iy = 0;
  int iz = 0;
  float fx = 0.0f;
  float fy = 0.0f;
  float fz = 0.0f;
  axis(px, v.origin.x, v.nx, ix, fx);
  axis(py, v.origin.y, v.ny, iy, fy);
  axis(pz, v.origin.z, v.nz, iz, fz);
  const int sx = 1;
  const int sy = v.nx;
  const int sz = v.nx * v.ny;
  const float* c = v.values + static_cast<std::ptrdiff_t>((iz * v.ny + iy) * v.nx + ix);
  const float c00 = c[0] + fx * (c[sx] - c[0]);
  const float c10 = c[sy] + fx * (c[sy + sx] - c[sy]);
  const float c01 = c[sz] + fx * (c[sz + sx] - c[sz]);
  const float c11 = c[sz + sy] + fx * (c[sz + sy + sx] - c[sz + sy]);
  const float c0 = c00 + fy * (c10 - c00);
  const float c1 = c01 + fy * (c11 - c01);
  return c0 + fz * (c1 - c0);
}

/// std::lround of @p x for grid coordinates, inline and the same in the vectorised probe: the
/// nearest integer, halves away from zero; -1 (off every grid) where |x| ≥ 10⁹.
inline int roundGridCoordinate(float x)
{
  if (!(std::fabs(x) < 1e9f))
  {
    return -1;
  }
  const int whole = static_cast<int>(x);                // towards zero
  const float fraction = x - static_cast<float>(whole); // exact
  return whole + (fraction >= 0.5f ? 1 : 0) - (fraction <= -0.5f ? 1 : 0);
}

/**
 * A lower bound of the surface's distance at @p q from the grid alone: a grid point c holds the
 * exact distance d(c) (clamped to the band: never more), and the distance is 1-Lipschitz, so
 * d(q) ≥ d(c) - |q - c|. Grid points along the way out @p n (unit) give nearly d(q) where the
 * surface is smooth: what settles most nodes too near it for the interpolation's error bound.
 */
inline float lipschitzBoundDistanceField(const DistanceFieldView& f,
  const glm::vec3& q,
  const glm::vec3& n)
{
  float best = -std::numeric_limits<float>::max();
  for (const float reach : { 0.75f, 1.25f })
  {
    const glm::vec3 g = (q + reach * f.voxel * n - f.origin) * f.inverseVoxel;
    const int x = roundGridCoordinate(g.x);
    const int y = roundGridCoordinate(g.y);
    const int z = roundGridCoordinate(g.z);
    if (x < 0 || y < 0 || z < 0 || x >= f.nx || y >= f.ny || z >= f.nz)
    {
      continue;
    }
    const glm::vec3 c = f.origin +
      f.voxel * glm::vec3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    const float value = f.values[(z * f.ny + y) * f.nx + x];
    // A little below the bound: the grid point's position is rounded, so is |q - c|.
    const float candidate = value - glm::length(q - c) * (1.0f + 1e-5f) - 1e-6f * f.voxel;
    best = best < candidate ? candidate : best;
  }
  return best;
}
} // namespace hair
