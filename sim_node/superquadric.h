// Moved to physics/superquadric.h; this header forwards to it.
#pragma once
#include "physics/superquadric.h"
