// Moved to wire/wire.h; this header forwards to it.
#pragma once
#include "wire/wire.h"
