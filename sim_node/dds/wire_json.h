// Moved to wire/wire_json.h; this header forwards to it.
#pragma once
#include "wire/wire_json.h"
