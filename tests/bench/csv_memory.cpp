// Peak memory of reading a big log (not part of the test suite): run under /usr/bin/time -v.
//   csv_memory stream FILE   CsvReader row by row (what a streaming consumer pays)
//   csv_memory table FILE    read_csv: every column in memory (what omnisim/fit pay today)
// Prints the rows read and a checksum so the work cannot be optimised away.
#include <cstdio>
#include <cstring>
#include <omnigen/csv.hpp>

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  double sum = 0;
  std::size_t rows = 0;
  try {
    if (std::strcmp(argv[1], "stream") == 0) {
      omnigen::CsvReader reader(argv[2]);
      std::vector<double> row;
      while (reader.next(row)) {
        sum += row[0];
        ++rows;
      }
    } else {
      const omnigen::CsvTable t = omnigen::read_csv(argv[2]);
      rows = t.rows();
      for (double v : t.columns[0]) sum += v;
    }
  } catch (const omnigen::UserError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf("rows %zu checksum %.6g\n", rows, sum);
  return 0;
}
