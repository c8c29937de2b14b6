# A project that uses an installed isopeel through find_package. Built by the test suite
# (tests/install_consumer.cmake) against a fresh `cmake --install` of the build under test.
cmake_minimum_required(VERSION 3.25)
project(isopeel_consumer LANGUAGES CXX)

find_package(isopeel REQUIRED)
foreach(target isopeel::core isopeel::verify isopeel::generators isopeel::reference
               isopeel::audit)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "find_package(isopeel) did not provide ${target}")
  endif()
endforeach()

add_executable(moebius_check moebius_check.cpp)
target_link_libraries(moebius_check PRIVATE isopeel::verify)
