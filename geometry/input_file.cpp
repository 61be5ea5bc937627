#include "fprm/geometry/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "fprm/geometry/input_error.hpp"

namespace fprm {

namespace {

/// A file descriptor opened for reading, closed on scope exit.
class ReadOnlyFile {
 public:
  explicit ReadOnlyFile(const std::string& path)
      : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
    if (fd_ < 0) throw InputError(path, "", "", open_failure(errno));
  }
  ~ReadOnlyFile() { ::close(fd_); }
  ReadOnlyFile(const ReadOnlyFile&) = delete;
  ReadOnlyFile& operator=(const ReadOnlyFile&) = delete;
  int fd() const { return fd_; }

 private:
  static std::string open_failure(int error) {
    switch (error) {
      case ENOENT:
        return "no such file";
      case ELOOP:
        return "cannot be opened: too many levels of symbolic links (a link loop?)";
      case EACCES:
        return "cannot be opened: permission denied";
      case ENOTDIR:
        return "cannot be opened: a component of the path is not a directory";
      default:
        return std::string("cannot be opened: ") + std::strerror(error);
    }
  }
  int fd_;
};

std::string not_regular(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory, not a file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "is a device, not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

std::uintmax_t checked_size(const ReadOnlyFile& file, const std::string& path,
                            std::uintmax_t max_bytes) {
  struct stat status {};
  if (::fstat(file.fd(), &status) != 0)
    throw InputError(path, "", "", std::string("cannot be examined: ") + std::strerror(errno));
  if (!S_ISREG(status.st_mode)) throw InputError(path, "", "", not_regular(status.st_mode));
  const auto size = static_cast<std::uintmax_t>(status.st_size);
  if (size > max_bytes)
    throw InputError(path, "", "",
                     "is " + std::to_string(size) + " bytes, more than the " +
                         std::to_string(max_bytes) + " accepted for this kind of file");
  return size;
}

}  // namespace

std::uintmax_t require_regular_file(const std::string& path, std::uintmax_t max_bytes) {
  const ReadOnlyFile file(path);
  return checked_size(file, path, max_bytes);
}

std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes) {
  const ReadOnlyFile file(path);
  const std::uintmax_t size = checked_size(file, path, max_bytes);
  std::string content(static_cast<std::size_t>(size), '\0');
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t got = ::read(file.fd(), content.data() + done, content.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0)
      throw InputError(path, "", "", std::string("reading failed: ") + std::strerror(errno));
    if (got == 0) break;  // the file shrank while being read: keep what is there
    done += static_cast<std::size_t>(got);
  }
  content.resize(done);
  return content;
}

}  // namespace fprm
