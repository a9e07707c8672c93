// symdyn: the command-line interface. Thin: it parses flags and calls the library.
//
// Exit codes: 0 success, 2 bad input or usage, 1 internal failure.

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "symdyn/codegen.hpp"
#include "symdyn/emit.hpp"
#include "symdyn/error.hpp"
#include "symdyn/inspect.hpp"
#include "symdyn/load.hpp"
#include "symdyn/urdf_loader.hpp"

namespace {

// The loader's remarks (snapped rotation entries, ignored URDF elements), one per line on
// stderr, so that a user sees what was changed in their file.
void print_notes(const symdyn::Model& model, bool quiet) {
  if (quiet) return;
  for (const auto& n : model.notes) std::fprintf(stderr, "%s: note: %s\n", model.source_file.c_str(), n.c_str());
}

int run(int argc, char** argv) {
  CLI::App app{"symdyn: exact, fast robot dynamics from DH tables and URDF files"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("symdyn ") + SYMDYN_VERSION);

  symdyn::LoadOptions load;
  bool quiet = false;
  auto add_model_options = [&](CLI::App* cmd) {
    cmd->add_option("MODEL", load.path, "model file: YAML DH table (.yaml) or URDF (.urdf)")
        ->required();
    cmd->add_option("--base", load.base, "URDF: root link of the chain or tree");
    cmd->add_option("--tip", load.tip, "URDF: tip link (default: the whole tree)");
    cmd->add_option("--name", load.name, "URDF: model name (default: the robot's name)");
    cmd->add_option("--gravity", load.gravity, "URDF: gravity vector X,Y,Z (default 0,0,-9.81)")
        ->delimiter(',')
        ->expected(3);
    cmd->add_flag("--quiet", quiet, "do not print the loader's notes (e.g. snapped rotations)");
  };

  CLI::App* inspect = app.add_subcommand("inspect", "print the equations of motion");
  add_model_options(inspect);
  std::string format = "text";
  bool steps = false;
  inspect->add_option("--format", format, "text | latex | json")
      ->check(CLI::IsMember({"text", "latex", "json"}));
  inspect->add_flag("--steps", steps, "print the Newton-Euler derivation link by link");

  CLI::App* generate = app.add_subcommand("generate", "write DIR/<name>_dynamics.hpp");
  add_model_options(generate);
  std::string out_dir, ns;
  bool stats = false;
  generate->add_option("--out", out_dir, "output directory (created if missing)")->required();
  generate->add_option("--namespace", ns, "C++ namespace (default: the model's name)");
  generate->add_flag("--stats", stats,
                     "print the operation counts of every function, the time each took and, per "
                     "optimizer pass, its time and the operations it saved");
  std::string functions, level = "default";
  generate->add_option("--functions", functions,
                       "comma-separated functions to generate (default: all), e.g. "
                       "inverse_dynamics,mass_matrix,gravity,forward_dynamics");
  generate->add_option("--optimize", level,
                       "default: the optimizer tries fewer variants as programs grow (4 up to 120 "
                       "statements, 2 up to 1000, then 1); max: all 4 for every program")
      ->check(CLI::IsMember({"default", "max"}));
  std::vector<std::string> skip_passes;
  generate->add_option("--skip-pass", skip_passes,
                       "leave an optimizer pass out (repeatable; to measure what it saves, see "
                       "--stats for the names)")
      ->delimiter(',');

  CLI::App* exporter = app.add_subcommand("export", "write a DH model as URDF (to stdout or --out)");
  add_model_options(exporter);
  std::string export_format = "urdf", export_out;
  exporter->add_option("--format", export_format, "urdf")->check(CLI::IsMember({"urdf"}));
  exporter->add_option("--out", export_out, "output file (default: stdout)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  if (*inspect) {
    const symdyn::Model model = symdyn::load_model(load);
    print_notes(model, quiet);
    if (model.dof() >= 5 && isatty(fileno(stderr)))
      std::fprintf(stderr, "symdyn: expanding the equations of %d joints...\n", model.dof());
    symdyn::InspectOptions opt;
    opt.format = format == "latex"  ? symdyn::InspectFormat::Latex
                 : format == "json" ? symdyn::InspectFormat::Json
                                    : symdyn::InspectFormat::Text;
    opt.steps = steps;
    const std::string text = symdyn::inspect(model, opt);
    std::fwrite(text.data(), 1, text.size(), stdout);
    return std::fflush(stdout) == 0 ? 0 : 1;
  }
  if (*exporter) {
    const symdyn::Model model = symdyn::load_model(load);
    print_notes(model, quiet);
    const std::string text = symdyn::export_urdf(model);
    if (export_out.empty()) {
      std::fwrite(text.data(), 1, text.size(), stdout);
      return std::fflush(stdout) == 0 ? 0 : 1;
    }
    try {
      symdyn::write_file_atomically(export_out, text);
    } catch (const std::runtime_error& e) {
      throw symdyn::InputError({export_out, 0, 0}, std::string(e.what()) +
                                                      "; check that the directory exists");
    }
    return 0;
  }
  if (*generate) {
    if (!ns.empty() && !symdyn::is_valid_namespace(ns))
      throw symdyn::InputError({}, "--namespace '" + ns +
                                       "' is not a valid C++ namespace; use identifiers "
                                       "separated by ::, e.g. robots::puma");
    const bool progress = isatty(fileno(stderr));
    auto say = [&](const std::string& what) {
      if (progress) std::fprintf(stderr, "symdyn: %s\n", what.c_str());
    };
    say("loading " + load.path);
    const symdyn::Model model = symdyn::load_model(load);
    print_notes(model, quiet);
    if (ns.empty() && !symdyn::is_valid_namespace(model.name))
      throw symdyn::InputError({model.source_file, 0, 0},
                               "the model name '" + model.name +
                                   "' is not a valid C++ namespace; pass --namespace NS");
    const symdyn::SymbolTable symbols(model);
    const symdyn::SymTree tree = symdyn::build_tree(model, symbols);
    say("generating " + std::to_string(tree.dof()) + "-DOF dynamics");
    symdyn::GenerateOptions options;
    if (!functions.empty()) options.functions = symdyn::parse_function_list(functions, "--functions");
    options.level = level == "max" ? symdyn::OptimizeLevel::Max : symdyn::OptimizeLevel::Default;
    symdyn::OptimizeStats optimizer_stats;
    if (stats) options.stats = &optimizer_stats;
    options.progress = [&](const std::string& what) { say("  " + what); };
    for (const auto& pass : skip_passes) {
      const auto names = symdyn::optimizer_passes();
      if (pass == "normalize" || pass == "emit" ||
          std::find(names.begin(), names.end(), pass) == names.end())
        throw symdyn::InputError({}, "--skip-pass '" + pass +
                                         "' is not a pass that can be left out; see the passes "
                                         "listed by --stats (all but normalize and emit)");
      options.skip_passes.insert(pass);
    }
    const symdyn::GeneratedModel g = symdyn::generate_model(model, symbols, tree, ns, options);
    const std::string text = symdyn::emit_header(g);
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec || !std::filesystem::is_directory(out_dir))
      throw symdyn::InputError({out_dir, 0, 0}, "cannot create the output directory '" + out_dir +
                                                    "'; check the path and its permissions");
    const std::string path = (std::filesystem::path(out_dir) / symdyn::header_file_name(g)).string();
    try {
      symdyn::write_file_atomically(path, text);
    } catch (const std::runtime_error& e) {
      throw symdyn::InputError({path, 0, 0}, std::string(e.what()) + "; check the permissions of '" +
                                                 out_dir + "'");
    }
    if (stats) {
      std::fputs(symdyn::stats_table(g).c_str(), stdout);
      std::fputs(symdyn::timing_table(g, optimizer_stats).c_str(), stdout);
    }
    say("wrote " + path);
    return 0;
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
