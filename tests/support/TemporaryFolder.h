#pragma once
/**
 * @file TemporaryFolder.h
 * @brief A fresh, empty folder under the system's temporary directory, removed with everything
 * in it when the object goes: the tests' one way to get a scratch folder.
 */
#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace follicle::test
{
class TemporaryFolder
{
public:
  /// A folder named follicle_<purpose>_<process>_<time>_<counter>: unique across the tests
  /// ctest runs side by side and across the folders one test makes.
  explicit TemporaryFolder(const std::string& purpose)
  {
    static std::atomic<int> counter{ 0 };
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = std::filesystem::temp_directory_path() /
      ("follicle_" + purpose + "_" + std::to_string(::getpid()) + "_" + std::to_string(stamp) +
        "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryFolder()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  TemporaryFolder(TemporaryFolder&&) = delete;
  TemporaryFolder& operator=(TemporaryFolder&&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// @p name inside the folder.
  std::filesystem::path operator/(const std::filesystem::path& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};
} // namespace follicle::test
