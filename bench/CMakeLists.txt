# Benchmarks: Google Benchmark executables and timing CLIs (never run by ctest).

# parse_bench: read_polygon_mesh throughput (MB/s) on a generated ≥ 5M-triangle mesh in binary
# PLY, ascii PLY, OFF and OBJ.
find_package(benchmark REQUIRED)
add_executable(parse_bench parse_bench.cpp)
isopeel_target_defaults(parse_bench)
target_link_libraries(parse_bench PRIVATE isopeel::verify benchmark::benchmark)
