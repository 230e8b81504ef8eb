#pragma once
/**
 * @file VolumeFile.h
 * @brief What a volume file claims to hold, read from its header alone, and the check that it
 * can hold it: so that a file whose header asks for more than it has (or than the machine has)
 * is refused with its name before any reader allocates for it.
 */
#include <cstdint>
#include <string>

namespace hair
{
/// The most points or cells a volume may have (indices are 32-bit).
inline constexpr std::uint64_t kMaxVolumePoints = 0x7fffffffull;
/// Uncompressed data takes at least this share of a byte per claimed byte (ASCII "0 " is two
/// bytes for a four-byte float): claims above this multiple of the file size are refused.
inline constexpr double kMaxVolumeExpansion = 2.0;
/// Compressed data: no compressor VTK or MetaImage use packs more than this (zlib's limit is
/// about 1032:1), as for images (kMaxImageCompression).
inline constexpr double kMaxVolumeCompression = 2048.0;
/// Reading a volume may plan to use at most this share of the machine's physical memory.
inline constexpr double kMaxVolumeMemoryShare = 0.8;

/// What the header of a volume file says.
struct VolumeClaim
{
  std::string format;            ///< "MetaImage", "VTK XML ImageData", ...
  std::uint64_t points = 0;      ///< grid points or nodes
  std::uint64_t cells = 0;       ///< unstructured grids: cells (0 when not stated)
  std::uint64_t dataBytes = 0;   ///< the least the data can take uncompressed
  std::uint64_t memoryBytes = 0; ///< what reading and converting it takes, about
  bool compressed = false;
  std::string dataFile; ///< where the data is (the file itself, or a MetaImage .raw)
};

/**
 * @brief Reads the header of @p path, by its extension: MetaImage (.mha, .mhd: DimSize,
 * ElementType, ElementNumberOfChannels, CompressedData, ElementDataFile), VTK XML (.vti, .vts:
 * WholeExtent; .vtu: the Pieces' NumberOfPoints and NumberOfCells; compressor) and legacy VTK
 * (.vtk: DIMENSIONS, POINTS, CELLS). Fields it cannot find are left 0.
 * @throws hair::Error naming the file when it cannot be opened or its header is malformed
 * (a size that is not a number, negative or overflowing).
 */
VolumeClaim readVolumeClaim(const std::string& path);

/**
 * @brief Checks the claim of readVolumeClaim(path) against the file and the machine: at most
 * kMaxVolumePoints points and cells; no more data than the data file could hold
 * (kMaxVolumeExpansion times its size uncompressed, kMaxVolumeCompression times compressed,
 * plus 64 KiB); no more memory than kMaxVolumeMemoryShare of the machine's.
 * @throws hair::Error "<path>: ..." saying what the header claims and what it has.
 */
void checkVolumeFile(const std::string& path);
} // namespace hair
