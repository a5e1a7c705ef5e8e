// libFuzzer target for the CSV log reader (runtime/omnigen/csv.hpp): any bytes become a file that read_csv and
// require_increasing("t") read, as omnisim and fit do with a log. A bad file must end in omnigen::CsvError; any
// other exception, a crash, a sanitizer report or a hang is a bug. The reader takes a path, so each input is
// written to one temporary file per process.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include <omnigen/csv.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/omnigen_fuzz_csv_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const omnigen::CsvTable table = omnigen::read_csv(path);
    if (table.has("t")) omnigen::require_increasing(table, "t");
    for (const auto& name : table.names) (void)table.column(name);
  } catch (const omnigen::CsvError&) {
  }
  return 0;
}
