find_package(GTest REQUIRED)
include(GoogleTest)

# Laid out like src/: tests/<stage>/<topic>_test.cc, the shared support headers in tests/ itself.
file(GLOB_RECURSE AEROBAT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER AEROBAT_TEST_SOURCES EXCLUDE REGEX ".*/tests/fuzz/.*")
add_executable(aerobat_tests ${AEROBAT_TEST_SOURCES})
target_include_directories(aerobat_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aerobat_tests PRIVATE aerobat aerobat_commands aerobat_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(aerobat_tests PRIVATE
  AEROBAT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AEROBAT_CLI_PATH="$<TARGET_FILE:aerobat_cli>"
  AEROBAT_STAGE_TABLE_PATH="${PROJECT_BINARY_DIR}/aerobat_stages.txt")
add_dependencies(aerobat_tests aerobat_cli)
gtest_discover_tests(aerobat_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
# The committed report's regression test reruns the whole pipeline: in the Release build only (under
# the sanitizers it would take many minutes and test nothing the other tests do not).
if(AEROBAT_SANITIZE)
  target_compile_definitions(aerobat_tests PRIVATE AEROBAT_SANITIZE_BUILD=1)
endif()
