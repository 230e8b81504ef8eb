#pragma once
/**
 * @file Cantilever.h
 * @brief Strand shape by the discrete cantilever-beam model of Anjyo et al. 1992.
 *
 * A strand of length L is a beam clamped at its pore. At arc length s the weight of the hair
 * beyond it, w (L - s), acting at lever arm (L - s)/2 across the strand, gives the bending moment
 * M(s) = w sin φ (L - s)² / 2 (φ = angle between strand and gravity); the curvature is M / EI.
 * Integrated exactly over each half segment, so the bend depends on the strand's own length: a
 * longer strand is heavier and bends more, and a short strand is not a truncated long one. For
 * small loads the tip deflection tends to the textbook w L⁴ / (8 EI).
 */
#include "hair/surface/BoundingVolume.h"
#include "hair/surface/DistanceField.h"

#include <glm/vec3.hpp>

#include <cstddef>
#include <span>

namespace hair
{
class CollisionSurface;

/**
 * Collision with the growth surface. A node nearer the surface than its target is moved out
 * along the field's gradient, then back to its segment's length from the node before (the
 * paper's push-out); node k's target is min(offset, k × segment × rampSlope), so a strand leaving
 * the skin at the minimum root angle is never pushed. A segment that would cross a part thinner
 * than itself (an ear) is turned along that part's surface instead: the strand drapes over it.
 */
struct SurfaceCollider
{
  DistanceFieldView field;
  const CollisionSurface* exact = nullptr; ///< where the field's gradient is no guide (deep inside)
  float offset = 0.0f;
  float rampSlope = 0.0f; ///< sin(minimum root angle)
};

/// Where one strand starts and how long it is.
struct StrandSeed
{
  glm::vec3 root{ 0.0f };
  glm::vec3 direction{ 0.0f, 0.0f, 1.0f }; ///< unit initial direction
  float length = 1.0f;
  /// This strand's EI (a stiffness map's value), or below 0: CantileverParameters::stiffness.
  float stiffness = -1.0f;
};

/// RK4 steps per segment of the continuous bend model.
inline constexpr int kContinuousSubsteps = 16;

struct CantileverParameters
{
  int segments = 15;                               ///< nodes per strand = segments + 1
  float stiffness = 1.0f;                          ///< EI, where a seed has none of its own
  bool perStrandStiffness = false;                 ///< some seeds carry their own EI
  float gravity = 1.0f;                            ///< weight per unit length w
  glm::vec3 gravityDirection{ 0.0f, -1.0f, 0.0f }; ///< unit
  /// The beam equation integrated along each segment (RK4, kContinuousSubsteps steps) instead of
  /// the paper's half-segment turns: the discrete model's limit as segments grow.
  bool continuous = false;
  /// Collide with it when set. A strand rooted inside the volume (below kRootOnVolume) is free of
  /// it until it has left it; from then on, as a strand rooted outside, no node enters it.
  const BoundingVolume* volume = nullptr;
  const SurfaceCollider* surface = nullptr; ///< collide with the growth surface when set
};

/**
 * Grows the strands of @p seeds. Output @p nodes: (#seeds × (segments + 1)), root first, every
 * segment of length L / segments (to float rounding) except where a collision push could not
 * keep it (a node that no turn of its segment gets out of the surface is placed out of it).
 */
void growCantileverStrands(std::span<const StrandSeed> seeds,
  const CantileverParameters& parameters,
  glm::vec3* nodes);

/// A root at this level or above lies on the volume (a fitted parametric surface's roots, to
/// rounding): the volume applies to its strand from the start.
inline constexpr float kRootOnVolume = 1.0f - 1e-4f;

/**
 * The nodes of one strand (@p nodes, @p count of them, root first) inside @p volume where it
 * applies: every node of a strand rooted outside it, and the nodes after a strand rooted inside
 * has first left it. The root is not counted; @p slack is the relative level tolerance.
 */
std::size_t nodesInsideVolume(const BoundingVolume& volume,
  const glm::vec3* nodes,
  std::size_t count,
  float slack = 1e-4f);

/// Counts of what collision did, for tests and statistics (optional).
struct CollisionCounts
{
  std::size_t pushed = 0;       ///< nodes moved out of the surface's clearance
  std::size_t draped = 0;       ///< segments turned so as not to cross a thin part
  std::size_t exact = 0;        ///< nodes that needed the exact surface
  std::size_t lengthBroken = 0; ///< nodes placed out of the surface at the cost of their segment
};

/// As above, adding what collision did to @p counts.
void growCantileverStrands(std::span<const StrandSeed> seeds,
  const CantileverParameters& parameters,
  glm::vec3* nodes,
  CollisionCounts* counts);
} // namespace hair
