// Moved to dds/fault_injection.h; this header forwards to it.
#pragma once
#include "dds/fault_injection.h"
