# isopeel::reference — the paper's PEEL on CGAL's Delaunay triangulation (EPICK), peel
# sequences and their checks.
isopeel_library(reference SOURCES
  src/simplicial_complex.cpp
  src/dihedral_angle.cpp
  src/peel.cpp
)
target_link_libraries(isopeel_reference PUBLIC isopeel::verify PRIVATE CGAL::CGAL TBB::tbb)

if(ISOPEEL_BUILD_TESTS)
  isopeel_gtest(reference_tests LABELS reference SOURCES
    tests/simplicial_complex_test.cpp
    tests/peel_test.cpp
    LIBS isopeel::reference)
endif()
