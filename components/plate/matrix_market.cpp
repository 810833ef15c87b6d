#include "components/plate/matrix_market.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

namespace mowersim::plate {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> tokens;
  std::istringstream in(line);
  std::string t;
  while (in >> t) tokens.push_back(t);
  return tokens;
}

bool blank(const std::string& line) {
  return std::all_of(line.begin(), line.end(),
                     [](unsigned char c) { return std::isspace(c) != 0; });
}

class Parser {
 public:
  explicit Parser(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw ResourceError(path + ": cannot open file");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw ResourceError(path_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  // Next line that is neither a comment nor blank; false at end of file.
  bool next_data_line(std::string& line) {
    while (std::getline(in_, line)) {
      ++line_no_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '%' || blank(line)) continue;
      return true;
    }
    return false;
  }
  bool next_raw_line(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_no_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  long long parse_index(const std::string& token, const char* what) const {
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || ptr != token.data() + token.size()) {
      fail(std::string("expected an integer ") + what + ", found '" + token + "'");
    }
    return v;
  }
  double parse_value(const std::string& token) const {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (ec != std::errc() || ptr != token.data() + token.size()) {
      fail("expected a real value, found '" + token + "'");
    }
    if (!std::isfinite(v)) fail("value '" + token + "' is not finite");
    return v;
  }
  int line_no() const { return line_no_; }

 private:
  std::string path_;
  std::ifstream in_;
  int line_no_ = 0;
};

}  // namespace

Eigen::SparseMatrix<double> read_matrix_market(const std::string& path) {
  Parser p(path);
  std::string line;
  if (!p.next_raw_line(line)) p.fail("empty file, expected a %%MatrixMarket header");
  const std::vector<std::string> header = split(line);
  if (header.size() != 5 || header[0] != "%%MatrixMarket" || lower(header[1]) != "matrix") {
    p.fail("expected header '%%MatrixMarket matrix <format> <field> <symmetry>'");
  }
  const std::string format = lower(header[2]);
  const std::string field = lower(header[3]);
  const std::string symmetry = lower(header[4]);
  if (format != "coordinate" && format != "array") {
    p.fail("format '" + header[2] + "' not supported (coordinate or array)");
  }
  if (field != "real" && field != "double" && field != "integer") {
    p.fail("field '" + header[3] + "' not supported (real, double or integer)");
  }
  if (symmetry != "general" && symmetry != "symmetric") {
    p.fail("symmetry '" + header[4] + "' not supported (general or symmetric)");
  }
  const bool symmetric = symmetry == "symmetric";
  const bool coordinate = format == "coordinate";

  if (!p.next_data_line(line)) p.fail("missing size line");
  const std::vector<std::string> size = split(line);
  if (size.size() != (coordinate ? 3u : 2u)) {
    p.fail(coordinate ? "size line must be '<rows> <cols> <entries>'"
                      : "size line must be '<rows> <cols>'");
  }
  const long long rows = p.parse_index(size[0], "row count");
  const long long cols = p.parse_index(size[1], "column count");
  // A million rows is far beyond any reduced model (the MTR 122 plate has a few hundred). The
  // cap keeps a corrupt size line from allocating: Eigen stores one index per column, so a
  // 62-byte file declaring 6e7 columns took 1 GB and 15 s (found by fuzz_matrix_market,
  // docs/hardening.md).
  constexpr long long kMaxDim = 1'000'000;
  if (rows < 1 || cols < 1 || rows > kMaxDim || cols > kMaxDim) p.fail("bad matrix dimensions");
  if (symmetric && rows != cols) p.fail("a symmetric matrix must be square");
  long long entries = 0;
  if (coordinate) {
    entries = p.parse_index(size[2], "entry count");
    if (entries < 0 || entries > rows * cols) p.fail("bad entry count");
  } else {
    if (rows * cols > 100'000'000) p.fail("array matrix too large");
    entries = symmetric ? rows * (rows + 1) / 2 : rows * cols;
  }

  std::vector<Eigen::Triplet<double>> trip;
  // Reserve no more than a small file could justify: the declared count is only a claim, and
  // a 30-byte file claiming 5e7 entries must not reserve 1.6 GB before its first entry.
  trip.reserve(static_cast<std::size_t>(std::min<long long>(entries, 100'000)) *
               (symmetric ? 2 : 1));
  std::set<std::pair<long long, long long>> seen;
  long long col_a = 0, row_a = 0;  // position for array format (column-major)
  for (long long e = 0; e < entries; ++e) {
    if (!p.next_data_line(line)) {
      throw ResourceError(path + ":" + std::to_string(p.line_no()) + ": expected " +
                          std::to_string(entries) + " entries, found " + std::to_string(e));
    }
    const std::vector<std::string> tok = split(line);
    long long i = 0, j = 0;
    double v = 0.0;
    if (coordinate) {
      if (tok.size() != 3) p.fail("expected '<row> <col> <value>'");
      i = p.parse_index(tok[0], "row index");
      j = p.parse_index(tok[1], "column index");
      v = p.parse_value(tok[2]);
      if (i < 1 || i > rows || j < 1 || j > cols) p.fail("index out of range");
      if (symmetric && i < j) {
        p.fail(
            "entry above the diagonal in a symmetric file (only the lower triangle is "
            "stored)");
      }
      if (!seen.emplace(i, j).second) p.fail("duplicate entry");
    } else {
      if (tok.size() != 1) p.fail("expected one value per line");
      v = p.parse_value(tok[0]);
      i = row_a + 1;
      j = col_a + 1;
      ++row_a;
      if (row_a == rows) {
        ++col_a;
        row_a = symmetric ? col_a : 0;
      }
    }
    if (v == 0.0) continue;
    trip.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1), v);
    if (symmetric && i != j) trip.emplace_back(static_cast<int>(j - 1), static_cast<int>(i - 1), v);
  }
  while (p.next_raw_line(line)) {
    if (!line.empty() && line[0] == '%') continue;
    if (!blank(line)) p.fail("unexpected data after the last entry");
  }
  Eigen::SparseMatrix<double> a(static_cast<int>(rows), static_cast<int>(cols));
  a.setFromTriplets(trip.begin(), trip.end());
  return a;
}

void write_matrix_market(const std::string& path, const Eigen::SparseMatrix<double>& a,
                         bool symmetric, const std::string& comment) {
  std::vector<std::pair<std::pair<int, int>, double>> entries;
  for (int col = 0; col < a.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, col); it; ++it) {
      if (symmetric && it.row() < col) continue;
      if (it.value() == 0.0) continue;
      entries.push_back({{static_cast<int>(it.row()), col}, it.value()});
    }
  }
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw ResourceError(path + ": cannot open for writing");
  std::fprintf(f, "%%%%MatrixMarket matrix coordinate real %s\n",
               symmetric ? "symmetric" : "general");
  if (!comment.empty()) {
    std::istringstream lines(comment);
    std::string l;
    while (std::getline(lines, l)) std::fprintf(f, "%% %s\n", l.c_str());
  }
  std::fprintf(f, "%d %d %zu\n", static_cast<int>(a.rows()), static_cast<int>(a.cols()),
               entries.size());
  for (const auto& [ij, v] : entries) {
    std::fprintf(f, "%d %d %.17g\n", ij.first + 1, ij.second + 1, v);
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw ResourceError(path + ": write failed");
}

}  // namespace mowersim::plate
