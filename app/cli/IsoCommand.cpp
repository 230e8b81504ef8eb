#include "IsoCommand.h"

#include "CommandLine.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/MeshIO.h"
#include "hair/iso/Isosurface.h"
#include "hair/surface/MeshTopology.h"

#include "HeatMap.h"
#include "MeshConversion.h"
#include "VolumeFiles.h"

#include <CLI/CLI.hpp>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

namespace follicle::cli
{
namespace
{
std::string lowerExtension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(),
    extension.end(),
    extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Writes the surface; a .vtp also gets @p carried (one value per vertex) as the point array
/// @p carriedName when it is given.
void writeSurface(const hair::TriangleMesh& mesh,
  const std::string& path,
  const std::string& carriedName = {},
  const std::vector<float>* carried = nullptr)
{
  const std::string extension = lowerExtension(path);
  if (extension == ".obj")
  {
    hair::writeObj(mesh, path);
    return;
  }
  const vtkSmartPointer<vtkPolyData> polyData = toPolyData(mesh);
  if (carried != nullptr && carried->size() == mesh.positions.size())
  {
    vtkNew<vtkFloatArray> values;
    values->SetName(carriedName.c_str());
    values->SetNumberOfTuples(static_cast<vtkIdType>(carried->size()));
    std::copy(carried->begin(), carried->end(), values->GetPointer(0));
    polyData->GetPointData()->SetScalars(values);
  }
  const std::filesystem::path temporary = hair::temporarySiblingPath(path);
  int written = 0;
  if (extension == ".ply")
  {
    vtkNew<vtkPLYWriter> writer;
    writer->SetFileName(temporary.string().c_str());
    writer->SetInputData(polyData);
    writer->SetFileTypeToBinary();
    written = writer->Write();
  }
  else if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(temporary.string().c_str());
    writer->SetInputData(polyData);
    writer->SetDataModeToBinary();
    written = writer->Write();
  }
  if (written == 0 || !std::filesystem::exists(temporary))
  {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw hair::Error(path + ": cannot write the surface");
  }
  hair::replaceWithTemporary(temporary, path);
}

struct IsoArguments
{
  std::optional<std::string> volume;
  std::optional<double> iso;
  std::optional<std::string> out;
  std::optional<std::string> array;
  std::optional<std::string> colorBy;
  std::optional<std::string> colorRange;
  std::optional<std::string> render;
  ImageSize size;
  std::string view = "front";
  int threads = 0;
  bool quiet = false;
};

/// "LO,HI" with LO < HI, both finite.
std::optional<std::array<double, 2>> parseRange(const std::string& text)
{
  const std::size_t comma = text.find(',');
  double lo = 0.0;
  double hi = 0.0;
  if (comma == std::string::npos || !CLI::detail::lexical_cast(text.substr(0, comma), lo) ||
    !CLI::detail::lexical_cast(text.substr(comma + 1), hi) || !std::isfinite(lo) ||
    !std::isfinite(hi) || !(lo < hi))
  {
    return std::nullopt;
  }
  return std::array<double, 2>{ lo, hi };
}

int runIso(const IsoArguments& a)
{
  const std::string& volumePath = requiredOption(a.volume, "--volume");
  const double iso = requiredOption(a.iso, "--iso");
  const std::string& out = requiredOption(a.out, "--out");
  hair::IsosurfaceOptions options;
  options.threads = a.threads;

  const auto start = std::chrono::steady_clock::now();
  const hair::Volume volume = readVolumeFile(volumePath, a.array.value_or(std::string()));
  // The field to colour by: the same file's other point array, on the same nodes.
  std::optional<hair::Volume> colour;
  if (a.colorBy)
  {
    if (!volume.elements)
    {
      throw hair::Error(
        volumePath + ": --color-by needs a finite-element volume (.vtu or .vtk unstructured grid)");
    }
    colour = readVolumeFile(volumePath, *a.colorBy);
    options.carry = &colour->elements->values;
  }
  hair::IsosurfaceReport report;
  const hair::TriangleMesh mesh =
    hair::extractIsosurface(volume, static_cast<float>(iso), options, &report);
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  writeSurface(mesh, out, a.colorBy.value_or(std::string()), a.colorBy ? &report.carried : nullptr);
  if (a.render)
  {
    // Per face, the mean of its vertices' values; a diverging scale centred on zero when the
    // values have both signs, unless --color-range fixes it.
    std::vector<float> faceValues(mesh.faces.size(), 0.0f);
    if (a.colorBy)
    {
      for (std::size_t f = 0; f < mesh.faces.size(); ++f)
      {
        const auto& face = mesh.faces[f];
        faceValues[f] =
          (report.carried[face[0]] + report.carried[face[1]] + report.carried[face[2]]) / 3.0f;
      }
    }
    HeatMapScale scale;
    scale.title = a.colorBy.value_or(std::string("isosurface"));
    if (a.colorRange)
    {
      const auto range = *parseRange(*a.colorRange);
      scale.range = range;
      scale.diverging = range[0] < 0.0 && range[1] > 0.0;
    }
    else
    {
      const auto [lo, hi] = hair::valueRange(faceValues);
      const double m =
        std::max(std::abs(static_cast<double>(lo)), std::abs(static_cast<double>(hi)));
      scale.diverging = lo < 0.0f && hi > 0.0f;
      scale.range = scale.diverging ? std::array<double, 2>{ -m, m }
                                    : std::array<double, 2>{ lo, hi > lo ? hi : lo + 1.0 };
    }
    HeatMapOptions render;
    render.width = a.size.width;
    render.height = a.size.height;
    render.view = a.view;
    renderHeatMapToPng(mesh, faceValues, scale, render, *a.render);
  }
  if (!a.quiet)
  {
    const hair::MeshTopology t = hair::computeMeshTopology(mesh);
    std::ostringstream line;
    line << "follicle-cli: " << volumePath << " at " << iso << ": " << mesh.positions.size()
         << " vertices, " << mesh.faces.size() << " triangles, " << t.components
         << " components, Euler characteristic " << t.eulerCharacteristic << ", " << t.boundaryEdges
         << " boundary edges (on the volume's border), " << report.tunnels << " tunnels";
    if (report.higherOrderElements > 0)
    {
      line << "; " << report.higherOrderElements << " higher-order elements subdivided to level "
           << report.deepestLevel << ", " << report.undecidedCells
           << " sub-cells undecided at the deepest level";
    }
    line << "; read and extracted in " << static_cast<int>(ms) << " ms; wrote " << out;
    if (a.render)
    {
      line << " and " << *a.render;
    }
    std::cerr << line.str() << '\n';
  }
  return 0;
}
} // namespace

