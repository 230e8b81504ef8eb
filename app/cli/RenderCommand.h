#pragma once
/**
 * @file RenderCommand.h
 * @brief `follicle-cli render`: a surface and a style in, an image out — with VTK's lines or
 * path traced (`--renderer path`).
 */
#include "CommandLine.h"

namespace follicle::cli
{
/// Registers `render` with @p cli.
Command addRenderCommand(CLI::App& cli);
} // namespace follicle::cli
