#pragma once
/**
 * @file IsoCommand.h
 * @brief `follicle-cli iso`: the isosurface of a scalar volume, written as a mesh.
 */
#include <string>
#include <vector>

namespace follicle::cli
{
/// Usage text of the iso command.
std::string isoUsage();

/// Runs `iso` with the arguments after the command name; returns the exit status.
int runIso(const std::vector<std::string>& args);
} // namespace follicle::cli
