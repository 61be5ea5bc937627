#include "fprm/io/output_file.hpp"

#include <sys/stat.h>

#include <filesystem>

#include "fprm/geometry/input_error.hpp"

namespace fprm {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) {
  struct stat first {
  }, second{};
  if (::stat(a.c_str(), &first) == 0 && ::stat(b.c_str(), &second) == 0)
    return first.st_dev == second.st_dev && first.st_ino == second.st_ino;
  std::error_code error_a, error_b;
  const fs::path normal_a = fs::weakly_canonical(fs::absolute(a), error_a);
  const fs::path normal_b = fs::weakly_canonical(fs::absolute(b), error_b);
  return !error_a && !error_b && normal_a == normal_b;
}

void require_safe_output(const std::string& path, const std::string& flag,
                         const std::vector<std::string>& inputs) {
  if (path.empty()) throw InputError("", flag, "\"\"", "must name a file to write");
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0 && !S_ISREG(status.st_mode))
    throw InputError("", flag, path,
                     S_ISDIR(status.st_mode)
                         ? "is a directory; name the file to write"
                         : "exists and is not a regular file (a device or FIFO); refusing to "
                           "replace it");
  for (const std::string& input : inputs)
    if (!input.empty() && same_file(path, input))
      throw InputError("", flag, path,
                       "is the input file " + input + "; writing it would destroy the input");
  const fs::path directory = fs::path(path).parent_path();
  std::error_code error;
  if (!fs::is_directory(directory.empty() ? fs::path(".") : directory, error))
    throw InputError("", flag, path, "its directory " + directory.string() + " does not exist");
}

}  // namespace fprm
