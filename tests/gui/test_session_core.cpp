// app/core without Qt: the stroke sampler (stamps spaced along the path, speed over the path),
// frame timing, style parameters and their scopes, mirrored stamps and parameter edits on a
// real session.
#include "FrameTiming.h"
#include "StrokeSampler.h"
#include "StyleParameters.h"
#include "StylingSession.h"

#include "hair/core/Error.h"
#include "hair/io/StyleIO.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <optional>
#include <vector>

namespace
{
/// A plane z = 0 seen from above: display pixel (x, y) is object point (x, y, 0) × @p scale.
/// Pixels with x in [gapFrom, gapTo) miss the surface.
struct Plane
{
  double scale = 0.01;
  double gapFrom = 1e30;
  double gapTo = 1e30;
  int* picks = nullptr;
  std::optional<follicle::SurfaceHit> operator()(double x, double y) const
  {
    if (picks)
    {
      ++*picks;
    }
    if (x >= gapFrom && x < gapTo)
    {
      return std::nullopt;
    }
    follicle::SurfaceHit hit;
    hit.position = glm::vec3(static_cast<float>(x * scale), static_cast<float>(y * scale), 0.0f);
    hit.normal = glm::vec3(0.0f, 0.0f, 1.0f);
    return hit;
  }
};

/// A cylinder of radius 1 around the y axis seen along -z, display x ∈ (-100, 100) across it:
/// a stroke across it runs over a curved surface, whose chords pass inside.
std::optional<follicle::SurfaceHit> cylinder(double x, double y)
{
  const double s = x / 100.0;
  if (std::abs(s) >= 1.0)
  {
    return std::nullopt;
  }
  follicle::SurfaceHit hit;
  const double z = std::sqrt(1.0 - s * s);
  hit.position =
    glm::vec3(static_cast<float>(s), static_cast<float>(y / 100.0), static_cast<float>(z));
  hit.normal = glm::vec3(static_cast<float>(s), 0.0f, static_cast<float>(z));
  return hit;
}

std::vector<follicle::StrokeStamp> run(follicle::StrokeSampler& sampler,
  const std::vector<glm::dvec3>& events, // x, y, seconds
  float radius,
  bool needsDirection)
{
  std::vector<follicle::StrokeStamp> all =
    sampler.begin(events[0].x, events[0].y, events[0].z, radius, needsDirection);
  for (std::size_t i = 1; i < events.size(); ++i)
  {
    const auto more = sampler.moveTo(events[i].x, events[i].y, events[i].z);
    all.insert(all.end(), more.begin(), more.end());
  }
  const auto last = sampler.end();
  all.insert(all.end(), last.begin(), last.end());
  return all;
}
} // namespace

TEST(StrokeSampler, StampsEveryQuarterRadiusAlongTheStrokeWhateverTheEventRate)
{
  // The same 10-unit stroke as 2 events (fast) and as 1001 events (slow): the same stamps.
  follicle::StrokeSampler fast{ Plane{} };
  const auto a = run(fast, { { 0, 0, 0.0 }, { 1000, 0, 0.1 } }, 1.0f, false);
  std::vector<glm::dvec3> slowEvents;
  for (int i = 0; i <= 1000; ++i)
  {
    slowEvents.emplace_back(i, 0, 0.01 * i);
  }
  follicle::StrokeSampler slow{ Plane{} };
  const auto b = run(slow, slowEvents, 1.0f, false);
  ASSERT_EQ(a.size(), 41U); // 0, 0.25, ..., 10
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_NEAR(a[i].hit.position.x, 0.25 * static_cast<double>(i), 1e-4) << i;
    EXPECT_NEAR(b[i].hit.position.x, a[i].hit.position.x, 1e-4) << i;
    // Stamps take the time the cursor passed them.
    EXPECT_NEAR(a[i].seconds, 0.1 * a[i].hit.position.x / 10.0, 1e-6) << i;
  }
  EXPECT_NEAR(fast.pathLength(), 10.0, 1e-4);
  EXPECT_NEAR(slow.pathLength(), 10.0, 1e-3);
}

