// Moved to wire/predictor_wire.h; this header forwards to it.
#pragma once
#include "wire/predictor_wire.h"
