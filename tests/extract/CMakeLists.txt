# tests/extract: extract/ tested as numerics and end to end through its executables (docs/extract.md).
find_package(CGAL REQUIRED)
get_filename_component(SEDSPH_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

add_executable(extract_tests
  alpha_complex_test.cpp   # includes CGAL/Alpha_shape_2.h: the reference the fast path is checked against
  bad_input_test.cpp
  command.cpp
  curve_test.cpp
  dam_break_d38_test.cpp
  experiment_test.cpp
  geometry_checks.cpp
  input_fuzz_test.cpp      # fuzzed frames, .pvd, experiment and WebPlotDigitizer files
  norms_test.cpp
  pieces_test.cpp          # the parallel form: a .pvtu and its pieces
  profile_cli_test.cpp
  report_cli_test.cpp
  synthetic.cpp
)
target_link_libraries(extract_tests PRIVATE sedsph_extract CGAL::CGAL GTest::gtest_main)
target_include_directories(extract_tests PRIVATE ${SEDSPH_SOURCE_ROOT}/tests/support)  # mutate.hpp (header only)
target_compile_definitions(extract_tests PRIVATE
  EXTRACT_PROFILE_EXE="$<TARGET_FILE:extract-profile>"
  EXTRACT_REPORT_EXE="$<TARGET_FILE:extract-report>"
  SEDSPH_SOURCE_DIR="${SEDSPH_SOURCE_ROOT}")
add_dependencies(extract_tests extract-profile extract-report)
gtest_discover_tests(extract_tests PROPERTIES LABELS extract)
