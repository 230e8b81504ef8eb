#pragma once
/**
 * @file StrandShape.h
 * @brief Clumps, curl and frizz (the clump and curl maps of issue 15): a strand drawn towards its
 * clump's centre strand, then a helix around that centre line, with a random deviation per node.
 *
 * Clumping first: node k of a strand with clump strength c moves to x_k + c (k / n) (C_k − x_k),
 * C the centre strand of its clump (Clumps.h; grown by the same cantilever, collision included)
 * and n the segments, so the root stays and, at c = 1, the tip meets the centre strand's tip: a
 * cone of hair narrowing to its point. The clumped polyline is the centre line the curl winds
 * round.
 *
 * Node k of a strand of length L and n segments lies at arc length s = k L / n of the centre line
 * (the kernel's output, collision included) and is moved by
 *     w(s) r (cos θ u + sin θ v) + w(s) F (a u + b v) / √2,   θ = 2π f s + phase,
 * where (u, v) is a frame perpendicular to the centre line's tangent carried along it by
 * rotation-minimising transport (Wang et al. 2008's double reflection: it never flips), r the
 * curl radius, f the turns per unit length, F the frizz and (a, b) uniform in [-1, 1)² per
 * node (so a node deviates by at most F). w(s) = min(1, s / ramp), ramp = max(r, 2 L / n)
 * (at most L), keeps the root on the skin and lets the helix grow from it. The phase and the
 * frizz come from the strand's own keyed stream (CurlSeed::key), never from processing order.
 *
 * The node count stays; a helix's nodes are not equidistant in 3D (its segments are the centre
 * line's, L / n, along the centre line). With collision, a node moved into the bounding volume
 * (deeper than its strand's root, for a strand rooted inside it that has not left it yet: the
 * cantilever's rule), or nearer the growth surface than its clearance target, is put back: out
 * along the volume's normal, pushed along the distance field's gradient, or, where that does not
 * settle it, given half or a quarter of its offset or none (its cantilever node, which collision
 * settled); the offset is the clump's and the curl's together.
 */
#include "hair/growth/Cantilever.h"
#include "hair/growth/Clumps.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <span>

namespace hair
{
/// One strand's curl, from the curl map at its root: all zero leaves the strand as it is.
struct CurlSeed
{
  float radius = 0.0f;    ///< helix radius, object units
  float frequency = 0.0f; ///< turns per unit length of the centre line
  float frizz = 0.0f;     ///< largest random deviation of a node, object units
  std::uint64_t key = 0;  ///< the strand's own random stream (phase, then two draws per node)
};

struct CurlParameters
{
  int segments = 15;                        ///< nodes per strand = segments + 1
  const BoundingVolume* volume = nullptr;   ///< the cantilever's volume, when it collides
  const SurfaceCollider* surface = nullptr; ///< the cantilever's surface collision, when on
};

/// The clumps of shapeStrands' strands.
struct ClumpInput
{
  std::span<const ClumpSeed> clumps; ///< one per seed, or empty (no clumping)
  /// The centre strands ClumpSeed::centre indexes: (#centres × (segments + 1)), root first.
  const glm::vec3* centres = nullptr;
};

/**
 * Clumps and curls the strands of @p seeds in place. @p curls: one per seed, or empty (no curl).
 * @p nodes: (#seeds × (segments + 1)), root first, as growCantileverStrands wrote them; on
 * return, the shaped strands. Strands with no curl and no clump strength are not touched (bit for
 * bit).
 */
void shapeStrands(std::span<const StrandSeed> seeds,
  std::span<const CurlSeed> curls,
  const CurlParameters& parameters,
  glm::vec3* nodes,
  const ClumpInput& clumps = {});
} // namespace hair
