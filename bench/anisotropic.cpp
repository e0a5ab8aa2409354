#include "anisotropic.hpp"

#include <cstdio>

#include "metree/balance.hpp"
#include "metree/forest.hpp"
#include "stopwatch.hpp"

using namespace metree::geometry;
using namespace metree::forest;
using namespace metree::balance;

namespace metree::bench {
namespace {

struct Outcome {
  std::size_t leaves = 0, points = 0;
  double seconds = 0;
};

Outcome refine_and_balance(const Forest& roots, const Refinement_criteria& criteria, bool isotropic) {
  Forest forest = roots;
  Refine_options options;
  options.isotropic = isotropic;
  const Stopwatch clock;
  refine_forest(forest, criteria, options);
  balance_synchronous(forest);
  return {forest.counts().leaves, forest.point_count(), clock.elapsed().cpu};
}

}  // namespace

void report_anisotropic_case(const Forest& roots) {
  // One region over the roots' cells; the root cube [0,1]^3 in micrometres.
  Device device;
  device.name = "bench";
  device.regions.push_back({"silicon", "Silicon", Box_shape{}, {}});
  Macro_grid grid{Lattice_frame({std::vector<Rational>{0, 1}, std::vector<Rational>{0, 1}, std::vector<Rational>{0, 1}}, 20), {}, 0};
  for (Node_index r = 0; r < roots.root_count(); ++r) grid.elements.push_back({roots.node(r).element, 0});

  // A p substrate (1e16) with an n+ Gaussian (1e20, std_dev 0.05) at the top face z = 1.
  Doping_profile substrate;
  substrate.type = Dopant_type::acceptor;
  substrate.concentration = Rational(mpz_class("10000000000000000"));
  Doping_profile junction;
  junction.shape = Profile_shape::gaussian;
  junction.concentration = Rational(mpz_class("100000000000000000000"));
  junction.position = 1;
  junction.std_dev = make_rational(1, 20);
  Refinement_input input;
  input.max_asinh_difference = Rational(1);
  input.limits.min_size = {make_rational(1, 128), make_rational(1, 128), make_rational(1, 128)};
  input.limits.max_size = {make_rational(1, 4), make_rational(1, 4), make_rational(1, 4)};
  const Refinement_criteria criteria(device, grid, input, Doping_field({substrate, junction}, input.intrinsic_density, {"silicon"}), {});

  const Outcome anisotropic = refine_and_balance(roots, criteria, false);
  const Outcome isotropic = refine_and_balance(roots, criteria, true);
  std::printf("doping along z (n+ Gaussian on p, max_asinh_difference 1, min_size 1/128, max_size 1/4):\n");
  std::printf("  anisotropic: %zu leaves, %zu points, %.2f CPU s (refine + balance_synchronous)\n", anisotropic.leaves,
              anisotropic.points, anisotropic.seconds);
  std::printf("  isotropic:   %zu leaves, %zu points, %.2f CPU s\n", isotropic.leaves, isotropic.points, isotropic.seconds);
  std::printf("  leaves anisotropic : isotropic = 1 : %.1f\n",
              static_cast<double>(isotropic.leaves) / static_cast<double>(anisotropic.leaves));
}

}  // namespace metree::bench
