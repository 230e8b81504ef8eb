#pragma once
/**
 * @file DistortionCommand.h
 * @brief `follicle-cli distortion`: how much a mapping distorts a surface, per face and in
 * summary; and a comparison of every mapping on several surfaces.
 */
#include <string>
#include <vector>

namespace follicle::cli
{
/// Usage text of the distortion command.
std::string distortionUsage();

/// Runs `distortion` with the arguments after the command name; returns the exit status.
int runDistortion(const std::vector<std::string>& args);
} // namespace follicle::cli
