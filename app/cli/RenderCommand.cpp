#include "RenderCommand.h"

#include "GrowCommand.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace follicle::cli
{
Command addRenderCommand(CLI::App& cli)
{
  auto a = std::make_shared<GrowArguments>();
  CLI::App* app = cli.add_subcommand("render",
    "grow a style and render it: VTK's lines (flat, Kajiya-Kay, Marschner) or path traced");
  app->footer(
    "usage: follicle-cli render (--mesh FILE | --surface NAME | --volume FILE --iso VALUE) "
    "--style STYLE.json --out IMAGE.png [--renderer vtk|path] [--spp N] [OPTIONS]\n"
    "The path tracer (--renderer path) needs no display; it shades strands with the style's "
    "fibre (appearance: melanin or the colour map, roughnesses, cuticle tilt) under a key light "
    "and an environment, and gives the same image for the same --sampler-seed on any --threads.");
  addGrowInputOptions(*app, *a);
  app->add_option("--out", a->render, "the image (.png); required");
  addRenderOptions(*app, a->renderArguments);
  app->add_flag("--quiet", a->quiet, "no progress on stderr");
  return { app,
    [a]
    {
      requiredOption(a->render, "--out");
      return runGrow(*a);
    } };
}
} // namespace follicle::cli
