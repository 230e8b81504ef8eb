// Tests of the lab tools in vtkHairWidgets: heat maps, histogram plots, .vtp strand round trips.
// The rendering tests need an X server (run ctest under xvfb-run, see CMakeLists.txt).
#include "HeatMap.h"
#include "StatisticsPlots.h"
#include "StrandFiles.h"
#include "vtkHairStrandSource.h"
#include "vtkHairStrandWriter.h"

#include "hair/analysis/Statistics.h"
#include "hair/core/Error.h"
#include "hair/mapping/Distortion.h"
#include "hair/mapping/Mapping.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkScalarBarActor.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>

namespace
{
std::filesystem::path outputPath(const std::string& name)
{
  const std::filesystem::path dir = FOLLICLE_TEST_OUTPUT_DIR;
  std::filesystem::create_directories(dir);
  return dir / name;
}

std::string fileBytes(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

hair::DistortionReport torusCylindrical(hair::TriangleMesh& mesh)
{
  mesh = hair::TorusSurface(8.0f, 3.0f).tessellate(48, 24);
  hair::MappingParameters p;
  p.kind = hair::MappingKind::Cylindrical;
  return hair::computeDistortion(mesh, hair::resolveMapping(p, mesh));
}

/// Distinct colours in @p image, quantised to 5 bits a channel.
std::size_t distinctColours(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  std::set<int> colours;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      colours.insert(((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3));
    }
  }
  return colours.size();
}

hair::Groom sampleGroom()
{
  hair::Groom groom(3, 1, 1, 16);
  for (hair::StrandTile* tile : { &groom.tile(0), &groom.tile(1) })
  {
    for (int s = 0; s < 3; ++s)
    {
      for (int i = 0; i < 3; ++i)
      {
        tile->nodes.emplace_back(0.25f * s, 0.5f * i, tile == &groom.tile(0) ? 0.0f : 1.0f);
      }
      tile->colours.emplace_back(0.1f * s, 0.7f, 0.3f);
      tile->texels.push_back(tile == &groom.tile(0) ? static_cast<std::uint32_t>(10 + s)
                                                    : hair::Groom::kSingleStrandTexel);
      tile->lengths.push_back(1.0f + 0.125f * s);
      tile->rootUvs.push_back(tile == &groom.tile(0)
          ? glm::vec2(0.25f * static_cast<float>(s), 0.75f)
          : glm::vec2(std::numeric_limits<float>::quiet_NaN()));
    }
  }
  return groom;
}
} // namespace

TEST(VtkHeatMap, SceneCarriesOneValuePerFaceAndALegend)
{
  hair::TriangleMesh mesh;
  const hair::DistortionReport report = torusCylindrical(mesh);
  const follicle::HeatMapScale scale =
    follicle::heatMapScale(report, follicle::HeatMapMetric::AreaLog2);
  EXPECT_TRUE(scale.diverging);
  EXPECT_LT(scale.range[0], 0.0);
  EXPECT_DOUBLE_EQ(scale.range[0], -scale.range[1]);
  const follicle::HeatMapScene scene = follicle::makeHeatMapScene(
    mesh, follicle::heatMapValues(report, follicle::HeatMapMetric::AreaLog2), scale);
  auto* data = vtkPolyData::SafeDownCast(scene.surface->GetMapper()->GetInput());
  ASSERT_NE(data, nullptr);
  ASSERT_NE(data->GetCellData()->GetScalars(), nullptr);
  EXPECT_EQ(data->GetCellData()->GetScalars()->GetNumberOfTuples(),
    static_cast<vtkIdType>(mesh.faces.size()));
  EXPECT_EQ(scene.legend->GetLookupTable(), scene.lookupTable.Get());
  const std::vector<float> folds = follicle::heatMapValues(report, follicle::HeatMapMetric::Folds);
  EXPECT_GT(
    std::count(folds.begin(), folds.end(), 2.0f) + std::count(folds.begin(), folds.end(), 3.0f), 0);
  EXPECT_THROW(follicle::makeHeatMapScene(mesh, std::vector<float>(3), scale), hair::Error);
}

