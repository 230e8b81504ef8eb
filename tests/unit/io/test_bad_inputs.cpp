// The bad-input catalogue (tests/bad_inputs/README.md) through the library API: every refused
// input throws a hair::Error whose message starts with the file and names the problem, and the
// caller's objects from before the failed call are unchanged; every accepted input gives what
// the catalogue says.
#include "hair/core/Error.h"
#include "hair/growth/HairGrower.h"
#include "hair/io/ImageIO.h"
#include "hair/io/MeshIO.h"
#include "hair/io/StyleIO.h"
#include "hair/mapping/Atlas.h"
#include "hair/style/Style.h"
#include "hair/surface/MeshPreparation.h"
#include "hair/surface/ParametricSurface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
const fs::path kBad = fs::path(FOLLICLE_TEST_DIR) / "bad_inputs";

/// The message of the hair::Error @p f throws; fails the test when it throws nothing or
/// something else.
template<typename F>
std::string errorOf(F&& f)
{
  try
  {
    f();
  }
  catch (const hair::Error& e)
  {
    return e.what();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << "not a hair::Error: " << e.what();
    return {};
  }
  ADD_FAILURE() << "nothing was thrown";
  return {};
}

/// A message the user can act on: it starts with the file and says what is wrong in one line.
void expectNamesFileAndProblem(const std::string& message,
  const fs::path& file,
  const std::string& problem)
{
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find(problem), std::string::npos) << "'" << problem << "' not in: " << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

struct Case
{
  const char* file;    ///< relative to tests/bad_inputs
  const char* problem; ///< a phrase the message must hold
};

hair::Style goodStyle()
{
  return hair::loadStyle(kBad / "maps" / "mixed_depths_and_sizes" / "style.json");
}

void expectSameStyle(const hair::Style& a, const hair::Style& b)
{
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.growth.maxDensity, b.growth.maxDensity);
  EXPECT_EQ(a.growth.segments, b.growth.segments);
  EXPECT_EQ(a.mapping.kind, b.mapping.kind);
  EXPECT_TRUE(a.placement.image == b.placement.image);
  EXPECT_TRUE(a.colour.image == b.colour.image);
  EXPECT_TRUE(a.comb.image == b.comb.image);
  EXPECT_EQ(a.placementFile, b.placementFile);
  EXPECT_EQ(a.colourFile, b.colourFile);
  EXPECT_EQ(a.combFile, b.combFile);
}
} // namespace

TEST(BadInputs, MapsAreRefusedNamingStyleMapAndProblem)
{
  const std::vector<Case> cases = {
    { "maps/truncated_png/placement.png", "truncated PNG: the file ends inside its IDAT chunk" },
    { "maps/truncated_exr/colour.exr", "colour.exr" },
    { "maps/corrupt_png/placement.png", "corrupt PNG: the (garbled) chunk fails its checksum" },
    { "maps/empty_png/placement.png", "the file is empty" },
    { "maps/not_an_image/placement.png", "cannot read the image (not a valid png file?)" },
    { "maps/huge_header/placement.png", "the image claims 100000x100000 pixels; the limit is" },
    { "maps/implausible_size/placement.png",
      "the image claims 8000x8000 pixels but the file has only" },
  };
  hair::Style current = goodStyle();
  const hair::Style before = current;
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.file);
    const fs::path map = kBad / c.file;
    ASSERT_TRUE(fs::exists(map));
    // The image reader names the image.
    hair::Image image(2, 2, 3, 0.5f);
    const hair::Image imageBefore = image;
    const std::string imageError = errorOf([&] { image = hair::readImage(map); });
    EXPECT_EQ(imageError.rfind(map.string() + ": ", 0), 0u) << imageError;
    EXPECT_TRUE(image == imageBefore);
    // The style names itself, the field and the image's problem.
    const fs::path style = map.parent_path() / "style.json";
    const std::string message = errorOf([&] { current = hair::loadStyle(style); });
    expectNamesFileAndProblem(message, style, c.problem);
    EXPECT_NE(message.find("maps."), std::string::npos) << message;
    expectSameStyle(current, before);
  }
}

TEST(BadInputs, MapsWithTooFewChannelsOrNonFiniteValuesAreRefused)
{
  const std::vector<Case> cases = {
    { "maps/one_channel/style.json", "\"placement.png\" has 1 channel; the map needs 3" },
    { "maps/two_channels/style.json", "\"placement.png\" has 2 channels; the map needs 3" },
    { "maps/nan_tif/style.json", "\"comb.tif\" has a non-finite value at pixel (1, 2)" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.file);
    expectNamesFileAndProblem(
      errorOf([&] { (void)hair::loadStyle(kBad / c.file); }), kBad / c.file, c.problem);
  }
  // The image itself reads: the channel count is the style's concern, not the reader's.
  EXPECT_EQ(hair::readImage(kBad / "maps/one_channel/placement.png").channels(), 1);
}

