#pragma once
/**
 * @file ProlateShell.h
 * @brief The tests' curvilinear volume: a thick ellipsoidal shell (a left ventricle) of curved
 * hexahedra in prolate spheroidal coordinates (λ, μ, θ), focal distance 1:
 * x = sinh λ sin μ cos θ, y = sinh λ sin μ sin θ, z = cosh λ cos μ.
 *
 * λ runs through the wall, μ from a small hole at the apex to the open base, θ around. One
 * definition for the isosurface unit tests, the VTK tests, the test volumes of the CLI tests and
 * the isosurface benchmark, so that they all extract from the same shell.
 */
#include "hair/iso/ScalarField.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>

namespace follicle::test
{
constexpr double kShellLambdaMin = 0.6;                 ///< inner wall
constexpr double kShellLambdaMax = 1.0;                 ///< outer wall
constexpr double kShellMuMin = 0.25;                    ///< the apex hole
constexpr double kShellMuMax = 0.65 * std::numbers::pi; ///< the open base

/// A node of the shell: its spheroidal coordinates and its position.
struct ShellNode
{
  double lambda;
  double mu;
  double theta;
  glm::dvec3 position;
};

/// Node (i, j, k) of a shell of @p nl × @p nm × @p nt cells (through, along, around);
/// k = nt is the θ = 2π seam.
inline ShellNode prolateShellNode(int i, int j, int k, int nl, int nm, int nt)
{
  ShellNode n{};
  n.lambda = kShellLambdaMin + (kShellLambdaMax - kShellLambdaMin) * i / nl;
  n.mu = kShellMuMin + (kShellMuMax - kShellMuMin) * j / nm;
  n.theta = 2.0 * std::numbers::pi * k / nt;
  n.position = glm::dvec3(std::sinh(n.lambda) * std::sin(n.mu) * std::cos(n.theta),
    std::sinh(n.lambda) * std::sin(n.mu) * std::sin(n.theta),
    std::cosh(n.lambda) * std::cos(n.mu));
  return n;
}

/**
 * The shell as a hair::HexMesh, periodic in θ (the seam shares its nodes, as a finite-element
 * mesh would). Output: (nl + 1)(nm + 1)·nt nodes, i fastest, with values field(node);
 * nl·nm·nt elements.
 */
inline hair::HexMesh prolateShellHexMesh(int nl,
  int nm,
  int nt,
  const std::function<double(const ShellNode&)>& field)
{
  hair::HexMesh mesh;
  const auto id = [&](int i, int j, int k)
  { return static_cast<std::uint32_t>(i + (nl + 1) * (j + (nm + 1) * (k % nt))); };
  for (int k = 0; k < nt; ++k)
  {
    for (int j = 0; j <= nm; ++j)
    {
      for (int i = 0; i <= nl; ++i)
      {
        const ShellNode node = prolateShellNode(i, j, k, nl, nm, nt);
        mesh.nodes.push_back(node.position);
        mesh.values.push_back(static_cast<float>(field(node)));
      }
    }
  }
  for (int k = 0; k < nt; ++k)
  {
    for (int j = 0; j < nm; ++j)
    {
      for (int i = 0; i < nl; ++i)
      {
        mesh.elements.push_back({ id(i, j, k),
          id(i + 1, j, k),
          id(i + 1, j + 1, k),
          id(i, j + 1, k),
          id(i, j, k + 1),
          id(i + 1, j, k + 1),
          id(i + 1, j + 1, k + 1),
          id(i, j + 1, k + 1) });
      }
    }
  }
  return mesh;
}

/// A smooth strain-like bump in the wall, across the θ = 0 seam; its 0.5 level is a closed
/// surface inside the shell.
inline double wallBump(const glm::dvec3& p)
{
  const glm::dvec3 c(0.81, 0.0, 0.55);
  return std::exp(-glm::dot(p - c, p - c) / 0.04);
}
} // namespace follicle::test
