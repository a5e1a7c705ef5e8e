// Errors that users see: bad input (exit status 2) names the file, line, column, field and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace omnigen {

// A place in an input file; line and column are 1-based, 0 when unknown.
struct SourcePos {
  std::string file;
  int line = 0;
  int column = 0;
};

// Bad input: a spec, a log or a command line the user has to fix. The CLI prints what() and exits with 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourcePos pos, std::string field, std::string message);
  const SourcePos& pos() const { return pos_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  SourcePos pos_;
  std::string field_;
  std::string message_;
};

// "file:line:column: error: field 'f': message" (parts omitted when unknown).
std::string format_input_error(const SourcePos& pos, const std::string& field, const std::string& message);

}  // namespace omnigen
