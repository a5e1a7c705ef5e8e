// The C definition of the model table (runtime/omnigen/model_table.h, the one source), as text: every generated
// header ends with it. The build turns the file into a string (generator/CMakeLists.txt, model_table_text.cpp.in).
#pragma once

namespace omnigen::emit {

extern const char* const kModelTableDefinition;

}  // namespace omnigen::emit
