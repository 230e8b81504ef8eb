#include "SurfaceSource.h"

#include "CommandLine.h"

#include "MeshFiles.h"
#include "VolumeFiles.h"

#include "hair/iso/Isosurface.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>

namespace follicle::cli
{
int SurfaceArguments::sourceCount() const
{
  return (mesh ? 1 : 0) + (surface ? 1 : 0) + (volume ? 1 : 0);
}

void addSurfaceOptions(CLI::App& app, SurfaceArguments& arguments, bool volumes)
{
  app.add_option("--mesh", arguments.mesh, "the mesh: OBJ (with UVs), PLY, STL, VTP or OFF");
  app.add_option("--surface", arguments.surface, "a parametric surface")
    ->check(CLI::IsMember({ "sphere", "ellipsoid", "cylinder", "torus" }));
  if (volumes)
  {
    CLI::Option* volume = app.add_option("--volume",
      arguments.volume,
      "grow on the isosurface of a volume (.vti, .mha/.mhd, .vts, .vtu, .vtk) ...");
    CLI::Option* iso = app.add_option(
      "--iso", arguments.iso, "... at this value (values at or above it are inside)");
    volume->needs(iso);
    iso->needs(volume);
    app
      .add_option("--array",
        arguments.array,
        "the volume's point array to take the isosurface of (default: its point scalars)")
      ->type_name("NAME")
      ->needs(volume);
    iso->check(CLI::Validator(
      [](const std::string& text)
      {
        double value = 0.0;
        return CLI::detail::lexical_cast(text, value) && std::isfinite(value)
          ? std::string()
          : "expects a finite number, got '" + text + "'";
      },
      ""));
    app
      .add_option(
        "--remesh", arguments.remesh, "isotropic remeshing of the mesh to edge length L first")
      ->type_name("L")
      ->check(CLI::NonNegativeNumber);
  }
}

SurfaceSource SurfaceSource::fromMeshFile(const std::string& path,
  const hair::MeshPreparationOptions& options,
  bool quiet)
{
  SurfaceSource source;
  const hair::PolygonSoup soup = follicle::readMeshFile(path);
  hair::MeshPreparationReport report;
  // Preparing a mesh of millions of faces takes a while: say what is happening. Small meshes
  // stay silent, so an error on them is the only line printed.
  constexpr std::size_t kLargeMesh = 100000;
  hair::MeshPreparationOptions prepareOptions = options;
  if (!quiet && soup.polygons.size() >= kLargeMesh && !prepareOptions.progress)
  {
    std::cerr << "follicle-cli: " << path << ": read " << soup.positions.size() << " vertices and "
              << soup.polygons.size() << " polygons\n";
    prepareOptions.progress = [&path](const std::string& step)
    { std::cerr << "follicle-cli: " << path << ": " << step << "...\n"; };
  }
  source.mesh_ = hair::prepareMesh(soup, prepareOptions, &report);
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

SurfaceSource SurfaceSource::fromVolumeFile(const std::string& path,
  float iso,
  const std::string& array,
  const hair::MeshPreparationOptions& options,
  bool quiet)
{
  // The isosurface has no UVs: the style's cylindrical or spherical mapping applies, as for an
  // OFF mesh. It goes through the same preparation as a mesh file.
  const hair::TriangleMesh surface =
    hair::extractIsosurface(follicle::readVolumeFile(path, array), iso);
  const hair::PolygonSoup soup = hair::toPolygonSoup(surface, path);
  SurfaceSource source;
  hair::MeshPreparationReport report;
  source.mesh_ = hair::prepareMesh(soup, options, &report);
  if (!quiet)
  {
    for (const std::string& warning : report.warnings)
    {
      std::cerr << "follicle-cli: " << path << ": warning: " << warning << '\n';
    }
  }
  source.description_ = "isosurface " + std::to_string(iso) + " of " + path + " (" +
    std::to_string(source.mesh_.positions.size()) + " vertices, " +
    std::to_string(source.mesh_.faces.size()) + " faces)";
  return source;
}

SurfaceSource SurfaceSource::fromParametric(const std::string& name)
{
  SurfaceSource source;
  source.parametric_ = hair::makeParametricSurface(name);
  source.description_ = "parametric " + name;
  return source;
}

SurfaceSource SurfaceSource::open(const SurfaceArguments& arguments, bool quiet)
{
  if (arguments.sourceCount() != 1)
  {
    throw UsageError{ arguments.volume || arguments.iso
        ? "give exactly one of --mesh FILE, --surface NAME and --volume FILE"
        : "give exactly one of --mesh FILE and --surface NAME" };
  }
  hair::MeshPreparationOptions preparation;
  preparation.remeshEdgeLength = arguments.remesh;
  if (arguments.mesh)
  {
    return fromMeshFile(*arguments.mesh, preparation, quiet);
  }
  if (arguments.volume)
  {
    return fromVolumeFile(*arguments.volume,
      static_cast<float>(*arguments.iso),
      arguments.array.value_or(std::string()),
      preparation,
      quiet);
  }
  return fromParametric(*arguments.surface);
}

hair::HairGrower SurfaceSource::makeGrower(const hair::Style& style) const
{
  if (parametric_)
  {
    return { *parametric_, style };
  }
  return { mesh_, style };
}
} // namespace follicle::cli