TEST(BadInputs, SixteenBitFloatAndMixedResolutionMapsAreAccepted)
{
  const hair::Style s = goodStyle();
  EXPECT_EQ(s.placement.image.encoding(), hair::PixelEncoding::UInt16);
  EXPECT_EQ(s.placement.width(), 32);
  EXPECT_EQ(s.placement.height(), 16);
  // 0.6 as a 16-bit code, read back exactly as code / 65535.
  EXPECT_NEAR(s.placement.density(31, 15), 0.6f, 1.0f / 65535.0f);
  EXPECT_EQ(s.colour.image.encoding(), hair::PixelEncoding::Float);
  EXPECT_EQ(s.colour.image.width(), 8);
  EXPECT_EQ(s.comb.image.width(), 5);
  EXPECT_EQ(s.comb.image.height(), 3);
  EXPECT_EQ(s.comb.image.channels(), 3) << "alpha is dropped";
  // Normal-map decoding of 8-bit codes: 255 -> +1, 128 -> 2 * 128 / 255 - 1.
  EXPECT_FLOAT_EQ(s.comb.vector(2, 1).y, 1.0f);
  EXPECT_FLOAT_EQ(s.comb.vector(2, 1).x, 2.0f * 128.0f / 255.0f - 1.0f);
}

TEST(BadInputs, BrokenMeshFilesAreRefusedByTheReaderWithTheirLine)
{
  const std::vector<Case> cases = {
    { "meshes/empty.off", "empty file" },
    { "meshes/truncated.off", "end of file at face 0 of 1" },
    { "meshes/nan.off", "non-finite value 'nan'" },
    { "meshes/inf.off", "non-finite value 'inf'" },
    { "meshes/negative_index.off", "vertex index -1" },
    { "meshes/two_corner_face.off", "face 0 has 2 vertices, at least 3 needed" },
    { "meshes/huge_counts.off", "more than" },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.file);
    const fs::path file = kBad / c.file;
    const std::string message = errorOf([&] { (void)hair::readOff(file); });
    expectNamesFileAndProblem(message, file, c.problem);
    EXPECT_NE(message.find(": line "), std::string::npos) << message;
  }
}

TEST(BadInputs, UnusableMeshesAreRefusedByPreparationAndTheCallersMeshSurvives)
{
  const std::vector<Case> cases = {
    { "meshes/index_out_of_range.off", "face 0 refers to vertex 7 but the mesh has 3 vertices" },
    { "meshes/no_faces.off", "no faces" },
    { "meshes/all_degenerate.off", "no faces (all 2 are degenerate)" },
    { "meshes/float_overflow.off", "vertex 1 has a non-finite coordinate" },
  };
  hair::TriangleMesh current =
    hair::prepareMesh(hair::readOff(kBad / "meshes/quads_and_degenerate.off"));
  const hair::TriangleMesh before = current;
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.file);
    const fs::path file = kBad / c.file;
    const std::string message = errorOf([&] { current = hair::prepareMesh(hair::readOff(file)); });
    expectNamesFileAndProblem(message, file, c.problem);
    EXPECT_EQ(current.positions, before.positions);
    EXPECT_EQ(current.faces, before.faces);
  }
}

TEST(BadInputs, QuadsAreTriangulatedAndDegenerateFacesDroppedWithAWarning)
{
  hair::MeshPreparationReport report;
  const hair::TriangleMesh mesh =
    hair::prepareMesh(hair::readOff(kBad / "meshes/quads_and_degenerate.off"), {}, &report);
  EXPECT_EQ(report.triangulatedPolygons, 6u);
  EXPECT_EQ(report.degenerateFacesDropped, 1u);
  EXPECT_EQ(mesh.faces.size(), 12u);
  EXPECT_EQ(mesh.positions.size(), 8u) << "the sliver's lone vertex is left out";
  EXPECT_EQ(report.holesLeftOpen, 0u);
  EXPECT_EQ(report.components, 1u);
  ASSERT_FALSE(report.warnings.empty());
  EXPECT_NE(report.warnings[0].find("degenerate"), std::string::npos) << report.warnings[0];
}

