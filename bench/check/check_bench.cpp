// One row of the check benchmark (bench/check/README.md): reads a mesh file, checks it with the fast
// checkers (and, with --reference, the all-rational reference), then builds CGAL's Epick Delaunay
// triangulation of the same points rounded to doubles, and prints cells, seconds, cells per second, the
// peak resident memory of the check and the ratio of check to triangulation time, all from this one run.
// The machine is shared: absolute times drift, the ratio measured in the same run much less.
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "metree/check/reference.hpp"
#include "metree/pipeline.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double peak_megabytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

double triangulation_seconds(const metree::Mesh& mesh) {
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Epick::Point_3> points;
  points.reserve(mesh.points.size());
  for (const metree::Rational_point& p : mesh.points) points.emplace_back(p[0].get_d(), p[1].get_d(), p[2].get_d());
  const auto start = std::chrono::steady_clock::now();
  CGAL::Delaunay_triangulation_3<Epick> triangulation(points.begin(), points.end());
  const double seconds = seconds_since(start);
  if (triangulation.number_of_vertices() == 0) std::fputs("empty triangulation\n", stderr);
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fputs("usage: metree_check_bench LABEL MESH [--threads N] [--reference]\n       metree_check_bench --header x\n", stderr);
    return 2;
  }
  if (std::strcmp(argv[1], "--header") == 0) {
    std::printf("| mesh | points | cells | read s | check s | cells/s | peak MB | threads | CGAL Delaunay s | check / CGAL | reference s | reference / check |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    return 0;
  }
  const std::string label = argv[1], file = argv[2];
  unsigned threads = 0;
  bool reference = false;
  for (int i = 3; i < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) threads = static_cast<unsigned>(std::stoul(argv[++i]));
    else if (std::strcmp(argv[i], "--reference") == 0) reference = true;
  }
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());

  auto start = std::chrono::steady_clock::now();
  const metree::Mesh mesh = metree::io::read_mesh_file(file);
  const double read = seconds_since(start);
  start = std::chrono::steady_clock::now();
  const metree::check::Check_report report = metree::check::check_mesh(mesh, {}, threads);
  const double check = seconds_since(start);
  const double peak = peak_megabytes();
  std::string reference_columns = "- | -";
  if (reference) {
    start = std::chrono::steady_clock::now();
    const metree::check::Check_report slow = metree::check::reference::check_mesh(mesh);
    const double seconds = seconds_since(start);
    if (!(slow == report)) {
      std::fprintf(stderr, "%s: the reference report differs from the fast one\n", file.c_str());
      return 1;
    }
    char text[64];
    std::snprintf(text, sizeof text, "%.2f | %.0f", seconds, seconds / check);
    reference_columns = text;
  }
  const double delaunay = triangulation_seconds(mesh);
  std::printf("| %s | %zu | %zu | %.2f | %.2f | %.0f | %.0f | %u | %.2f | %.2f | %s |\n", label.c_str(), mesh.points.size(),
              mesh.cells.size(), read, check, static_cast<double>(mesh.cells.size()) / check, peak, threads, delaunay, check / delaunay,
              reference_columns.c_str());
  std::fflush(stdout);
  return 0;
}
