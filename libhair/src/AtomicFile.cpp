#include "hair/AtomicFile.h"

#include "hair/Error.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

namespace hair
{
namespace
{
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
} // namespace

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
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec)
  {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw Error(target.string() + ": cannot replace the file: " + ec.message());
  }
}

void writeFileAtomically(const std::filesystem::path& path, std::string_view contents)
{
  const std::filesystem::path temporary = temporarySiblingPath(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
    {
      throw Error(path.string() + ": cannot create " + temporary.filename().string() + ": " +
        std::strerror(errno));
    }
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    // close() flushes; its failure (disk full, quota) must not be lost in the destructor.
    out.close();
    if (!out)
    {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw Error(path.string() + ": write failed (disk full?)");
    }
  }
  replaceWithTemporary(temporary, path);
}
} // namespace hair
