#pragma once
/**
 * @file StrandIO.h
 * @brief Strands in interchange formats: Cem Yuksel's cyHair `.hair` (read and write), OBJ
 * polylines and USD ASCII `.usda` BasisCurves (write). VTK `.vtp` lives in vtkHairWidgets
 * (StrandFiles.h). Alembic is not packaged in Debian 12 and is not offered.
 *
 * Every writer replaces its file atomically (hair/AtomicFile.h). Strands are written in the
 * groom's order: tile by tile, the single strands last.
 */
#include "hair/growth/Groom.h"

#include <filesystem>

namespace hair
{
/// How thick written strands are (world units) — cyHair thickness, USD widths.
struct StrandWriteOptions
{
  float rootWidth = 0.01f;
  float tipWidth = 0.01f; ///< linear from root to tip
};

/**
 * @brief Writes cyHair: the 128-byte header ("HAIR", strand and point counts, array flags
 * segments | points | thickness | colour, defaults, info text), then the segments (uint16 per
 * strand), points (float xyz), thickness (float per point) and colour (float rgb per point)
 * arrays, little-endian. Throws hair::Error naming the file when it cannot be written, or when a
 * strand has more than 65,535 segments.
 */
void writeCyHair(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options = {});

/**
 * @brief Reads a cyHair file into a groom of one tile (texels 0; colours from the colour array,
 * else the default colour; lengths measured along the polylines).
 *
 * Throws hair::Error "<file>: <problem>" for a bad signature, counts that disagree with each
 * other or with the file size (checked before allocating), non-finite points, or strands with
 * different segment counts (a Groom holds strands of one node count).
 */
Groom readCyHair(const std::filesystem::path& file);

/// Writes OBJ polylines: `v x y z` per node, then `l i j …` (1-based) per strand; a comment
/// header gives the counts.
void writeObjPolylines(const Groom& groom, const std::filesystem::path& file);

/**
 * @brief Writes a USD ASCII layer with one `BasisCurves` prim: type "linear",
 * curveVertexCounts, points, widths (varying: one per node, root to tip) and displayColor
 * (uniform: one per strand).
 */
void writeUsda(const Groom& groom,
  const std::filesystem::path& file,
  const StrandWriteOptions& options = {});

/// Builds a groom of one tile from flat node data: @p nodes (#strands × nodesPerStrand),
/// @p colours (#strands). Lengths are measured along the polylines.
Groom makeImportedGroom(int nodesPerStrand,
  std::vector<glm::vec3> nodes,
  std::vector<glm::vec3> colours);
} // namespace hair
