#pragma once
/**
 * @file SurfaceProbeAvx512.h
 * @brief Internal to the surface probe: its pass over a whole strand group in one AVX-512
 * register, and what it shares with the AVX2 and lane-by-lane passes.
 */
#include "hair/growth/SurfaceProbe.h"

#include <glm/vec3.hpp>

namespace hair
{
/// Above a floor by this many voxels, a trilinear sample is above it too, whatever it rounds.
inline constexpr float kProbeFloorMargin = 1e-4f;

/// Whether the CPU runs probeAvx512.
bool hasAvx512();

/**
 * probeSurfaceLanes over 2 × kSurfaceLanes lanes: @p in's arrays hold all of them, and bit l of
 * @p mayCrossLanes is lane l's group's mayCrossAny. The same bits as the two groups probed one
 * after the other.
 */
bool probeAvx512(const DistanceFieldView& f, const SurfaceProbeLanes& in, unsigned mayCrossLanes);

/// firstInsideOnSegment of up to 16 pieces in one pass: the same samples, the same answer.
int firstInsideAvx512(const DistanceFieldView& f,
  const glm::vec3& previous,
  const glm::vec3& q,
  int pieces);
/// firstInsideOnSegments in AVX-512 passes: all walks' cell masks first, then the fine reads.
void firstInsideManyAvx512(const DistanceFieldView& f,
  const SegmentWalk* walks,
  int count,
  int* entries);
/// blockBoundDistanceField of @p table at 16 points (@p x, @p y, @p z) into @p bounds.
void blockBoundsAvx512(const DistanceFieldView& f,
  const float* table,
  const float* x,
  const float* y,
  const float* z,
  float* bounds);
} // namespace hair
