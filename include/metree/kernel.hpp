#pragma once
// The exact kernel: number type, exact decimal parsing, lattice coordinates, convex polytopes.
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/lattice.hpp"
#include "metree/kernel/number.hpp"
#include "metree/kernel/polytope.hpp"
