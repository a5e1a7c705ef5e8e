// omnisim's CSV output, streamed row by row into an AtomicFile (omnigen/atomic_file.hpp) that becomes -o only when
// the run has succeeded (an error or an interrupt leaves no half-written file); without -o the rows go to stdout.
// With --plot the figure is drawn from the finished temporary file before it is renamed.
#pragma once

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "omnigen/atomic_file.hpp"
#include "options.hpp"
#include "plot.hpp"

namespace omnisim {

class CsvOutput {
 public:
  CsvOutput(const Options& o, const std::string& title) : title_(title) {
    if (o.count("--plot")) plot_ = o.at("--plot"), check_plot_path(plot_);
    if (o.count("-o")) target_ = o.at("-o");
    if (target_.empty() && plot_.empty()) return;  // stdout only
    // Without -o the rows wait in a scratch file for the figure and are then copied to stdout (never renamed).
    const std::filesystem::path to = target_.empty() ? std::filesystem::temp_directory_path() / "omnisim" : std::filesystem::path(target_);
    try {
      file_.emplace(to);
    } catch (const std::runtime_error&) {
      throw UserError("-o: cannot write '" + (target_.empty() ? omnigen::AtomicFile::temporary_for(to).string() : target_) +
                     "' (does its folder exist?)");
    }
  }
  CsvOutput(const CsvOutput&) = delete;
  CsvOutput& operator=(const CsvOutput&) = delete;

  std::ostream& out() { return file_ ? file_->stream() : std::cout; }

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
    if (!file_) return;
    try {
      file_->close();
    } catch (const std::runtime_error&) {
      throw UserError("-o: cannot write '" + target_ + "'");
    }
    const std::string rows = file_->temporary().string();
    if (!plot_.empty()) plot_csv(rows, columns_, plot_, title_);
    if (target_.empty()) {
      std::ifstream in(rows, std::ios::binary);
      std::cout << in.rdbuf();
      return;
    }
    try {
      file_->commit();
    } catch (const std::runtime_error& e) {
      throw UserError(std::string("-o: ") + e.what());
    }
  }

 private:
  std::string title_, plot_, target_;
  std::optional<omnigen::AtomicFile> file_;  // with -o or --plot; removed unless committed
  std::vector<std::string> columns_;
};

}  // namespace omnisim