TEST(StrokeSampler, SpeedIsMeasuredOverThePath)
{
  // 10 units in 0.1 s is 100 units/s, whether it comes as 2 events or 11 (10 ms apart, as a
  // mouse gives them); 10 units in 10 s is 1 unit/s, as 2 events or 101.
  for (const int events : { 1, 10, 100 })
  {
    for (const double duration : { 0.1, 10.0 })
    {
      if (duration / events < 0.005)
      {
        continue; // faster than a mouse reports: the first 4 ms of speed are not measured
      }
      std::vector<glm::dvec3> path;
      for (int i = 0; i <= events; ++i)
      {
        path.emplace_back(1000.0 * i / events, 0, duration * i / events);
      }
      follicle::StrokeSampler sampler{ Plane{} };
      const auto stamps = run(sampler, path, 1.0f, false);
      ASSERT_GT(stamps.size(), 10U);
      for (std::size_t i = 1; i < stamps.size(); ++i)
      {
        EXPECT_NEAR(stamps[i].speed, 10.0 / duration, 1e-3 * 10.0 / duration)
          << "events " << events << ", " << duration << " s, stamp " << i;
      }
    }
  }
}

TEST(StrokeSampler, DirectionFollowsThePathAndTheFirstCombStampWaitsForIt)
{
  follicle::StrokeSampler sampler{ Plane{} };
  // Right, then up: directions +x, then +y.
  const auto stamps =
    run(sampler, { { 0, 0, 0.0 }, { 500, 0, 0.05 }, { 500, 500, 0.1 } }, 1.0f, true);
  ASSERT_GE(stamps.size(), 40U);
  EXPECT_NEAR(stamps[0].hit.position.x, 0.0f, 1e-6);
  EXPECT_NEAR(stamps[0].direction.x, 1.0f, 1e-5); // waited for the path's direction
  EXPECT_GT(stamps[0].speed, 0.0f);
  EXPECT_NEAR(stamps[5].direction.x, 1.0f, 1e-5);
  EXPECT_NEAR(stamps.back().direction.y, 1.0f, 1e-5);
  // Without a direction needed, the first stamp comes at the press, before any motion.
  follicle::StrokeSampler placement{ Plane{} };
  EXPECT_EQ(placement.begin(0, 0, 0.0, 1.0f, false).size(), 1U);
  follicle::StrokeSampler comb{ Plane{} };
  EXPECT_TRUE(comb.begin(0, 0, 0.0, 1.0f, true).empty());
  EXPECT_EQ(comb.end().size(), 1U); // a click: the stamp comes at the release, without direction
}

TEST(StrokeSampler, OffTheSurfaceTheBandBreaksAndStartsAgainAtTheEdge)
{
  Plane plane;
  plane.gapFrom = 400;
  plane.gapTo = 600;
  follicle::StrokeSampler sampler{ plane };
  const auto stamps = run(sampler, { { 0, 0, 0.0 }, { 1000, 0, 0.1 } }, 1.0f, false);
  bool resumed = false;
  for (const auto& s : stamps)
  {
    EXPECT_FALSE(s.hit.position.x > 4.0f && s.hit.position.x < 6.0f) << s.hit.position.x;
    if (s.hit.position.x >= 6.0f && !resumed)
    {
      resumed = true;
      EXPECT_NEAR(s.hit.position.x, 6.0f, 0.011f); // within a pixel of where the surface is again
    }
  }
  EXPECT_TRUE(resumed);
  EXPECT_NEAR(stamps.back().hit.position.x, 10.0f, 0.26f);
}

TEST(StrokeSampler, StampsLieOnACurvedSurfaceNotOnTheChordsBetweenEvents)
{
  follicle::StrokeSampler sampler{ cylinder };
  // Two events across the whole cylinder: their chord passes through its axis.
  const auto stamps = run(sampler, { { -95, 0, 0.0 }, { 95, 0, 0.1 } }, 0.2f, false);
  ASSERT_GT(stamps.size(), 40U);
  for (std::size_t i = 0; i < stamps.size(); ++i)
  {
    const glm::vec3& p = stamps[i].hit.position;
    EXPECT_NEAR(std::hypot(p.x, p.z), 1.0, 2e-3) << i; // on the surface to the chord's sag
    if (i > 0)
    {
      EXPECT_NEAR(glm::length(p - stamps[i - 1].hit.position), 0.05f, 2e-3f) << i;
    }
  }
}

