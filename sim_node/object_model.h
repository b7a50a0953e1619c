// Moved to physics/object_model.h; this header forwards to it.
#pragma once
#include "physics/object_model.h"
