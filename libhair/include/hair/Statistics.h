#pragma once
/**
 * @file Statistics.h
 * @brief What a groom holds, in numbers: counts, lengths, density achieved vs requested.
 */
#include "hair/Groom.h"
#include "hair/HairGrower.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hair
{
struct LengthSummary
{
  float min = 0.0f;
  float mean = 0.0f;
  float max = 0.0f;
  /// Counts of strands in equal bins over [min, max]; shape: #bins.
  std::vector<std::size_t> histogram;
};

struct GroomStatistics
{
  std::size_t strands = 0;
  std::size_t nodes = 0;
  std::size_t singleStrands = 0;
  LengthSummary length;
  std::size_t penetratingNodes = 0; ///< nodes inside their strand's collision level
  double expectedStrands = 0.0;     ///< requested by the maps (integral of density)
  double surfaceArea = 0.0;
  std::size_t memoryBytes = 0;
  double growMilliseconds = 0.0;    ///< filled in by the caller that timed the growth
};

/// Computes the statistics of @p groom grown by @p grower. @p bins: histogram bins (≥ 1).
GroomStatistics computeStatistics(const Groom& groom, const HairGrower& grower, int bins = 20);

/// The statistics as a JSON object (keys: strands, nodes, single_strands, penetrating_nodes,
/// length {min, mean, max, histogram}, expected_strands, achieved_over_expected,
/// surface_area, strands_per_area, memory_bytes, bytes_per_strand, grow_ms).
std::string statisticsToJson(const GroomStatistics& statistics);
} // namespace hair
