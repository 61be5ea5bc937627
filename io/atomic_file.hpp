#pragma once
/// Output files that are never left half-written: content goes to a temporary file in the
/// same directory, which is renamed over the target only once it is complete.

#include <functional>
#include <ostream>
#include <string>

namespace fprm {

/// Calls `write` with a stream to a temporary sibling of `path`, then renames it to `path`.
/// If `write` throws or the stream fails, the temporary is removed, `path` is untouched and the
/// error propagates (stream failures as InputError naming `path`). `binary` opens in binary mode.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary = false);

/// Removes the temporary of the atomic write in progress, if any: for a signal handler that
/// ends the process (async-signal-safe; only unlink() is called).
void remove_unfinished_temporary() noexcept;

/// Convenience for text already in memory.
void write_text_file_atomically(const std::string& path, const std::string& text);

}  // namespace fprm
