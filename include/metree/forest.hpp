#pragma once
// The mixed element forest (Section 4.1) and its 1-irregular balance (Algorithm 2, Section 4.4.1).
#include "metree/forest/balance.hpp"
#include "metree/forest/forest.hpp"
