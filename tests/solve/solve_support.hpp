#pragma once
// Random brick devices for the solver's properties: tensor grids of bricks with random exact spacings
// and a random region per brick, their closed-form box data and their matrix.
#include <rapidcheck.h>

#include <cmath>
#include <ostream>

#include "metree/testing/check_generators.hpp"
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

/// RapidCheck prints a shrunk case with this: the grid lines per axis and each brick's region.
inline void showValue(const Brick_case& c, std::ostream& os) {
  for (std::size_t a = 0; a < 3; ++a) {
    os << "xyz"[a] << " lines:";
    for (const auto& x : c.lines[a]) os << " " << to_exact_string(x);
    os << "\n";
  }
  os << "regions:";
  for (const auto& cell : c.mesh.cells) os << " " << cell.region;
  os << "\n";
}

inline double to_double(const Rational& x) { return x.get_d(); }

/// c0 + c1 x + c2 y + c3 z, integer coefficients in [-5, 5].
struct Linear_function {
  std::array<double, 4> c;
  double operator()(const Rational_point& p) const {
    return c[0] + c[1] * to_double(p[0]) + c[2] * to_double(p[1]) + c[3] * to_double(p[2]);
  }
};

inline rc::Gen<Linear_function> linear_function() {
  return rc::gen::construct<Linear_function>(rc::gen::container<std::array<double, 4>>(
      rc::gen::map(rc::gen::inRange(-5, 6), [](int k) { return double(k); })));
}

/// The patch test: every boundary point fixed at f, the rest solved for.
struct Patch_result {
  std::vector<bool> is_fixed;
  std::size_t unknowns = 0;
  double error = 0;  ///< max_i |u_i - f(p_i)| / max(1, max_i |f(p_i)|)
};

inline Patch_result patch_test(const Mesh& mesh, const solve::Box_matrix& a, const Linear_function& f) {
  Patch_result r;
  solve::Dirichlet_values fixed(mesh.points.size());
  r.is_fixed.assign(mesh.points.size(), false);
  for (const auto p : solve::boundary_points(mesh)) {
    fixed[p] = f(mesh.points[p]);
    r.is_fixed[p] = true;
  }
  const solve::Dirichlet_solution s = solve::solve_dirichlet(a, fixed);
  r.unknowns = s.unknowns;
  double scale = 1;
  for (const auto& p : mesh.points) scale = std::max(scale, std::abs(f(p)));
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
    r.error = std::max(r.error, std::abs(s.potentials[i] - f(mesh.points[i])) / scale);
  return r;
}

}  // namespace metree::testing
