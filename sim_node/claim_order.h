#pragma once
// The claim order lives in ownership/ (the node's ownership protocol); this header forwards.
#include "ownership/claim_order.h"
