// Reading CSV files with a header row of names (docs/conventions.md section 2): logs, input series, pose trajectories.
//
// CsvReader streams a file row by row (the text is never held whole, so a 1 GB log costs one line of memory);
// read_csv() collects every column into a CsvTable. Every error is a UserError (omnigen/user_error.hpp) that names
// file:line:column, the column's name, and what was expected. Accepted quietly: a UTF-8 byte-order mark, CRLF line ends, blank lines,
// spaces around fields, and lines starting with '#' (comments).
//
// CsvFormat describes other loggers' files: the delimiter (',' by default; ';', tab, '|'), and several header
// rows (e.g. description / unit / name, the Festo Robotino logs) of which one holds the column names; the
// others are skipped (an all-numeric one is an error: the file has fewer header rows than said). A names row
// that ends with the delimiter ("t;x;") marks a trailing delimiter on every line: one is dropped from each row.
#pragma once

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "omnigen/user_error.hpp"

namespace omnigen {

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
inline void split(std::string_view line, std::vector<std::string_view>& fields, std::vector<long>& columns, char delimiter = ',') {
  fields.clear();
  columns.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(delimiter, start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    fields.push_back(trim(raw));
    columns.push_back(static_cast<long>(start + lead + 1));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

// A number in full, or false; `range` tells a number that does not fit a double (1e400) from text.
inline bool parse_double(std::string_view s, double& v, bool* range = nullptr) {
  if (s.size() > 1 && s.front() == '+' && (std::isdigit(static_cast<unsigned char>(s[1])) || s[1] == '.')) s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (range) *range = ec == std::errc::result_out_of_range && end == s.data() + s.size();
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

// At most 60 characters of `s`, for messages.
inline std::string shown(std::string_view s) {
  return s.size() <= 60 ? std::string(s) : std::string(s.substr(0, 57)) + "...";
}

}  // namespace detail

// How a file lays out its header and fields. The default is the plain form: ',' and one row of names.
struct CsvFormat {
  char delimiter = ',';
  int header_rows = 1;  // rows before the data (comment and blank lines not counted)
  int names_row = 1;    // the one of them (1-based) that holds the column names

  // The delimiters a format may use; the others would clash with numbers, comments or the trimmed spaces.
  static bool valid_delimiter(char c) { return c == ',' || c == ';' || c == '\t' || c == '|'; }
  // "comma-separated", "semicolon-separated", ... for messages.
  std::string separated() const {
    switch (delimiter) {
      case ',': return "comma-separated";
      case ';': return "semicolon-separated";
      case '\t': return "tab-separated";
      default: return std::string("'").append(1, delimiter).append("'-separated");
    }
  }
};

class CsvReader {
 public:
  explicit CsvReader(std::string path, CsvFormat format = {})
      : path_(std::move(path)), format_(format), in_(path_, std::ios::binary) {
    if (!CsvFormat::valid_delimiter(format_.delimiter))
      throw std::invalid_argument(std::string("CsvFormat: delimiter '").append(1, format_.delimiter).append("' (expected ',', ';', tab or '|')"));
    if (format_.header_rows < 1 || format_.names_row < 1 || format_.names_row > format_.header_rows)
      throw std::invalid_argument("CsvFormat: expected 1 <= names_row <= header_rows, got names_row " + std::to_string(format_.names_row) +
                                  ", header_rows " + std::to_string(format_.header_rows));
    if (!in_) throw UserError({path_, 0, 0}, "cannot open the file for reading");
    const bool plain = format_.header_rows == 1;
    std::string text, names_text;
    for (int row = 1; row <= format_.header_rows; ++row) {
      if (!next_line(text)) {
        if (row == 1)
          throw UserError({path_, 1, 1}, "the file is empty; expected a header row of column names (e.g. t,tau_fl,...)");
        throw UserError({path_, line_ + 1, 0},
                       "the file ends after " + std::to_string(row - 1) + " of its " + std::to_string(format_.header_rows) +
                           " header rows; expected " + (row <= format_.names_row ? "the row of column names (row " : "header row ") +
                           std::to_string(row <= format_.names_row ? format_.names_row : row) + ") and data rows");
      }
      // Old Mac line ends (CR alone) would make the whole file one header line.
      if (const std::size_t cr = text.find('\r'); cr != std::string::npos)
        throw UserError({path_, line_, static_cast<long>(cr + 1)},
                       "line ends are a bare carriage return (CR); expected LF or CRLF line ends");
      if (row == format_.names_row) {
        header_line_ = line_;
        names_text = text;
        continue;
      }
      // A description or unit row. All numbers: the file has fewer header rows than the format says.
      detail::split(text, fields_, columns_, format_.delimiter);
      bool numbers = true;
      for (const auto& f : fields_) {
        double ignored;
        numbers = numbers && (f.empty() || detail::parse_double(f, ignored));
      }
      if (numbers)
        throw UserError({path_, line_, 1},
                       "header row " + std::to_string(row) + " of " + std::to_string(format_.header_rows) + " is '" +
                           detail::shown(detail::trim(text)) + "': expected a description or unit row, got numbers (does the file have " +
                           std::to_string(format_.header_rows) + " header rows?)");
    }
    detail::split(names_text, fields_, columns_, format_.delimiter);
    // "t;x;": a trailing delimiter on the names row means one on every row, not an empty last column.
    if (fields_.size() > 1 && fields_.back().empty()) {
      trailing_ = true;
      fields_.pop_back();
      columns_.pop_back();
    }
    header_columns_ = columns_;
    // One name holding another delimiter: the file is separated differently from what the format says.
    if (fields_.size() == 1)
      for (const char c : {',', ';', '\t', '|'})
        if (c != format_.delimiter && fields_[0].find(c) != std::string_view::npos) {
          const std::string d = c == '\t' ? std::string("a tab") : std::string("'").append(1, c).append("'");
          throw UserError({path_, header_line_, columns_[0] + static_cast<long>(fields_[0].find(c))},
                         "the names row is one column holding " + d + ": expected " + format_.separated() + " names (for a " +
                             CsvFormat{c, 1, 1}.separated() + " file, set the delimiter to " + d + ")");
        }
    std::set<std::string> seen;
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      const std::string name(fields_[k]);
      double ignored;
      if (name.empty()) throw UserError({path_, header_line_, columns_[k]}, "empty column name in the header row");
      if (detail::parse_double(name, ignored))
        throw UserError({path_, header_line_, columns_[k]},
                       (plain ? std::string("the first row is '") : "header row " + std::to_string(format_.names_row) + " is '") +
                           detail::shown(detail::trim(names_text)) +
                           (plain ? "': expected a header row of column names (e.g. t,tau_fl,...), got a number"
                                  : "': expected the row of column names, got a number"));
      if (!seen.insert(name).second)
        throw UserError({path_, header_line_, columns_[k]}, "column '" + detail::shown(name) + "' appears twice in the header");
      names_.push_back(name);
    }
  }

  const std::string& path() const { return path_; }
  const CsvFormat& format() const { return format_; }
  const std::vector<std::string>& names() const { return names_; }
  long line() const { return line_; }                     // line of the row last read
  long header_line() const { return header_line_; }
  long column(std::size_t k) const { return columns_[k]; }  // where field k of that row starts
  long header_column(std::size_t k) const { return header_columns_[k]; }  // where name k starts in the header

  // The next data row; false at the end of the file.
  bool next(std::vector<double>& row) {
    std::string text;
    if (!next_line(text)) return false;
    detail::split(text, fields_, columns_, format_.delimiter);
    if (trailing_ && fields_.size() > 1 && fields_.back().empty()) fields_.pop_back(), columns_.pop_back();
    if (fields_.size() != names_.size())  // at the first extra field, or at the end of a short line
      throw UserError({path_, line_, fields_.size() > names_.size() ? columns_[names_.size()] : static_cast<long>(text.size()) + 1},
                     "expected " + std::to_string(names_.size()) + " " + format_.separated() + " fields (as in the header" +
                         (trailing_ ? std::string(", and a trailing '").append(1, format_.delimiter).append("'") : std::string()) +
                         "), got " + std::to_string(fields_.size()));
    row.resize(names_.size());
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      bool range = false;
      if (!detail::parse_double(fields_[k], row[k], &range))
        throw UserError({path_, line_, columns_[k]},
                       "column '" + names_[k] + "': expected a " + (range ? "number within the range of a double" : "number") +
                           ", got '" + detail::shown(fields_[k]) + "'");
      if (!std::isfinite(row[k]))
        throw UserError({path_, line_, columns_[k]},
                       "column '" + names_[k] + "': expected a finite number, got '" + detail::shown(fields_[k]) + "'");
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
  CsvFormat format_;
  std::ifstream in_;
  long line_ = 0, header_line_ = 0;
  bool trailing_ = false;
  std::vector<std::string> names_;
  std::vector<std::string_view> fields_;
  std::vector<long> columns_;
  std::vector<long> header_columns_;
};

// A whole CSV file, column by column, with the file line of every row (for errors found later).
struct CsvTable {
  std::string path;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[k][row]
  std::vector<long> lines;                   // lines[row]
  std::vector<long> name_columns;            // where names[k] starts in the header row
  long header_line = 1;                      // the names row's line (after comments, blank lines, other header rows)
  CsvFormat format;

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
      throw UserError({path, header_line, 0}, "missing column '" + name + "' (the header has: " + have + ")");
    }
    return columns[static_cast<std::size_t>(k)];
  }
};

// An empty table with the reader's header (names, where they are): to be filled by append_rows.
inline CsvTable table_header(const CsvReader& reader) {
  CsvTable table;
  table.path = reader.path();
  table.format = reader.format();
  table.names = reader.names();
  table.header_line = reader.header_line();
  for (std::size_t k = 0; k < table.names.size(); ++k) table.name_columns.push_back(reader.header_column(k));
  table.columns.resize(table.names.size());
  return table;
}

// Appends up to `max_rows` rows from the reader; false once the file is exhausted (streaming in chunks: a long
// input series is simulated chunk by chunk, never held whole).
inline bool append_rows(CsvReader& reader, CsvTable& table, std::size_t max_rows = static_cast<std::size_t>(-1)) {
  std::vector<double> row;
  for (std::size_t n = 0; n < max_rows; ++n) {
    if (!reader.next(row)) return false;
    for (std::size_t k = 0; k < row.size(); ++k) table.columns[k].push_back(row[k]);
    table.lines.push_back(reader.line());
  }
  return true;
}

inline CsvTable read_csv(const std::string& path, const CsvFormat& format = {}) {
  CsvReader reader(path, format);
  CsvTable table = table_header(reader);
  append_rows(reader, table);
  return table;
}

// Where field k of data row `row` of `table` starts (1-based column), for an error found after reading: the
// table keeps only the line of each row, so that line is read again. 0 if the file changed meanwhile.
inline long field_column(const CsvTable& table, std::size_t row, std::size_t k) {
  if (row >= table.lines.size() || k >= table.names.size()) return 0;
  std::ifstream in(table.path, std::ios::binary);
  std::string text;
  for (long line = 1; line <= table.lines[row]; ++line)
    if (!std::getline(in, text)) return 0;
  if (table.lines[row] == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  std::vector<std::string_view> fields;
  std::vector<long> columns;
  detail::split(text, fields, columns, table.format.delimiter);
  return k < columns.size() ? columns[k] : 0;
}

// Checks that column `name` of `table` exists, has at least `min_rows` rows and strictly increases.
inline void require_increasing(const CsvTable& table, const std::string& name, std::size_t min_rows = 2) {
  const auto& t = table.column(name);
  if (t.size() < min_rows)
    throw UserError({table.path, table.lines.empty() ? 1 : table.lines.back(), 0},
                   "expected at least " + std::to_string(min_rows) + " data rows, got " + std::to_string(t.size()));
  const auto k = static_cast<std::size_t>(table.index(name));
  for (std::size_t r = 1; r < t.size(); ++r) {
    if (t[r] == t[r - 1])
      throw UserError({table.path, table.lines[r], field_column(table, r, k)},
                     "column '" + name + "': duplicate time " + detail::number_text(t[r]) + " (also on line " +
                         std::to_string(table.lines[r - 1]) + "); expected strictly increasing times");
    if (t[r] < t[r - 1])
      throw UserError({table.path, table.lines[r], field_column(table, r, k)},
                     "column '" + name + "': time " + detail::number_text(t[r]) + " is before the previous row's " +
                         detail::number_text(t[r - 1]) + "; expected strictly increasing times");
  }
}

}  // namespace omnigen
