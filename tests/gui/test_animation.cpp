// app/core's animations (issue 20): the talking head's frames, made here by
// follicle-make-talking-head, loaded for a session on head.off; each frame grows what
// HairGrower::setPose grows, the rest pose the static groom, and strokes made on a frame paint
// the rest pose's maps.
#include "Animation.h"
#include "StylingSession.h"

#include "hair/core/Error.h"
#include "hair/io/StyleIO.h"

#include "../support/GroomQueries.h"
#include "../support/TemporaryFolder.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
constexpr int kFrames = 8; // frame 2: the jaw wide open (14°), the head turned 25°

/// The talking head's frames in a folder of their own (made once for the whole program).
const std::filesystem::path& talkingHead()
{
  static follicle::test::TemporaryFolder folder("talking_head");
  static const bool made = [&]
  {
    const std::string command = std::string("\"" FOLLICLE_MAKE_TALKING_HEAD "\" \"")
                                  .append(FOLLICLE_MESH_DIR "/head.off\" \"")
                                  .append(folder.path().string())
                                  .append("\" ")
                                  .append(std::to_string(kFrames))
                                  .append(" > /dev/null");
    return std::system(command.c_str()) == 0;
  }();
  EXPECT_TRUE(made);
  return folder.path();
}

std::string framePattern()
{
  return (talkingHead() / "frame_*.off").string();
}

/// The full beard at a tenth of its density: the same shapes, grown fast.
hair::Style smallBeard()
{
  hair::Style style = hair::loadStyle(FOLLICLE_DATA_DIR "/styles/full-beard/style.json");
  style.growth.maxDensity = 1.0f;
  return style;
}

std::unique_ptr<follicle::StylingSession> headSession()
{
  auto session = std::make_unique<follicle::StylingSession>();
  session->reset(follicle::loadMeshSurface(FOLLICLE_MESH_DIR "/head.off"), smallBeard(), 2);
  return session;
}

} // namespace

TEST(Animation, EachFrameGrowsWhatSetPoseGrowsAndTheRestPoseTheStaticGroom)
{
  auto session = headSession();
  ASSERT_GT(session->groom().strandCount(), 1000u);
  ASSERT_TRUE(session->style().collision.enabled);
  const hair::Groom rest = session->groom();
  const auto animation = follicle::Animation::load(framePattern(), session->surface());
  ASSERT_EQ(animation->frameCount(), std::size_t(kFrames));
  EXPECT_EQ(animation->frameName(2), "frame_0002.off");
  session->setAnimation(animation);
  EXPECT_EQ(session->frame(), follicle::StylingSession::kRestFrame);
  EXPECT_TRUE(session->groom().identical(rest));

  // What `grow --frames` does for frame k: a grower of the style on the rest mesh, posed.
  hair::Style style = session->style();
  const follicle::SessionSurface surface = follicle::loadMeshSurface(FOLLICLE_MESH_DIR "/head.off");
  for (const int k : { 2, 1, 3 })
  {
    session->setFrame(k);
    EXPECT_EQ(session->frame(), k);
    EXPECT_TRUE(session->grower().posed());
    const auto grower = follicle::makeGrower(surface, style);
    grower->setPose(animation->pose(static_cast<std::size_t>(k)));
    const hair::Groom expected = grower->grow(1);
    EXPECT_TRUE(session->groom().identical(expected)) << "frame " << k;
    EXPECT_FALSE(session->groom().identical(rest)) << "frame " << k;
    // The displayed surface is the pose.
    EXPECT_EQ(session->grower().displayMesh().positions, grower->displayMesh().positions);
  }
  // Each frame's collision surface is kept (three frames here), within the budget.
  const std::size_t kept = session->frameCollisionBytes();
  EXPECT_GT(kept, 0u);
  EXPECT_LE(kept, follicle::StylingSession::kFrameCollisionBytes);
  std::cout << "three frames' collision surfaces: " << kept / 1e6 << " MB\n";
  // Frame 2 opens the jaw: the chin's roots are lower than at rest.
  session->setFrame(2);
  EXPECT_LT(follicle::test::lowestRoot(session->groom()), follicle::test::lowestRoot(rest) - 0.3f);
  session->setFrame(follicle::StylingSession::kRestFrame);
  EXPECT_FALSE(session->grower().posed());
  EXPECT_TRUE(session->groom().identical(rest));
  EXPECT_TRUE(session->groom().identical(follicle::makeGrower(surface, style)->grow(1)));
  EXPECT_THROW(session->setFrame(kFrames), hair::Error);
}