TEST(FrameTiming, LatencyIsFromTheInputToTheFrameIncludingItsWaitInTheQueue)
{
  follicle::FrameTiming timing;
  // The first event is handled at once: its clock offset is 10000 - 500.
  timing.input(500, 10000.0);
  EXPECT_DOUBLE_EQ(*timing.frameShown(10040.0), 40.0);
  // An event made at 600 (window clock) waited 200 ms in the queue behind a frame.
  timing.input(600, 10300.0);
  timing.input(620, 10301.0); // a later one in the same frame does not shorten the wait
  EXPECT_DOUBLE_EQ(*timing.frameShown(10350.0), 250.0);
  EXPECT_FALSE(timing.frameShown(10400.0)); // a frame no input asked for
  EXPECT_DOUBLE_EQ(*timing.lastLatency(), 250.0);
}

TEST(FrameTiming, FrameRateIsCountedFromFramesShown)
{
  follicle::FrameTiming timing;
  for (int i = 0; i <= 10; ++i)
  {
    timing.frameShown(1000.0 + 100.0 * i); // 10 fps
  }
  EXPECT_NEAR(timing.framesPerSecond(2000.0), 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(timing.framesPerSecond(5000.0), 0.0); // nothing drawn for 3 s
  EXPECT_EQ(timing.frames(), 11U);
}

TEST(StyleParameters, ScopeIsWhatTheChangeNeeds)
{
  const hair::Style style = hair::loadStyle(FOLLICLE_DATA_DIR "/styles/full-beard/style.json");
  const follicle::StyleParameters p = follicle::parametersOf(style);
  EXPECT_EQ(follicle::scopeOf(p, p), follicle::ParameterScope::Unchanged);
  follicle::StyleParameters q = p;
  q.appearance.rootToTip += 0.1f;
  EXPECT_EQ(follicle::scopeOf(p, q), follicle::ParameterScope::Appearance);
  q.growth.maxLength *= 2.0f;
  EXPECT_EQ(follicle::scopeOf(p, q), follicle::ParameterScope::Growth);
  EXPECT_EQ(follicle::changedFields(p, q),
    (std::vector<std::string>{ "growth.max_length", "appearance.root_to_tip" }));
  q.volume.fitScale = 0.8f;
  EXPECT_EQ(follicle::scopeOf(p, q), follicle::ParameterScope::Grower);
  // Export settings regrow nothing, but are an edit (undoable, saved with the style).
  follicle::StyleParameters e = p;
  e.exports.units = hair::LengthUnit::Centimetre;
  EXPECT_EQ(follicle::scopeOf(p, e), follicle::ParameterScope::Appearance);
  EXPECT_EQ(follicle::changedFields(p, e), (std::vector<std::string>{ "export.units" }));
  follicle::StyleParameters r = p;
  r.mapping.kind = hair::MappingKind::Spherical;
  EXPECT_EQ(follicle::scopeOf(p, r), follicle::ParameterScope::Grower);
}

namespace
{
/// The head with the full beard, on two threads.
follicle::StylingSession& headSession()
{
  static follicle::StylingSession session;
  if (!session.ready())
  {
    session.reset(follicle::loadMeshSurface(FOLLICLE_MESH_DIR "/head.off"),
      hair::loadStyle(FOLLICLE_DATA_DIR "/styles/full-beard/style.json"),
      2);
  }
  return session;
}

/// The point of the head's surface nearest @p p (its vertices and faces, by brute force).
float distanceToSurface(const follicle::StylingSession& session, const glm::vec3& p)
{
  float best = 1e30f;
  const hair::TriangleMesh& mesh = session.brush().mesh();
  for (const auto& f : mesh.faces)
  {
    // Sampled barycentrically: enough to tell "on the surface" from "a unit off it".
    for (int i = 0; i <= 8; ++i)
    {
      for (int j = 0; i + j <= 8; ++j)
      {
        const float a = static_cast<float>(i) / 8.0f;
        const float b = static_cast<float>(j) / 8.0f;
        const glm::vec3 q = mesh.positions[f[0]] * (1.0f - a - b) + mesh.positions[f[1]] * a +
          mesh.positions[f[2]] * b;
        best = std::min(best, glm::length(q - p));
      }
    }
  }
  return best;
}
} // namespace

TEST(StylingSession, MirroredStampsLandOnTheOtherSideOfTheFace)
{
  follicle::StylingSession& session = headSession();
  EXPECT_NEAR(session.surfaceSize(), 24.13f, 0.05f); // the head's bounding-box diagonal
  const std::optional<follicle::MirrorPlane> plane =
    session.mirrorPlane(follicle::MirrorMode::Mapping);
  ASSERT_TRUE(plane);
  // The beard's mapping: axis +Y, front -X, so the plane is x-y through the head's centre.
  EXPECT_NEAR(std::abs(plane->normal.z), 1.0f, 1e-6f);
  follicle::SurfaceHit cheek;
  cheek.position = glm::vec3(-5.49796f, 8.457f, 2.02943f); // a vertex of the left cheek
  cheek.normal = glm::normalize(glm::vec3(-0.5f, 0.0f, 0.8f));
  const std::optional<follicle::SurfaceHit> other = session.mirrored(cheek, *plane, 1.0f);
  ASSERT_TRUE(other);
  EXPECT_LT(other->position.z, -1.8f); // the other cheek
  EXPECT_LT(glm::length(other->position - plane->point(cheek.position)), 1.0f);
  EXPECT_LT(distanceToSurface(session, other->position), 0.05f);
  EXPECT_NEAR(other->normal.z, -cheek.normal.z, 1e-5f);
  // Far from any surface, no image.
  follicle::SurfaceHit away = cheek;
  away.position = glm::vec3(-20.0f, 8.0f, 3.0f);
  EXPECT_FALSE(session.mirrored(away, *plane, 1.0f));
}

TEST(StylingSession, ParameterEditsRegrowAndUndoBitForBit)
{
  follicle::StylingSession& session = headSession();
  const hair::Groom original = session.groom();
  const follicle::StyleParameters before = follicle::parametersOf(session.style());
  follicle::StyleParameters longer = before;
  longer.growth.maxLength *= 1.5f;
  const follicle::SessionEdit edit = session.editParameters(longer, "max length");
  ASSERT_FALSE(edit.empty());
  EXPECT_FALSE(session.groom().identical(original));
  EXPECT_EQ(session.style().growth.maxLength, longer.growth.maxLength);
  // What a fresh grow of the edited style gives.
  hair::Style edited = session.style();
  const hair::Groom fresh = follicle::makeGrower(session.surface(), edited)->grow(1);
  EXPECT_TRUE(session.groom().identical(fresh));
  EXPECT_EQ(session.apply(edit, true).scope, follicle::ParameterScope::Growth);
  EXPECT_TRUE(session.groom().identical(original));
  EXPECT_EQ(session.apply(edit, false).scope, follicle::ParameterScope::Growth);
  EXPECT_TRUE(session.groom().identical(fresh));
  session.apply(edit, true);
  // A mapping the surface cannot take (uv on a mesh without UVs) is refused and changes nothing.
  follicle::StyleParameters uv = before;
  uv.mapping.kind = hair::MappingKind::ExplicitUV;
  EXPECT_THROW(session.setParameters(uv), hair::Error);
  EXPECT_EQ(session.style().mapping.kind, before.mapping.kind);
  EXPECT_TRUE(session.groom().identical(original));
}

TEST(StylingSession, MapBrushesCreateTheirMapPaintAndUndoBitForBit)
{
  follicle::StylingSession& session = headSession();
  const hair::Groom original = session.groom();
  const follicle::StyleParameters parameters = follicle::parametersOf(session.style());
  follicle::StrokeStamp cheek;
  cheek.hit.position = glm::vec3(-5.49796f, 8.457f, 2.02943f); // a vertex of the left cheek
  cheek.hit.normal = glm::normalize(glm::vec3(-0.5f, 0.0f, 0.8f));
  for (const hair::BrushKind kind : { hair::BrushKind::Curl,
         hair::BrushKind::Clump,
         hair::BrushKind::Stiffness,
         hair::BrushKind::Thickness,
         hair::BrushKind::Ageing })
  {
    SCOPED_TRACE(hair::brushName(kind));
    const hair::MapKind map = hair::paintedMap(kind);
    ASSERT_TRUE(hair::mapImage(session.style(), map).empty());
    hair::BrushSettings& s = session.brushSettings();
    s = hair::BrushSettings{};
    s.kind = kind;
    s.radius = 1.5f;
    s.strength = 1.0f;
    s.curlRadius = 1.0f;
    s.curlFrequency = 1.0f;
    s.clumpStrength = 1.0f;
    s.stiffness = 0.05f;
    s.rootWidth = 1.0f;
    s.ageingColour = { 1.0f, 1.0f, 1.0f };
    const float time = session.style().growth.time;
    session.mutableStyle().growth.time = 1.0f; // ageing shows at its ageing time
    session.regrowAll();
    const hair::Groom before = session.groom();
    const follicle::StrokeStart start = session.beginStroke();
    EXPECT_TRUE(start.painting);
    EXPECT_TRUE(start.createdMap);
    EXPECT_NE(start.message.find(hair::mapName(map)), std::string::npos) << start.message;
    ASSERT_FALSE(hair::mapImage(session.style(), map).empty());
    // Created, nothing painted yet: the same strands (widths aside for thickness).
    if (kind == hair::BrushKind::Curl || kind == hair::BrushKind::Stiffness)
    {
      EXPECT_TRUE(session.groom().identical(before));
    }
    const follicle::StampResult result = session.stamp(cheek);
    EXPECT_FALSE(result.tiles.empty());
    EXPECT_LT(result.tiles.size(), session.groom().tiles().size() / 4);
    const follicle::SessionEdit edit = session.endStroke();
    ASSERT_FALSE(edit.empty());
    ASSERT_TRUE(edit.createdMap);
    EXPECT_FALSE(session.groom().identical(before));
    // What a fresh grow of the painted style gives.
    hair::Style painted = session.style();
    const hair::Groom fresh = follicle::makeGrower(session.surface(), painted)->grow(1);
    EXPECT_TRUE(session.groom().identical(fresh));
    // Undo removes the map and the scales it set: the strands of before, bit for bit.
    session.apply(edit, true);
    EXPECT_TRUE(hair::mapImage(session.style(), map).empty());
    follicle::StyleParameters expected = parameters;
    expected.growth.time = 1.0f;
    EXPECT_EQ(follicle::scopeOf(follicle::parametersOf(session.style()), expected),
      follicle::ParameterScope::Unchanged);
    EXPECT_TRUE(session.groom().identical(before));
    session.apply(edit, false);
    EXPECT_TRUE(session.groom().identical(fresh));
    EXPECT_TRUE(hair::mapImage(session.style(), map) == hair::mapImage(painted, map));
    session.apply(edit, true);
    session.mutableStyle().growth.time = time;
    session.regrowAll();
  }
  EXPECT_TRUE(session.groom().identical(original));
}

TEST(StylingSession, AMapStrokeThatPaintsNothingLeavesNoMap)
{
  follicle::StylingSession& session = headSession();
  const hair::Groom original = session.groom();
  session.brushSettings() = hair::BrushSettings{};
  session.brushSettings().kind = hair::BrushKind::Curl;
  ASSERT_TRUE(session.beginStroke().createdMap);
  follicle::StrokeStamp away;
  away.hit.position = glm::vec3(-40.0f, 8.0f, 3.0f); // far off the head
  session.stamp(away);
  EXPECT_TRUE(session.endStroke().empty());
  EXPECT_FALSE(session.style().curlMap.present());
  EXPECT_EQ(session.style().growth.maxCurlRadius, 0.0f);
  EXPECT_TRUE(session.groom().identical(original));
}

TEST(StylingSession, AStiffnessBrushOnUnbendableStrandsSaysWhyAndPaintsNothing)
{
  follicle::StylingSession& session = headSession();
  const float stiffness = session.style().growth.stiffness;
  session.mutableStyle().growth.stiffness = 0.0f;
  session.brushSettings() = hair::BrushSettings{};
  session.brushSettings().kind = hair::BrushKind::Stiffness;
  const follicle::StrokeStart start = session.beginStroke();
  EXPECT_FALSE(start.painting);
  EXPECT_NE(start.message.find("stiffness is 0"), std::string::npos) << start.message;
  follicle::StrokeStamp cheek;
  cheek.hit.position = glm::vec3(-5.49796f, 8.457f, 2.02943f);
  EXPECT_TRUE(session.stamp(cheek).tiles.empty());
  EXPECT_TRUE(session.endStroke().empty());
  EXPECT_FALSE(session.style().stiffnessMap.present());
  session.mutableStyle().growth.stiffness = stiffness;
}
