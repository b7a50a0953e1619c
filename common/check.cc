#include "common/check.h"

#include <cstdio>
#include <cstdlib>

namespace dsim::internal {
void AbortOnFailedDemand(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "dsim internal error: DSIM_DEMAND(%s) failed at %s:%d\n", condition, file,
               line);
  std::abort();
}
}  // namespace dsim::internal
