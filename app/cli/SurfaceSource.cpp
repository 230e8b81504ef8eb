#include "SurfaceSource.h"

#include "vtkHairMeshReader.h"

#include <iostream>

namespace follicle::cli
{
SurfaceSource SurfaceSource::fromMeshFile(
  const std::string& path, const hair::MeshPreparationOptions& options, bool quiet)
{
  SurfaceSource source;
  const hair::PolygonSoup soup = follicle::readMeshFile(path);
  hair::MeshPreparationReport report;
  source.mesh_ = hair::prepareMesh(soup, options, &report);
  if (!quiet)
  {
    for (const std::string& warning : report.warnings)
    {
      std::cerr << "follicle-cli: " << path << ": warning: " << warning << '\n';
    }
  }
  source.description_ = path + " (" + std::to_string(source.mesh_.positions.size()) +
    " vertices, " + std::to_string(source.mesh_.faces.size()) + " faces)";
  return source;
}

SurfaceSource SurfaceSource::fromParametric(const std::string& name)
{
  SurfaceSource source;
  source.parametric_ = hair::makeParametricSurface(name);
  source.description_ = "parametric " + name;
  return source;
}

hair::HairGrower SurfaceSource::makeGrower(const hair::Style& style) const
{
  if (parametric_)
  {
    return hair::HairGrower(*parametric_, style);
  }
  return hair::HairGrower(mesh_, style);
}
} // namespace follicle::cli
