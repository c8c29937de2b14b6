# Per-target build settings. No global flags: every isopeel target calls one of these.

# isopeel_target_defaults(<target>): C++20, warnings (errors under ISOPEEL_WERROR) and,
# under ISOPEEL_SANITIZE, ASan + UBSan that stop at the first error.
function(isopeel_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(ISOPEEL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(ISOPEEL_SANITIZE)
    set(_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_compile_options(${target} PRIVATE ${_san} -O1)
    target_link_options(${target} PRIVATE ${_san})
  endif()
  if(ISOPEEL_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# isopeel_library(<name> SOURCES ... ) — one of the four libraries: target isopeel_<name>,
# alias isopeel::<name>, headers under <name>/include, exported for find_package(isopeel).
function(isopeel_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(isopeel_${name} ${ARG_SOURCES})
  add_library(isopeel::${name} ALIAS isopeel_${name})
  set_target_properties(isopeel_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME isopeel_${name})
  target_include_directories(isopeel_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  isopeel_target_defaults(isopeel_${name})
  install(TARGETS isopeel_${name} EXPORT isopeelTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# isopeel_gtest(<name> SOURCES ... LIBS ... [LABELS ...] [ENVIRONMENT VAR=value ...]): a
# GoogleTest executable registered with CTest (ENVIRONMENT applies when ctest runs it).
# Tests are discovered when ctest runs (PRE_TEST), so building never runs test binaries.
function(isopeel_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  isopeel_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${ARG_ENVIRONMENT}")
endfunction()
