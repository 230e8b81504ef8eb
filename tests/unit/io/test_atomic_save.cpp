// Saves survive a kill mid-write: a child process is stopped inside a save and killed with
// SIGKILL, and the previous file (or style) must be intact, never replaced by part of the new.
#include "hair/core/Error.h"
#include "hair/io/AtomicFile.h"
#include "hair/io/ImageIO.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include "TemporaryFolder.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace
{
namespace fs = std::filesystem;

/// The write end of the pipe the child tells the parent on, for the observer (a plain function).
int gNotifyFd = -1;

/// Stops the writer after its first chunk: tells the parent where it is, then waits to be killed.
void stopMidWrite(const fs::path&, std::size_t written, std::size_t total)
{
  if (written < total)
  {
    const char byte = 'w';
    (void)::write(gNotifyFd, &byte, 1);
    for (;;)
    {
      ::pause();
    }
  }
}

std::string readAll(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(in.tellg(), 0)), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

class AtomicSave : public ::testing::Test
{
protected:
  /// Runs @p save in a child that stops inside its first large write, then kills the child
  /// with SIGKILL. Returns once the child is dead.
  template<typename Save>
  void killMidWrite(Save save)
  {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      ::close(fds[0]);
      gNotifyFd = fds[1];
      hair::setAtomicWriteObserver(&stopMidWrite);
      try
      {
        save();
      }
      catch (...)
      {
        ::_exit(3);
      }
      ::_exit(2); // the save finished: the observer never stopped it
    }
    ::close(fds[1]);
    char byte = 0;
    const ssize_t n = ::read(fds[0], &byte, 1);
    ::close(fds[0]);
    if (n != 1)
    {
      int status = 0;
      ::waitpid(child, &status, 0);
      FAIL() << "the child never stopped mid-write (exit status " << WEXITSTATUS(status) << ")";
    }
    partialFiles_ = temporaries();
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  }

  std::vector<fs::path> temporaries() const
  {
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(dir_))
    {
      if (entry.path().filename().string().find(".tmp") != std::string::npos)
      {
        found.push_back(entry.path());
      }
    }
    return found;
  }

  follicle::test::TemporaryFolder folder_{ "atomic" };
  const fs::path dir_ = folder_.path();
  std::vector<fs::path> partialFiles_; ///< temporaries that existed while the child was stopped
};
} // namespace

TEST_F(AtomicSave, KilledMidWriteLeavesThePreviousFileIntact)
{
  const fs::path target = dir_ / "session.json";
  const std::string previous = "{ \"previous\": true }\n";
  hair::writeFileAtomically(target, previous);
  const std::string next(8u << 20, 'n'); // 8 MiB: eight writes of 1 MiB

  killMidWrite([&] { hair::writeFileAtomically(target, next); });

  EXPECT_EQ(readAll(target), previous);
  // The child really was mid-write: a partial temporary of 1 MiB existed beside the target.
  ASSERT_EQ(partialFiles_.size(), 1u);
  EXPECT_EQ(fs::file_size(partialFiles_[0]), 1u << 20);
  // A later save still works and replaces the file whole.
  hair::writeFileAtomically(target, next);
  EXPECT_EQ(readAll(target), next);
}

TEST_F(AtomicSave, KilledAtAnyMomentTheFileIsOneWholeVersion)
{
  // No hook: a child rewrites the file over and over (each version 2 MiB of one letter) and is
  // killed after a varying delay; the file must always be one complete version.
  const fs::path target = dir_ / "map.bin";
  const std::size_t size = 2u << 20;
  hair::writeFileAtomically(target, std::string(size, 'a'));
  for (int round = 0; round < 12; ++round)
  {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0)
    {
      for (int v = 0;; ++v)
      {
        hair::writeFileAtomically(target, std::string(size, static_cast<char>('b' + v % 20)));
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(3 + 7 * round));
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    const std::string contents = readAll(target);
    ASSERT_EQ(contents.size(), size) << "round " << round;
    EXPECT_EQ(contents.find_first_not_of(contents[0]), std::string::npos) << "round " << round;
  }
}

TEST_F(AtomicSave, StyleKilledMidSaveLoadsAsItWasWithItsMaps)
{
  const fs::path file = dir_ / "style.json";
  hair::Style before = hair::makeEmptyStyle(32);
  before.name = "before";
  before.growth.maxDensity = 3.0f;
  before.placement.image.at(4, 5, 0) = 1.0f;
  hair::saveStyle(before, file);
  const std::string placementBytes = readAll(dir_ / "placement.png");
  const std::string jsonBytes = readAll(file);

  hair::Style after = before;
  after.name = "after";
  after.growth.maxDensity = 7.0f;
  after.placement.image = hair::Image(64, 64, 3, 1.0f);
  // 20 000 single strands make a JSON of a few MiB, so the stop comes inside its write, after
  // every map is written.
  after.singleStrands.assign(20000, hair::SingleStrand{});
  killMidWrite([&] { hair::saveStyle(after, file); });

  EXPECT_EQ(readAll(file), jsonBytes);
  EXPECT_EQ(readAll(dir_ / "placement.png"), placementBytes)
    << "a map was replaced before the style was complete";
  const hair::Style loaded = hair::loadStyle(file);
  EXPECT_EQ(loaded.name, "before");
  EXPECT_EQ(loaded.growth.maxDensity, 3.0f);
  EXPECT_TRUE(loaded.placement.image.pixels() == before.placement.image.pixels());
  EXPECT_TRUE(loaded.singleStrands.empty());
}

TEST_F(AtomicSave, FailedStyleSaveChangesNothing)
{
  const fs::path file = dir_ / "style.json";
  hair::Style before = hair::makeEmptyStyle(16);
  hair::saveStyle(before, file);
  const std::string placementBytes = readAll(dir_ / "placement.png");
  const std::string jsonBytes = readAll(file);
  // The comb (written after the placement and colour maps) cannot be stored: a float map in a PNG.
  hair::Style after = before;
  after.placement.image = hair::Image(16, 16, 3, 1.0f);
  after.comb.image.setEncoding(hair::PixelEncoding::Float);
  EXPECT_THROW(hair::saveStyle(after, file), hair::Error);
  EXPECT_EQ(readAll(dir_ / "placement.png"), placementBytes);
  EXPECT_EQ(readAll(file), jsonBytes);
  EXPECT_TRUE(temporaries().empty()) << temporaries()[0];
}

TEST_F(AtomicSave, WriteErrorsNameTheFileAndLeaveNothingBehind)
{
  const fs::path target = dir_ / "missing_folder" / "out.json";
  try
  {
    hair::writeFileAtomically(target, "x");
    FAIL() << "writing into a missing folder succeeded";
  }
  catch (const hair::Error& e)
  {
    EXPECT_EQ(std::string(e.what()).rfind(target.string() + ": cannot create", 0), 0u) << e.what();
  }
  EXPECT_FALSE(fs::exists(target));
}
