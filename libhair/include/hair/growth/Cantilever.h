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

#include <glm/vec3.hpp>

#include <span>

namespace hair
{
/// Where one strand starts and how long it is.
struct StrandSeed
{
  glm::vec3 root{ 0.0f };
  glm::vec3 direction{ 0.0f, 0.0f, 1.0f }; ///< unit initial direction
  float length = 1.0f;
};

struct CantileverParameters
{
  int segments = 15;                               ///< nodes per strand = segments + 1
  float stiffness = 1.0f;                          ///< EI
  float gravity = 1.0f;                            ///< weight per unit length w
  glm::vec3 gravityDirection{ 0.0f, -1.0f, 0.0f }; ///< unit
  const BoundingVolume* volume = nullptr;          ///< collide with it when set
};

/**
 * Grows the strands of @p seeds. Output @p nodes: (#seeds × (segments + 1)), root first, every
 * segment of length L / segments (to float rounding) except where a collision push could not
 * keep it: a node never ends inside the volume's level set through its root, or the volume
 * itself when the root is outside.
 */
void growCantileverStrands(std::span<const StrandSeed> seeds,
  const CantileverParameters& parameters,
  glm::vec3* nodes);

/// The level a strand rooted at @p root must stay at or above: min(1, level(root)).
float collisionLevel(const BoundingVolume& volume, const glm::vec3& root);
} // namespace hair