TEST(VtkHeatMap, LegendSaysWhenValuesAreClampedAndOnlyThen)
{
  // The cylindrical torus clamps at its p95: the faces beyond it are drawn in the end colours,
  // and the legend's title says so.
  hair::TriangleMesh mesh;
  const hair::DistortionReport report = torusCylindrical(mesh);
  const follicle::HeatMapScale scale =
    follicle::heatMapScale(report, follicle::HeatMapMetric::AreaLog2);
  const std::vector<float> values =
    follicle::heatMapValues(report, follicle::HeatMapMetric::AreaLog2);
  const auto beyond = std::count_if(
    values.begin(), values.end(), [&](float v) { return std::abs(v) > scale.range[1]; });
  ASSERT_GT(beyond, 0);
  const follicle::HeatMapScene clamped = follicle::makeHeatMapScene(mesh, values, scale);
  const std::string title = clamped.legend->GetTitle();
  EXPECT_EQ(title, scale.title + "\nclamped at ±p95");

  // Every value within the range: the title is the scale's, with no note.
  std::vector<float> inside = values;
  for (float& v : inside)
  {
    v = std::clamp(v, static_cast<float>(scale.range[0]), static_cast<float>(scale.range[1]));
  }
  inside.front() = std::numeric_limits<float>::quiet_NaN(); // grey, not clamped
  const follicle::HeatMapScene exact = follicle::makeHeatMapScene(mesh, inside, scale);
  EXPECT_EQ(std::string(exact.legend->GetTitle()), scale.title);

  // A range chosen by hand says its numbers, on either side.
  follicle::HeatMapScale fixed;
  fixed.range = { -1.0, 1.0 };
  fixed.title = "log2 density";
  std::vector<float> density(mesh.faces.size(), 0.5f);
  EXPECT_EQ(follicle::heatMapLegendTitle(density, fixed), "log2 density");
  density.back() = -3.0f;
  EXPECT_EQ(
    follicle::heatMapLegendTitle(density, fixed), "log2 density\nvalues beyond [-1, 1] clamped");
  density.back() = std::numeric_limits<float>::infinity();
  EXPECT_EQ(
    follicle::heatMapLegendTitle(density, fixed), "log2 density\nvalues beyond [-1, 1] clamped");
  // A sequential p95 scale with a value below its start: the numbers, not "p95".
  follicle::HeatMapScale stretch =
    follicle::heatMapScale(report, follicle::HeatMapMetric::StretchL2);
  ASSERT_EQ(stretch.clampNote, "p95");
  std::vector<float> low(mesh.faces.size(), 1.05f);
  EXPECT_EQ(follicle::heatMapLegendTitle(low, stretch), stretch.title);
  low.back() = 100.0f;
  EXPECT_EQ(follicle::heatMapLegendTitle(low, stretch), stretch.title + "\nclamped at p95");
  low.front() = 0.5f;
  EXPECT_NE(
    follicle::heatMapLegendTitle(low, stretch).find("values beyond [1, "), std::string::npos);
}

TEST(VtkHeatMap, RendersTheScaleOnTheSurface)
{
  hair::TriangleMesh mesh;
  const hair::DistortionReport report = torusCylindrical(mesh);
  follicle::HeatMapOptions options;
  options.width = 320;
  options.height = 240;
  options.view = "top";
  const auto image = follicle::renderHeatMap(mesh,
    follicle::heatMapValues(report, options.metric),
    follicle::heatMapScale(report, options.metric),
    options);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320);
  EXPECT_EQ(dims[1], 240);
  // Background, a shaded range of the diverging scale on the torus and in the legend, labels.
  EXPECT_GT(distinctColours(image), 40u);
  const auto path = outputPath("heatmap_torus.png");
  follicle::renderHeatMapToPng(mesh, report, options, path.string());
  EXPECT_GT(std::filesystem::file_size(path), 1000u);
}

