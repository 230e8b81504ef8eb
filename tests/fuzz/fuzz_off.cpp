// Fuzz target: the OFF reader libhair owns (hair::readOff), then mesh preparation on what it
// reads, since every soup a file gives goes there next.
//
// Oracles beyond "no crash, no sanitizer report": every failure is a hair::Error; a soup that is
// read has consistent attribute counts; a prepared mesh passes validateMesh and writes back as
// OFF that reads again with the same counts.
#include "FuzzSupport.h"

#include "hair/core/Error.h"
#include "hair/io/MeshIO.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/TriangleMesh.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::filesystem::path file = follicle::fuzz::scratchFolder() / "mesh.off";
  follicle::fuzz::writeBytes(file, data, size);
  hair::PolygonSoup soup;
  try
  {
    soup = hair::readOff(file);
  }
  catch (const hair::Error&)
  {
    return 0;
  }
  if ((!soup.normals.empty() && soup.normals.size() != soup.positions.size()) ||
    (!soup.uvs.empty() && soup.uvs.size() != soup.positions.size()))
  {
    follicle::fuzz::violated("readOff returned attributes not matching the vertex count");
  }
  for (const auto& polygon : soup.polygons)
  {
    if (polygon.size() < 3)
    {
      follicle::fuzz::violated("readOff returned a polygon with fewer than 3 corners");
    }
  }
  // CGAL's preparation is far slower than reading: keep the fuzzer on small soups.
  if (soup.positions.size() > 64 || soup.polygons.size() > 64)
  {
    return 0;
  }
  hair::TriangleMesh mesh;
  try
  {
    mesh = hair::prepareMesh(soup);
  }
  catch (const hair::Error&)
  {
    return 0;
  }
  try
  {
    hair::validateMesh(mesh, "prepared");
    const std::filesystem::path out = follicle::fuzz::scratchFolder() / "prepared.off";
    hair::writeOff(mesh, out);
    const hair::PolygonSoup back = hair::readOff(out);
    if (back.positions.size() != mesh.positions.size() || back.polygons.size() != mesh.faces.size())
    {
      follicle::fuzz::violated("a prepared mesh written as OFF reads back with other counts");
    }
  }
  catch (const hair::Error&)
  {
    follicle::fuzz::violated("a prepared mesh does not validate, write or read back");
  }
  return 0;
}
