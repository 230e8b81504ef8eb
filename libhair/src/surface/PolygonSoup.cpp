#include "hair/surface/PolygonSoup.h"

#include "hair/surface/TriangleMesh.h"

namespace hair
{
PolygonSoup toPolygonSoup(const TriangleMesh& mesh, const std::string& source)
{
  PolygonSoup soup;
  soup.source = source;
  soup.positions = mesh.positions;
  soup.normals = mesh.normals;
  soup.uvs = mesh.uvs;
  soup.polygons.reserve(mesh.faces.size());
  for (const auto& face : mesh.faces)
  {
    soup.polygons.push_back({ face[0], face[1], face[2] });
  }
  return soup;
}
} // namespace hair
