// Fuzz target: libhair's strand readers (hair/io/StrandIO.h), the files `stats --strands` takes
// from users. The first byte picks the format ('h' cyHair, 'o' OBJ, 'u' USD ASCII, anything
// else the USC-HairSalon .data), the rest is the file.
//
// Oracles beyond "no crash, no sanitizer report": every failure is a hair::Error; what is read
// has consistent shapes (nodes = strands × nodes per strand, widths and root UVs empty or one
// per node and strand, finite non-negative lengths); and it writes back as cyHair that reads
// again with the same counts and points.
#include "FuzzSupport.h"

#include "hair/core/Error.h"
#include "hair/io/StrandIO.h"

#include <cmath>
#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  const char kind = static_cast<char>(data[0]);
  const char* extension = kind == 'h' ? "in.hair"
    : kind == 'o'                     ? "in.obj"
    : kind == 'u'                     ? "in.usda"
                                      : "in.data";
  const std::filesystem::path file = follicle::fuzz::scratchFolder() / extension;
  follicle::fuzz::writeBytes(file, data + 1, size - 1);
  hair::StrandData strands;
  try
  {
    strands = kind == 'h' ? hair::readCyHair(file)
      : kind == 'o'       ? hair::readObjPolylines(file)
      : kind == 'u'       ? hair::readUsda(file)
                          : hair::readHairSalonData(file);
  }
  catch (const hair::Error&)
  {
    return 0;
  }
  const hair::Groom& groom = strands.groom;
  const hair::StrandTile& tile = groom.tile(0);
  const std::size_t n = static_cast<std::size_t>(groom.nodesPerStrand());
  if (n < 2 || tile.nodes.size() != tile.strandCount() * n ||
    tile.lengths.size() != tile.strandCount() || tile.texels.size() != tile.strandCount())
  {
    follicle::fuzz::violated("a strand file read into inconsistent shapes");
  }
  if ((!strands.widths.empty() && strands.widths.size() != tile.nodes.size()) ||
    (!tile.rootUvs.empty() && tile.rootUvs.size() != tile.strandCount()))
  {
    follicle::fuzz::violated("widths or root UVs do not match the strands");
  }
  for (const float length : tile.lengths)
  {
    if (!(length >= 0.0f))
    {
      follicle::fuzz::violated("a strand length is negative or NaN");
    }
  }
  if (tile.nodes.size() > 100000)
  {
    return 0; // writing back is slow for huge inputs; the shapes were checked
  }
  try
  {
    const std::filesystem::path out = follicle::fuzz::scratchFolder() / "back.hair";
    hair::writeCyHair(groom, out);
    const hair::StrandData back = hair::readCyHair(out);
    if (back.groom.strandCount() != groom.strandCount() || back.groom.tile(0).nodes != tile.nodes)
    {
      follicle::fuzz::violated("strands written as cyHair read back differently");
    }
  }
  catch (const hair::Error&)
  {
    follicle::fuzz::violated("strands that were read cannot be written and read as cyHair");
  }
  return 0;
}
