#pragma once
// Mesh files written by the reader tests: text in a per-process temporary file, and the message a
// reader refuses it with.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fprm/geometry/input_error.hpp"

namespace fprm::test {

/// Writes `bytes` to a temporary file whose name ends in `name` (its extension picks the reader)
/// and returns its path.
inline std::string write_temp_mesh(const std::string& name, const std::string& bytes) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("fprm_mesh_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

/// The message of the InputError that `read(file)` throws for a file `name` holding `text`, or ""
/// if it reads.
template <typename Read>
std::string refusal(const std::string& name, const std::string& text, Read read) {
  const std::string file = write_temp_mesh(name, text);
  std::string message;
  try {
    read(file);
  } catch (const InputError& error) {
    message = error.what();
  }
  std::filesystem::remove(file);
  return message;
}

}  // namespace fprm::test
