#pragma once
/**
 * @file GrowCommand.h
 * @brief `follicle-cli grow`: a surface and a style in; strands, statistics and a render out.
 */
#include "CommandLine.h"

namespace follicle::cli
{
/// Registers `grow` with @p cli.
Command addGrowCommand(CLI::App& cli);
} // namespace follicle::cli
