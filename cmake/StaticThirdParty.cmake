# Static third-party archives for the aerobat executable (docs/performance.md, "Process start-up").
#
# Debian's Ceres and yaml-cpp bring 17 shared objects (glog, gflags, eight SuiteSparse libraries, ATLAS's
# LAPACK and BLAS, the Fortran runtime, yaml-cpp), which the dynamic loader maps and relocates at the
# start of every command, before any work. An executable that sets the target property
# AEROBAT_STATIC_THIRD_PARTY links each of them from its static archive instead, where Debian ships one
# built from the same sources as the shared object (the same directory once symbolic links, such as the
# BLAS alternatives, are resolved); any other library stays shared.
#
# Libraries are not affected: libaerobat, the Python module and the tests keep the shared objects, so a
# program that links libaerobat beside its own Ceres or glog never gets a second copy of glog's flags.
#
# How: the link interfaces of the imported targets are rewritten once, each shared item becoming
#   $<IF:$<BOOL:$<TARGET_PROPERTY:AEROBAT_STATIC_THIRD_PARTY>>, archive, item>
# which CMake evaluates on the target being linked. An item replaced by its archive no longer brings its
# own interface, so that interface follows it under the same condition, and so do the shared objects an
# archive needs that its CMake target does not name (the DT_NEEDED entries of the .so it replaces).

set(_aerobat_static_if "$<BOOL:$<TARGET_PROPERTY:AEROBAT_STATIC_THIRD_PARTY>>")

# The static archive built beside a shared library FILE, or "" when there is none.
function(_aerobat_archive_beside out file)
  set(${out} "" PARENT_SCOPE)
  if(NOT file MATCHES "^(.*/lib[^/]+)\\.so(\\.[0-9.]+)?$")
    return()
  endif()
  set(archive "${CMAKE_MATCH_1}.a")
  if(NOT EXISTS "${archive}")
    return()
  endif()
  get_filename_component(so_dir "${file}" REALPATH)
  get_filename_component(so_dir "${so_dir}" DIRECTORY)
  get_filename_component(a_dir "${archive}" REALPATH)
  get_filename_component(a_dir "${a_dir}" DIRECTORY)
  get_filename_component(name "${archive}" NAME)
  string(REPLACE "." "_" name "${name}")
  string(REPLACE "-" "_" name "${name}")
  if(so_dir STREQUAL a_dir AND NOT _aerobat_no_archive_${name})
    set(${out} "${archive}" PARENT_SCOPE)
  endif()
endfunction()

