#pragma once
/**
 * @file DistortionCommand.h
 * @brief `follicle-cli distortion`: how much a mapping distorts a surface, per face and in
 * summary; and a comparison of every mapping on several surfaces.
 */
#include "CommandLine.h"

namespace follicle::cli
{
/// Registers `distortion` with @p cli.
Command addDistortionCommand(CLI::App& cli);
} // namespace follicle::cli
