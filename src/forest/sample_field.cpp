// The sample field of sample_field.hpp: CSV reading and an exact k-d tree.
#include "metree/forest/sample_field.hpp"

#include <algorithm>

#include "metree/geometry/device.hpp"
#include "metree/geometry/device_reader.hpp"
#include "metree/kernel/decimal.hpp"
#include "metree/kernel/vector.hpp"

namespace metree::forest {
using geometry::Device_error;
using geometry::Diagnostic;
using geometry::read_text_file;
using geometry::Source_location;

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i)
    if (i == line.size() || line[i] == ',') {
      std::string_view f = line.substr(start, i - start);
      while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
      while (!f.empty() && (f.back() == ' ' || f.back() == '\t' || f.back() == '\r')) f.remove_suffix(1);
      fields.push_back(f);
      start = i + 1;
    }
  return fields;
}

}  // namespace

Sample_field Sample_field::from_csv(std::string_view text, const std::string& file_name, std::size_t max_samples) {
  std::vector<Sample> samples;
  std::vector<Diagnostic> problems;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size() && problems.size() < 20) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const auto fields = split_fields(line);
    if ((fields.size() == 1 && fields[0].empty()) || (!line.empty() && line.front() == '#')) {
      if (end == text.size()) break;
      continue;
    }
    const Source_location where{file_name, line_number, 1};
    if (samples.empty() && problems.empty() && fields.size() == 4 && fields[0] == "x" && fields[1] == "y" &&
        fields[2] == "z" && fields[3] == "value")
      continue;  // the header
    if (fields.size() != 4) {
      problems.push_back({where, "E0808", "a sample line needs 4 fields x,y,z,value, not " + std::to_string(fields.size())});
      continue;
    }
    Sample s;
    try {
      for (std::size_t k = 0; k < 3; ++k) s.point[k] = parse_rational(fields[k]);
      s.value = parse_rational(fields[3]);
    } catch (const Input_error& e) {
      problems.push_back({where, "E0808", std::string("not an exact number: ") + e.what()});
      continue;
    }
    if (samples.size() == max_samples) {
      problems.push_back({where, "E0111", "too many samples: at most " + std::to_string(max_samples) + " are supported"});
      break;
    }
    s.row = samples.size();
    samples.push_back(std::move(s));
    if (end == text.size()) break;
  }
  if (problems.empty() && samples.empty()) problems.push_back({{file_name, 1, 1}, "E0809", "the field file has no sample"});
  if (!problems.empty()) throw Device_error(std::move(problems));
  return Sample_field(std::move(samples));
}

Sample_field Sample_field::from_csv_file(const std::string& path, std::size_t max_samples) {
  return from_csv(read_text_file(path), path, max_samples);
}

Sample_field::Sample_field(std::vector<Sample> samples) : samples_(std::move(samples)) {
  if (samples_.empty()) throw Input_error("a sample field needs at least one sample");
  std::vector<std::size_t> order(samples_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  nodes_.reserve(samples_.size());
  root_ = build(order, 0, order.size(), 0);
}

// A balanced tree: the median along the axis of the level (ties by row, so the tree is deterministic).
std::size_t Sample_field::build(std::vector<std::size_t>& order, std::size_t begin, std::size_t end, int depth) {
  if (begin == end) return npos;
  const int axis = depth % 3;
  const std::size_t mid = begin + (end - begin) / 2;
  const auto k = static_cast<std::size_t>(axis);
  std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin), order.begin() + static_cast<std::ptrdiff_t>(mid),
                   order.begin() + static_cast<std::ptrdiff_t>(end), [&](std::size_t a, std::size_t b) {
                     const int c = cmp(samples_[a].point[k], samples_[b].point[k]);
                     return c != 0 ? c < 0 : a < b;
                   });
  const std::size_t node = nodes_.size();
  nodes_.push_back({order[mid], axis, npos, npos});
  const std::size_t left = build(order, begin, mid, depth + 1);
  const std::size_t right = build(order, mid + 1, end, depth + 1);
  nodes_[node].left = left;
  nodes_[node].right = right;
  return node;
}

void Sample_field::search(std::size_t node, const Rational_point& p, std::size_t& best, Rational& best_distance) const {
  if (node == npos) return;
  const Node& n = nodes_[node];
  const Sample& s = samples_[n.sample];
  const Rational d = squared_distance(s.point, p);
  if (best == npos || d < best_distance || (d == best_distance && s.row < samples_[best].row)) {
    best = n.sample;
    best_distance = d;
  }
  const auto k = static_cast<std::size_t>(n.axis);
  const Rational offset = p[k] - s.point[k];
  const bool left_first = sgn(offset) <= 0;
  search(left_first ? n.left : n.right, p, best, best_distance);
  // The other side can hold a sample at most as near (ties matter: equal distance, earlier row).
  if (offset * offset <= best_distance) search(left_first ? n.right : n.left, p, best, best_distance);
}

const Sample_field::Sample& Sample_field::nearest(const Rational_point& p) const {
  std::size_t best = npos;
  Rational best_distance;
  search(root_, p, best, best_distance);
  return samples_[best];
}

}  // namespace metree::forest
