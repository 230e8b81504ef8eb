#pragma once
/**
 * @file SurfaceProbe.h
 * @brief The common path of surface collision for a group of strands side by side: which of
 * their new nodes are near the surface (or whose segment could cross a thin part of it), from the
 * distance field's rings and floors (DistanceFieldView::rings), its block bounds beyond the last
 * ring and, only where those do not settle it, its trilinear sample.
 *
 * Every node of every strand asks this, so it runs on kSurfaceLanes lanes at once: with AVX2
 * gathers where the CPU has them, else lane by lane; a pair of groups in one AVX-512 pass where
 * the CPU has that. All give the same bits (the same float operations in the same order, no
 * contraction to FMA).
 */
#include "hair/surface/DistanceField.h"

#include <glm/vec3.hpp>

#include <span>

namespace hair
{
/// Strands the growth kernel grows side by side (one AVX register of floats).
inline constexpr int kSurfaceLanes = 8;

/// One group of lanes' nodes and what the probe decides for them. Arrays of kSurfaceLanes.
struct SurfaceProbeLanes
{
  // Inputs.
  const float* x = nullptr; ///< node positions
  const float* y = nullptr;
  const float* z = nullptr;
  const float* target = nullptr;      ///< the clearance each node must keep
  const float* step = nullptr;        ///< each lane's segment length
  const float* clearBefore = nullptr; ///< a lower bound of the previous node's distance
  float fieldError = 0.0f;            ///< the field's error bound
  float crossingMinimum = 0.0f;       ///< segments longer than this may hide a thin part
  bool mayCrossAny = false;           ///< whether any lane's segment is longer than that
  // Outputs.
  float* clear = nullptr; ///< a lower bound of the node's distance (meaningful where it can cross)
  float* rare = nullptr;  ///< 1: the node takes the rare path (near, or its segment may cross)
  float* cross = nullptr; ///< 1: its segment may cross a thin part
  float* near = nullptr;  ///< 1: the node is nearer than its target (else at least that away)
  float* lower = nullptr; ///< a lower bound of the node's distance outside the surface (0 inside)
  float* phi = nullptr;   ///< the field's sample where it was read, else NaN
  /// Where all three are set (on the pair's first group), probeSurfaceLanePair's one-pass probe
  /// also writes cross and near as bits (lane l of the pair: bit l) and sets *bitsWritten; the
  /// other paths leave all three as they are.
  unsigned* crossBits = nullptr;
  unsigned* nearBits = nullptr;
  bool* bitsWritten = nullptr;
};

/// Fills @p lanes' outputs from field @p f; returns whether any lane is rare.
bool probeSurfaceLanes(const DistanceFieldView& f, const SurfaceProbeLanes& lanes);

/**
 * probeSurfaceLanes of two groups side by side (a strand group of 2 × kSurfaceLanes lanes), in one
 * AVX-512 pass where the CPU has it and @p second's arrays follow @p first's; else one after the
 * other. The same bits either way. Returns whether any lane of either is rare.
 */
bool probeSurfaceLanePair(const DistanceFieldView& f,
  const SurfaceProbeLanes& first,
  const SurfaceProbeLanes& second);

/// Whether probeSurfaceLanePair costs one pass here (AVX-512), not two.
bool surfaceLanePairsInOnePass();

/// probeSurfaceLanes lane by lane, without AVX2: the reference the fast path must equal.
bool probeSurfaceLanesReference(const DistanceFieldView& f, const SurfaceProbeLanes& lanes);

/**
 * The first of the samples k = 1 … @p pieces - 1 at previous + k / pieces × (q - previous) where
 * the field is negative (inside), or -1: whether a long segment passes through a thin part (an
 * ear) between its two outside ends. At most 16 pieces.
 */
int firstInsideOnSegment(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces);

/// A segment for firstInsideOnSegments: from @p previous to @p q, sampled in @p pieces pieces.
struct SegmentWalk
{
  glm::vec3 previous{ 0.0f };
  glm::vec3 q{ 0.0f };
  int pieces = 0;
};

/**
 * firstInsideOnSegment of each of @p walks into @p entries (one per walk), the same answers. The
 * walks read their cells' masks together, so that those reads (often from beyond the core's
 * cache) overlap instead of each walk waiting for its own.
 */
void firstInsideOnSegments(const DistanceFieldView& f,
  std::span<const SegmentWalk> walks,
  std::span<int> entries);

/// Points side by side for blockBounds: a strand group's lanes.
inline constexpr int kBlockBoundLanes = 2 * kSurfaceLanes;

/**
 * blockBoundDistanceField of @p table (one of @p f's block tables) at kBlockBoundLanes points
 * @p x, @p y, @p z into @p bounds: in one AVX-512 pass where the CPU has it, the same bits.
 */
void blockBounds(const DistanceFieldView& f,
  const float* table,
  const float* x,
  const float* y,
  const float* z,
  float* bounds);

/// firstInsideOnSegment sample by sample, without AVX2: the reference.
int firstInsideOnSegmentReference(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces);
} // namespace hair
