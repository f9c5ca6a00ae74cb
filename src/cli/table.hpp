// Plain-text tables and fixed-point numbers for the tool's human output.
#pragma once

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace sentinel::cli {

inline std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

/// At most six significant digits, as a reader wants a derived number (a step of
/// 0.13636363636363635 s reads 0.136364 s); JSON keeps every digit.
inline std::string rounded(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

/// [x, y] of a point, each rounded().
template <class Point>
std::string rounded_point(const Point& p) {
  return "[" + rounded(p.x()) + ", " + rounded(p.y()) + "]";
}

/// Two significant digits in exponent form (errors, tolerances): 1.1e-02.
inline std::string scientific(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.1e", value);
  return buffer;
}

class Table {
 public:
  explicit Table(std::vector<std::string> header) : rows_{std::move(header)} {}
  void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  void print(std::ostream& out) const {
    std::vector<std::size_t> width(rows_.front().size(), 0);
    for (const auto& row : rows_)
      for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
    // Columns are padded to line up; the last one is not, so that no row ends in spaces.
    for (const auto& row : rows_) {
      for (std::size_t c = 0; c < row.size(); ++c) {
        out << row[c];
        if (c + 1 < row.size()) out << std::string(width[c] - row[c].size() + 2, ' ');
      }
      out << "\n";
    }
  }

 private:
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace sentinel::cli
