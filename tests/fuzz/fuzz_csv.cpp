// libFuzzer target for the CSV log reader (runtime/omnigen/csv.hpp): any bytes become a file that read_csv and
// require_increasing("t") read, as omnisim and fit do with a log. A bad file must end in omnigen::UserError; any
// other exception, a crash, a sanitizer report or a hang is a bug. The reader takes a path, so each input is
// written to one in-memory file per process (memfd, read back through /proc/self/fd/N): a file under /tmp cost a
// truncate per input, which on a disk mounted with online discard waited for the device (about 300 inputs/s
// instead of thousands), and was left behind.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <omnigen/csv.hpp>

namespace {

int memory_file() {
  const int fd = ::memfd_create("omnigen_fuzz_csv", 0);
  if (fd < 0) {
    std::perror("fuzz_csv: memfd_create");
    std::abort();
  }
  return fd;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const int fd = memory_file();
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  if (::ftruncate(fd, 0) != 0) std::abort();
  for (size_t done = 0; done < size;) {
    const ssize_t n = ::pwrite(fd, data + done, size - done, static_cast<off_t>(done));
    if (n <= 0) std::abort();
    done += static_cast<size_t>(n);
  }
  try {
    const omnigen::CsvTable table = omnigen::read_csv(path);
    if (table.has("t")) omnigen::require_increasing(table, "t");
    for (const auto& name : table.names) (void)table.column(name);
  } catch (const omnigen::UserError&) {
  }
  return 0;
}
