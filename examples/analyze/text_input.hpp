#pragma once
// Reading text input for rollkin-analyze: the error type every reader throws (its message names
// the file, the line and the problem), splitting a line into fields, and strict number parsing.
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace analyze {

/// Bad input. what() is "FILE:LINE: problem" (or "FILE: problem" when no line applies).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, long line, const std::string& problem)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                           problem),
        file_(file),
        line_(line) {}
  const std::string& file() const { return file_; }
  long line() const { return line_; }

 private:
  std::string file_;
  long line_;
};

/// The whitespace-separated fields of a line.
inline std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t k = 0;
  const std::size_t n = line.size();
  while (k < n) {
    while (k < n && (line[k] == ' ' || line[k] == '\t' || line[k] == '\r')) ++k;
    if (k >= n) break;
    std::size_t e = k;
    while (e < n && line[e] != ' ' && line[e] != '\t' && line[e] != '\r') ++e;
    out.push_back(line.substr(k, e - k));
    k = e;
  }
  return out;
}

/// The comma-separated fields of a CSV line (no quoting: numbers and plain names only), trimmed.
inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t k = 0;
  while (true) {
    const std::size_t e = line.find(',', k);
    std::string f = line.substr(k, e == std::string::npos ? std::string::npos : e - k);
    const std::size_t a = f.find_first_not_of(" \t\r");
    const std::size_t b = f.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1));
    if (e == std::string::npos) break;
    k = e + 1;
  }
  return out;
}

/// True if the line holds nothing but white space.
inline bool blank(const std::string& line) {
  return line.find_first_not_of(" \t\r") == std::string::npos;
}

/// Parses a whole field as a double; false if it is not a number (trailing text included).
/// NaN and infinities parse (strtod accepts them); callers check finiteness with their context.
inline bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

/// Parses a whole field as a signed integer.
inline bool parse_int(const std::string& s, long long& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

/// A finite number from field `s` of column `column` at file:line, or an InputError.
inline double finite_field(const std::string& s, const std::string& column,
                           const std::string& file, long line) {
  double v = 0;
  if (!parse_double(s, v))
    throw InputError(file, line, "column '" + column + "': '" + s + "' is not a number");
  if (std::isnan(v)) throw InputError(file, line, "column '" + column + "' is NaN");
  if (!std::isfinite(v)) throw InputError(file, line, "column '" + column + "' is infinite");
  return v;
}

/// An integer-valued number (ids, image flags; written as integers or as whole doubles).
inline std::int64_t integer_field(const std::string& s, const std::string& column,
                                  const std::string& file, long line) {
  long long i = 0;
  if (parse_int(s, i)) return i;
  const double v = finite_field(s, column, file, line);
  if (v != std::floor(v) || std::abs(v) > 9.0e15)
    throw InputError(file, line, "column '" + column + "': '" + s + "' is not an integer");
  return static_cast<std::int64_t>(v);
}

}  // namespace analyze
