// Moved to physics/broadphase.h; this header forwards to it.
#pragma once
#include "physics/broadphase.h"
