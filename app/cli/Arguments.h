#pragma once
/**
 * @file Arguments.h
 * @brief `--name value` and `--flag` command-line options, checked against what a command takes.
 */
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace follicle::cli
{
/// A wrong command line: main prints it with the usage and exits with status 2.
struct UsageError
{
  std::string message;
};

/**
 * @class Arguments
 * @brief Options parsed from argv; an unknown option, a missing value or a repeated option is
 * a UsageError naming it.
 */
class Arguments
{
public:
  Arguments(const std::vector<std::string>& args,
    const std::set<std::string>& valueOptions,
    const std::set<std::string>& flags);

  bool has(const std::string& name) const;
  std::optional<std::string> value(const std::string& name) const;
  std::string required(const std::string& name) const;
  int integer(const std::string& name, int fallback, int min, int max) const;
  double number(const std::string& name, double fallback) const;

private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};
} // namespace follicle::cli
