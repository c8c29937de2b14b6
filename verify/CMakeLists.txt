# isopeel::verify — topology of triangle/polygon meshes on raw indices, mesh and point I/O.
# Dependency rule: OpenMesh, Boost.Graph and nlohmann_json only; never isopeel::reference.
isopeel_library(verify SOURCES
  src/atomic_file.cpp
  src/classification.cpp
  src/complex_analysis.cpp
  src/topology.cpp
  src/orientation.cpp
  src/expectation.cpp
  src/homology.cpp
  src/coincident_vertices.cpp
  src/polygon_mesh.cpp
  src/mesh_reader.cpp
  src/io/text_lines.cpp
  src/io/mesh_formats.cpp
  src/io/off_reader.cpp
  src/io/ply_reader.cpp
  src/io/obj_reader.cpp
  src/io/stl_reader.cpp
  src/mesh_writer.cpp
  src/point_io.cpp
)
# Private headers of the readers and writers (src/io/*.hpp, src/coincident_vertices.hpp).
target_include_directories(isopeel_verify PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(isopeel_verify PUBLIC OpenMeshCore Boost::headers nlohmann_json::nlohmann_json)

if(ISOPEEL_BUILD_TESTS)
  isopeel_gtest(verify_tests LABELS verify SOURCES
    tests/atomic_file_test.cpp
    tests/classification_test.cpp
    tests/topology_test.cpp
    tests/orientation_test.cpp
    tests/expectation_test.cpp
    tests/homology_test.cpp
    LIBS isopeel::verify)
endif()

# Mesh and point I/O tests; the malformed corpus is read from the source tree.
if(ISOPEEL_BUILD_TESTS)
  isopeel_gtest(verify_io_tests LABELS verify SOURCES
    tests/mesh_reader_test.cpp
    tests/mesh_writer_test.cpp
    tests/point_io_test.cpp
    tests/malformed_test.cpp
    LIBS isopeel::verify)
  target_compile_definitions(verify_io_tests PRIVATE
    ISOPEEL_IO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
endif()
