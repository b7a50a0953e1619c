// Moved to physics/state_io.h; this header forwards to it.
#pragma once
#include "physics/state_io.h"