TEST(BadInputs, NonManifoldEdgesSeveralComponentsAndOpenBordersAreAccepted)
{
  hair::MeshPreparationReport report;
  const hair::TriangleMesh mesh =
    hair::prepareMesh(hair::readOff(kBad / "meshes/non_manifold_components_open.off"), {}, &report);
  EXPECT_EQ(mesh.faces.size(), 5u);
  EXPECT_GE(report.components, 2u);
  bool warned = false;
  for (const std::string& w : report.warnings)
  {
    warned = warned || w.find("not manifold") != std::string::npos;
  }
  EXPECT_TRUE(warned) << "no warning about the non-manifold edge";
  EXPECT_TRUE(mesh.hasNormals());
}

TEST(BadInputs, NonManifoldMeshWithUVsIsRefusedRatherThanDetachingUVs)
{
  hair::PolygonSoup soup = hair::readOff(kBad / "meshes/non_manifold_components_open.off");
  soup.uvs.assign(soup.positions.size(), glm::vec2(0.5f));
  expectNamesFileAndProblem(
    errorOf([&] { (void)hair::prepareMesh(soup); }), soup.source, "not manifold");
}

TEST(BadInputs, StylesAreRefusedNamingFileFieldAndProblem)
{
  const std::vector<Case> cases = {
    { "styles/invalid_json.json", "invalid JSON at 1:" },
    { "styles/empty.json", "invalid JSON at 1:1" },
    { "styles/not_an_object.json", "expected an object, got an array" },
    { "styles/no_version.json", "\"follicle_style\" version field is missing" },
    { "styles/future_version.json",
      "written by a newer Follicle (version 2); this build reads up to 1" },
    { "styles/wrong_type_string.json", "growth.max_length: expected a number, got a string" },
    { "styles/wrong_type_fraction.json", "growth.segments: expected an integer, got 2.5" },
    { "styles/wrong_vector_size.json", "mapping.axis: expected an array of 3 numbers" },
    { "styles/wrong_type_maps.json", "maps: expected an object, got a string" },
    { "styles/negative_length.json", "growth.max_length: -1 must not be negative" },
    { "styles/huge_density.json", "growth.max_density: number 1e39 is out of range" },
    { "styles/huge_segments.json", "growth.segments: 100000 is outside [1, 255]" },
    { "styles/zero_stiffness.json", "growth.stiffness: 0 must be positive" },
    { "styles/float_overflow.json", "growth.max_length: number 1e40 is out of range" },
    { "styles/missing_map.json", "map file \"nowhere.png\" not found" },
    { "styles/escaping_map.json", "leaves the style's folder" },
    { "styles/absolute_map.json", "is an absolute path" },
    { "styles/duplicate_key.json", "duplicate key \"max_length\"" },
    { "styles/deep_nesting.json", "nesting deeper than 256 levels" },
    { "styles/no_such_style.json", "no such file" },
    { "styles/atlas_corrupt/style.json", "mapping.atlas.file: " },
    { "styles/atlas_without_uvs/style.json", "\"atlas.off\" has no texture coordinates" },
    { "styles/atlas_bad_gutter.json", "mapping.atlas.gutter: 0 is outside [1, 64]" },
  };
  hair::Style current = goodStyle();
  const hair::Style before = current;
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.file);
    const fs::path file = kBad / c.file;
    expectNamesFileAndProblem(errorOf([&] { current = hair::loadStyle(file); }), file, c.problem);
    expectSameStyle(current, before);
  }
}

TEST(BadInputs, AMinimalStyleTakesTheDocumentedDefaults)
{
  const hair::Style s = hair::loadStyle(kBad / "styles/minimal_defaults.json");
  const hair::Style defaults;
  EXPECT_EQ(s.growth.maxDensity, defaults.growth.maxDensity);
  EXPECT_EQ(s.growth.segments, 15);
  EXPECT_EQ(s.volume.kind, hair::VolumeKind::None);
  EXPECT_EQ(s.placement.width(), 256);
  EXPECT_EQ(s.placement.density(0, 0), 0.0f);
}

TEST(BadInputs, AnAtlasMadeForAnotherSurfaceIsReplacedNotUsed)
{
  const hair::Style style = hair::loadStyle(kBad / "maps/atlas_other_surface/style.json");
  ASSERT_TRUE(style.atlas);
  EXPECT_EQ(style.atlas->mesh.faces.size(), 1u);
  const hair::SphereSurface sphere(1.0f);
  const hair::HairGrower grower(sphere, style);
  EXPECT_TRUE(grower.atlasComputed());
  ASSERT_TRUE(grower.atlas());
  EXPECT_TRUE(hair::atlasFits(*grower.atlas(), sphere.tessellate()));
  EXPECT_GT(grower.grow().strandCount(), 0u);
}
