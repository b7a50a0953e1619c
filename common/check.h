#pragma once
// Two kinds of check, as in Drake:
//  - DSIM_THROW_UNLESS(cond, message): bad input from a user or the network; throws
//    std::invalid_argument with a message that says how to fix it.
//  - DSIM_DEMAND(cond): an invariant of our own code; on failure prints where and aborts.
#include <stdexcept>
#include <string>

namespace dsim::internal {
[[noreturn]] void AbortOnFailedDemand(const char* condition, const char* file, int line);
}  // namespace dsim::internal

#define DSIM_THROW_UNLESS(cond, message)                            \
  do {                                                              \
    if (!(cond)) throw std::invalid_argument(std::string(message)); \
  } while (0)

#define DSIM_DEMAND(cond)                                                          \
  do {                                                                             \
    if (!(cond)) ::dsim::internal::AbortOnFailedDemand(#cond, __FILE__, __LINE__); \
  } while (0)
