# Benchmarks: Google Benchmark executables and timing CLIs (never run by ctest).