TEST(VtkPlots, HistogramsOfTheStatisticsRender)
{
  hair::GroomStatistics s;
  s.length = { 0.5f, 1.0f, 1.5f, { 1, 4, 9, 4, 1 } };
  s.rootAngle = { 0.0f, 10.0f, 30.0f, { 5, 3, 1 } };
  s.curvature = { 0.0f, 0.1f, 0.2f, { 2, 2 } };
  const std::vector<follicle::Histogram> histograms = follicle::statisticsHistograms(s);
  ASSERT_EQ(histograms.size(), 3u);
  EXPECT_EQ(histograms[0].counts, s.length.histogram);
  // Each plot states N, the mean and the bin width.
  EXPECT_NE(histograms[0].title.find("N = 19, mean = 1, bin width = 0.2"), std::string::npos)
    << histograms[0].title;
  EXPECT_NE(histograms[1].title.find("N = 9, mean = 10, bin width = 10"), std::string::npos)
    << histograms[1].title;
  const auto image = follicle::renderHistogram(histograms[0], 320, 200);
  EXPECT_GT(distinctColours(image), 3u); // white, bars, axes and text
  const std::vector<std::string> written =
    follicle::writeStatisticsPlots(s, outputPath("").string());
  ASSERT_EQ(written.size(), 3u);
  for (const std::string& file : written)
  {
    EXPECT_GT(std::filesystem::file_size(file), 1000u) << file;
  }
  // A missing folder is made; a file in the way of the folder is an error naming it.
  const auto made = outputPath("plots_made/deeper");
  std::filesystem::remove_all(outputPath("plots_made"));
  EXPECT_EQ(follicle::writeStatisticsPlots(s, made.string()).size(), 3u);
  const auto blocked = outputPath("plots_blocked");
  std::filesystem::remove_all(blocked);
  std::ofstream(blocked) << "a file";
  try
  {
    follicle::writeStatisticsPlots(s, (blocked / "inside").string());
    ADD_FAILURE() << "plots written under a file";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("plots_blocked"), std::string::npos) << e.what();
  }
  // Strands from a file have no root angles: no root-angle plot, rather than an empty one.
  s.hasRootAngles = false;
  const std::vector<follicle::Histogram> withoutRoots = follicle::statisticsHistograms(s);
  ASSERT_EQ(withoutRoots.size(), 2u);
  EXPECT_EQ(withoutRoots[1].name, "curvature");
}

