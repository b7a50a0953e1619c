// Moved to physics/scene.h; this header forwards to it.
#pragma once
#include "physics/scene.h"
