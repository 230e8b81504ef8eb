// follicle::SessionLoader (app/core, no Qt): what the app's background load does, tested
// without a window: the groom it grows, its progress, cancellation, failures.
#include "SessionLoader.h"

#include "hair/growth/HairGrower.h"
#include "hair/io/StyleIO.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace
{
const std::string kHead = FOLLICLE_MESH_DIR "/head.off";
const std::string kBeard = FOLLICLE_DATA_DIR "/styles/full-beard/style.json";

follicle::LoadRequest headWith(const std::string& style)
{
  follicle::LoadRequest request;
  request.mesh = kHead;
  request.style = style;
  return request;
}

/// The outcome of a SessionLoader run, waited for on this thread.
struct Waited
{
  std::mutex mutex;
  std::condition_variable ended;
  bool done = false;
  follicle::LoadOutcome outcome;

  follicle::SessionLoader::Finished callback()
  {
    return [this](follicle::LoadOutcome o)
    {
      const std::lock_guard<std::mutex> lock(mutex);
      outcome = std::move(o);
      done = true;
      ended.notify_all();
    };
  }
  bool wait()
  {
    std::unique_lock<std::mutex> lock(mutex);
    return ended.wait_for(lock, std::chrono::minutes(2), [this] { return done; });
  }
};
} // namespace

TEST(SessionLoader, GrowsWhatTheGrowerGrowsAndReportsRisingProgress)
{
  std::vector<int> progress;
  const std::atomic<bool> cancel{ false };
  follicle::LoadOutcome outcome = follicle::loadSession(
    headWith(kBeard), 2, cancel, [&progress](int percent) { progress.push_back(percent); });
  ASSERT_EQ(outcome.status, follicle::LoadStatus::Loaded) << outcome.error;
  EXPECT_TRUE(outcome.error.empty());
  EXPECT_EQ(outcome.surface.source, kHead);
  // Batch by batch on two threads, the groom a one-call grow gives on one.
  const hair::Style style = hair::loadStyle(kBeard);
  const follicle::SessionSurface surface = follicle::loadMeshSurface(kHead);
  const hair::Groom whole = follicle::makeGrower(surface, style)->grow(1);
  EXPECT_GT(whole.strandCount(), 10000U);
  EXPECT_TRUE(outcome.groom.identical(whole));
  ASSERT_GE(progress.size(), 4U);
  EXPECT_EQ(progress[0], 10);
  EXPECT_EQ(progress[1], 20);
  EXPECT_EQ(progress.back(), 100);
  for (std::size_t i = 1; i < progress.size(); ++i)
  {
    EXPECT_GT(progress[i], progress[i - 1]) << i;
  }
}

TEST(SessionLoader, StopsAtTheNextBatchOnceCancelled)
{
  std::atomic<bool> cancel{ false };
  int reports = 0;
  const follicle::LoadOutcome outcome = follicle::loadSession(headWith(kBeard),
    1,
    cancel,
    [&](int percent)
    {
      ++reports;
      if (percent > 20)
      {
        cancel.store(true); // after the first batch of tiles
      }
    });
  EXPECT_EQ(outcome.status, follicle::LoadStatus::Cancelled);
  EXPECT_EQ(reports, 3); // 10, 20 and the first batch; no batch after the cancel
  EXPECT_FALSE(outcome.grower);
  EXPECT_EQ(outcome.groom.strandCount(), 0U);
}

TEST(SessionLoader, FailuresNameTheFileAndHoldNothing)
{
  const std::filesystem::path dir =
    std::filesystem::path(FOLLICLE_TEST_OUTPUT_DIR) / "session_loader_failures";
  std::filesystem::create_directories(dir);
  const std::string notAStyle = (dir / "not-a-style.json").string();
  std::ofstream(notAStyle) << R"({ "name": "a JSON file, not a style" })";
  struct Case
  {
    follicle::LoadRequest request;
    std::string named;
  };
  follicle::LoadRequest passwdMesh;
  passwdMesh.mesh = "/etc/passwd";
  follicle::LoadRequest unknownSurface;
  unknownSurface.surface = "klein-bottle";
  for (const Case& c : { Case{ passwdMesh, "/etc/passwd" },
         Case{ headWith("/etc/passwd"), "/etc/passwd" },
         Case{ headWith(notAStyle), notAStyle },
         Case{
           headWith(FOLLICLE_TEST_DIR "/bad_inputs/maps/corrupt_png/style.json"), "placement.png" },
         Case{ unknownSurface, "klein-bottle" } })
  {
    const std::atomic<bool> cancel{ false };
    const follicle::LoadOutcome outcome = follicle::loadSession(c.request, 0, cancel);
    EXPECT_EQ(outcome.status, follicle::LoadStatus::Failed) << c.named;
    EXPECT_NE(outcome.error.find(c.named), std::string::npos) << outcome.error;
    EXPECT_FALSE(outcome.style);
    EXPECT_FALSE(outcome.grower);
  }
}

