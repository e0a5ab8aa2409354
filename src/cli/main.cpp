// The metree command line. Exit statuses (docs/cli.md): 0 success, 2 usage error, 3 invalid input,
// 4 a limit was reached, 5 an I/O error, 6 an internal error (a bug).
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "metree/element.hpp"
#include "metree/geometry/cut_patterns.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/geometry/fit.hpp"
#include "metree/geometry/validation.hpp"
#include "metree/version.hpp"

namespace {

constexpr int exit_usage = 2;
constexpr int exit_invalid_input = 3;
constexpr int exit_limit = 4;
constexpr int exit_internal = 6;

// `metree fit FILE`: the macro-element counts by type and region, like the caption of Figure 14.
int run_fit(const std::string& file, const metree::Fit_options& options) {
  const metree::Device device = metree::read_device_file(file);
  const metree::Macro_grid grid = metree::fit_device(device, options);

  std::vector<std::map<metree::Element_type, std::size_t>> counts(device.regions.size());
  std::map<metree::Element_type, std::size_t> total;
  for (const auto& m : grid.elements) ++counts[m.region][m.element.type], ++total[m.element.type];
  auto lines = [&](int axis) { return std::to_string(grid.frame.lines(axis).size()); };
  std::cout << "device '" << device.name << "': " << device.regions.size() << " regions, tensor grid " << lines(0)
            << " x " << lines(1) << " x " << lines(2) << " lines (" << grid.grid_passes << " closure passes)\n"
            << "The number of macro-elements is " << grid.elements.size() << ": "
            << total[metree::Element_type::pyramid] << " pyramids, " << total[metree::Element_type::prism]
            << " prisms and " << total[metree::Element_type::brick] << " bricks.\n";
  std::size_t width = 6;
  for (const auto& r : device.regions) width = std::max(width, r.name.size());
  std::cout << "  " << std::string("region") + std::string(width - 6, ' ') << "  bricks  prisms  pyramids  material\n";
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    const auto& name = device.regions[r].name;
    auto column = [](std::size_t n, std::size_t w) {
      const std::string s = std::to_string(n);
      return std::string(w > s.size() ? w - s.size() : 0, ' ') + s;
    };
    std::cout << "  " << name << std::string(width - name.size(), ' ') << column(counts[r][metree::Element_type::brick], 8)
              << column(counts[r][metree::Element_type::prism], 8) << column(counts[r][metree::Element_type::pyramid], 10)
              << "  " << device.regions[r].material << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"metree: exact mixed element tree meshes for the box method"};
  app.set_version_flag("--version,-V", std::string("metree ") + metree::version_string);
  app.require_subcommand(1);

  auto* explain = app.add_subcommand("explain", "print one of the tables metree is built on");
  std::string topic;
  explain->add_option("topic", topic, "refinement (the split table of Section 3.3) or patterns (the cut patterns of Fig. 13)")
      ->required()
      ->check(CLI::IsMember({"refinement", "patterns"}));

  auto* fit = app.add_subcommand("fit", "read a device, check it and fit it with macro-elements (Section 4.2)");
  std::string file;
  metree::Fit_options options;
  fit->add_option("FILE", file, "the device file (.toml)")->required();
  fit->add_option("--max-grid-lines", options.grid.max_lines_per_axis,
                  "the most tensor-grid lines per axis before the closure is declared not to terminate")
      ->capture_default_str();
  fit->add_option("--max-depth", options.max_depth, "the lattice resolution: the deepest refinement allowed")
      ->capture_default_str()
      ->check(CLI::Range(0, metree::max_supported_depth));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : exit_usage;
  }

  try {
    if (*explain) {
      std::cout << (topic == "refinement" ? metree::explain_refinement() : metree::explain_cut_patterns());
      return 0;
    }
    if (*fit) return run_fit(file, options);
  } catch (const metree::Input_error& e) {
    std::cerr << e.what() << "\n";
    return exit_invalid_input;
  } catch (const metree::Limit_error& e) {
    std::cerr << "metree: limit reached: " << e.what() << "\n";
    return exit_limit;
  } catch (const std::exception& e) {
    std::cerr << "metree: internal error: " << e.what() << "\n";
    return exit_internal;
  }
  return exit_usage;
}
