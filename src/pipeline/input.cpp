// The device file, read once (pipeline.hpp, "Input").
#include <utility>

#include "detail.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/pipeline.hpp"

namespace metree::pipeline {

Pipeline_input parse_pipeline_input(std::string file, std::string bytes, const geometry::Poly_options& poly) {
  detail::Stopwatch clock;
  geometry::Device device = geometry::read_device(bytes, file, poly);
  geometry::Refinement_and_doping refinement = geometry::read_refinement(bytes, file, device);
  return Pipeline_input{std::move(file), std::move(bytes), std::move(device), std::move(refinement), clock.lap()};
}

Pipeline_input read_pipeline_input(const std::string& path, const geometry::Poly_options& poly) {
  detail::Stopwatch clock;
  geometry::require_device_file_name(path);  // before the file is read
  std::string bytes = geometry::read_text_file(path);
  const double reading = clock.lap();
  Pipeline_input input = parse_pipeline_input(path, std::move(bytes), poly);
  input.seconds += reading;
  return input;
}

}  // namespace metree::pipeline
