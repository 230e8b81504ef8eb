#pragma once
/**
 * @file StrandFiles.h
 * @brief Follicle's one strand writer and one strand reader, chosen by extension: VTK XML
 * PolyData `.vtp` (here, with every array), and libhair's cyHair `.hair`, OBJ `.obj`, USD
 * `.usda` and (read only) USC-HairSalon `.data` (hair/io/StrandIO.h). `follicle-cli grow --out`,
 * `stats --export` and the app's Export all write through writeStrandFile.
 */
#include "vtkHairWidgetsModule.h" // for export macro

#include "hair/growth/Groom.h"
#include "hair/io/StrandIO.h"

#include <string>

namespace follicle
{
/// The extensions writeStrandFile knows: ".vtp .hair .obj .usda".
VTKHAIRWIDGETS_EXPORT const char* strandWriteExtensions();
/// The extensions readStrandFile knows: ".vtp .hair .obj .usda .data".
VTKHAIRWIDGETS_EXPORT const char* strandReadExtensions();

/// Throws hair::Error "<path>: unknown strand format '<ext>' (known: …)" unless writeStrandFile
/// can write @p path: call it before any work whose result would go there.
VTKHAIRWIDGETS_EXPORT void checkStrandWritePath(const std::string& path);

/**
 * Writes @p groom as binary `.vtp` polylines, atomically: vtkHairStrandSource with
 * StrandAttributes (point data Colour, Tangent, StrandParameter, Width; cell data StrandId,
 * Length, Texel, StrandColour, RootUV), the units and up axis as field data "Units" and
 * "UpAxis" (strings), points in the options' up axis.
 * @throws hair::Error naming @p path when it cannot be written.
 */
VTKHAIRWIDGETS_EXPORT void writeStrandsVtp(const hair::Groom& groom,
  const std::string& path,
  const hair::StrandWriteOptions& options = {});

/**
 * Reads polylines from a `.vtp` file, every polyline one strand (of other point counts:
 * resampled, hair::importPolylines): colours from StrandColour, else the first point's Colour,
 * else grey; lengths from Length, else measured; texels from Texel, else 0; widths from Width;
 * root UVs from RootUV; units and up axis from the field data.
 * @throws hair::Error "<path>: <problem>" for a missing or unreadable file or no polylines.
 */
VTKHAIRWIDGETS_EXPORT hair::StrandData readStrandsVtp(const std::string& path);

/// Reads any strand file by its extension (strandReadExtensions()); hair::Error naming the
/// extensions known for another.
VTKHAIRWIDGETS_EXPORT hair::StrandData readStrandFile(const std::string& path);

/**
 * Writes strands in the format the extension of @p path names (strandWriteExtensions()),
 * with @p options' widths, units and up axis.
 * @throws hair::Error for another extension (before anything is written) or a failed write.
 */
VTKHAIRWIDGETS_EXPORT void writeStrandFile(const hair::Groom& groom,
  const std::string& path,
  const hair::StrandWriteOptions& options = {});
} // namespace follicle
