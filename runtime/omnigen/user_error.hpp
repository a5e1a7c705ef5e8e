// Bad input that the user has to fix: a spec, a log, a mapping, an input CSV or a command line. One type for both
// programs and the libraries (the spec reader, the CSV and log readers, the fit), one text: the compilers'
// "file:line:column: error: field 'f': message". The programs print it and exit with status 2 (docs/cli.md).
// Header-only and here, beside the CSV reader that throws it, because every target (the runtime, the generator,
// the fit library, an installed consumer) already sees the runtime's headers.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace omnigen {

// A place in an input file; line and column are 1-based, 0 when unknown. No file: the command line.
struct SourcePos {
  std::string file;
  long line = 0;
  long column = 0;
};

// "file:line:column: error: field 'f': message", parts omitted when unknown; without a file "error: message".
inline std::string format_user_error(const SourcePos& pos, const std::string& field, const std::string& message) {
  std::string s;
  if (!pos.file.empty()) {
    s = pos.file;
    if (pos.line > 0) {
      s += ':' + std::to_string(pos.line);
      if (pos.column > 0) s += ':' + std::to_string(pos.column);
    }
    s += ": ";
  }
  s += "error: ";
  if (!field.empty()) s += "field '" + field + "': ";
  return s + message;
}

class UserError : public std::runtime_error {
 public:
  UserError(SourcePos pos, std::string field, std::string message)
      : std::runtime_error(format_user_error(pos, field, message)),
        pos_(std::move(pos)), field_(std::move(field)), message_(std::move(message)) {}
  UserError(SourcePos pos, std::string message) : UserError(std::move(pos), std::string(), std::move(message)) {}
  // About the command line (no file): "--dt: expected a finite number, got 'x'".
  explicit UserError(std::string message) : UserError(SourcePos{}, std::string(), std::move(message)) {}

  const SourcePos& pos() const { return pos_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

  // The line a program prints: what() when it names a file, else what() after the program's name, as compilers
  // do ("omnisim plan: error: --dt: expected ...").
  std::string report(const std::string& program) const {
    return pos_.file.empty() ? program + ": " + what() : std::string(what());
  }

 private:
  SourcePos pos_;
  std::string field_;
  std::string message_;
};

}  // namespace omnigen
