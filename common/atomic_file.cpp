#include "omnigen/atomic_file.hpp"

#include <unistd.h>

#include <stdexcept>
#include <system_error>

namespace omnigen {

namespace fs = std::filesystem;

fs::path AtomicFile::temporary_for(const fs::path& target) {
  return target.string() + ".tmp." + std::to_string(::getpid());
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)), temporary_(temporary_for(target_)) {
  out_.open(temporary_, std::ios::binary);
  if (!out_) throw std::runtime_error("cannot write '" + target_.string() + "'");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void AtomicFile::close() {
  if (out_.is_open()) {
    out_.flush();
    const bool written = static_cast<bool>(out_);
    out_.close();
    failed_ = !written || !out_;
  }
  if (failed_) throw std::runtime_error("cannot write '" + target_.string() + "'");
}

void AtomicFile::commit() {
  close();
  // A failed rename (the target is a folder, another file system, ...) leaves the temporary to the destructor.
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) throw std::runtime_error("cannot write '" + target_.string() + "': " + ec.message());
  committed_ = true;
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  AtomicFile file(path);
  file.stream() << content;
  file.commit();
}

}  // namespace omnigen
