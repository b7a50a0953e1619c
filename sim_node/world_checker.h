#pragma once
// The world checker lives in ownership/ (beside the claim order it shares with the nodes);
// this header forwards.
#include "ownership/world_checker.h"
