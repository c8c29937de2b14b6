# libFuzzer targets (preset `fuzz`, clang only): one per reader and one for the sequence
# parser. tests/fuzz/run.sh builds them and runs each for a bounded time on its seed corpus.
foreach(format off ply obj stl xyz)
  add_executable(fuzz_${format} mesh_reader_fuzz.cpp)
  isopeel_target_defaults(fuzz_${format})
  target_compile_definitions(fuzz_${format} PRIVATE ISOPEEL_FUZZ_EXTENSION=".${format}")
  target_link_libraries(fuzz_${format} PRIVATE isopeel::verify)
  target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_sequence sequence_parser_fuzz.cpp)
isopeel_target_defaults(fuzz_sequence)
target_link_libraries(fuzz_sequence PRIVATE isopeel::reference)
target_link_options(fuzz_sequence PRIVATE -fsanitize=fuzzer)
