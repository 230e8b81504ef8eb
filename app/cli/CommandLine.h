#pragma once
/**
 * @file CommandLine.h
 * @brief What the follicle-cli commands share: registration with the CLI11 parser, usage
 * errors, and the option parsers several commands take.
 */
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace CLI
{
class App;
class Option;
} // namespace CLI

namespace follicle::cli
{
/// A wrong command line found after parsing (options that only fail together): main prints it
/// like CLI11's own errors, with the command's name, and exits with status 2.
struct UsageError
{
  std::string message;
};

/**
 * @brief A subcommand registered with the parser. Its options write into state that run()
 * owns; main calls run() of the one subcommand parsed and returns its exit status.
 */
struct Command
{
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// The value of an option the command cannot do without, or a UsageError naming it. Checked
/// after parsing rather than with CLI11's required(), so that an unknown option is what a
/// command line with both faults reports.
template<typename T>
const T& requiredOption(const std::optional<T>& value, const std::string& name)
{
  if (!value)
  {
    throw UsageError{ name + " is required" };
  }
  return *value;
}

/// An image size "WxH", each side in [16, 8192].
struct ImageSize
{
  int width = 800;
  int height = 800;
};

/// Parses @p text as "WxH"; nothing when it is not one or a side is out of range.
std::optional<ImageSize> parseImageSize(const std::string& text);

/// `--size WxH` (validated at parse time) writing into @p size.
CLI::Option* addSizeOption(CLI::App& app, ImageSize& size, const std::string& description);

/// `--threads N`: 0 = all cores (the default). The result never depends on it.
CLI::Option* addThreadsOption(CLI::App& app, int& threads);

/// `--seed N`, overriding the style's seed.
CLI::Option* addSeedOption(CLI::App& app, std::optional<std::uint64_t>& seed);

/**
 * @p pattern with its one printf number (`%d`, `%4d`, `%04d`) replaced by @p frame. Throws a
 * UsageError naming @p option when it has none, or anything else after a `%`.
 */
std::string numberedPath(const std::string& pattern, int frame, const std::string& option);

/// `--view front|back|left|right|top`.
CLI::Option* addViewOption(CLI::App& app, std::string& view);
} // namespace follicle::cli
