// Moved to physics/modal_integrator.h; this header forwards to it.
#pragma once
#include "physics/modal_integrator.h"
