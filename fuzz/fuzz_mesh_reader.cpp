// read_mesh on arbitrary bytes as a file of one format (FPRM_FUZZ_EXTENSION: .off, .ply, .obj
// or .stl). Bad input must end as an InputError; anything else is a bug.

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/mesh_reader.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    fprm::read_mesh(fprm::fuzz::input_file(data, size, std::string("input") + FPRM_FUZZ_EXTENSION));
  } catch (const fprm::InputError&) {
  }
  return 0;
}