TEST(Animation, AStrokeOnAFramePaintsTheRestPoseAndUndoesOnAnyFrame)
{
  // The same stamp, picked on frame 2's chin, and on the rest pose at the point it maps to.
  auto onFrame = headSession();
  auto onRest = headSession();
  const hair::Groom original = onRest->groom();
  onFrame->setAnimation(follicle::Animation::load(framePattern(), onFrame->surface()));
  const hair::TriangleMesh& restMesh = onFrame->brush().mesh();
  // A face of the chin (the lowest face in front of the neck) and a point inside it.
  std::size_t chin = 0;
  float lowest = 1e30f;
  for (std::size_t f = 0; f < restMesh.faces.size(); ++f)
  {
    const auto& t = restMesh.faces[f];
    const glm::vec3 c =
      (restMesh.positions[t[0]] + restMesh.positions[t[1]] + restMesh.positions[t[2]]) / 3.0f;
    if (c.x < -5.0f && c.y < lowest)
    {
      lowest = c.y;
      chin = f;
    }
  }
  const auto& t = restMesh.faces[chin];
  const glm::vec3 b(0.2f, 0.3f, 0.5f);
  const glm::vec3 restPoint = b.x * restMesh.positions[t[0]] + b.y * restMesh.positions[t[1]] +
    b.z * restMesh.positions[t[2]];

  onFrame->setFrame(2);
  const hair::TriangleMesh& posed = onFrame->grower().displayMesh();
  follicle::SurfaceHit shown;
  shown.face = chin;
  shown.position =
    b.x * posed.positions[t[0]] + b.y * posed.positions[t[1]] + b.z * posed.positions[t[2]];
  shown.normal = glm::normalize(glm::cross(
    posed.positions[t[1]] - posed.positions[t[0]], posed.positions[t[2]] - posed.positions[t[0]]));
  ASSERT_GT(glm::length(shown.position - restPoint), 0.3f); // the jaw moved it
  const follicle::SurfaceHit mapped = onFrame->restHit(shown);
  EXPECT_EQ(mapped.face, chin);
  EXPECT_LT(glm::length(mapped.position - restPoint), 1e-4f);

  hair::BrushSettings settings = onFrame->brushSettings();
  settings.kind = hair::BrushKind::Cut;
  settings.radius = 1.0f;
  settings.strength = 1.0f;
  settings.cutLength = 0.1f;
  onFrame->brushSettings() = settings;
  onRest->brushSettings() = settings;
  const hair::Groom frameBefore = onFrame->groom();
  onFrame->beginStroke();
  const follicle::StampResult painted = onFrame->stamp({ shown, 0.0, glm::vec3(0.0f), 0.0f });
  EXPECT_FALSE(painted.tiles.empty());
  const follicle::SessionEdit edit = onFrame->endStroke();
  ASSERT_FALSE(edit.empty());
  EXPECT_FALSE(onFrame->groom().identical(frameBefore)); // frame 2 shows the stroke
  // Frame 2 regrew as a fresh grow of the painted style on frame 2's pose.
  {
    hair::Style painted2 = onFrame->style();
    const auto grower = follicle::makeGrower(onFrame->surface(), painted2);
    grower->setPose(onFrame->animation()->pose(2));
    EXPECT_TRUE(onFrame->groom().identical(grower->grow(1)));
  }

  onRest->beginStroke();
  onRest->stamp({ mapped, 0.0, glm::vec3(0.0f), 0.0f });
  ASSERT_FALSE(onRest->endStroke().empty());
  onFrame->setFrame(follicle::StylingSession::kRestFrame);
  EXPECT_TRUE(
    onFrame->style().placement.image.pixels() == onRest->style().placement.image.pixels());
  EXPECT_TRUE(onFrame->groom().identical(onRest->groom()));

  // Undo on frame 1, then back to rest: the original groom; redo on rest: the stroke again.
  onFrame->setFrame(1);
  onFrame->apply(edit, true);
  onFrame->setFrame(follicle::StylingSession::kRestFrame);
  EXPECT_TRUE(onFrame->groom().identical(original));
  onFrame->apply(edit, false);
  EXPECT_TRUE(onFrame->groom().identical(onRest->groom()));
}

TEST(Animation, StyleParameterEditsKeepTheFrame)
{
  auto session = headSession();
  const auto animation = follicle::Animation::load(framePattern(), session->surface());
  session->setAnimation(animation);
  session->setFrame(2);
  // A new grower (the bounding volume off) is posed on the frame shown.
  follicle::StyleParameters parameters = follicle::parametersOf(session->style());
  parameters.mapping.kind = hair::MappingKind::Spherical;
  ASSERT_EQ(session->setParameters(parameters), follicle::ParameterScope::Grower);
  EXPECT_EQ(session->frame(), 2);
  EXPECT_TRUE(session->grower().posed());
  hair::Style style = session->style();
  const auto grower = follicle::makeGrower(session->surface(), style);
  grower->setPose(animation->pose(2));
  EXPECT_TRUE(session->groom().identical(grower->grow(1)));
}

