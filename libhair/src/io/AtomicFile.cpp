#include "hair/io/AtomicFile.h"

#include "hair/core/Error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <random>
#include <string>
#include <system_error>

namespace hair
{
namespace
{
/// Bytes handed to one write(2): the observer sees the file grow in steps of this.
constexpr std::size_t kWriteChunk = std::size_t{ 1 } << 20;

std::atomic<AtomicWriteObserver> writeObserver{ nullptr };

/// A per-process random prefix plus a counter: unique across threads and concurrent processes.
std::string uniqueToken()
{
  static const unsigned long long processToken = []
  {
    std::random_device device;
    return (static_cast<unsigned long long>(device()) << 32) ^ device();
  }();
  static std::atomic<unsigned long long> counter{ 0 };
  const unsigned long long n = counter.fetch_add(1);
  return std::to_string(processToken % 1000000007ULL) + "_" + std::to_string(n);
}

std::string errnoText(int error)
{
  return std::strerror(error);
}

/// Closes a descriptor on every path out of a scope.
class Descriptor
{
public:
  explicit Descriptor(int fd)
    : fd_(fd)
  {
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor()
  {
    if (fd_ >= 0)
    {
      ::close(fd_);
    }
  }
  int get() const { return fd_; }
  /// Closes now, reporting close(2)'s error (NFS and quotas report write errors there).
  int close()
  {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }

private:
  int fd_;
};

/// Flushes a folder's entries (the rename) to disk. File systems that cannot sync a folder
/// (EINVAL) keep it as durable as they can; nothing more can be done there.
void syncFolder(const std::filesystem::path& folder, const std::filesystem::path& target)
{
  const std::filesystem::path path = folder.empty() ? std::filesystem::path(".") : folder;
  const Descriptor fd(::open(path.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (fd.get() < 0)
  {
    return; // the rename happened; only its durability across a power cut is unconfirmed
  }
  if (::fsync(fd.get()) != 0 && errno != EINVAL && errno != EROFS)
  {
    throw Error(target.string() + ": cannot flush the folder to disk: " + errnoText(errno));
  }
}

void removeQuietly(const std::filesystem::path& path)
{
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}
} // namespace

void setAtomicWriteObserver(AtomicWriteObserver observer)
{
  writeObserver.store(observer);
}

std::filesystem::path temporarySiblingPath(const std::filesystem::path& target)
{
  const std::filesystem::path folder = target.parent_path();
  const std::string stem = target.stem().string();
  const std::string extension = target.extension().string();
  for (;;)
  {
    std::filesystem::path candidate = folder / (stem + ".tmp" + uniqueToken() + extension);
    std::error_code ec;
    if (!std::filesystem::exists(candidate, ec))
    {
      return candidate;
    }
  }
}

void replaceWithTemporary(const std::filesystem::path& temporary,
  const std::filesystem::path& target)
{
  // The data must be on disk before the name points at it, or a power cut after the rename
  // can leave the new name on an empty file (ext4 delayed allocation, XFS).
  {
    Descriptor fd(::open(temporary.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0 || ::fsync(fd.get()) != 0)
    {
      const std::string problem = errnoText(errno);
      fd.close();
      removeQuietly(temporary);
      throw Error(target.string() + ": cannot flush " + temporary.filename().string() +
        " to disk: " + problem);
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec)
  {
    removeQuietly(temporary);
    throw Error(target.string() + ": cannot replace the file: " + ec.message());
  }
  syncFolder(target.parent_path(), target);
}

void writeTemporaryFile(const std::filesystem::path& temporary,
  std::string_view contents,
  const std::filesystem::path& target)
{
  Descriptor fd(::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_TRUNC | O_CLOEXEC, 0666));
  if (fd.get() < 0)
  {
    throw Error(target.string() + ": cannot create " + temporary.filename().string() + ": " +
      errnoText(errno));
  }
  const auto fail = [&](const std::string& problem)
  {
    fd.close();
    removeQuietly(temporary);
    throw Error(target.string() + ": " + problem);
  };
  std::size_t written = 0;
  const AtomicWriteObserver observer = writeObserver.load();
  while (written < contents.size())
  {
    const std::size_t chunk = std::min(kWriteChunk, contents.size() - written);
    const ssize_t n = ::write(fd.get(), contents.data() + written, chunk);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      fail("write failed: " + errnoText(errno));
    }
    written += static_cast<std::size_t>(n);
    if (observer != nullptr)
    {
      observer(temporary, written, contents.size());
    }
  }
  // fsync before any rename (see replaceWithTemporary); its failure (disk full on delayed
  // allocation, EIO) must not be lost.
  if (::fsync(fd.get()) != 0)
  {
    fail("cannot flush to disk (disk full?): " + errnoText(errno));
  }
  if (fd.close() != 0)
  {
    const std::string problem = errnoText(errno);
    removeQuietly(temporary);
    throw Error(target.string() + ": write failed (disk full?): " + problem);
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents)
{
  const std::filesystem::path temporary = temporarySiblingPath(path);
  writeTemporaryFile(temporary, contents, path);
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec)
  {
    removeQuietly(temporary);
    throw Error(path.string() + ": cannot replace the file: " + ec.message());
  }
  syncFolder(path.parent_path(), path);
}
} // namespace hair