# The shared library file an imported target links, or "".
function(_aerobat_imported_file out target)
  set(${out} "" PARENT_SCOPE)
  get_target_property(type ${target} TYPE)
  if(NOT type MATCHES "^(SHARED|UNKNOWN)_LIBRARY$")
    return()
  endif()
  foreach(property IMPORTED_LOCATION_RELEASE IMPORTED_LOCATION_NONE IMPORTED_LOCATION)
    get_target_property(file ${target} ${property})
    if(file)
      set(${out} "${file}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
endfunction()

# What an archive needs that its CMake target does not say: the shared objects its .so was linked with
# (objdump -p lists them as NEEDED) and that no rewritten item already provides. Plain paths and flags,
# not targets, so that CMake keeps them after the archive.
find_library(AEROBAT_METIS_LIBRARY NAMES metis libmetis.so.5)   # Debian's METIS: no archive, no .so link
set(_aerobat_fortran_runtime "")
foreach(_runtime gfortran quadmath)                              # ATLAS's LAPACK and BLAS are Fortran
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${_runtime}.a
                  OUTPUT_VARIABLE _file OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(IS_ABSOLUTE "${_file}" AND EXISTS "${_file}")
    list(APPEND _aerobat_fortran_runtime "${_file}")
  else()
    list(APPEND _aerobat_fortran_runtime "-l${_runtime}")
  endif()
endforeach()
set(_aerobat_archive_needs_libglog_a -lunwind)                   # glog's stack traces
if(AEROBAT_METIS_LIBRARY)
  set(_aerobat_archive_needs_libcholmod_a "${AEROBAT_METIS_LIBRARY}" -lgomp)
else()  # CHOLMOD then keeps its shared object, which names METIS itself
  set(_aerobat_archive_needs_libcholmod_a "")
  set(_aerobat_no_archive_libcholmod_a TRUE)
endif()
set(_aerobat_archive_needs_libatlas_a ${_aerobat_fortran_runtime})  # the last of the BLAS group

function(_aerobat_needs_of out archive)
  get_filename_component(name "${archive}" NAME)
  string(REPLACE "." "_" name "${name}")
  string(REPLACE "-" "_" name "${name}")
  set(${out} "${_aerobat_archive_needs_${name}}" PARENT_SCOPE)
endfunction()

# Rewrites the link interface of TARGET and, first, of every imported target in it.
function(_aerobat_rewrite_interface target)
  get_property(done GLOBAL PROPERTY _aerobat_rewritten_${target} SET)
  if(done)
    return()
  endif()
  set_property(GLOBAL PROPERTY _aerobat_rewritten_${target} TRUE)
  get_target_property(items ${target} INTERFACE_LINK_LIBRARIES)
  if(NOT items)
    return()
  endif()
  set(rewritten "")
  foreach(item IN LISTS items)
    set(inner "${item}")
    set(link_only FALSE)
    if(item MATCHES "^\\$<LINK_ONLY:([^$<>]+)>$")
      set(inner "${CMAKE_MATCH_1}")
      set(link_only TRUE)
    endif()
    set(archive "")
    set(follows "")
    if(TARGET "${inner}")
      get_target_property(imported ${inner} IMPORTED)
      if(imported)
        _aerobat_rewrite_interface(${inner})
        _aerobat_imported_file(file ${inner})
        if(file)
          _aerobat_archive_beside(archive "${file}")
        endif()
        if(archive)
          get_target_property(follows ${inner} INTERFACE_LINK_LIBRARIES)
          if(NOT follows)
            set(follows "")
          endif()
        endif()
      endif()
    elseif(IS_ABSOLUTE "${inner}")
      _aerobat_archive_beside(archive "${inner}")
    endif()
    if(NOT archive)
      list(APPEND rewritten "${item}")
      continue()
    endif()
    _aerobat_needs_of(needs "${archive}")
    get_target_property(target_imported ${target} IMPORTED)
    set(choice "$<IF:${_aerobat_static_if},${archive},${inner}>")
    set(extras "")
    foreach(next IN LISTS follows needs)
      set(next "$<${_aerobat_static_if}:${next}>")
      if(NOT target_imported)
        set(next "$<BUILD_INTERFACE:${next}>")
      endif()
      list(APPEND extras "${next}")
    endforeach()
    if(NOT target_imported)
      # One of aerobat's own targets: the choice is the build tree's; its installed export keeps the item.
      set(choice "$<BUILD_INTERFACE:${choice}>")
      list(APPEND extras "$<INSTALL_INTERFACE:${inner}>")
    endif()
    if(link_only)
      set(wrapped "")
      foreach(next IN LISTS choice extras)
        list(APPEND wrapped "$<LINK_ONLY:${next}>")
      endforeach()
      list(POP_FRONT wrapped choice)
      set(extras "${wrapped}")
    endif()
    list(APPEND rewritten "${choice}" ${extras})
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_LINK_LIBRARIES "${rewritten}")
endfunction()

# aerobat_link_third_party_statically(<executable> <target>...)
# Links the executable against the static archives of the given targets' third-party dependencies.
function(aerobat_link_third_party_statically executable)
  foreach(target IN LISTS ARGN)
    _aerobat_rewrite_interface(${target})
  endforeach()
  set_target_properties(${executable} PROPERTIES AEROBAT_STATIC_THIRD_PARTY ON)
  # The C++ runtime too (GCC's runtime library exception allows it): resolving the executable's calls
  # into the shared libstdc++ was about a third of the instructions of `aerobat --help`, in the dynamic
  # loader's symbol look-ups. Safe because none of the shared objects left (NLopt, METIS, libunwind,
  # OpenMP, libm, libc) needs libstdc++ or libgcc_s, so the process holds one copy of the C++ runtime;
  # tests/install_test.sh checks both with objdump and ldd. Exceptions unwind as before: the
  # executable's _Unwind_* calls bind to the shared libunwind (glog's), which they did through the
  # shared libstdc++ too.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_link_options(${executable} PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endfunction()
