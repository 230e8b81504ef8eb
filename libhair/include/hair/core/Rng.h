#pragma once
/**
 * @file Rng.h
 * @brief A counter-based random number generator: values depend on a key, never on call order.
 *
 * Every random choice in growth is keyed by (seed, texel[, face], pore index), which is what
 * makes a partial regrow equal a full one and results independent of thread count.
 */
#include <cstdint>

namespace hair
{
/// SplitMix64's finaliser: a bijective 64-bit mix with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// Combines keys into one stream key; order matters, so (a, b) and (b, a) differ.
constexpr std::uint64_t hashKey(std::uint64_t a, std::uint64_t b)
{
  return mix64(a ^ (mix64(b) + 0x632be59bd9b4e019ull + (a << 6) + (a >> 2)));
}

/**
 * @class KeyedRandom
 * @brief The stream of uniform numbers for one key: the n-th value is mix64(key + n·φ).
 */
class KeyedRandom
{
public:
  constexpr explicit KeyedRandom(std::uint64_t key, std::uint64_t counter = 0)
    : key_(key)
    , counter_(counter)
  {
  }

  constexpr std::uint64_t nextBits() { return mix64(key_ + (counter_++) * 0x9e3779b97f4a7c15ull); }
  /// Uniform in [0, 1) with 24 bits, exactly representable as float.
  constexpr float uniform() { return static_cast<float>(nextBits() >> 40) * 0x1.0p-24f; }
  /// Uniform in [-1, 1).
  constexpr float symmetric() { return 2.0f * uniform() - 1.0f; }

private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};
} // namespace hair