TEST(VtkStrandIO, VtpRoundTripsWithEveryArray)
{
  const hair::Groom groom = sampleGroom();
  const auto path = outputPath("strands_roundtrip.vtp");
  hair::StrandWriteOptions options;
  options.rootWidth = 0.04f;
  options.tipWidth = 0.01f;
  options.units = hair::LengthUnit::Millimetre;
  follicle::writeStrandsVtp(groom, path.string(), options);

  // VTK's own reader sees the source's arrays and the extra ones.
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  EXPECT_EQ(data->GetNumberOfLines(), 6);
  for (const char* name : { follicle::strand_arrays::kColour,
         follicle::strand_arrays::kTangent,
         follicle::strand_arrays::kStrandParameter,
         follicle::strand_arrays::kWidth })
  {
    EXPECT_NE(data->GetPointData()->GetArray(name), nullptr) << name;
  }
  for (const char* name : { follicle::strand_arrays::kStrandId,
         follicle::strand_arrays::kLength,
         follicle::strand_arrays::kTexel,
         follicle::strand_arrays::kStrandColour,
         follicle::strand_arrays::kRootUv })
  {
    EXPECT_NE(data->GetCellData()->GetArray(name), nullptr) << name;
  }
  // Widths root to tip, and root UVs, as VTK reads them.
  vtkDataArray* widths = data->GetPointData()->GetArray(follicle::strand_arrays::kWidth);
  ASSERT_NE(widths, nullptr);
  EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(3)), 0.04f);
  EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(4)), 0.025f);
  EXPECT_FLOAT_EQ(static_cast<float>(widths->GetTuple1(5)), 0.01f);
  vtkDataArray* uvs = data->GetCellData()->GetArray(follicle::strand_arrays::kRootUv);
  ASSERT_NE(uvs, nullptr);
  EXPECT_EQ(uvs->GetComponent(2, 0), 0.5);
  EXPECT_EQ(uvs->GetComponent(2, 1), 0.75);
  EXPECT_TRUE(std::isnan(uvs->GetComponent(4, 0))); // a single strand

  const hair::StrandData read = follicle::readStrandFile(path.string());
  const hair::Groom& back = read.groom;
  EXPECT_EQ(read.units, hair::LengthUnit::Millimetre);
  EXPECT_EQ(read.up, hair::UpAxis::Y);
  ASSERT_EQ(read.widths.size(), 18u);
  EXPECT_FLOAT_EQ(read.widths[2], 0.01f);
  ASSERT_TRUE(read.hasRootUvs);
  EXPECT_EQ(back.tile(0).rootUvs[1], glm::vec2(0.25f, 0.75f));
  ASSERT_EQ(back.strandCount(), groom.strandCount());
  EXPECT_EQ(back.nodesPerStrand(), 3);
  std::vector<glm::vec3> nodes;
  std::vector<float> lengths;
  std::vector<std::uint32_t> texels;
  std::vector<glm::vec3> colours;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    nodes.insert(nodes.end(), tile.nodes.begin(), tile.nodes.end());
    lengths.insert(lengths.end(), tile.lengths.begin(), tile.lengths.end());
    texels.insert(texels.end(), tile.texels.begin(), tile.texels.end());
    colours.insert(colours.end(), tile.colours.begin(), tile.colours.end());
  }
  EXPECT_EQ(back.tile(0).nodes, nodes);
  EXPECT_EQ(back.tile(0).lengths, lengths);
  EXPECT_EQ(back.tile(0).texels, texels);
  EXPECT_EQ(back.tile(0).colours, colours);
  EXPECT_THROW(follicle::readStrandFile(outputPath("missing.vtp").string()), hair::Error);
  try
  {
    follicle::writeStrandFile(groom, outputPath("strands.abc").string());
    ADD_FAILURE() << "an unknown extension was written";
  }
  catch (const hair::Error& e)
  {
    // The message names the extensions known.
    EXPECT_NE(std::string(e.what()).find(".vtp .hair .obj .usda"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(outputPath("strands.abc")));
}

// One writer, one reader, every format: counts, points (each format keeps floats exactly:
// binary, or shortest round-trip text), widths, colours (USD's linear ones to 1e-5) and root
// UVs where the format has them.
TEST(VtkStrandIO, EveryFormatRoundTripsThroughTheOneWriterAndReader)
{
  const hair::Groom groom = sampleGroom();
  hair::StrandWriteOptions options;
  options.rootWidth = 0.02f;
  options.tipWidth = 0.01f;
  std::vector<glm::vec3> nodes;
  std::vector<glm::vec3> colours;
  std::vector<glm::vec2> uvs;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    nodes.insert(nodes.end(), tile.nodes.begin(), tile.nodes.end());
    colours.insert(colours.end(), tile.colours.begin(), tile.colours.end());
    uvs.insert(uvs.end(), tile.rootUvs.begin(), tile.rootUvs.end());
  }
  for (const std::string ext : { ".vtp", ".hair", ".obj", ".usda" })
  {
    const auto path = outputPath("every_format" + ext);
    follicle::writeStrandFile(groom, path.string(), options);
    const hair::StrandData back = follicle::readStrandFile(path.string());
    ASSERT_EQ(back.groom.strandCount(), groom.strandCount()) << ext;
    ASSERT_EQ(back.groom.nodesPerStrand(), groom.nodesPerStrand()) << ext;
    EXPECT_EQ(back.groom.tile(0).nodes, nodes) << ext;
    if (ext != ".obj") // OBJ lines carry no widths or colours
    {
      ASSERT_EQ(back.widths.size(), nodes.size()) << ext;
      EXPECT_FLOAT_EQ(back.widths[0], 0.02f) << ext;
      EXPECT_FLOAT_EQ(back.widths[1], 0.015f) << ext;
      EXPECT_FLOAT_EQ(back.widths[2], 0.01f) << ext;
      ASSERT_TRUE(back.hasColours) << ext;
      for (std::size_t s = 0; s < colours.size(); ++s)
      {
        for (int c = 0; c < 3; ++c)
        {
          EXPECT_NEAR(back.groom.tile(0).colours[s][c], colours[s][c], 1e-5f) << ext << s;
        }
      }
    }
    if (ext == ".vtp" || ext == ".usda")
    {
      ASSERT_TRUE(back.hasRootUvs) << ext;
      for (std::size_t s = 0; s < uvs.size(); ++s)
      {
        const glm::vec2 uv = back.groom.tile(0).rootUvs[s];
        EXPECT_TRUE(std::isnan(uvs[s].x) ? std::isnan(uv.x) : uv == uvs[s]) << ext << s;
      }
    }
  }
}

