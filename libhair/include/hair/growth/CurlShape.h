#pragma once
/**
 * @file CurlShape.h
 * @brief Curl and frizz (the curl map of issue 15): a strand as a helix around its
 * cantilever-bent centre line, with a random deviation per node.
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
 * settle it, given half or a quarter of its offset or none (its centre-line node, which collision
 * settled).
 */
#include "hair/growth/Cantilever.h"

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

/**
 * Curls the strands of @p seeds in place. @p curls: one per seed. @p nodes: (#seeds ×
 * (segments + 1)), root first, as growCantileverStrands wrote them (the centre lines); on
 * return, the curled strands. Strands whose curl is all zero are not touched (bit for bit).
 */
void curlStrands(std::span<const StrandSeed> seeds,
  std::span<const CurlSeed> curls,
  const CurlParameters& parameters,
  glm::vec3* nodes);
} // namespace hair
