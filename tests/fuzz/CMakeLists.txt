# libFuzzer targets, one per parser (docs/testing.md). Built only with -DAEROBAT_FUZZ=ON and clang.
# They link their own copy of the library without the report, the viewer, the identification's solver
# and the CLI's commands (the parsers need none of them; the flight-log reader is
# identification/flight_log.cc, and identify.cc alone takes minutes to compile instrumented), built
# with the aerobat_warnings flags for fuzzing.
set(AEROBAT_FUZZ_SOURCES ${AEROBAT_SOURCES})
list(FILTER AEROBAT_FUZZ_SOURCES EXCLUDE REGEX ".*/src/(report|viz)/.*")
list(FILTER AEROBAT_FUZZ_SOURCES EXCLUDE REGEX ".*/src/identification/identify\\.cc$")

add_library(aerobat_fuzz_parsers STATIC ${AEROBAT_FUZZ_SOURCES})
target_include_directories(aerobat_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(aerobat_fuzz_parsers
  PUBLIC Eigen3::Eigen aerobat_warnings Ceres::ceres NLopt::nlopt yaml-cpp CLI11::CLI11 ${SuiteSparse_LIBRARIES})
# The definitions the top-level CMakeLists.txt gives src/io/data_dir.cc as source properties, which do not
# reach a target of this directory.
target_compile_definitions(aerobat_fuzz_parsers PRIVATE AEROBAT_VERSION="${PROJECT_VERSION}"
  AEROBAT_BUILD_TREE_DIR="${PROJECT_BINARY_DIR}" AEROBAT_SOURCE_TREE_DIR="${PROJECT_SOURCE_DIR}")

set(AEROBAT_FUZZ_TARGETS planform scenario coefficients flight_log runs_file cli_range section_table tuned_gains
  tune_journal)
foreach(target IN LISTS AEROBAT_FUZZ_TARGETS)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_include_directories(${target}_fuzz PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target}_fuzz PRIVATE aerobat_fuzz_parsers)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
endforeach()
