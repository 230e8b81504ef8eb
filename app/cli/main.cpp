// follicle-cli: grow hair from texture maps without a window.
#include "CommandLine.h"
#include "DistortionCommand.h"
#include "GrowCommand.h"
#include "HugePageHeap.h"
#include "IsoCommand.h"
#include "RenderCommand.h"
#include "StatsCommand.h"

#include "hair/core/Error.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#ifndef FOLLICLE_VERSION
#define FOLLICLE_VERSION "unknown"
#endif

namespace
{
/// The name of the subcommand a command line asks for ("" for none), for error messages.
std::string commandName(const std::vector<follicle::cli::Command>& commands)
{
  for (const follicle::cli::Command& command : commands)
  {
    if (command.app->parsed())
    {
      return command.app->get_name();
    }
  }
  return {};
}

/// A usage error, the way every command reports one: exit status 2.
int reportUsage(const std::string& command, std::string message)
{
  // CLI11's words for an unknown option, in the project's.
  for (const auto& [theirs, ours] :
    { std::pair{ "The following argument was not expected: ", "unknown option or argument " },
      std::pair{ "The following arguments were not expected: ", "unknown options or arguments " } })
  {
    if (message.rfind(theirs, 0) == 0)
    {
      message = ours + message.substr(std::string(theirs).size());
    }
  }
  if (command.empty())
  {
    std::cerr << "follicle-cli: " << message << "\n(see 'follicle-cli --help')\n";
  }
  else
  {
    std::cerr << "follicle-cli " << command << ": " << message << "\n(see 'follicle-cli " << command
              << " --help')\n";
  }
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  // Growing touches ~100 MiB once; on huge pages that costs a few hundred page faults, not
  // 28,000 (a quarter of a second on the bunny). See HugePageHeap.h.
  follicle::cli::reserveHugePageHeap(std::size_t{ 256 } << 20);
  CLI::App cli("follicle-cli: grow hair from texture maps without a window", "follicle-cli");
  cli.set_version_flag("--version", "follicle-cli " FOLLICLE_VERSION);
  cli.require_subcommand(0, 1);
  cli.fallthrough(false);
  std::vector<follicle::cli::Command> commands;
  commands.push_back(follicle::cli::addGrowCommand(cli));
  commands.push_back(follicle::cli::addRenderCommand(cli));
  commands.push_back(follicle::cli::addDistortionCommand(cli));
  commands.push_back(follicle::cli::addStatsCommand(cli));
  commands.push_back(follicle::cli::addIsoCommand(cli));
  // `follicle-cli help [COMMAND]`, as before CLI11: the same text as `COMMAND --help`.
  std::string helpTopic;
  CLI::App* help = cli.add_subcommand("help", "this text, or 'follicle-cli help COMMAND'");
  help->add_option("command", helpTopic, "a command");

  if (argc < 2)
  {
    std::cerr << cli.help();
    return 2;
  }
  try
  {
    cli.parse(argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    std::cout << cli.help();
    return 0;
  }
  catch (const CLI::CallForAllHelp&)
  {
    std::cout << cli.help("", CLI::AppFormatMode::All);
    return 0;
  }
  catch (const CLI::CallForVersion& e)
  {
    std::cout << e.what() << '\n';
    return 0;
  }
  catch (const CLI::ParseError& e)
  {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success))
    {
      return cli.exit(e); // a subcommand's --help
    }
    const std::string first = argv[1];
    if (first.rfind('-', 0) != 0 && cli.get_subcommands().empty() &&
      commandName(commands).empty() && first != "help")
    {
      return reportUsage("", "unknown command '" + first + "'");
    }
    return reportUsage(commandName(commands), e.what());
  }

  if (help->parsed())
  {
    for (const follicle::cli::Command& command : commands)
    {
      if (command.app->get_name() == helpTopic)
      {
        std::cout << command.app->help("follicle-cli");
        return 0;
      }
    }
    if (!helpTopic.empty())
    {
      return reportUsage("", "unknown command '" + helpTopic + "'");
    }
    std::cout << cli.help();
    return 0;
  }
  const std::string command = commandName(commands);
  try
  {
    for (const follicle::cli::Command& c : commands)
    {
      if (c.app->parsed())
      {
        return c.run();
      }
    }
    std::cerr << cli.help();
    return 2;
  }
  catch (const follicle::cli::UsageError& e)
  {
    return reportUsage(command, e.message);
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
