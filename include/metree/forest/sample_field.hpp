#pragma once
// An a-posteriori field given at scattered points (a CSV file `x,y,z,value`, e.g. an error estimate on
// the points.csv of an earlier mesh), for the field criterion of [[refinement.field]]. The field's value
// at a point is the value of the nearest sample (exact squared distances; of equally near samples the
// one on the earliest row), found with an exact k-d tree. Values are exact rationals like all input.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "metree/kernel/polytope.hpp"

namespace metree::forest {

class Sample_field {
 public:
  struct Sample {
    Rational_point point;
    Rational value;
    std::size_t row;  // 0-based data row
  };

  /// Reads CSV text: an optional header line `x,y,z,value`, then one sample per line; numbers as
  /// parse_rational reads them; blank lines and lines starting with `#` are skipped.
  /// \throws Device_error (E0808) naming file and line for a malformed line, E0809 for no samples,
  ///         E0111 beyond `max_samples`.
  static Sample_field from_csv(std::string_view text, const std::string& file_name, std::size_t max_samples = 10'000'000);
  /// \throws Device_error (E0110) when the file cannot be read, and what from_csv throws.
  static Sample_field from_csv_file(const std::string& path, std::size_t max_samples = 10'000'000);

  explicit Sample_field(std::vector<Sample> samples);

  std::size_t size() const { return samples_.size(); }
  const std::vector<Sample>& samples() const { return samples_; }
  /// The nearest sample to p (see above).
  const Sample& nearest(const Rational_point& p) const;

 private:
  struct Node {
    std::size_t sample;  // index into samples_
    int axis;
    std::size_t left, right;  // node indices, npos when absent
  };
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t build(std::vector<std::size_t>& order, std::size_t begin, std::size_t end, int depth);
  void search(std::size_t node, const Rational_point& p, std::size_t& best, Rational& best_distance) const;

  std::vector<Sample> samples_;
  std::vector<Node> nodes_;
  std::size_t root_ = npos;
};

}  // namespace metree::forest
