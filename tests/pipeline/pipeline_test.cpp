// The pipeline as a library (docs/pipeline.md): this executable links metree_pipeline alone, meshes
// device files in process, and finds the very files `metree mesh` wrote for them (the fixtures of
// tests/pipeline/CMakeLists.txt), byte for byte; then the options, the entry point after refinement,
// the progress callbacks and the input read once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "metree/kernel/errors.hpp"
#include "metree/pipeline.hpp"

namespace metree::pipeline {
namespace {

// The source tree and the directory the fixtures of `metree mesh` write into (tests/pipeline/CMakeLists.txt).
std::string example(const std::string& name) { return std::string(METREE_SOURCE_DIR) + "/examples/" + name; }

std::string contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void expect_same_files(const std::string& device, const std::string& directory, const Pipeline_options& options) {
  const Pipeline_result result = run_pipeline(read_pipeline_input(example(device)), options);
  const auto files = mesh_files(result);
  const std::filesystem::path written = std::string(METREE_CLI_MESH_DIR) + "/" + directory;
  std::size_t on_disk = 0;
  for (const auto& entry : std::filesystem::directory_iterator(written)) {
    ++on_disk;
    const std::string name = entry.path().filename().string();
    ASSERT_TRUE(files.count(name)) << name << " was written by metree mesh, not by mesh_files";
    // Every file, summary.json too: no time or memory figure is written (run_json has them).
    EXPECT_TRUE(files.at(name) == contents(entry.path())) << name << " differs from what metree mesh wrote";
  }
  EXPECT_EQ(on_disk, files.size());
}

TEST(Pipeline, WritesTheFilesOfMetreeMesh) { expect_same_files("pyramid.toml", "pyramid", {}); }

TEST(Pipeline, WritesTheFilesOfMetreeMeshTetsOnly) {
  Pipeline_options options;
  options.mesh.tets_only = true;
  expect_same_files("trench.toml", "trench_tets", options);
}

TEST(Pipeline, ReadsTheInputOnce) {
  const std::string file = example("pyramid.toml");
  const Pipeline_input input = read_pipeline_input(file);
  EXPECT_EQ(input.bytes, contents(file));
  EXPECT_EQ(input.device.name, "pyramid");
  const Pipeline_input again = parse_pipeline_input(file, input.bytes);
  EXPECT_EQ(again.device.regions.size(), input.device.regions.size());
  // The SHA-256 of summary.json is that of these bytes: FIPS 180-2's test vector first.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const Pipeline_result result = run_pipeline(input, {});
  EXPECT_NE(mesh_files(result).at("summary.json").find("\"sha256\": \"" + sha256_hex(input.bytes) + "\""), std::string::npos);
}

TEST(Pipeline, RefusesAFileNoReaderTakesBeforeReadingIt) {
  try {
    read_pipeline_input("/nonexistent/device.stl");
    FAIL() << "no error";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("only .toml and .poly"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, StopsAfterBalanceWithoutSmoothing) {
  Pipeline_options options;
  options.mesh.smoothing = false;
  const Pipeline_result result = run_pipeline(read_pipeline_input(example("mosfet.toml")), options);
  EXPECT_FALSE(result.meshed.mesh);
  EXPECT_FALSE(result.meshed.report);
  EXPECT_FALSE(result.meshed.box_data);
  EXPECT_GT(result.meshed.counts.leaves, result.grid.elements.size());
  EXPECT_EQ(result.meshed.counts.leaves, result.meshed.forest.counts().leaves);
}

TEST(Pipeline, ChecksAsThePolicySays) {
  const Pipeline_input input = read_pipeline_input(example("pyramid.toml"));
  Pipeline_options options;
  options.mesh.check = Check_policy::never;
  options.mesh.box_data = false;
  const Pipeline_result unchecked = run_pipeline(input, options);
  EXPECT_FALSE(unchecked.meshed.report);
  EXPECT_FALSE(unchecked.meshed.box_data);
  EXPECT_TRUE(unchecked.point_fields.empty());
  options.mesh.check = Check_policy::always;
  const Pipeline_result checked = run_pipeline(input, options);
  ASSERT_TRUE(checked.meshed.report);
  EXPECT_TRUE(checked.meshed.report->admissible()) << verdict_text(*checked.meshed.report);
  EXPECT_EQ(checked.meshed.report->conformity.total_volume, expected_volumes(checked.meshed.forest, checked.grid.frame).domain_volume);
}

TEST(Pipeline, AppliesTheOverridesToTheFile) {
  const Pipeline_input input = read_pipeline_input(example("resistor.toml"));
  Pipeline_options options;
  options.mesh.smoothing = false;
  const std::size_t leaves = run_pipeline(input, options).leaves_after_refinement;
  options.refinement.max_size = geometry::Axis_lengths{Rational(1), Rational(1), Rational(1)};
  const Pipeline_result coarse = run_pipeline(input, options);
  EXPECT_LT(coarse.leaves_after_refinement, leaves);
  EXPECT_EQ(coarse.input.refinement.refinement.limits.max_size[0], Rational(1));
  options.refinement.min_size = geometry::Axis_lengths{Rational(2), std::nullopt, std::nullopt};
  try {
    run_pipeline(input, options);
    FAIL() << "min_size 2 over max_size 1 was accepted";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("error[E0802]: min_size 2 exceeds max_size 1 along x"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, ReportsEveryStageInOrder) {
  std::vector<Stage> stages;
  Pipeline_options options;
  options.mesh.check = Check_policy::always;
  options.progress.done = [&stages](Stage stage, const std::string& line, double seconds) {
    stages.push_back(stage);
    EXPECT_EQ(line.rfind(std::string(to_string(stage)) + ": ", 0), 0u) << line;
    EXPECT_GE(seconds, 0);
  };
  run_pipeline(read_pipeline_input(example("pyramid.toml")), options);
  const std::vector<Stage> expected{Stage::fit, Stage::refine, Stage::balance, Stage::smoothing, Stage::tessellate, Stage::check, Stage::voronoi};
  EXPECT_EQ(stages, expected);
}

TEST(Pipeline, MeshesAForestFromItsRoots) {
  // Two bricks of different regions, the second refined across x: Algorithm 3 and the mesh from here.
  const Lattice_coordinate s = Lattice_coordinate{1} << 20;
  const element::Lattice_box left{Lattice_point{{0, 0, 0}}, Lattice_point{{s, s, s}}};
  const element::Lattice_box right{Lattice_point{{s, 0, 0}}, Lattice_point{{2 * s, s, s}}};
  forest::Forest forest({{element::Element{element::Element_type::brick, 0, left}, 0},
                         {element::Element{element::Element_type::brick, 0, right}, 1}});
  forest.refine(1, element::Axis_set(1u));
  const Lattice_frame frame({std::vector<Rational>{0, 1, 3}, std::vector<Rational>{0, 2}, std::vector<Rational>{0, 1}}, 20);
  Mesh_options options;
  options.check = Check_policy::always;
  const Mesh_result result = mesh_forest(std::move(forest), frame, {"a", "b"}, {}, options);
  ASSERT_TRUE(result.mesh && result.report && result.box_data);
  EXPECT_TRUE(result.report->admissible()) << verdict_text(*result.report);
  EXPECT_EQ(result.report->conformity.region_volumes.at(0), Rational(2));
  EXPECT_EQ(result.report->conformity.region_volumes.at(1), Rational(4));
  EXPECT_EQ(result.mesh->region_names, (std::vector<std::string>{"a", "b"}));
  Rational boxes = 0;
  for (const Box_volume& box : result.box_data->volumes) boxes += box.volume;
  EXPECT_EQ(boxes, Rational(6));
}

TEST(Pipeline, RefusesAContactTheDeviceLacks) {
  const Pipeline_input input = read_pipeline_input(example("resistor.toml"));
  EXPECT_NO_THROW(check_contact_names(input, {{"cathode", 1.0}}));
  try {
    check_contact_names(input, {{"gate", 1.0}});
    FAIL() << "an unknown contact was accepted";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("error[E1206]"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, NamesItsChoices) {
  for (const Balance_variant v : {Balance_variant::synchronous, Balance_variant::algorithm_2})
    EXPECT_EQ(balance_variant_from_string(to_string(v)), v);
  EXPECT_FALSE(balance_variant_from_string("fast"));
  EXPECT_STREQ(io::to_string(io::Msh_version::v2_2), "2.2");
}

}  // namespace
}  // namespace metree::pipeline