// The strand writer against VTK's own: the same bytes as vtkXMLPolyDataWriter (binary) writes
// for the source's output, with the per-strand arrays StrandAttributes adds.
TEST(VtkStrandIO, WriterWritesWhatVtksXmlWriterWrites)
{
  const hair::Groom groom = sampleGroom();
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  source->StrandAttributesOn();
  const auto path = outputPath("strands_writer.vtp");
  vtkNew<vtkHairStrandWriter> writer;
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 1);
  EXPECT_TRUE(writer->GetErrorMessage().empty()) << writer->GetErrorMessage();

  const auto reference = outputPath("strands_writer_reference.vtp");
  vtkNew<vtkXMLPolyDataWriter> vtkWriter;
  vtkWriter->SetInputConnection(source->GetOutputPort());
  vtkWriter->SetFileName(reference.c_str());
  vtkWriter->SetDataModeToBinary();
  ASSERT_EQ(vtkWriter->Write(), 1);
  EXPECT_EQ(fileBytes(path), fileBytes(reference));

  vtkCellData* cells = source->GetOutput()->GetCellData();
  ASSERT_NE(cells->GetArray(follicle::strand_arrays::kLength), nullptr);
  EXPECT_EQ(cells->GetArray(follicle::strand_arrays::kLength)->GetTuple1(4), 1.125);
  EXPECT_EQ(cells->GetArray(follicle::strand_arrays::kTexel)->GetTuple1(1), 11.0);
  EXPECT_EQ(cells->GetArray(follicle::strand_arrays::kTexel)->GetTuple1(3),
    static_cast<double>(hair::Groom::kSingleStrandTexel));
  // writeStrandsVtp is this pipeline, with the strand file's widths and frame added.
  const auto viaFunction = outputPath("strands_writer_function.vtp");
  follicle::writeStrandsVtp(groom, viaFunction.string());
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(viaFunction.c_str());
  reader->Update();
  vtkPolyData* written = reader->GetOutput();
  ASSERT_EQ(written->GetNumberOfPoints(), source->GetOutput()->GetNumberOfPoints());
  for (vtkIdType i = 0; i < written->GetNumberOfPoints(); ++i)
  {
    double a[3];
    double b[3];
    written->GetPoint(i, a);
    source->GetOutput()->GetPoint(i, b);
    EXPECT_EQ(a[0], b[0]);
    EXPECT_EQ(a[1], b[1]);
    EXPECT_EQ(a[2], b[2]);
  }
  EXPECT_NE(written->GetPointData()->GetArray(follicle::strand_arrays::kWidth), nullptr);
  EXPECT_NE(written->GetFieldData()->GetAbstractArray(follicle::strand_arrays::kUnits), nullptr);

  // Without StrandAttributes (the default) a view's source has no per-strand file arrays.
  vtkNew<vtkHairStrandSource> view;
  view->SetGroom(&groom);
  view->Update();
  EXPECT_EQ(view->GetOutput()->GetCellData()->GetArray(follicle::strand_arrays::kLength), nullptr);
}

