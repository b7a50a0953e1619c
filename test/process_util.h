// Moved to test/support/process_util.h; this header forwards to it.
#pragma once
#include "test/support/process_util.h"
