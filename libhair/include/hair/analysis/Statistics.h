#pragma once
/**
 * @file Statistics.h
 * @brief What a groom holds, in numbers: counts, lengths, root angles, curvature, density
 * achieved vs requested per unit area, nodes inside the surface or the bounding volume, memory.
 */
#include "hair/growth/Groom.h"
#include "hair/growth/HairGrower.h"

#include <cstddef>
#include <string>
#include <vector>

namespace hair
{
/// Summary of one per-strand value (length, root angle, curvature).
struct LengthSummary
{
  float min = 0.0f;
  float mean = 0.0f;
  float max = 0.0f;
  /// Counts of strands in equal bins over [min, max]; shape: #bins.
  std::vector<std::size_t> histogram;
};

/**
 * @brief Achieved hair density per unit surface area against what the maps request.
 *
 * The request has the shape of the density map over the surface (the texel's density where a
 * strand would grow, i.e. where its length is positive), scaled so it integrates to the
 * expected strand count. Compared per block of blockTexels × blockTexels placement texels (big
 * enough that counting noise stays small: a few hundred strands a block). The paper's per-texel
 * density on a distorting mapping misses the request where texture space is squeezed or
 * stretched; the per-area mode meets it.
 */
struct DensityStatistics
{
  bool perAreaMode = false;
  int blockTexels = 0;           ///< side of a comparison block, in placement texels
  std::size_t blocks = 0;        ///< blocks where hair is requested
  double requestedPerArea = 0.0; ///< expected strands / area where hair is requested
  double achievedPerArea = 0.0;  ///< map strands / the same area
  double rmseRelative = 0.0;     ///< area-weighted RMSE of achieved − requested, / requested
  /// Per face of the grower's display mesh: achieved / requested of its block (NaN where no hair
  /// is requested). Filled only with StatisticsOptions::faceDensity; shape #F or empty.
  std::vector<float> faceRatio;
};

/// What computeStatistics measures beyond counts and lengths.
struct StatisticsOptions
{
  int bins = 20;            ///< histogram bins (≥ 1)
  bool density = true;      ///< achieved vs requested density (DensityStatistics)
  bool faceDensity = false; ///< also DensityStatistics::faceRatio, for a heat map
  int densityBlock = 0;     ///< block side in texels (power of two); 0 = chosen for ~400 strands
  bool roots = true;        ///< root angles to the normal of the root's face
  bool penetration = true;  ///< nodes inside the surface (InsideTest) and the bounding volume
  int threads = 0;          ///< 0 = all cores
};

struct GroomStatistics
{
  std::size_t strands = 0;
  std::size_t nodes = 0;
  std::size_t singleStrands = 0;
  LengthSummary length;
  /// Nodes (roots excluded) inside the growth surface or inside the bounding volume, counted by
  /// exact tests, not by the distance field collision uses (analysis/InsideTest.h).
  std::size_t penetratingNodes = 0;
  /// Nodes (roots excluded) inside the growth surface: its generalised winding number above ½.
  std::size_t insideSurfaceNodes = 0;
  /// Nodes inside the bounding volume where it applies: every node of a strand rooted outside
  /// it, the nodes after a strand rooted inside has left it (growth/Cantilever.h).
  std::size_t insideVolumeNodes = 0;
  double expectedStrands = 0.0; ///< requested by the maps (integral of density)
  double surfaceArea = 0.0;
  /// Angle between each strand's first segment and the normal of its root's face, degrees.
  LengthSummary rootAngle;
  /// Mean discrete curvature along each strand (Menger curvature of consecutive nodes, 1/unit).
  LengthSummary curvature;
  /// Root and tip widths (object units) of the strands that carry their own (a thickness map's;
  /// single strands do not), as growth gave them to every export.
  LengthSummary rootWidth;
  LengthSummary tipWidth;
  bool hasWidths = false; ///< false: no strand carries a width (written as null)
  /// Strands whose nodes form a helix (analysis/HelixMeasure: measured, not the curl map's
  /// request), and their radius and pitch (rise per turn), object units.
  std::size_t curledStrands = 0;
  LengthSummary curlRadius;
  LengthSummary curlPitch;
  /// Clumps with a member (StrandTile::clumps), members per clump, and per clump of two or more
  /// the root-mean-square distance of its members' roots and tips from their mean: how wide a
  /// clump is at the skin and at the tips (equal without clumping, 0 at the tips at strength 1).
  std::size_t clumps = 0;
  LengthSummary clumpMembers;
  LengthSummary clumpRootRadius;
  LengthSummary clumpTipRadius;
  bool hasClumps = false; ///< false: the strands carry no clump keys (written as null)
  DensityStatistics density;
  std::size_t memoryBytes = 0;
  double growMilliseconds = 0.0; ///< filled in by the caller that timed the growth
  /// The surface grown on as a JSON value (a parametric surface's kind and dimensions, null for
  /// a mesh), filled in by the caller that knows it; empty: not known (written as null).
  std::string surfaceJson;
  /// What was measured: strands read from a file know no surface, maps, density, root faces or
  /// inside; their quantities are reported as unknown (JSON null, no CSV row), never as 0.
  bool hasSurface = true;
  bool hasRootAngles = true;
  bool hasPenetration = true;
  bool hasDensity = true;
};

/// One row per strand, in the groom's order; every vector has shape #strands. NaN (and, for
/// texels, Groom::kSingleStrandTexel) where a value is unknown.
struct StrandTable
{
  std::vector<float> length;
  std::vector<float> rootAngle; ///< degrees to the normal of the root's face
  std::vector<float> curvature; ///< mean Menger curvature, 1/unit
  std::vector<glm::vec2> rootUv;
  std::vector<std::uint32_t> texel;
  std::vector<float> width; ///< root width, object units; filled in by the caller that knows it
};

/// The per-strand values of @p groom; root angles need @p grower (null: strands from a file).
StrandTable computeStrandTable(const Groom& groom, const HairGrower* grower, int threads = 0);

/// CSV with header `id,length,root_angle_deg,curvature,root_u,root_v,texel,width`; unknown
/// values are empty fields.
std::string strandTableToCsv(const StrandTable& table);

/// Computes the statistics of @p groom grown by @p grower. @p bins: histogram bins (≥ 1).
GroomStatistics computeStatistics(const Groom& groom, const HairGrower& grower, int bins = 20);

/// Computes what @p options ask for of @p groom grown by @p grower.
GroomStatistics computeStatistics(const Groom& groom,
  const HairGrower& grower,
  const StatisticsOptions& options);

/// Counts, lengths and curvature of strands read from a file (no surface, no maps): density,
/// root angles and penetration are marked unknown (GroomStatistics::hasSurface false).
GroomStatistics computeStrandStatistics(const Groom& groom, int bins = 20);

/// The statistics as a JSON object (keys: strands, nodes, single_strands, penetrating_nodes,
/// inside_surface_nodes, inside_volume_nodes,
/// length {count, min, mean, max, bin_width, histogram}, root_angle_deg {…}, curvature {…},
/// root_width {…}, tip_width {…}, curled_strands, curl_radius {…}, curl_pitch {…}, clumps,
/// clump_members {…}, clump_root_radius {…}, clump_tip_radius {…}, expected_strands,
/// achieved_over_expected, surface_area, strands_per_area, density {mode, block_texels, blocks,
/// requested_per_area, achieved_per_area, rmse_relative}, memory_bytes, bytes_per_strand,
/// grow_ms, surface); null for what was not measured.
std::string statisticsToJson(const GroomStatistics& statistics);

/// The same numbers as CSV rows `quantity,statistic,value` (histogram bins as bin_0, bin_1, …).
std::string statisticsToCsv(const GroomStatistics& statistics);
} // namespace hair
