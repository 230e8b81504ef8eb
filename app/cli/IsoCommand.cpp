#include "IsoCommand.h"

#include "Arguments.h"

#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/MeshIO.h"
#include "hair/iso/Isosurface.h"
#include "hair/surface/MeshTopology.h"

#include "MeshConversion.h"
#include "VolumeFiles.h"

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
std::string isoUsage()
{
  return R"(usage: follicle-cli iso --volume FILE --iso VALUE --out MESH [options]
  --volume FILE       scalar volume: .vti, .mha/.mhd (regular grid) or .vts (curvilinear grid)
  --iso VALUE         the isovalue; values at or above it are inside
  --out MESH          the surface: .obj, .ply or .vtp (positions, normals, triangles)
  --threads N         threads (0 = all cores, the default); the result does not depend on it
  --quiet             no summary on stderr
)";
}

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
} // namespace

int runIso(const std::vector<std::string>& args)
{
  const Arguments a(args, { "--volume", "--iso", "--out", "--threads" }, { "--quiet" });
  const std::string volumePath = a.required("--volume");
  const std::string out = a.required("--out");
  const std::string extension = lowerExtension(out);
  if (extension != ".obj" && extension != ".ply" && extension != ".vtp")
  {
    throw UsageError{ "--out must end in .obj, .ply or .vtp, got '" + out + "'" };
  }
  a.required("--iso");
  const double iso = a.number("--iso", 0.0);
  if (!std::isfinite(iso))
  {
    throw UsageError{ "--iso expects a finite number" };
  }
  hair::IsosurfaceOptions options;
  options.threads = a.integer("--threads", 0, 0, 1024);

  const auto start = std::chrono::steady_clock::now();
  const hair::Volume volume = readVolumeFile(volumePath);
  hair::IsosurfaceReport report;
  const hair::TriangleMesh mesh =
    hair::extractIsosurface(volume, static_cast<float>(iso), options, &report);
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  writeSurface(mesh, out);
  if (!a.has("--quiet"))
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
} // namespace follicle::cli
