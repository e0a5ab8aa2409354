#pragma once
// Random brick devices for the solver's properties: tensor grids of bricks with random exact spacings
// and a random region per brick, their closed-form box data and their matrix.
#include <rapidcheck.h>

#include "../check/check_generators.hpp"
#include "brick_box_data.hpp"
#include "metree/solve.hpp"

namespace metree::testing {

struct Brick_case {
  std::array<std::vector<Rational>, 3> lines;
  Mesh mesh;
  Box_data data;
};

/// `min_cells` to `max_cells` bricks per axis, each brick in region 0 or 1.
inline rc::Gen<Brick_case> brick_case(int min_cells, int max_cells) {
  return rc::gen::exec([=] {
    Brick_case c;
    c.lines = *grid_lines(min_cells, max_cells);
    const std::size_t cells = (c.lines[0].size() - 1) * (c.lines[1].size() - 1) * (c.lines[2].size() - 1);
    const auto regions = *rc::gen::container<std::vector<std::uint32_t>>(cells, rc::gen::inRange<std::uint32_t>(0, 2));
    c.mesh = brick_mesh(c.lines, regions);
    c.mesh.region_names = {"r0", "r1"};
    c.data = brick_box_data(c.mesh);
    return c;
  });
}

inline double to_double(const Rational& x) { return x.get_d(); }

}  // namespace metree::testing
