#pragma once
/**
 * @file StrandFiles.h
 * @brief Strands as VTK XML PolyData (`.vtp`), written with every array and read back for
 * statistics; and reading any strand file Follicle writes (`.vtp`, cyHair `.hair`).
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/growth/Groom.h"

#include <string>

namespace follicle
{
/**
 * Writes @p groom as binary `.vtp` polylines, atomically: vtkHairStrandSource with
 * StrandAttributes (point data Colour, Tangent, StrandParameter; cell data StrandId, Length,
 * Texel and StrandColour) into vtkHairStrandWriter.
 * @throws hair::Error naming @p path when it cannot be written.
 */
VTKHAIRWIDGETS_EXPORT void writeStrandsVtp(const hair::Groom& groom, const std::string& path);

/**
 * Reads polylines from a `.vtp` file into a groom of one tile, every polyline one strand:
 * colours from StrandColour, else the first point's Colour, else grey; lengths from Length,
 * else measured; texels from Texel, else 0.
 * @throws hair::Error "<path>: <problem>" for a missing or unreadable file, no polylines, or
 * polylines of different point counts.
 */
VTKHAIRWIDGETS_EXPORT hair::Groom readStrandsVtp(const std::string& path);

/// readStrandsVtp() for `.vtp`, hair::readCyHair() for `.hair`; hair::Error for other extensions.
VTKHAIRWIDGETS_EXPORT hair::Groom readStrandFile(const std::string& path);

/**
 * Writes strands in the format the extension of @p path names: `.vtp`, `.hair` (cyHair), `.obj`
 * (polylines) or `.usda` (USD BasisCurves), with strand width @p width (cyHair, USD).
 * @throws hair::Error for another extension or a failed write.
 */
VTKHAIRWIDGETS_EXPORT void writeStrandFile(const hair::Groom& groom,
  const std::string& path,
  float width = 0.01f);
} // namespace follicle
