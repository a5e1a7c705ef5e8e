// Files written whole or not at all: the content goes to a temporary beside the target (same folder, so the same
// file system) and becomes the target by a rename, so an error or an interrupt never leaves a half-written output.
// Both programs write every user-visible file through it (omnigen's headers, omnisim's CSV and fit outputs).
// The header sits under omnigen/ so that `#include "omnigen/atomic_file.hpp"` names it from either program.
#pragma once

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

namespace omnigen {

// An output being written: stream() into the temporary, then commit() renames it to the target. Destroyed
// without a commit (an error on the way), it removes the temporary and leaves the target as it was.
// Errors are std::runtime_error("cannot write '<target>'"), with ": <reason>" when the rename fails.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);  // opens the temporary; throws if it cannot
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ostream& stream() { return out_; }
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }  // complete once close() returned
  // Flushes and closes the temporary (for reading it back before the commit); throws if the writing failed.
  void close();
  // close(), then the rename onto the target.
  void commit();

  // Where the temporary of `target` goes: "<target>.tmp.<pid>".
  static std::filesystem::path temporary_for(const std::filesystem::path& target);

 private:
  std::filesystem::path target_, temporary_;
  std::ofstream out_;
  bool committed_ = false, failed_ = false;
};

// The whole content at once: AtomicFile(path), the content, commit().
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace omnigen