// Smooth strands in a .vtp, read back with VTK's own reader: every strand a polyline of
// (nodes - 1) × samples + 1 points through its nodes, a width per point.
TEST(VtkStrandIO, SmoothCurvesAreSampledPolylinesThroughTheNodes)
{
  const hair::Groom groom = sampleGroom();
  hair::StrandWriteOptions options;
  options.curveSamples = 5;
  const auto path = outputPath("strands_smooth.vtp");
  follicle::writeStrandFile(groom, path.string(), options);
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* written = reader->GetOutput();
  const auto perStrand = static_cast<vtkIdType>((groom.nodesPerStrand() - 1) * 5 + 1);
  ASSERT_EQ(written->GetNumberOfCells(), static_cast<vtkIdType>(groom.strandCount()));
  ASSERT_EQ(written->GetNumberOfPoints(), perStrand * written->GetNumberOfCells());
  ASSERT_NE(written->GetPointData()->GetArray(follicle::strand_arrays::kWidth), nullptr);
  EXPECT_EQ(written->GetPointData()->GetArray(follicle::strand_arrays::kWidth)->GetNumberOfTuples(),
    written->GetNumberOfPoints());
  std::vector<glm::vec3> nodes;
  for (const hair::StrandTile& tile : groom.tiles())
  {
    nodes.insert(nodes.end(), tile.nodes.begin(), tile.nodes.end());
  }
  for (vtkIdType c = 0; c < written->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = written->GetCell(c);
    ASSERT_EQ(cell->GetNumberOfPoints(), perStrand);
    for (int k = 0; k < groom.nodesPerStrand(); ++k)
    {
      double p[3];
      written->GetPoint(cell->GetPointId(k * 5), p);
      const glm::vec3& node = nodes[static_cast<std::size_t>(c * groom.nodesPerStrand() + k)];
      EXPECT_FLOAT_EQ(static_cast<float>(p[0]), node.x) << "strand " << c << " node " << k;
      EXPECT_FLOAT_EQ(static_cast<float>(p[1]), node.y);
      EXPECT_FLOAT_EQ(static_cast<float>(p[2]), node.z);
    }
  }
}

// A failed write names the file and leaves what was there, and no temporary beside it.
TEST(VtkStrandIO, FailedWriteKeepsTheFileAndSaysWhy)
{
  const hair::Groom groom = sampleGroom();
  const std::filesystem::path folder = outputPath("strand_writer_readonly");
  std::filesystem::create_directories(folder);
  const std::filesystem::path path = folder / "kept.vtp";
  follicle::writeStrandsVtp(groom, path.string());
  const std::string before = fileBytes(path);
  ASSERT_FALSE(before.empty());

  // A folder where the file should be: nothing can be renamed over it.
  const std::filesystem::path blocked = folder / "blocked.vtp";
  std::filesystem::create_directories(blocked / "inside");
  vtkNew<vtkHairStrandSource> source;
  source->SetGroom(&groom);
  vtkNew<vtkHairStrandWriter> writer;
  vtkNew<vtkCallbackCommand> quiet; // keeps the expected error off stderr
  writer->AddObserver(vtkCommand::ErrorEvent, quiet);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  writer->SetInputConnection(source->GetOutputPort());
  writer->SetFileName(blocked.c_str());
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_EQ(writer->GetErrorMessage().rfind(blocked.string() + ": ", 0), 0u)
    << writer->GetErrorMessage();
  EXPECT_TRUE(std::filesystem::is_directory(blocked / "inside"));

  const std::filesystem::path missingFolder = folder / "no_such_folder" / "strands.vtp";
  try
  {
    follicle::writeStrandsVtp(groom, missingFolder.string());
    ADD_FAILURE() << "no error";
  }
  catch (const hair::Error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind(missingFolder.string() + ": ", 0), 0u) << e.what();
  }
  EXPECT_EQ(fileBytes(path), before);
  for (const auto& entry : std::filesystem::directory_iterator(folder))
  {
    const std::string name = entry.path().filename().string();
    EXPECT_TRUE(name == "kept.vtp" || name == "blocked.vtp") << "left behind: " << name;
  }

  std::ostringstream printed;
  writer->Print(printed);
  EXPECT_NE(printed.str().find("FileName: " + blocked.string()), std::string::npos);
}
