// `metree fit FILE`: the macro-element counts by type and region, like the caption of Figure 14.
#include <iostream>
#include <map>

#include "commands.hpp"

namespace metree::cli {

using element::Element_type;

int run_fit(const Device_options& options, int max_depth) {
  // The whole file is read, so that every problem of it is reported, even here.
  const pipeline::Pipeline_input input = pipeline::read_pipeline_input(options.file, {options.grid});
  const geometry::Device& device = input.device;
  const geometry::Macro_grid grid = geometry::fit_device(device, {options.grid, max_depth});

  std::vector<std::map<Element_type, std::size_t>> counts(device.regions.size());
  std::map<Element_type, std::size_t> total;
  for (const auto& m : grid.elements) ++counts[m.region][m.element.type], ++total[m.element.type];
  auto lines = [&](int axis) { return std::to_string(grid.frame.lines(axis).size()); };
  std::cout << "device '" << device.name << "': " << device.regions.size() << " regions, tensor grid " << lines(0)
            << " x " << lines(1) << " x " << lines(2) << " lines (" << grid.grid_passes << " closure passes)\n"
            << "The number of macro-elements is " << grid.elements.size() << ": " << total[Element_type::pyramid]
            << " pyramids, " << total[Element_type::prism] << " prisms and " << total[Element_type::brick] << " bricks.\n";
  std::size_t width = 6;
  for (const auto& r : device.regions) width = std::max(width, r.name.size());
  std::cout << "  " << std::string("region") + std::string(width - 6, ' ') << "  bricks  prisms  pyramids  material\n";
  for (std::size_t r = 0; r < device.regions.size(); ++r) {
    const auto& name = device.regions[r].name;
    auto column = [](std::size_t n, std::size_t w) {
      const std::string s = std::to_string(n);
      return std::string(w > s.size() ? w - s.size() : 0, ' ') + s;
    };
    std::cout << "  " << name << std::string(width - name.size(), ' ') << column(counts[r][Element_type::brick], 8)
              << column(counts[r][Element_type::prism], 8) << column(counts[r][Element_type::pyramid], 10) << "  "
              << device.regions[r].material << "\n";
  }
  return 0;
}

}  // namespace metree::cli
