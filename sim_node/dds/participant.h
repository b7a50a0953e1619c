// Moved to dds/participant.h; this header forwards to it.
#pragma once
#include "dds/participant.h"
