#pragma once
// The generic CSV input of rollkin-analyze: a header line of column names, then one row per
// line, comma-separated numbers. Lines starting with '#' and blank lines are skipped. Problems
// throw InputError naming the file and the line.
#include "text_input.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace analyze {

/// A CSV file held as text fields; columns are parsed on demand.
struct CsvTable {
  std::string file;
  std::vector<std::string> columns;
  long header_line = 0;
  std::vector<std::vector<std::string>> rows;
  std::vector<long> row_line;

  std::size_t size() const { return rows.size(); }
  int find(const std::string& name) const {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == name) return static_cast<int>(k);
    return -1;
  }
  bool has(const std::string& name) const { return find(name) >= 0; }
  std::vector<double> column(const std::string& name) const {
    const int c = require(name);
    std::vector<double> out(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      out[r] = finite_field(rows[r][static_cast<std::size_t>(c)], name, file, row_line[r]);
    return out;
  }
  std::vector<std::int64_t> integer_column(const std::string& name) const {
    const int c = require(name);
    std::vector<std::int64_t> out(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r)
      out[r] = integer_field(rows[r][static_cast<std::size_t>(c)], name, file, row_line[r]);
    return out;
  }

 private:
  int require(const std::string& name) const {
    const int c = find(name);
    if (c < 0) {
      std::string have;
      for (const std::string& s : columns) have += (have.empty() ? "" : ",") + s;
      throw InputError(file, header_line, "no column '" + name + "' (the header has: " + have + ")");
    }
    return c;
  }
};

/// Reads a CSV file (see the file comment).
inline CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot open the file");
  CsvTable t;
  t.file = path;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (blank(line) || line[line.find_first_not_of(" \t")] == '#') continue;
    std::vector<std::string> f = split_csv(line);
    if (t.columns.empty()) {
      t.columns = f;
      t.header_line = n;
      for (const std::string& c : t.columns)
        if (c.empty()) throw InputError(path, n, "empty column name in the header");
      continue;
    }
    if (f.size() != t.columns.size())
      throw InputError(path, n,
                       std::to_string(f.size()) + " values, but the header (line " +
                           std::to_string(t.header_line) + ") names " +
                           std::to_string(t.columns.size()) + " columns" +
                           (f.size() < t.columns.size() ? " (truncated line?)" : ""));
    t.rows.push_back(std::move(f));
    t.row_line.push_back(n);
  }
  if (t.columns.empty()) throw InputError(path, 0, "the file is empty (no header line)");
  return t;
}

}  // namespace analyze
