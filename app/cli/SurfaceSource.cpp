#include "SurfaceSource.h"

#include "CommandLine.h"

#include "MeshFiles.h"
#include "VolumeFiles.h"

#include "hair/iso/Isosurface.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace follicle::cli
{
int SurfaceArguments::sourceCount() const
{
  return (mesh ? 1 : 0) + (surface ? 1 : 0) + (volume ? 1 : 0);
}

namespace
{
/// The command-line option of a dimension a style file calls @p field.
std::string optionOf(const std::string& field)
{
  std::string option = "--" + field;
  std::replace(option.begin(), option.end(), '_', '-');
  return option;
}

/// "A,B,C" as three numbers, or an error text for CLI11.
std::string parseRadii(const std::string& text, glm::vec3& radii)
{
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true)
  {
    const std::size_t comma = text.find(',', start);
    parts.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos)
    {
      break;
    }
    start = comma + 1;
  }
  if (parts.size() != 3)
  {
    return "expects three radii A,B,C, got '" + text + "'";
  }
  for (int i = 0; i < 3; ++i)
  {
    double value = 0.0;
    if (!CLI::detail::lexical_cast(parts[static_cast<std::size_t>(i)], value) ||
      !std::isfinite(value) || !(value > 0.0))
    {
      return "expects three positive numbers A,B,C, got '" + text + "'";
    }
    radii[i] = static_cast<float>(value);
  }
  return {};
}
} // namespace

void addParametricOptions(CLI::App& app,
  std::optional<std::string>& surface,
  hair::ParametricParameters& dimensions)
{
  app.add_option("--surface", surface, "a parametric surface (sphere, ellipsoid, cylinder, torus)")
    ->check(CLI::IsMember({ "sphere", "ellipsoid", "cylinder", "torus" }));
  hair::ParametricParameters* d = &dimensions;
  const auto dimension =
    [&app](const char* name, const char* type, std::optional<float>& out, const char* help)
  { app.add_option(name, out, help)->type_name(type)->check(CLI::PositiveNumber); };
  dimension(
    "--radius", "R", d->radius, "--surface sphere (default 8) or cylinder (default 7): radius");
  dimension("--height", "H", d->height, "--surface cylinder: height along Y (default 16)");
  dimension("--major-radius",
    "R",
    d->majorRadius,
    "--surface torus: from the axis to the tube's centre (default 8)");
  dimension("--minor-radius",
    "r",
    d->minorRadius,
    "--surface torus: the tube's radius, below the major radius (default 3)");
  app
    .add_option_function<std::string>(
      "--radii",
      [d](const std::string& text)
      {
        glm::vec3 radii(0.0f);
        parseRadii(text, radii);
        d->radii = radii;
      },
      "--surface ellipsoid: semi-axes along X, Y, Z (default 7,9,8)")
    ->type_name("A,B,C")
    ->check(CLI::Validator(
      [](const std::string& text)
      {
        glm::vec3 radii(0.0f);
        return parseRadii(text, radii);
      },
      ""));
}

std::unique_ptr<hair::ParametricSurface> openParametric(const std::string& name,
  const hair::ParametricParameters& dimensions,
  const hair::Style* style)
{
  const std::vector<std::string> allowed = hair::parametricDimensionNames(name);
  for (const std::string& field : dimensions.setNames())
  {
    if (std::find(allowed.begin(), allowed.end(), field) == allowed.end())
    {
      std::string list;
      for (const std::string& a : allowed)
      {
        list += (list.empty() ? "" : ", ") + optionOf(a);
      }
      throw UsageError{ "--surface " + name + " has no " + optionOf(field) +
        " (its dimensions: " + list + ")" };
    }
  }
  hair::ParametricParameters parameters;
  if (style != nullptr && style->surface && style->surface->kind == name)
  {
    parameters = style->surface->parameters;
  }
  return hair::makeParametricSurface(name, parameters.overriddenBy(dimensions));
}

void addSurfaceOptions(CLI::App& app, SurfaceArguments& arguments, bool volumes)
{
  app.add_option("--mesh", arguments.mesh, "the mesh: OBJ (with UVs), PLY, STL, VTP or OFF");
  addParametricOptions(app, arguments.surface, arguments.dimensions);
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

SurfaceSource SurfaceSource::fromParametric(const std::string& name,
  const hair::ParametricParameters& dimensions)
{
  SurfaceSource source;
  source.parametric_ = hair::makeParametricSurface(name, dimensions);
  source.description_ = "parametric " + hair::describeParametricSurface(*source.parametric_);
  return source;
}

std::string SurfaceSource::parametersJson() const
{
  return parametric_ ? hair::parametricSurfaceJson(*parametric_) : std::string("null");
}

SurfaceSource SurfaceSource::open(const SurfaceArguments& arguments,
  bool quiet,
  const hair::Style* style)
{
  if (arguments.sourceCount() != 1)
  {
    throw UsageError{ arguments.volume || arguments.iso
        ? "give exactly one of --mesh FILE, --surface NAME and --volume FILE"
        : "give exactly one of --mesh FILE and --surface NAME" };
  }
  if (!arguments.surface && !arguments.dimensions.setNames().empty())
  {
    throw UsageError{ optionOf(arguments.dimensions.setNames().front()) +
      " is a dimension of a parametric surface: give it with --surface NAME" };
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
  SurfaceSource source;
  source.parametric_ = openParametric(*arguments.surface, arguments.dimensions, style);
  source.description_ = "parametric " + hair::describeParametricSurface(*source.parametric_);
  return source;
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
