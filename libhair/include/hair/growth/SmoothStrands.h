#pragma once
/**
 * @file SmoothStrands.h
 * @brief Strands as smooth curves through their nodes: uniform Catmull-Rom splines, sampled.
 *
 * The paper's strands are polylines of equidistant nodes; drawn or exported as they are, 8 nodes
 * show their corners. A Catmull-Rom spline passes through every node with a continuous tangent,
 * so a few nodes read as a smooth hair. The ends use reflected phantom nodes (P₋₁ = 2P₀ − P₁),
 * which keeps a straight strand straight.
 */
#include "hair/growth/Groom.h"

#include <glm/vec3.hpp>

#include <span>

namespace hair
{
/// The most points a segment may be sampled with.
inline constexpr int kMaxCurveSamples = 64;

/**
 * Samples the Catmull-Rom spline through @p nodes (#nodes ≥ 1) with @p samplesPerSegment
 * points per segment (1 … kMaxCurveSamples).
 * @param[out] out (#nodes − 1) × samplesPerSegment + 1 points; point k × samplesPerSegment is
 * node k, exactly.
 */
void sampleCatmullRom(std::span<const glm::vec3> nodes,
  int samplesPerSegment,
  std::span<glm::vec3> out);

/**
 * @p groom with every strand replaced by its Catmull-Rom curve sampled with
 * @p samplesPerSegment points per segment: (nodesPerStrand − 1) × samplesPerSegment + 1 nodes a
 * strand, every other per-strand value (colour, texel, length, root UV, widths) as it was.
 * Throws hair::Error for a count outside 1 … kMaxCurveSamples.
 */
Groom smoothGroom(const Groom& groom, int samplesPerSegment);
} // namespace hair
