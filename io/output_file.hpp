#pragma once
/// Checks that commands make on their output files before doing any work, so that a typo can
/// never destroy an input or a device, and a refused run costs nothing.

#include <string>
#include <vector>

namespace fprm {

/// Throws InputError naming `flag` and `path` when `path` exists but is not a regular file (a
/// directory, a device such as /dev/full, a FIFO), or is the same file as one of `inputs` (by
/// device and inode when both exist, else by normalized absolute path), or when its directory
/// does not exist. Inputs that are empty strings are skipped.
void require_safe_output(const std::string& path, const std::string& flag,
                         const std::vector<std::string>& inputs);

/// True when `a` and `b` name the same file (see require_safe_output).
bool same_file(const std::string& a, const std::string& b);

}  // namespace fprm
