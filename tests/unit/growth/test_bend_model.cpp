// The continuous bend model (growth.bend_model "continuous"): the beam equation integrated along
// the strand. At small load it gives the linear cantilever's tip deflection wL⁴/(8EI); the
// paper's discrete model converges to it as segments increase; it hardly depends on the segment
// count itself; and the style carries the choice.
#include "hair/core/Error.h"
#include "hair/growth/Cantilever.h"
#include "hair/io/StyleIO.h"
#include "hair/style/Style.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
/// The tip of one horizontal strand of length 1 under gravity -Y with w/EI = @p load.
glm::vec3 tip(int segments, bool continuous, float load)
{
  hair::StrandSeed seed;
  seed.direction = { 1.0f, 0.0f, 0.0f };
  seed.length = 1.0f;
  hair::CantileverParameters p;
  p.segments = segments;
  p.stiffness = 1.0f;
  p.gravity = load;
  p.continuous = continuous;
  std::vector<glm::vec3> nodes(static_cast<std::size_t>(segments) + 1);
  hair::growCantileverStrands({ &seed, 1 }, p, nodes.data());
  return nodes.back();
}

TEST(BendModel, ContinuousSmallLoadGivesTheBeamLawsTipDeflection)
{
  // δ = w L⁴ / (8 EI): at w/EI = 0.08 a hundredth of the length.
  const float load = 0.08f;
  const float drop = -tip(15, true, load).y;
  EXPECT_NEAR(drop, load / 8.0f, 0.01f * load / 8.0f);
  // Twice as stiff, half the deflection (the same law).
  EXPECT_NEAR(-tip(15, true, 0.5f * load).y, 0.5f * drop, 0.01f * drop);
}

TEST(BendModel, DiscreteModelConvergesToTheContinuousOne)
{
  // A heavy strand, bent well past 45 degrees: the models differ at few segments, less and less
  // as segments increase.
  const float load = 6.0f;
  const glm::vec3 limit = tip(256, true, load);
  ASSERT_GT(-limit.y, 0.5f); // really bent
  double previous = 1e9;
  std::vector<double> errors;
  for (const int n : { 4, 8, 16, 32, 64, 128 })
  {
    const double error = glm::length(tip(n, false, load) - limit);
    EXPECT_LT(error, previous) << n << " segments";
    errors.push_back(error);
    previous = error;
  }
  EXPECT_GT(errors.front(), 0.01); // the test can tell them apart
  EXPECT_LT(errors.back(), errors.front() / 16.0);
  EXPECT_LT(errors.back(), 0.005);
  // The continuous model itself barely depends on the segments it is sampled at.
  EXPECT_LT(glm::length(tip(8, true, load) - limit), 1e-3f);
}

TEST(BendModel, StyleCarriesTheModelAndRefusesAnUnknownOne)
{
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("follicle_bend_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  hair::Style style;
  style.placement.image = hair::Image(4, 4, 3, 0.5f);
  style.colour.image = hair::Image(4, 4, 3, 0.5f);
  style.comb.image = hair::Image(4, 4, 3, 0.5f);
  style.growth.bendModel = hair::BendModel::Continuous;
  const std::filesystem::path path = folder / "style.json";
  hair::saveStyle(style, path.string());
  EXPECT_EQ(hair::loadStyle(path.string()).growth.bendModel, hair::BendModel::Continuous);

  std::ostringstream read;
  read << std::ifstream(path).rdbuf();
  std::string text = read.str();
  const std::size_t at = text.find("\"continuous\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "\"springy\"");
  std::ofstream(path) << text;
  try
  {
    hair::loadStyle(path.string());
    FAIL() << "an unknown bend model was accepted";
  }
  catch (const hair::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("growth.bend_model"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(folder);
}
} // namespace
