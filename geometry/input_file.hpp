#pragma once
/// Opening input files the same careful way in every reader: only regular files are read
/// (following symbolic links), so a directory, a FIFO, a device or a link loop is a clear
/// InputError at once instead of a hang, a read of /dev/zero until memory runs out, or "no such
/// file".

#include <cstdint>
#include <string>

namespace fprm {

/// Throws InputError naming `path` unless it opens as a regular file of at most `max_bytes`
/// bytes; returns its size. Never blocks (a FIFO is refused without waiting for a writer).
std::uintmax_t require_regular_file(const std::string& path, std::uintmax_t max_bytes);

/// The whole content of `path`, after the checks of require_regular_file.
std::string read_regular_file(const std::string& path, std::uintmax_t max_bytes);

}  // namespace fprm
