#include "spec/error.hpp"

#include <sstream>

namespace omnigen {

std::string format_input_error(const SourcePos& pos, const std::string& field, const std::string& message) {
  std::ostringstream s;
  s << (pos.file.empty() ? std::string("<input>") : pos.file);
  if (pos.line > 0) {
    s << ':' << pos.line;
    if (pos.column > 0) s << ':' << pos.column;
  }
  s << ": error: ";
  if (!field.empty()) s << "field '" << field << "': ";
  s << message;
  return s.str();
}

InputError::InputError(SourcePos pos, std::string field, std::string message)
    : std::runtime_error(format_input_error(pos, field, message)),
      pos_(std::move(pos)),
      field_(std::move(field)),
      message_(std::move(message)) {}

}  // namespace omnigen
