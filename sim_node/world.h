// Moved to physics/world.h; this header forwards to it.
#pragma once
#include "physics/world.h"
