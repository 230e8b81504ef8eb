// follicle-cli: grow hair from texture maps without a window.
#include "Arguments.h"
#include "DistortionCommand.h"
#include "GrowCommand.h"
#include "IsoCommand.h"
#include "StatsCommand.h"

#include "hair/core/Error.h"

#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* const kUsage = R"(usage: follicle-cli COMMAND [options]
commands:
  grow     grow a style on a mesh or parametric surface; write strands, statistics, a render
  distortion  measure a mapping's distortion on a surface, or compare all mappings
  stats    strand statistics (JSON, CSV, plots) of a grown style or a strand file; export
  iso      the isosurface of a scalar volume (.vti, .mha, .vts), written as a mesh
  help     this text, or 'follicle-cli help COMMAND'
)";
} // namespace

int main(int argc, char** argv)
{
  const std::vector<std::string> all(argv + 1, argv + argc);
  if (all.empty() || all[0] == "help" || all[0] == "--help" || all[0] == "-h")
  {
    if (all.size() > 1 && all[1] == "grow")
    {
      std::cout << follicle::cli::growUsage();
    }
    else if (all.size() > 1 && all[1] == "iso")
    {
      std::cout << follicle::cli::isoUsage();
    }
    else if (all.size() > 1 && all[1] == "distortion")
    {
      std::cout << follicle::cli::distortionUsage();
    }
    else if (all.size() > 1 && all[1] == "stats")
    {
      std::cout << follicle::cli::statsUsage();
    }
    else
    {
      std::cout << kUsage;
    }
    return all.empty() ? 2 : 0;
  }
  const std::string& command = all[0];
  const std::vector<std::string> args(all.begin() + 1, all.end());
  try
  {
    if (command == "grow")
    {
      return follicle::cli::runGrow(args);
    }
    if (command == "iso")
    {
      return follicle::cli::runIso(args);
    }
    if (command == "distortion")
    {
      return follicle::cli::runDistortion(args);
    }
    if (command == "stats")
    {
      return follicle::cli::runStats(args);
    }
    std::cerr << "follicle-cli: unknown command '" << command << "'\n" << kUsage;
    return 2;
  }
  catch (const follicle::cli::UsageError& e)
  {
    std::cerr << "follicle-cli " << command << ": " << e.message << "\n"
              << "(see 'follicle-cli help " << command << "')\n";
    return 2;
  }
  catch (const hair::Error& e)
  {
    std::cerr << "follicle-cli: " << e.what() << '\n';
    return 1;
  }
  catch (const std::exception& e)
  {
    std::cerr << "follicle-cli: unexpected error: " << e.what() << '\n';
    return 1;
  }
}
