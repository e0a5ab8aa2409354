#pragma once
// The anisotropic case of issue 4's benchmark: a doping profile varying along one axis only (a shallow
// Gaussian junction under the top face of the root cube), refined once anisotropically and once with
// isotropic splits (Omega_oct), both balanced; Table 1 of the paper puts the ratio of leaves near 1:5
// for its CMOS example.
#include "metree/forest/forest.hpp"

namespace metree::bench {
using namespace metree::forest;


/// `roots` holds unrefined macro-elements on a tensor grid of unit cells of lattice side 2^20 (the
/// benchmark's unit-cube brick). Prints leaves, points, seconds and the ratio anisotropic : isotropic.
void report_anisotropic_case(const Forest& roots);

}  // namespace metree::bench
