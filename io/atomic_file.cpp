#include "fprm/io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "fprm/geometry/input_error.hpp"

namespace fprm {

namespace {

// The temporary being written, for remove_unfinished_temporary: a fixed buffer, as a signal
// handler may read it at any moment (set before the file is created, cleared once it is gone).
constexpr std::size_t kTemporaryCapacity = 4096;
char g_temporary[kTemporaryCapacity];
std::atomic<bool> g_temporary_set{false};

class TemporaryInFlight {
 public:
  explicit TemporaryInFlight(const std::string& path) {
    if (path.size() >= kTemporaryCapacity) return;
    std::memcpy(g_temporary, path.c_str(), path.size() + 1);
    g_temporary_set.store(true);
  }
  ~TemporaryInFlight() { g_temporary_set.store(false); }
  TemporaryInFlight(const TemporaryInFlight&) = delete;
  TemporaryInFlight& operator=(const TemporaryInFlight&) = delete;
};

}  // namespace

void remove_unfinished_temporary() noexcept {
  if (g_temporary_set.load()) ::unlink(g_temporary);
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  // rename() would replace a device node or FIFO by a regular file (as root, /dev/full).
  std::error_code status_error;
  const fs::file_status existing = fs::status(target, status_error);
  if (fs::exists(existing) && !fs::is_regular_file(existing))
    throw InputError(path, "", "", "exists and is not a regular file; refusing to replace it");
  // The pid keeps concurrent writers of the same target from sharing a temporary.
  fs::path temporary = target;
  temporary += ".tmp." + std::to_string(::getpid());
  const TemporaryInFlight in_flight(temporary.string());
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
