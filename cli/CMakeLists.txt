# The `isopeel` executable. A thin layer: parsing options and printing, the work is in the
# libraries.
add_executable(isopeel
  src/main.cpp
  src/demo_command.cpp
  src/peel_command.cpp
  src/audit_command.cpp
  src/verify_command.cpp
  src/sample_command.cpp
  src/sequence/sequence.cpp
  src/sequence/validate.cpp
  src/sequence/compat.cpp
  src/sequence/classify.cpp
  src/sequence/canonical.cpp
  src/conditions_command.cpp
)
isopeel_target_defaults(isopeel)
target_compile_definitions(isopeel PRIVATE ISOPEEL_VERSION="${PROJECT_VERSION}")
target_link_libraries(isopeel PRIVATE isopeel::verify isopeel::generators isopeel::reference
                                      isopeel::audit CLI11::CLI11)
install(TARGETS isopeel RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
