/// \file demo_command.cpp
/// `isopeel demo`: sample known surfaces, reconstruct them with PEEL, verify the outputs.

#include <filesystem>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace isopeel::cli {

void add_demo_command(CLI::App& app, CommandContext& context) {
  auto* cmd = app.add_subcommand(
      "demo",
      "Sample a Möbius band and a sphere with three holes, reconstruct each with PEEL, "
      "verify each output against the surface's known topology");
  auto output_dir = std::make_shared<std::string>("isopeel-demo");
  cmd->add_option("--output-dir", *output_dir, "folder for the output meshes")
      ->capture_default_str();
  cmd->callback([output_dir, &context] {
    std::filesystem::create_directories(*output_dir);
    std::cout << "isopeel demo: the samplers (generators/), PEEL (reference/) and the verifier "
                 "(verify/) are not there yet; nothing to run.\n";
    context.exit_status = kExitOk;
  });
}

}  // namespace isopeel::cli
