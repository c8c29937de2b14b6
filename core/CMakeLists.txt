# isopeel::core — the basics every isopeel library shares: the InputError exception, Point3 and
# its vector algebra, atomic file writes, reading a text file, the points hash, number text.
# Dependency rule: the C++ standard library only.
isopeel_library(core SOURCES
  src/atomic_file.cpp
  src/hash.cpp
  src/text_file.cpp
)

if(ISOPEEL_BUILD_TESTS)
  isopeel_gtest(core_tests LABELS core SOURCES
    tests/atomic_file_test.cpp
    tests/hash_test.cpp
    tests/number_format_test.cpp
    tests/text_file_test.cpp
    LIBS isopeel::core)
endif()
