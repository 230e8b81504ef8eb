#include "Arguments.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace follicle::cli
{
Arguments::Arguments(const std::vector<std::string>& args,
  const std::set<std::string>& valueOptions,
  const std::set<std::string>& flags)
{
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    if (flags.count(arg))
    {
      flags_.insert(arg);
    }
    else if (valueOptions.count(arg))
    {
      if (i + 1 >= args.size())
      {
        throw UsageError{ arg + " needs a value" };
      }
      if (!values_.emplace(arg, args[++i]).second)
      {
        throw UsageError{ arg + " is given twice" };
      }
    }
    else
    {
      throw UsageError{ "unknown option '" + arg + "'" };
    }
  }
}

bool Arguments::has(const std::string& name) const
{
  return flags_.count(name) > 0 || values_.count(name) > 0;
}

std::optional<std::string> Arguments::value(const std::string& name) const
{
  const auto it = values_.find(name);
  return it == values_.end() ? std::nullopt : std::optional<std::string>(it->second);
}

std::string Arguments::required(const std::string& name) const
{
  const auto v = value(name);
  if (!v)
  {
    throw UsageError{ name + " is required" };
  }
  return *v;
}

int Arguments::integer(const std::string& name, int fallback, int min, int max) const
{
  const auto v = value(name);
  if (!v)
  {
    return fallback;
  }
  long long parsed = 0;
  const auto [end, error] = std::from_chars(v->data(), v->data() + v->size(), parsed);
  if (error != std::errc() || end != v->data() + v->size() || parsed < min || parsed > max)
  {
    throw UsageError{ name + " expects an integer in [" + std::to_string(min) + ", " +
      std::to_string(max) + "], got '" + *v + "'" };
  }
  return static_cast<int>(parsed);
}

double Arguments::number(const std::string& name, double fallback) const
{
  const auto v = value(name);
  if (!v)
  {
    return fallback;
  }
  char* end = nullptr;
  const double parsed = std::strtod(v->c_str(), &end);
  if (v->empty() || end != v->c_str() + v->size() || !std::isfinite(parsed))
  {
    throw UsageError{ name + " expects a number, got '" + *v + "'" };
  }
  return parsed;
}
} // namespace follicle::cli
