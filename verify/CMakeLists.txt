# isopeel::verify — topology of triangle/polygon meshes on raw indices, mesh and point I/O.
# Dependency rule: OpenMesh, Boost.Graph and nlohmann_json only; never isopeel::reference.
isopeel_library(verify SOURCES
  src/atomic_file.cpp
)
target_link_libraries(isopeel_verify PUBLIC OpenMeshCore Boost::headers nlohmann_json::nlohmann_json)

if(ISOPEEL_BUILD_TESTS)
  isopeel_gtest(verify_tests LABELS verify SOURCES
    tests/atomic_file_test.cpp
    LIBS isopeel::verify)
endif()
