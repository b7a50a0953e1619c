// Moved to physics/modal_basis.h; this header forwards to it.
#pragma once
#include "physics/modal_basis.h"
