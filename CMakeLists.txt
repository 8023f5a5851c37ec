cmake_minimum_required(VERSION 3.20)
project(aerobat VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Aerodynamics and nonlinear control toolkit for aerobatic fixed-wing aircraft")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AEROBAT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AEROBAT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(AEROBAT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BUILD_SHARED_LIBS "Build libaerobat as a shared library (default: a static archive)" OFF)
option(AEROBAT_FUZZ "Build the libFuzzer targets of tests/fuzz under ASan + UBSan (needs clang++, docs/testing.md)" OFF)
if(AEROBAT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AEROBAT_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(NLopt REQUIRED)
# Debian's SuiteSparse 5 ships no CMake package; Ceres installs a finder beside its own config.
list(APPEND CMAKE_MODULE_PATH "${Ceres_DIR}")
find_package(SuiteSparse REQUIRED COMPONENTS CHOLMOD)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)

add_library(aerobat_warnings INTERFACE)
target_compile_options(aerobat_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(AEROBAT_SANITIZE)
  target_compile_options(aerobat_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(aerobat_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(AEROBAT_FUZZ)
  # The library carries libFuzzer's coverage instrumentation; the targets link the fuzzer's main.
  target_compile_options(aerobat_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=all)
  target_link_options(aerobat_warnings INTERFACE -fsanitize=address,undefined)
endif()

# The library: one target per stage of the pipeline, aerobat_<stage> built from src/<stage>/ with its
# headers in include/aerobat/<stage>/ (docs/architecture.md). Each stage links the earlier stages it
# reads from and nothing later, in the order of the data flow, and the table of those links is
# written to the build tree, where tests/layering_test.cc checks every #include against it: a header
# of a later stage included from an earlier one fails the tests. math/ is header-only and open to all.
add_library(aerobat_math INTERFACE)
target_include_directories(aerobat_math INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(aerobat_math INTERFACE cxx_std_17)
target_link_libraries(aerobat_math INTERFACE Eigen3::Eigen)
set(AEROBAT_STAGE_TABLE "# stage: the earlier stages whose headers it may include (CMakeLists.txt, aerobat_stage)\n")
set(AEROBAT_STAGE_TARGETS aerobat_math)
set(AEROBAT_SOURCES "")
# aerobat_stage(<stage> [TARGET <name>] [DIR <folder of the sources, default src>] SOURCES <globs under DIR>
#               READS <stages> PACKAGES <private packages>)
macro(aerobat_stage stage)
  cmake_parse_arguments(_stage "" "TARGET;DIR" "SOURCES;READS;PACKAGES" ${ARGN})
  if(NOT _stage_TARGET)
    set(_stage_TARGET aerobat_${stage})
  endif()
  if(NOT _stage_DIR)
    set(_stage_DIR src)
  endif()
  set(_stage_sources "")
  foreach(_pattern IN LISTS _stage_SOURCES)
    file(GLOB _found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${_stage_DIR}/${_pattern})
    list(APPEND _stage_sources ${_found})
  endforeach()
  add_library(${_stage_TARGET} ${_stage_sources})
  set(_stage_links aerobat_math)
  foreach(_read IN LISTS _stage_READS)
    list(APPEND _stage_links ${AEROBAT_TARGET_OF_${_read}})
  endforeach()
  target_link_libraries(${_stage_TARGET} PUBLIC ${_stage_links} PRIVATE $<BUILD_INTERFACE:aerobat_warnings> ${_stage_PACKAGES})
  target_compile_definitions(${_stage_TARGET} PRIVATE AEROBAT_VERSION="${PROJECT_VERSION}")
  set(AEROBAT_TARGET_OF_${stage} ${_stage_TARGET})
  if(_stage_DIR STREQUAL "src")
    list(APPEND AEROBAT_STAGE_TARGETS ${_stage_TARGET})
    list(APPEND AEROBAT_SOURCES ${_stage_sources})
  endif()
  string(REPLACE ";" " " _reads "${_stage_READS}")
  string(APPEND AEROBAT_STAGE_TABLE "${stage}: ${_reads}\n")
endmacro()
# error.h (InputError, NumericalError) belongs to io, the infrastructure every stage reads.
aerobat_stage(io SOURCES error.cc io/*.cc PACKAGES yaml-cpp)
aerobat_stage(geometry SOURCES geometry/*.cc READS io PACKAGES yaml-cpp)
aerobat_stage(aero SOURCES aero/*.cc READS geometry io PACKAGES Ceres::ceres yaml-cpp)
aerobat_stage(dynamics SOURCES dynamics/*.cc READS aero geometry io PACKAGES Ceres::ceres)
aerobat_stage(control SOURCES control/*.cc READS dynamics aero io PACKAGES Ceres::ceres NLopt::nlopt)
aerobat_stage(simulation SOURCES simulation/*.cc READS control dynamics aero geometry io PACKAGES yaml-cpp NLopt::nlopt)
aerobat_stage(identification SOURCES identification/*.cc READS simulation dynamics geometry io
              PACKAGES Ceres::ceres yaml-cpp ${SuiteSparse_LIBRARIES})
aerobat_stage(viz SOURCES viz/*.cc READS simulation geometry io PACKAGES yaml-cpp)
aerobat_stage(report SOURCES report/*.cc READS viz simulation dynamics aero geometry io)
# The command-line program (apps/aerobat/): its commands (apps/aerobat/cli/, private headers included as
# "cli/...", never installed) are the last stage of the table but not part of the library; the
# executable is apps/aerobat/main.cc alone.
set(_aerobat_shared_libs ${BUILD_SHARED_LIBS})
set(BUILD_SHARED_LIBS OFF)  # the commands are linked into the executable and the tests, never installed
aerobat_stage(cli TARGET aerobat_commands DIR apps/aerobat SOURCES cli/*.cc
              READS report viz identification simulation dynamics aero geometry io PACKAGES CLI11::CLI11 yaml-cpp)
set(BUILD_SHARED_LIBS ${_aerobat_shared_libs})
target_include_directories(aerobat_commands PUBLIC ${PROJECT_SOURCE_DIR}/apps/aerobat)
file(WRITE ${PROJECT_BINARY_DIR}/aerobat_stages.txt "${AEROBAT_STAGE_TABLE}")
# The whole library, aerobat::aerobat: every stage.
add_library(aerobat INTERFACE)
target_link_libraries(aerobat INTERFACE ${AEROBAT_STAGE_TARGETS})
add_library(aerobat::aerobat ALIAS aerobat)
# The multi-surface lifting line's Biot-Savart loop vectorises only when sqrt need not set errno
# (its arguments are sums of squares plus a positive core: never negative). docs/performance.md.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/aero/multi_surface.cc PROPERTIES COMPILE_OPTIONS -fno-math-errno)
# The controller's and the plant's inner loops likewise (no code there reads errno): sin and cos of one
# argument become one sincos, sqrt stays inline. The same sources inline more: their function templates
# (the force law's speeds and partials in Jet and Taylor2, the trajectory's Horner loops) were left as
# calls by GCC's default limit for functions not declared inline, and -fno-semantic-interposition lets a
# function of the -fPIC library inline another of its own file (the look-up's residual). Neither changes
# an operation on baseline x86-64, which has no fused multiply-add for GCC's default -ffp-contract=fast
# to form, so the values are the same bit for bit there (on a target with FMA, inlining can fuse
# differently); docs/performance.md. (The limits are GCC's; clang has no such parameters.)
file(GLOB AEROBAT_ERRNO_FREE_SOURCES ${PROJECT_SOURCE_DIR}/src/control/*.cc ${PROJECT_SOURCE_DIR}/src/dynamics/*.cc)
set_source_files_properties(${AEROBAT_ERRNO_FREE_SOURCES} PROPERTIES COMPILE_OPTIONS
  "-fno-math-errno;-fno-semantic-interposition;$<$<CXX_COMPILER_ID:GNU>:--param=max-inline-insns-auto=400>;$<$<CXX_COMPILER_ID:GNU>:--param=max-inline-insns-single=800>")
# The bundled data (io/data_dir.h): the source tree is a fallback only for executables inside this build
# tree; an installed aerobat finds share/aerobat beside its bin/. Only this one file sees the paths.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/io/data_dir.cc PROPERTIES COMPILE_DEFINITIONS
  "AEROBAT_BUILD_TREE_DIR=\"${PROJECT_BINARY_DIR}\";AEROBAT_SOURCE_TREE_DIR=\"${PROJECT_SOURCE_DIR}\"")

add_executable(aerobat_cli apps/aerobat/main.cc)
set_target_properties(aerobat_cli PROPERTIES OUTPUT_NAME aerobat)
target_link_libraries(aerobat_cli PRIVATE aerobat_commands aerobat_warnings)
# Third-party libraries from their static archives: 9 shared objects to load instead of 27 at every
# command's start (cmake/StaticThirdParty.cmake, docs/performance.md). Off for the sanitizer builds.
option(AEROBAT_STATIC_THIRD_PARTY "Link the aerobat executable against the static archives of its third-party libraries" ON)
# Not with BUILD_SHARED_LIBS: the stages' shared objects would bring the shared yaml-cpp beside the archive's.
if(AEROBAT_STATIC_THIRD_PARTY AND NOT AEROBAT_SANITIZE AND NOT AEROBAT_FUZZ AND NOT BUILD_SHARED_LIBS)
  include(cmake/StaticThirdParty.cmake)
  aerobat_link_third_party_statically(aerobat_cli Ceres::ceres ${AEROBAT_STAGE_TARGETS} aerobat_commands)
endif()

# The Python module (python/, docs/python.md): ON when pybind11 and Debian's Python are found, except in
# the sanitizer and fuzz builds (an instrumented module cannot be loaded by a plain interpreter).
if(NOT AEROBAT_SANITIZE AND NOT AEROBAT_FUZZ AND (NOT DEFINED AEROBAT_BUILD_PYTHON OR AEROBAT_BUILD_PYTHON))
  # pybind11-dev is built for Debian's interpreter; a pyenv python3 first on PATH is another ABI.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the aerobat module")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  find_package(pybind11 2.10 CONFIG QUIET)
  set(_aerobat_python_default OFF)
  if(Python3_FOUND AND pybind11_FOUND)
    set(_aerobat_python_default ON)
  endif()
  option(AEROBAT_BUILD_PYTHON "Build the Python module (pybind11; docs/python.md)" ${_aerobat_python_default})
endif()
if(AEROBAT_BUILD_PYTHON)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "AEROBAT_BUILD_PYTHON=ON needs Python3 (Interpreter, Development.Module) and pybind11 2.10: "
                        "run tools/install-deps.sh (python3-dev, pybind11-dev)")
  endif()
  # The static libraries are linked into a shared module: position-independent code.
  foreach(_target IN LISTS AEROBAT_STAGE_TARGETS)
    if(NOT _target STREQUAL aerobat_math)
      set_target_properties(${_target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
  endforeach()
  add_subdirectory(python)
endif()

# Installation (docs/install.md): the executable, the library, the public headers, a CMake package and
# the bundled data under share/aerobat, laid out so that the executable finds it from its own location.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(AEROBAT_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/aerobat)
set(AEROBAT_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aerobat)
install(TARGETS aerobat ${AEROBAT_STAGE_TARGETS} aerobat_cli EXPORT aerobatTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public API: every header but io/yaml_reader.h, the library's strict YAML layer, whose yaml-cpp
# types stay private (no installed header includes it; tests/install_test.sh compiles each one alone).
install(DIRECTORY include/aerobat DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN "yaml_reader.h" EXCLUDE)
install(EXPORT aerobatTargets NAMESPACE aerobat:: DESTINATION ${AEROBAT_INSTALL_CMAKE_DIR})
configure_package_config_file(cmake/aerobatConfig.cmake.in ${PROJECT_BINARY_DIR}/aerobatConfig.cmake
  INSTALL_DESTINATION ${AEROBAT_INSTALL_CMAKE_DIR}
  PATH_VARS AEROBAT_INSTALL_DATA_DIR)
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/aerobatConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/aerobatConfig.cmake ${PROJECT_BINARY_DIR}/aerobatConfigVersion.cmake
  DESTINATION ${AEROBAT_INSTALL_CMAKE_DIR})

# Bundled data. The scenarios keep data/scenarios/ so their `planform: ../../planforms/...` still resolves.
install(DIRECTORY planforms/ DESTINATION ${AEROBAT_INSTALL_DATA_DIR}/planforms FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY data/scenarios/ DESTINATION ${AEROBAT_INSTALL_DATA_DIR}/data/scenarios FILES_MATCHING PATTERN "*.yaml")
install(FILES tools/viewer/replay.html tools/viewer/replay.css tools/viewer/replay.js
  DESTINATION ${AEROBAT_INSTALL_DATA_DIR}/viewer)
# The replay page inlines these two files of the pinned three.js (tools/viewer/package-lock.json).
set(_aerobat_three ${PROJECT_SOURCE_DIR}/tools/viewer/node_modules/three)
if(EXISTS ${_aerobat_three}/build/three.module.min.js)
  install(FILES ${_aerobat_three}/build/three.module.min.js
    DESTINATION ${AEROBAT_INSTALL_DATA_DIR}/viewer/node_modules/three/build)
  install(FILES ${_aerobat_three}/examples/jsm/controls/OrbitControls.js
    DESTINATION ${AEROBAT_INSTALL_DATA_DIR}/viewer/node_modules/three/examples/jsm/controls)
  install(FILES ${_aerobat_three}/LICENSE DESTINATION ${AEROBAT_INSTALL_DATA_DIR}/viewer/node_modules/three)
else()
  message(WARNING "tools/viewer/node_modules/three is missing (run tools/install-deps.sh): "
                  "an install of this build has no three.js, and its `aerobat view` fails")
endif()
install(FILES docs/references.md README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(AEROBAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AEROBAT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(AEROBAT_BUILD_BENCHMARKS AND NOT AEROBAT_SANITIZE AND NOT AEROBAT_FUZZ)
  add_subdirectory(bench)
endif()
