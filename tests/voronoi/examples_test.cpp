// VOR-FAST-4: the fast box data equal the reference's on the mesh of every bundled device
// (examples/*.toml, as `metree mesh` makes it, without the check), found in the source tree at run time
// so that a new example is tested without a change here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "metree/pipeline.hpp"
#include "metree/voronoi/reference.hpp"

namespace metree {
namespace {

const std::filesystem::path examples = std::filesystem::path(METREE_SOURCE_DIR) / "examples";

std::vector<std::string> example_devices() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(examples))
    if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class VoronoiExamples : public ::testing::TestWithParam<std::string> {};

TEST_P(VoronoiExamples, FastEqualsTheReference) {
  pipeline::Pipeline_options options;
  options.mesh.check = pipeline::Check_policy::never;
  const std::filesystem::path file = (examples / GetParam()).replace_extension(".toml");
  const pipeline::Pipeline_result result = pipeline::run_pipeline(pipeline::read_pipeline_input(file.string()), options);
  ASSERT_TRUE(result.meshed.mesh && result.meshed.box_data);
  EXPECT_TRUE(*result.meshed.box_data == voronoi::reference::assemble_voronoi_surfaces(*result.meshed.mesh));
}

TEST(VoronoiExampleFiles, TheSourceTreeHasExamples) { EXPECT_GE(example_devices().size(), 6u); }

INSTANTIATE_TEST_SUITE_P(Devices, VoronoiExamples, ::testing::ValuesIn(example_devices()),
                         [](const ::testing::TestParamInfo<std::string>& device) { return device.param; });

}  // namespace
}  // namespace metree