TEST(Animation, AFrameOfAnotherTopologyOrAParametricSurfaceIsRefusedNamingIt)
{
  auto session = headSession();
  follicle::test::TemporaryFolder folder("bad_animation");
  std::filesystem::copy_file(talkingHead() / "frame_0000.off", folder.path() / "frame_0000.off");
  std::filesystem::copy_file(FOLLICLE_MESH_DIR "/bunny00.off", folder.path() / "frame_0001.off");
  try
  {
    (void)follicle::Animation::load((folder.path() / "frame_*.off").string(), session->surface());
    FAIL() << "a bunny frame for the head was taken";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("frame_0001.off"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not the same topology"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
    (void)follicle::Animation::load((folder.path() / "none_*.off").string(), session->surface()),
    hair::Error);
  const follicle::SessionSurface sphere = follicle::parametricSurface("sphere");
  try
  {
    (void)follicle::Animation::load(framePattern(), sphere);
    FAIL() << "a parametric surface took an animation";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("parametric"), std::string::npos) << e.what();
  }
}

TEST(Animation, OnAFrameSingleStrandsAndMirrorImagesAreWhereTheFrameShowsThem)
{
  // A strand placed on frame 2's chin is found again where frame 2 shows its root (the roots
  // are the rest pose's), and the brush's mirror image is drawn on frame 2's surface, not at
  // the rest pose's point.
  auto session = headSession();
  session->setAnimation(follicle::Animation::load(framePattern(), session->surface()));
  session->setFrame(2);
  const hair::TriangleMesh& rest = session->brush().mesh();
  const hair::TriangleMesh& posed = session->grower().displayMesh();
  std::size_t chin = 0;
  float lowest = 1e30f;
  for (std::size_t f = 0; f < rest.faces.size(); ++f)
  {
    const auto& t = rest.faces[f];
    const glm::vec3 c = (rest.positions[t[0]] + rest.positions[t[1]] + rest.positions[t[2]]) / 3.0f;
    if (c.x < -5.0f && c.y < lowest && std::abs(c.z) > 1.5f)
    {
      lowest = c.y;
      chin = f;
    }
  }
  const auto& t = posed.faces[chin];
  follicle::SurfaceHit shown;
  shown.face = chin;
  shown.position =
    0.2f * posed.positions[t[0]] + 0.3f * posed.positions[t[1]] + 0.5f * posed.positions[t[2]];
  shown.normal = glm::normalize(glm::cross(
    posed.positions[t[1]] - posed.positions[t[0]], posed.positions[t[2]] - posed.positions[t[0]]));
  const follicle::SurfaceHit atRest = session->restHit(shown);
  ASSERT_GT(glm::length(atRest.position - shown.position), 0.3f); // the jaw moved it
  EXPECT_LT(glm::length(session->shownHit(atRest).position - shown.position), 1e-4f);

  session->addSingleStrand(shown);
  ASSERT_EQ(session->style().singleStrands.size(), 1u);
  EXPECT_EQ(session->nearestSingleStrand(shown, 0.1f), std::optional<std::size_t>(0));
  follicle::SurfaceHit elsewhere = shown;
  elsewhere.position += glm::vec3(0.0f, 0.5f, 0.0f);
  elsewhere.face = rest.faces.size(); // off the mesh: compared as given
  EXPECT_FALSE(session->nearestSingleStrand(elsewhere, 0.1f).has_value());

  const std::optional<follicle::MirrorPlane> plane = session->mirrorPlane(follicle::MirrorMode::Z);
  ASSERT_TRUE(plane.has_value());
  const std::optional<follicle::SurfaceHit> image = session->mirrored(atRest, *plane, 1.0f);
  ASSERT_TRUE(image.has_value());
  const follicle::SurfaceHit drawn = session->shownHit(*image);
  const auto& m = posed.faces[drawn.face];
  const glm::vec3 b = glm::vec3(glm::length(glm::cross(posed.positions[m[1]] - drawn.position,
                                  posed.positions[m[2]] - drawn.position)),
                        glm::length(glm::cross(posed.positions[m[2]] - drawn.position,
                          posed.positions[m[0]] - drawn.position)),
                        glm::length(glm::cross(posed.positions[m[0]] - drawn.position,
                          posed.positions[m[1]] - drawn.position))) /
    glm::length(glm::cross(posed.positions[m[1]] - posed.positions[m[0]],
      posed.positions[m[2]] - posed.positions[m[0]]));
  EXPECT_NEAR(b.x + b.y + b.z, 1.0f, 1e-3f); // inside its face of the posed surface
  EXPECT_GT(glm::length(drawn.position - image->position), 0.3f); // not the rest pose's point
}
