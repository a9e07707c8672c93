// symdyn: the command-line interface. Thin: it parses flags and calls the library.
//
// Exit codes: 0 success, 2 bad input or usage, 1 internal failure.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "symdyn/error.hpp"
#include "symdyn/inspect.hpp"
#include "symdyn/load.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"symdyn: exact, fast robot dynamics from DH tables and URDF files"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("symdyn ") + SYMDYN_VERSION);

  symdyn::LoadOptions load;
  auto add_model_options = [&](CLI::App* cmd) {
    cmd->add_option("MODEL", load.path, "model file: YAML DH table (.yaml) or URDF (.urdf)")
        ->required();
    cmd->add_option("--base", load.base, "URDF: root link of the chain or tree");
    cmd->add_option("--tip", load.tip, "URDF: tip link (default: the whole tree)");
    cmd->add_option("--name", load.name, "URDF: model name (default: the robot's name)");
    cmd->add_option("--gravity", load.gravity, "URDF: gravity vector X,Y,Z (default 0,0,-9.81)")
        ->delimiter(',')
        ->expected(3);
  };

  CLI::App* inspect = app.add_subcommand("inspect", "print the equations of motion");
  add_model_options(inspect);
  std::string format = "text";
  bool steps = false;
  inspect->add_option("--format", format, "text | latex | json")
      ->check(CLI::IsMember({"text", "latex", "json"}));
  inspect->add_flag("--steps", steps, "print the Newton-Euler derivation link by link");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (*inspect) {
    const symdyn::Model model = symdyn::load_model(load);
    symdyn::InspectOptions opt;
    opt.format = format == "latex"  ? symdyn::InspectFormat::Latex
                 : format == "json" ? symdyn::InspectFormat::Json
                                    : symdyn::InspectFormat::Text;
    opt.steps = steps;
    const std::string text = symdyn::inspect(model, opt);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const symdyn::InputError& e) {
    std::cerr << e.formatted() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "symdyn: internal error: " << e.what() << "\n";
    return 1;
  }
}
