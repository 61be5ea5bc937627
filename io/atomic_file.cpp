#include "io/atomic_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "geometry/input_error.hpp"

namespace fprm {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // The pid keeps concurrent writers of the same target from sharing a temporary.
  fs::path temporary = target;
  temporary += ".tmp." + std::to_string(::getpid());
  try {
    {
      std::ofstream out(temporary, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
      if (!out) throw InputError(path, "", "", "cannot open the file for writing");
      write(out);
      out.flush();
      if (!out) throw InputError(path, "", "", "writing failed (disk full?)");
    }
    std::error_code error;
    fs::rename(temporary, target, error);
    if (error)
      throw InputError(path, "", "",
                       "cannot move the finished file into place: " + error.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

void write_text_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace fprm
