# Properties of the paper's propositions and theorems (RapidCheck + GoogleTest).
# One executable per property file, each labelled "property" so campaigns can select them
# (ctest -L property); add a new file with isopeel_property_test(<name> <file> LIBS ...).
function(isopeel_property_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  isopeel_gtest(${name} LABELS property SOURCES ${source}
    LIBS ${ARG_LIBS} rapidcheck rapidcheck_gtest)
endfunction()

isopeel_property_test(generators_properties generators_properties.cpp
  LIBS isopeel::generators)
