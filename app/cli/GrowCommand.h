#pragma once
/**
 * @file GrowCommand.h
 * @brief `follicle-cli grow`: a surface and a style in; strands, statistics and a render out.
 */
#include <string>
#include <vector>

namespace follicle::cli
{
/// Usage text of the grow command.
std::string growUsage();

/// Runs `grow` with the arguments after the command name; returns the exit status.
int runGrow(const std::vector<std::string>& args);
} // namespace follicle::cli
