fprm_add_module(io
  SOURCES
    atomic_file.cpp
    json_reader.cpp
  HEADERS
    atomic_file.hpp
    json_reader.hpp
  PUBLIC_DEPS fprm::mechanics nlohmann_json::nlohmann_json)
