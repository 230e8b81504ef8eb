#include "CommandLine.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <regex>

namespace follicle::cli
{
std::optional<ImageSize> parseImageSize(const std::string& text)
{
  const auto x = text.find('x');
  if (x == std::string::npos)
  {
    return std::nullopt;
  }
  ImageSize size;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [widthEnd, widthError] = std::from_chars(begin, begin + x, size.width);
  const auto [heightEnd, heightError] = std::from_chars(begin + x + 1, end, size.height);
  if (widthError != std::errc() || heightError != std::errc() || widthEnd != begin + x ||
    heightEnd != end)
  {
    return std::nullopt;
  }
  const auto inRange = [](int side) { return side >= 16 && side <= 8192; };
  if (!inRange(size.width) || !inRange(size.height))
  {
    return std::nullopt;
  }
  return size;
}

CLI::Option* addSizeOption(CLI::App& app, ImageSize& size, const std::string& description)
{
  return app
    .add_option_function<std::string>(
      "--size",
      [&size](const std::string& text) { size = *parseImageSize(text); },
      description + " (default 800x800)")
    ->type_name("WxH")
    ->check(CLI::Validator(
      [](const std::string& text)
      {
        return parseImageSize(text)
          ? std::string()
          : "expects WxH with each side in [16, 8192], got '" + text + "'";
      },
      ""));
}

CLI::Option* addThreadsOption(CLI::App& app, int& threads)
{
  return app.add_option("--threads", threads, "threads (0 = all cores, the default)")
    ->check(CLI::Range(0, 1024));
}

CLI::Option* addSeedOption(CLI::App& app, std::optional<std::uint64_t>& seed)
{
  return app.add_option("--seed", seed, "random seed (overrides the style's)")
    ->check(CLI::Range(std::uint64_t{ 0 }, std::uint64_t{ 2147483647 }));
}

CLI::Option* addViewOption(CLI::App& app, std::string& view)
{
  return app
    .add_option("--view",
      view,
      "camera view: front, back, left, right, top or oblique (35° above the front); default "
      "front, oblique for --surface torus and cylinder")
    ->check(CLI::IsMember({ "front", "back", "left", "right", "top", "oblique" }));
}

std::string numberedPath(const std::string& pattern, int frame, const std::string& option)
{
  static const std::regex number("%(0?[0-9]*)d");
  std::smatch match;
  if (!std::regex_search(pattern, match, number))
  {
    throw UsageError{ option + " " + pattern +
      ": needs a frame number with --frames, such as strands_%04d.vtp" };
  }
  const std::string rest = match.suffix().str();
  if (match.prefix().str().find('%') != std::string::npos || rest.find('%') != std::string::npos)
  {
    throw UsageError{ option + " " + pattern + ": one frame number (%d or %04d) and no other %" };
  }
  const std::string width = match[1].str();
  std::string digits = std::to_string(frame);
  const std::size_t minimum = width.empty() ? 0 : static_cast<std::size_t>(std::stoi(width));
  if (digits.size() < minimum)
  {
    digits.insert(0, minimum - digits.size(), width.front() == '0' ? '0' : ' ');
  }
  return match.prefix().str() + digits + rest;
}
} // namespace follicle::cli
