#pragma once
/**
 * @file Error.h
 * @brief The one exception type libhair throws.
 */
#include <stdexcept>
#include <string>

namespace hair
{
/**
 * @class Error
 * @brief A failure the user can act on: the message names the file or value and the problem.
 *
 * Every libhair function that rejects input throws this and leaves its outputs untouched.
 */
class Error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
} // namespace hair
