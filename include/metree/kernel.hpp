#pragma once
// The exact kernel: number type, exact decimal parsing, exact vectors, lattice coordinates, convex
// polytopes, plain mesh and box data, the error classes (docs/kernel.md).
#include "metree/kernel/box_data.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/errors.hpp"
#include "metree/kernel/lattice.hpp"
#include "metree/kernel/mesh.hpp"
#include "metree/kernel/number.hpp"
#include "metree/kernel/polytope.hpp"
#include "metree/kernel/vector.hpp"
