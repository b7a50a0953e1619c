#pragma once
// The recording store moved to the dsim::record library (record/record_store.h).
#include "record/record_store.h"
