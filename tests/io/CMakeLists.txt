fprm_add_test_suite(fprm_io_tests
  SOURCES
    atomic_file_test.cpp
    json_reader_test.cpp
  LIBS fprm::io)
