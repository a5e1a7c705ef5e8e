// omnisim's CSV output, streamed row by row into a temporary file that becomes -o by a rename only when the run
// has succeeded (an error or an interrupt leaves no half-written file); without -o the rows go to stdout. With
// --plot the figure is drawn from the finished temporary file before it is renamed.
#pragma once

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "options.hpp"
#include "plot.hpp"

namespace omnisim {

class CsvOutput {
 public:
  CsvOutput(const Options& o, const std::string& title) : title_(title) {
    if (o.count("--plot")) plot_ = o.at("--plot"), check_plot_path(plot_);
    if (o.count("-o")) target_ = o.at("-o");
    if (target_.empty() && plot_.empty()) return;  // stdout only
    tmp_ = (target_.empty() ? (std::filesystem::temp_directory_path() / "omnisim").string() : target_) + ".tmp." +
           std::to_string(::getpid());
    file_.open(tmp_, std::ios::binary);
    if (!file_) throw BadInput("-o: cannot write '" + (target_.empty() ? tmp_ : target_) + "' (does its folder exist?)");
  }
  CsvOutput(const CsvOutput&) = delete;
  CsvOutput& operator=(const CsvOutput&) = delete;
  ~CsvOutput() {
    if (!tmp_.empty()) std::remove(tmp_.c_str());
  }

  std::ostream& out() { return tmp_.empty() ? std::cout : static_cast<std::ostream&>(file_); }

  // Column names are identifiers (the model's names, validated by the spec reader, with fixed prefixes): no
  // delimiter, quote, newline or spreadsheet formula (=, +, -, @) can reach the file (docs/security.md).
  void header(const std::vector<std::string>& columns) {
    for (const auto& c : columns)
      if (c.empty() || c.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos ||
          std::isdigit(static_cast<unsigned char>(c[0])))
        throw std::logic_error("CSV column name '" + c + "' is not an identifier");
    columns_ = columns;
    for (size_t k = 0; k < columns.size(); ++k) out() << (k ? "," : "") << columns[k];
    out() << "\n";
  }

  // Completes the output: the figure, then -o (rename) or stdout (copy).
  void finish() {
    if (tmp_.empty()) return;
    file_.close();
    if (!file_) throw BadInput("-o: cannot write '" + target_ + "'");
    if (!plot_.empty()) plot_csv(tmp_, columns_, plot_, title_);
    if (target_.empty()) {
      std::ifstream in(tmp_, std::ios::binary);
      std::cout << in.rdbuf();
      return;
    }
    std::error_code ec;
    std::filesystem::rename(tmp_, target_, ec);
    if (ec) throw BadInput("-o: cannot write '" + target_ + "': " + ec.message());
    tmp_.clear();
  }

 private:
  std::string title_, plot_, target_, tmp_;
  std::ofstream file_;
  std::vector<std::string> columns_;
};

}  // namespace omnisim
