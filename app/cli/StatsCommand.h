#pragma once
/**
 * @file StatsCommand.h
 * @brief `follicle-cli stats`: strand statistics of a grown style or of a strand file, as
 * JSON, CSV and histogram plots; and strand export (.vtp, cyHair .hair, OBJ, USD .usda).
 */
#include <string>
#include <vector>

namespace follicle::cli
{
/// Usage text of the stats command.
std::string statsUsage();

/// Runs `stats` with the arguments after the command name; returns the exit status.
int runStats(const std::vector<std::string>& args);
} // namespace follicle::cli
