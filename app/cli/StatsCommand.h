#pragma once
/**
 * @file StatsCommand.h
 * @brief `follicle-cli stats`: strand statistics of a grown style or of a strand file, as
 * JSON, CSV and histogram plots; and strand export (.vtp, cyHair .hair, OBJ, USD .usda).
 */
#include "CommandLine.h"

namespace follicle::cli
{
/// Registers `stats` with @p cli.
Command addStatsCommand(CLI::App& cli);
} // namespace follicle::cli
