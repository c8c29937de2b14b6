# Every test name a document cites exists: the docs that map the paper's results to tests
# (docs/theorem_conditions.md and the others given in DOCS) name GoogleTest tests as
# `Suite.Name`, and a renamed or never-written test would leave the map pointing at nothing.
#
# Usage: cmake "-DDOCS=a.md|b.md" "-DEXECUTABLES=x|y" -P doc_test_names.cmake
#
# The known names are what the test executables list with --gtest_list_tests (the names
# ctest runs). A citation, in backquotes, is one of
#   `Suite.Name`           a test (Name capitalised, so `file.hpp` is not read as one); also
#                          matches a parameterized one, Prefix/Suite.Name/N
#   `Prefix/Suite.*`       any test of that (instantiated) suite
#   `…Tail`                a test of the suite cited last before it whose name ends in Tail
#                          (the docs abbreviate a shared prefix this way)
# Fails listing every citation that matches no test, and when a document cites nothing
# (then the pattern above no longer reads it).

if(NOT DOCS OR NOT EXECUTABLES)
  message(FATAL_ERROR "doc_test_names.cmake: pass -DDOCS=... and -DEXECUTABLES=...")
endif()
string(REPLACE "|" ";" DOCS "${DOCS}")
string(REPLACE "|" ";" EXECUTABLES "${EXECUTABLES}")

# Known tests: "Suite.Name" exactly as listed, plus the forms with the instantiation prefix
# and the parameter index dropped, and "Suite.*".
set(known "")
foreach(exe IN LISTS EXECUTABLES)
  execute_process(COMMAND ${exe} --gtest_list_tests OUTPUT_VARIABLE listing
                  RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${exe} --gtest_list_tests failed (${status}): ${errors}")
  endif()
  # List separators and brackets in the parameter comments would split CMake lists.
  string(REGEX REPLACE "[;\\[\\]]" "," listing "${listing}")
  string(REPLACE "\n" ";" lines "${listing}")
  set(suite "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^([A-Za-z0-9_/]+)\\.")
      set(suite "${CMAKE_MATCH_1}")
      string(REGEX REPLACE "^[A-Za-z0-9_]+/" "" bare_suite "${suite}")
      list(APPEND known "${suite}.*" "${bare_suite}.*")
    elseif(line MATCHES "^  ([A-Za-z0-9_/]+)" AND suite)
      set(name "${CMAKE_MATCH_1}")
      string(REGEX REPLACE "/[0-9]+$" "" bare_name "${name}")
      list(APPEND known "${suite}.${name}" "${bare_suite}.${bare_name}")
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES known)
list(LENGTH known known_count)
if(known_count EQUAL 0)
  message(FATAL_ERROR "no test names listed by: ${EXECUTABLES}")
endif()

set(missing "")
foreach(doc IN LISTS DOCS)
  file(READ "${doc}" text)
  string(REGEX MATCHALL "`(…[A-Za-z0-9_]+|[A-Z][A-Za-z0-9_]*(/[A-Za-z0-9_]+)?\\.([A-Z][A-Za-z0-9_]*|\\*))`"
         citations "${text}")
  list(LENGTH citations citation_count)
  if(citation_count EQUAL 0)
    message(FATAL_ERROR "${doc}: no test name cited (is this the right document?)")
  endif()
  set(last_suite "")
  foreach(citation IN LISTS citations)
    string(REPLACE "`" "" citation "${citation}")
    if(citation MATCHES "^…(.+)$")
      set(tail "${CMAKE_MATCH_1}")
      set(found FALSE)
      foreach(k IN LISTS known)
        if(k MATCHES "^${last_suite}\\.[A-Za-z0-9_]*${tail}$")
          set(found TRUE)
          break()
        endif()
      endforeach()
      if(NOT found)
        list(APPEND missing "${doc}: ${citation} (read as ${last_suite}.*${tail})")
      endif()
    else()
      string(REGEX REPLACE "\\..*$" "" last_suite "${citation}")
      list(FIND known "${citation}" at)
      if(at EQUAL -1)
        list(APPEND missing "${doc}: ${citation}")
      endif()
    endif()
  endforeach()
  message(STATUS "${doc}: ${citation_count} test citations")
endforeach()

if(missing)
  list(JOIN missing "\n  " missing_lines)
  message(FATAL_ERROR "test names cited in the docs that no test executable lists:\n  "
                      "${missing_lines}")
endif()
message(STATUS "every cited test exists (${known_count} known names)")
