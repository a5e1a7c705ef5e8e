// Reading CSV files with a header row of names (DESIGN.md section 2): logs, input series, pose trajectories.
//
// CsvReader streams a file row by row (the text is never held whole, so a 1 GB log costs one line of memory);
// read_csv() collects every column into a CsvTable. Every error is a CsvError that names file:line:column, the
// column's name, and what was expected. Accepted quietly: a UTF-8 byte-order mark, CRLF line ends, blank lines,
// spaces around fields, and lines starting with '#' (comments).
#pragma once

#include <charconv>
#include <cmath>
#include <fstream>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace omnigen {

struct CsvError : std::runtime_error {
  std::string file;
  long line = 0, column = 0;  // 1-based; 0 = not about one place
  CsvError(std::string file_, long line_, long column_, const std::string& what)
      : std::runtime_error(location(file_, line_, column_) + "error: " + what),
        file(std::move(file_)), line(line_), column(column_) {}

  static std::string location(const std::string& f, long l, long c) {
    std::string s = f;
    if (l > 0) s.append(":").append(std::to_string(l));
    if (c > 0) s.append(":").append(std::to_string(c));
    return s.append(": ");
  }
};

namespace detail {

inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Fields of one line and the 1-based column where each starts.
inline void split(std::string_view line, std::vector<std::string_view>& fields, std::vector<long>& columns) {
  fields.clear();
  columns.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    fields.push_back(trim(raw));
    columns.push_back(static_cast<long>(start + lead + 1));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

inline bool parse_double(std::string_view s, double& v) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

}  // namespace detail

class CsvReader {
 public:
  explicit CsvReader(std::string path) : path_(std::move(path)), in_(path_, std::ios::binary) {
    if (!in_) throw CsvError(path_, 0, 0, "cannot open the file for reading");
    std::string text;
    if (!next_line(text))
      throw CsvError(path_, 1, 1, "the file is empty; expected a header row of column names (e.g. t,tau_fl,...)");
    detail::split(text, fields_, columns_);
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      const std::string name(fields_[k]);
      double ignored;
      if (name.empty()) throw CsvError(path_, line_, columns_[k], "empty column name in the header row");
      if (detail::parse_double(name, ignored))
        throw CsvError(path_, line_, columns_[k],
                       "the first row is '" + std::string(detail::trim(text)) +
                           "': expected a header row of column names (e.g. t,tau_fl,...), got a number");
      for (const auto& seen : names_)
        if (seen == name) throw CsvError(path_, line_, columns_[k], "column '" + name + "' appears twice in the header");
      names_.push_back(name);
    }
  }

  const std::string& path() const { return path_; }
  const std::vector<std::string>& names() const { return names_; }
  long line() const { return line_; }                     // line of the row last read
  long column(std::size_t k) const { return columns_[k]; }  // where field k of that row starts

  // The next data row; false at the end of the file.
  bool next(std::vector<double>& row) {
    std::string text;
    if (!next_line(text)) return false;
    detail::split(text, fields_, columns_);
    if (fields_.size() != names_.size())
      throw CsvError(path_, line_, 0,
                     "expected " + std::to_string(names_.size()) + " comma-separated fields (as in the header), got " +
                         std::to_string(fields_.size()));
    row.resize(names_.size());
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      if (!detail::parse_double(fields_[k], row[k]))
        throw CsvError(path_, line_, columns_[k],
                       "column '" + names_[k] + "': expected a number, got '" + std::string(fields_[k]) + "'");
      if (!std::isfinite(row[k]))
        throw CsvError(path_, line_, columns_[k],
                       "column '" + names_[k] + "': expected a finite number, got '" + std::string(fields_[k]) + "'");
    }
    return true;
  }

 private:
  // Skips blank and comment lines; strips a UTF-8 BOM on the first line and a trailing CR.
  bool next_line(std::string& text) {
    while (std::getline(in_, text)) {
      ++line_;
      if (line_ == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
      if (!text.empty() && text.back() == '\r') text.pop_back();
      const std::string_view t = detail::trim(text);
      if (t.empty() || t.front() == '#') continue;
      return true;
    }
    return false;
  }

  std::string path_;
  std::ifstream in_;
  long line_ = 0;
  std::vector<std::string> names_;
  std::vector<std::string_view> fields_;
  std::vector<long> columns_;
};

// A whole CSV file, column by column, with the file line of every row (for errors found later).
struct CsvTable {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[k][row]
  std::vector<long> lines;                   // lines[row]

  std::size_t rows() const { return lines.size(); }
  bool has(const std::string& name) const { return index(name) >= 0; }
  int index(const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k)
      if (names[k] == name) return static_cast<int>(k);
    return -1;
  }
  const std::vector<double>& column(const std::string& name) const {
    const int k = index(name);
    if (k < 0) {
      std::string have;
      for (const auto& n : names) have.append(have.empty() ? "" : ", ").append(n);
      throw CsvError(path, 1, 0, "missing column '" + name + "' (the header has: " + have + ")");
    }
    return columns[static_cast<std::size_t>(k)];
  }
};

inline CsvTable read_csv(const std::string& path) {
  CsvReader reader(path);
  CsvTable table;
  table.path = path;
  table.names = reader.names();
  table.columns.resize(table.names.size());
  std::vector<double> row;
  while (reader.next(row)) {
    for (std::size_t k = 0; k < row.size(); ++k) table.columns[k].push_back(row[k]);
    table.lines.push_back(reader.line());
  }
  return table;
}

// Checks that column `name` of `table` exists, has at least `min_rows` rows and strictly increases.
inline void require_increasing(const CsvTable& table, const std::string& name, std::size_t min_rows = 2) {
  const auto& t = table.column(name);
  if (t.size() < min_rows)
    throw CsvError(table.path, table.lines.empty() ? 1 : table.lines.back(), 0,
                   "expected at least " + std::to_string(min_rows) + " data rows, got " + std::to_string(t.size()));
  for (std::size_t r = 1; r < t.size(); ++r) {
    if (t[r] == t[r - 1])
      throw CsvError(table.path, table.lines[r], 0,
                     "column '" + name + "': duplicate time " + detail::number_text(t[r]) + " (also on line " +
                         std::to_string(table.lines[r - 1]) + "); expected strictly increasing times");
    if (t[r] < t[r - 1])
      throw CsvError(table.path, table.lines[r], 0,
                     "column '" + name + "': time " + detail::number_text(t[r]) + " is before the previous row's " +
                         detail::number_text(t[r - 1]) + "; expected strictly increasing times");
  }
}

}  // namespace omnigen
