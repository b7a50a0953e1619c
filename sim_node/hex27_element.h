// Moved to physics/hex27_element.h; this header forwards to it.
#pragma once
#include "physics/hex27_element.h"
