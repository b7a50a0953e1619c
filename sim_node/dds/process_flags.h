// Moved to dds/process_flags.h; this header forwards to it.
#pragma once
#include "dds/process_flags.h"
