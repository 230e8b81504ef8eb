#pragma once
/**
 * @file IsoCommand.h
 * @brief `follicle-cli iso`: the isosurface of a scalar volume, written as a mesh.
 */
#include "CommandLine.h"

namespace follicle::cli
{
/// Registers `iso` with @p cli.
Command addIsoCommand(CLI::App& cli);
} // namespace follicle::cli
