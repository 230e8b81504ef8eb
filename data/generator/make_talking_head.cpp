// The talking head of issue 20, made from libcgal-demo's head.off: frames of the same topology in
// which the jaw opens and closes twice and the head turns left and right once, written as OFF
// files frame_0000.off, frame_0001.off, … for `follicle-cli grow --frames`, and the same frames as
// blend shapes (where built with VTK): shapes.vtp, the rest head with a point array frame_NNNN (3
// floats a vertex) of each later frame's displacement from the rest. Usage:
// follicle-make-talking-head HEAD.off OUTPUT_DIR [FRAMES]   (FRAMES defaults to 24) Head frame
// (libcgal-demo's head.off): Y up, the face towards -X, chin at y ≈ 6, mouth at y ≈ 9.5. Frame 0 is
// the rest pose, its positions bit for bit the file's. Deterministic.
#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/MeshIO.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#ifdef FOLLICLE_WRITE_SHAPES_VTP
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
constexpr double kPi = 3.14159265358979323846;

/// The vertices below the mouth turned about a left-right axis under the ears by @p degrees,
/// blended in over a band of one unit so the cheeks stretch instead of tearing.
glm::vec3 openJaw(const glm::vec3& p, double degrees)
{
  const glm::dvec2 pivot(-1.0, 9.5);
  const double below = std::clamp((9.6 - p.y) / 1.0, 0.0, 1.0);
  const double front = std::clamp((1.0 - p.x) / 2.0, 0.0, 1.0);
  const double angle = degrees * kPi / 180.0 * below * front;
  const glm::dvec2 d(p.x - pivot.x, p.y - pivot.y);
  return { static_cast<float>(pivot.x + std::cos(angle) * d.x - std::sin(angle) * d.y),
    static_cast<float>(pivot.y + std::sin(angle) * d.x + std::cos(angle) * d.y),
    p.z };
}

/// The whole head turned by @p degrees about the vertical axis through the neck (x = z = 0).
glm::vec3 turnHead(const glm::vec3& p, double degrees)
{
  const double angle = degrees * kPi / 180.0;
  return { static_cast<float>(std::cos(angle) * p.x + std::sin(angle) * p.z),
    p.y,
    static_cast<float>(-std::sin(angle) * p.x + std::cos(angle) * p.z) };
}

std::string offText(const hair::PolygonSoup& soup, const std::vector<glm::vec3>& positions)
{
  std::ostringstream out;
  out.precision(9);
  out << "OFF\n" << positions.size() << ' ' << soup.polygons.size() << " 0\n";
  for (const glm::vec3& p : positions)
  {
    out << p.x << ' ' << p.y << ' ' << p.z << '\n';
  }
  for (const auto& polygon : soup.polygons)
  {
    out << polygon.size();
    for (const std::uint32_t v : polygon)
    {
      out << ' ' << v;
    }
    out << '\n';
  }
  return out.str();
}

#ifdef FOLLICLE_WRITE_SHAPES_VTP
/// The rest head (@p soup) as poly data with no arrays yet.
vtkNew<vtkPolyData> restPolyData(const hair::PolygonSoup& soup)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  for (const glm::vec3& p : soup.positions)
  {
    points->InsertNextPoint(p.x, p.y, p.z);
  }
  vtkNew<vtkCellArray> faces;
  for (const auto& polygon : soup.polygons)
  {
    faces->InsertNextCell(static_cast<int>(polygon.size()));
    for (const std::uint32_t v : polygon)
    {
      faces->InsertCellPoint(v);
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(faces);
  return mesh;
}
#endif
} // namespace

int main(int argc, char** argv)
{
  if (argc < 3 || argc > 4)
  {
    std::cerr << "usage: follicle-make-talking-head HEAD.off OUTPUT_DIR [FRAMES]\n";
    return 2;
  }
  try
  {
    const hair::PolygonSoup head = hair::readOff(argv[1]);
    const int frames = argc == 4 ? std::stoi(argv[3]) : 24;
    if (frames < 1 || frames > 10000)
    {
      throw hair::Error("FRAMES must be 1 to 10000, got " + std::to_string(frames));
    }
    const std::filesystem::path folder(argv[2]);
    std::filesystem::create_directories(folder);
#ifdef FOLLICLE_WRITE_SHAPES_VTP
    vtkNew<vtkPolyData> shapes = restPolyData(head);
#endif
    for (int f = 0; f < frames; ++f)
    {
      const double t = static_cast<double>(f) / static_cast<double>(frames);
      const double jaw = 14.0 * 0.5 * (1.0 - std::cos(4.0 * kPi * t)); // open, shut, twice
      const double turn = 25.0 * std::sin(2.0 * kPi * t);
      std::vector<glm::vec3> positions = head.positions;
      if (f > 0) // frame 0 is the rest pose, bit for bit
      {
        for (glm::vec3& p : positions)
        {
          p = turnHead(openJaw(p, jaw), turn);
        }
      }
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%04d.off", f);
      hair::writeFileAtomically((folder / name).string(), offText(head, positions));
#ifdef FOLLICLE_WRITE_SHAPES_VTP
      if (f > 0)
      {
        // The displacement in float, as a blend shape of the frame's OFF (whose 9 digits give
        // these floats back) computes it: the same frames either way, bit for bit.
        vtkNew<vtkFloatArray> displacement;
        std::snprintf(name, sizeof(name), "frame_%04d", f);
        displacement->SetName(name);
        displacement->SetNumberOfComponents(3);
        displacement->SetNumberOfTuples(static_cast<vtkIdType>(positions.size()));
        for (std::size_t v = 0; v < positions.size(); ++v)
        {
          const glm::vec3 d = positions[v] - head.positions[v];
          displacement->SetTypedTuple(static_cast<vtkIdType>(v), &d.x);
        }
        shapes->GetPointData()->AddArray(displacement);
      }
#endif
    }
#ifdef FOLLICLE_WRITE_SHAPES_VTP
    // Written beside, then renamed: a reader never sees half a file.
    const std::filesystem::path shapesFile = folder / "shapes.vtp";
    const std::filesystem::path partial = folder / "shapes.vtp.partial";
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(partial.string().c_str());
    writer->SetInputData(shapes);
    if (writer->Write() != 1)
    {
      throw hair::Error(partial.string() + ": could not write the blend shapes");
    }
    std::filesystem::rename(partial, shapesFile);
#endif
    std::cout << "wrote " << frames << " frames to " << folder.string() << '\n';
    return 0;
  }
  catch (const std::exception& e)
  {
    std::cerr << "follicle-make-talking-head: " << e.what() << '\n';
    return 1;
  }
}