TEST(SessionLoader, RunsOneLoadAtATimeOnItsOwnThread)
{
  follicle::SessionLoader loader;
  Waited waited;
  std::atomic<bool> sawOtherThread{ false };
  const std::thread::id caller = std::this_thread::get_id();
  ASSERT_TRUE(loader.start(
    headWith(kBeard),
    0,
    [&](int) { sawOtherThread.store(std::this_thread::get_id() != caller); },
    waited.callback()));
  EXPECT_FALSE(loader.start(headWith({}), 0, {}, {})); // one at a time
  ASSERT_TRUE(waited.wait());
  loader.wait();
  EXPECT_FALSE(loader.running());
  EXPECT_TRUE(sawOtherThread.load());
  EXPECT_EQ(waited.outcome.status, follicle::LoadStatus::Loaded) << waited.outcome.error;
  EXPECT_GT(waited.outcome.groom.strandCount(), 10000U);

  // Then the next one starts, and a cancel reaches it.
  Waited second;
  ASSERT_TRUE(loader.start(
    headWith(kBeard),
    1,
    [&loader](int percent)
    {
      if (percent >= 20)
      {
        loader.cancel();
      }
    },
    second.callback()));
  ASSERT_TRUE(second.wait());
  EXPECT_EQ(second.outcome.status, follicle::LoadStatus::Cancelled);
}

TEST(SessionLoader, DestructorCancelsAndWaits)
{
  std::atomic<int> finished{ 0 };
  {
    follicle::SessionLoader loader;
    ASSERT_TRUE(loader.start(headWith(kBeard),
      1,
      {},
      [&finished](follicle::LoadOutcome outcome)
      { finished.store(outcome.status == follicle::LoadStatus::Loaded ? 1 : 2); }));
  }
  EXPECT_NE(finished.load(), 0); // the worker ended before the loader went
}

TEST(SessionLoader, SurfaceKeysRoundTrip)
{
  follicle::LoadRequest volume;
  volume.volume = "/data/blobs@2.vti";
  volume.iso = 0.1f;
  follicle::LoadRequest sphere;
  sphere.surface = "sphere";
  follicle::LoadRequest mesh;
  mesh.mesh = "/meshes/head.off";
  EXPECT_EQ(mesh.surfaceKey(), "/meshes/head.off");
  EXPECT_EQ(sphere.surfaceKey(), "surface:sphere");
  for (const follicle::LoadRequest& r : { volume, sphere, mesh })
  {
    const follicle::LoadRequest back = follicle::LoadRequest::fromSurfaceKey(r.surfaceKey());
    EXPECT_EQ(back.mesh, r.mesh);
    EXPECT_EQ(back.volume, r.volume);
    EXPECT_EQ(back.iso, r.iso); // the float itself, not a rounding of it
    EXPECT_EQ(back.surface, r.surface);
    EXPECT_TRUE(back.style.empty());
  }
}

TEST(SessionLoader, AParametricSurfaceTakesTheStylesDimensions)
{
  // A style made for a thin torus: opened on "torus", the session's torus has its dimensions;
  // opened again with a style of other dimensions, the shared surface is not reused.
  const std::filesystem::path dir =
    std::filesystem::temp_directory_path() / "follicle_loader_surface_dimensions";
  std::filesystem::create_directories(dir);
  const auto styleWith = [&dir](const std::string& name, const std::string& surface)
  {
    const std::filesystem::path file = dir / name;
    std::ofstream(file) << R"({"follicle_style": 1, "surface": )" << surface << "}";
    return file.string();
  };
  follicle::LoadRequest request;
  request.surface = "torus";
  request.style =
    styleWith("thin.json", R"({"kind": "torus", "major_radius": 8, "minor_radius": 1})");
  const std::atomic<bool> cancel{ false };
  follicle::LoadOutcome thin = follicle::loadSession(request, 1, cancel);
  ASSERT_EQ(thin.status, follicle::LoadStatus::Loaded) << thin.error;
  ASSERT_NE(thin.surface.parametric, nullptr);
  EXPECT_EQ(thin.surface.parametric->parameters().minorRadius, 1.0f);
  EXPECT_EQ(thin.surface.description, "torus (major_radius 8, minor_radius 1)");

  auto shared = std::make_shared<const follicle::SessionSurface>(thin.surface.share());
  request.sameSurface = shared;
  request.style =
    styleWith("fat.json", R"({"kind": "torus", "major_radius": 4, "minor_radius": 3})");
  const follicle::LoadOutcome fat = follicle::loadSession(request, 1, cancel);
  ASSERT_EQ(fat.status, follicle::LoadStatus::Loaded) << fat.error;
  EXPECT_NE(fat.surface.parametric, shared->parametric);
  EXPECT_EQ(fat.surface.parametric->parameters().majorRadius, 4.0f);
  // The same dimensions again: the surface is shared, not made anew.
  request.style = styleWith("thin_again.json", R"({"kind": "torus", "minor_radius": 1})");
  const follicle::LoadOutcome again = follicle::loadSession(request, 1, cancel);
  ASSERT_EQ(again.status, follicle::LoadStatus::Loaded) << again.error;
  EXPECT_EQ(again.surface.parametric, shared->parametric);
  // A style of another kind leaves the torus its defaults.
  request.sameSurface.reset();
  request.style = styleWith("sphere.json", R"({"kind": "sphere", "radius": 2})");
  const follicle::LoadOutcome other = follicle::loadSession(request, 1, cancel);
  ASSERT_EQ(other.status, follicle::LoadStatus::Loaded) << other.error;
  EXPECT_EQ(other.surface.parametric->parameters().majorRadius, 8.0f);
  EXPECT_EQ(other.surface.parametric->parameters().minorRadius, 3.0f);
  std::filesystem::remove_all(dir);
}
