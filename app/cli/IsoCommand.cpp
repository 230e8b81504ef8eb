#include "IsoCommand.h"

#include "CommandLine.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/MeshIO.h"
#include "hair/iso/Isosurface.h"
#include "hair/surface/MeshTopology.h"

#include "MeshConversion.h"
#include "VolumeFiles.h"

#include <CLI/CLI.hpp>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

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

void writeSurface(const hair::TriangleMesh& mesh, const std::string& path)
{
  const std::string extension = lowerExtension(path);
  if (extension == ".obj")
  {
    hair::writeObj(mesh, path);
    return;
  }
  const vtkSmartPointer<vtkPolyData> polyData = toPolyData(mesh);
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
  int threads = 0;
  bool quiet = false;
};

int runIso(const IsoArguments& a)
{
  const std::string& volumePath = requiredOption(a.volume, "--volume");
  const double iso = requiredOption(a.iso, "--iso");
  const std::string& out = requiredOption(a.out, "--out");
  hair::IsosurfaceOptions options;
  options.threads = a.threads;

  const auto start = std::chrono::steady_clock::now();
  const hair::Volume volume = readVolumeFile(volumePath);
  hair::IsosurfaceReport report;
  const hair::TriangleMesh mesh =
    hair::extractIsosurface(volume, static_cast<float>(iso), options, &report);
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  writeSurface(mesh, out);
  if (!a.quiet)
  {
    const hair::MeshTopology t = hair::computeMeshTopology(mesh);
    std::ostringstream line;
    line << "follicle-cli: " << volumePath << " at " << iso << ": " << mesh.positions.size()
         << " vertices, " << mesh.faces.size() << " triangles, " << t.components
         << " components, Euler characteristic " << t.eulerCharacteristic << ", " << t.boundaryEdges
         << " boundary edges (on the volume's border), " << report.tunnels
         << " tunnels; read and extracted in " << static_cast<int>(ms) << " ms; wrote " << out;
    std::cerr << line.str() << '\n';
  }
  return 0;
}
} // namespace

Command addIsoCommand(CLI::App& cli)
{
  auto a = std::make_shared<IsoArguments>();
  CLI::App* app = cli.add_subcommand(
    "iso", "the isosurface of a scalar volume (.vti, .mha, .vts), written as a mesh");
  app->footer("usage: follicle-cli iso --volume FILE --iso VALUE --out MESH [OPTIONS]");
  app->add_option("--volume",
    a->volume,
    "scalar volume: .vti, .mha/.mhd (regular grid) or .vts (curvilinear grid); required");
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
  addThreadsOption(*app, a->threads);
  app->add_flag("--quiet", a->quiet, "no summary on stderr");
  return { app, [a] { return runIso(*a); } };
}
} // namespace follicle::cli