Command addIsoCommand(CLI::App& cli)
{
  auto a = std::make_shared<IsoArguments>();
  CLI::App* app = cli.add_subcommand(
    "iso", "the isosurface of a scalar volume (.vti, .mha, .vts, .vtu, .vtk), written as a mesh");
  app->footer("usage: follicle-cli iso --volume FILE --iso VALUE --out MESH [OPTIONS]");
  app->add_option("--volume",
    a->volume,
    "scalar volume: .vti, .mha/.mhd (regular grid), .vts (curvilinear grid), .vtu or legacy "
    ".vtk (finite elements: tetrahedra, pyramids, wedges, hexahedra, higher-order tetrahedra "
    "and hexahedra); required");
  app
    ->add_option("--array",
      a->array,
      "the point array to take the isosurface of (default: the point scalars, or the only "
      "one-component point array)")
    ->type_name("NAME");
  app->add_option("--iso", a->iso, "the isovalue; values at or above it are inside; required")
    ->check(CLI::Validator(
      [](const std::string& text)
      {
        double value = 0.0;
        return CLI::detail::lexical_cast(text, value) && std::isfinite(value)
          ? std::string()
          : "expects a finite number, got '" + text + "'";
      },
      ""));
  app
    ->add_option(
      "--out", a->out, "the surface: .obj, .ply or .vtp (positions, normals, triangles); required")
    ->check(CLI::Validator(
      [](const std::string& path)
      {
        const std::string extension = lowerExtension(path);
        return extension == ".obj" || extension == ".ply" || extension == ".vtp"
          ? std::string()
          : "must end in .obj, .ply or .vtp, got '" + path + "'";
      },
      ""));
  app
    ->add_option("--color-by",
      a->colorBy,
      "finite elements: another point array of the volume, interpolated on the surface (a point "
      "array of the .vtp, the colours of --render)")
    ->type_name("NAME");
  app
    ->add_option(
      "--color-range", a->colorRange, "the colour scale's range (default: the values' range)")
    ->type_name("LO,HI")
    ->check(CLI::Validator(
      [](const std::string& text) {
        return parseRange(text) ? std::string() : "expects LO,HI with LO < HI, got '" + text + "'";
      },
      ""));
  app->add_option("--render", a->render, "also render the surface, coloured, to this PNG")
    ->type_name("PNG");
  addSizeOption(*app, a->size, "the render's size");
  addViewOption(*app, a->view);
  addThreadsOption(*app, a->threads);
  app->add_flag("--quiet", a->quiet, "no summary on stderr");
  return { app, [a] { return runIso(*a); } };
}
} // namespace follicle::cli
