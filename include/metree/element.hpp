#pragma once
// The element algebra: macro-element types, their cube symmetries and their regular refinement.
#include "metree/element/element.hpp"
#include "metree/element/split.hpp"
#include "metree/element/symmetry.hpp"
