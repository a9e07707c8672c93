// symdyn: the command-line interface. Thin: it parses flags and calls the library.
//
// Exit codes: 0 success, 2 bad input or usage, 1 internal failure.

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>

#include "symdyn/codegen.hpp"
#include "symdyn/emit.hpp"
#include "symdyn/error.hpp"
#include "symdyn/identify.hpp"
#include "symdyn/inspect.hpp"
#include "symdyn/limits.hpp"
#include "symdyn/load.hpp"
#include "symdyn/report.hpp"
#include "symdyn/urdf_loader.hpp"
#include "symdyn/verify.hpp"

namespace {

// The loader's remarks (snapped rotation entries, ignored URDF elements), one per line on
// stderr, so that a user sees what was changed in their file.
void print_notes(const symdyn::Model& model, bool quiet) {
  if (quiet) return;
  for (const auto& n : model.notes) std::fprintf(stderr, "%s: note: %s\n", model.source_file.c_str(), n.c_str());
}

// Models this big print generate's progress also when stderr is not a terminal.
constexpr int kProgressJoints = 20;

// What the run was doing, for the message of an internal error (main): the model and the stage.
std::string g_model, g_stage = "reading the command line";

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
    cmd->add_flag("--urdf-friction", load.urdf_friction,
                  "URDF: load each moving joint's <dynamics damping friction> as viscous and "
                  "Coulomb friction (default: rigid-body dynamics only, with a note)");
    cmd->add_flag("--quiet", quiet,
                  "do not print the loader's notes (e.g. snapped rotations) or generate's progress");
    cmd->add_option("--snap-angles", load.snap_angles,
                    "rad: replace an angle (DH alpha/theta, URDF rpy) within TOL of a multiple of "
                    "pi/2 by that multiple, e.g. 1e-4 for rpy=\"1.5708 0 0\" (default 1e-12: "
                    "round-off only; at most 0.01)")
        ->type_name("TOL")
        ->check(CLI::Range(0.0, symdyn::LoadOptions::kMaxSnapAngles));
    cmd->add_option("--max-joints", load.max_joints,
                    "refuse models with more moving joints than this (default " +
                        std::to_string(symdyn::limits::kJoints) + ")")
        ->check(CLI::PositiveNumber);
  };

  CLI::App* inspect = app.add_subcommand("inspect", "print the equations of motion");
  add_model_options(inspect);
  std::string format = "text";
  bool steps = false;
  inspect->add_option("--format", format, "text | latex | json")
      ->check(CLI::IsMember({"text", "latex", "json"}));
  inspect->add_flag("--steps", steps, "print the Newton-Euler derivation link by link");
  bool base_parameters = false;
  inspect->add_flag("--base-parameters", base_parameters,
                    "print the base parameters' grouping formulas (Khalil and Bennis; "
                    "ZZR1 = ZZ1 + ...) and the eliminated standard parameters");

  CLI::App* generate = app.add_subcommand("generate", "write DIR/<name>_dynamics.hpp");
  add_model_options(generate);
  std::string out_dir, ns;
  bool stats = false, force_progress = false;
  generate->add_flag("--progress", force_progress,
                     "print a line per stage and per function on stderr (the default on a "
                     "terminal and for models of " + std::to_string(kProgressJoints) +
                         " joints or more)");
  generate->add_option("--out", out_dir, "output directory (created if missing)")->required();
  generate->add_option("--namespace", ns, "C++ namespace (default: the model's name)");
  generate->add_flag("--stats", stats,
                     "print the operation counts of every function, the time each took and, per "
                     "optimizer pass, its time and the operations it saved");
  bool no_verify = false;
  generate->add_flag("--no-verify", no_verify,
                     "skip the self-verification of the generated programs against the reference "
                     "Newton-Euler (on by default; it costs a few percent of the generation time)");
  std::string functions, level = "default";
  generate->add_option("--functions", functions,
                       "comma-separated functions to generate (default: all), e.g. "
                       "inverse_dynamics,mass_matrix,gravity,forward_dynamics");
  generate->add_option("--optimize", level,
                       "default: the optimizer tries fewer variants as programs grow (4 up to 120 "
                       "statements, 2 up to 200, then 1; one rescale_pairs run above 1000 in the "
                       "Coriolis matrices and derivatives), "
                       "and V, the Coriolis matrices, Craig's C "
                       "and the forward dynamics take tau's angle-sum form when it won by more "
                       "than 2%; max: all 4 variants for every program, both forms for every "
                       "function")
      ->check(CLI::IsMember({"default", "max"}));
  std::vector<std::string> skip_passes;
  generate->add_option("--skip-pass", skip_passes,
                       "leave an optimizer pass out (repeatable; to measure what it saves, see "
                       "--stats for the names)")
      ->delimiter(',');
  bool regressor = false, identify = false;
  generate->add_flag("--regressor", regressor,
                     "also generate the identification functions: num_base_parameters, "
                     "regressor (tau = Y beta), base_parameters, base_parameters_from_standard, "
                     "base_parameter_names");
  generate->add_flag("--identify", identify,
                     "make every link's standard parameters (XX1 .. M1, Ia1, Fv1, Fcp1, Fcn1 "
                     "where declared) symbolic members of Parameters");
  std::vector<int> identify_links;
  generate->add_option("--identify-links", identify_links,
                       "as --identify, for these links only (1-based, comma-separated, e.g. 5,6)")
      ->delimiter(',');

  CLI::App* exporter = app.add_subcommand("export", "write a DH model as URDF (to stdout or --out)");
  add_model_options(exporter);
  std::string export_format = "urdf", export_out;
  exporter->add_option("--format", export_format, "urdf")->check(CLI::IsMember({"urdf"}));
  exporter->add_option("--out", export_out, "output file (default: stdout)");

  CLI::App* reporter = app.add_subcommand("report", "write DIR/<name>.html, a self-contained page");
  add_model_options(reporter);
  std::string report_out;
  std::vector<std::string> report_set;
  reporter->add_option("--out", report_out, "output directory (created if missing)")->required();
  reporter->add_option("--set", report_set,
                       "NAME=VALUE: a symbolic parameter's value for the drawing and plots "
                       "(repeatable; default g = 9.81, others 1)")
      ->delimiter(',');
  bool report_regressor = false;
  reporter->add_flag("--regressor", report_regressor,
                     "add the base-parameter formulas of generate --regressor's header (as "
                     "inspect --base-parameters prints them)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  g_model = load.path;
  g_stage = "loading";
  if (*inspect) {
    const symdyn::Model model = symdyn::load_model(load);
    g_stage = "inspecting";
    print_notes(model, quiet);
    if (base_parameters) {
      const std::string text = symdyn::identify::print_base_parameters(
          model, format == "latex"  ? symdyn::identify::Format::Latex
                 : format == "json" ? symdyn::identify::Format::Json
                                    : symdyn::identify::Format::Text);
      std::fwrite(text.data(), 1, text.size(), stdout);
      return std::fflush(stdout) == 0 ? 0 : 1;
    }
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
  if (*reporter) {
    symdyn::ReportOptions options;
    options.regressor = report_regressor;
    for (const auto& item : report_set) symdyn::parse_report_value(item, options.values);
    const symdyn::KatexAssets katex = symdyn::load_katex();  // before the work: a missing package fails fast
    const symdyn::Model model = symdyn::load_model(load);
    print_notes(model, quiet);
    const std::string text = symdyn::report_html(model, options, katex);
    std::error_code ec;
    std::filesystem::create_directories(report_out, ec);
    if (ec || !std::filesystem::is_directory(report_out))
      throw symdyn::InputError({report_out, 0, 0}, "cannot create the output directory '" + report_out +
                                                       "'; check the path and its permissions");
    const std::string path = (std::filesystem::path(report_out) / symdyn::report_file_name(model)).string();
    try {
      symdyn::write_file_atomically(path, text);
    } catch (const std::runtime_error& e) {
      throw symdyn::InputError({path, 0, 0}, std::string(e.what()) + "; check the permissions of '" +
                                                 report_out + "'");
    }
    return 0;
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
      throw symdyn::InputError({export_out, 0, 0},
                               std::string(e.what()) +
                                   "; check that the directory exists and is writable");
    }
    return 0;
  }
  if (*generate) {
    if (!ns.empty() && !symdyn::is_valid_namespace(ns))
      throw symdyn::InputError({}, "--namespace '" + ns +
                                       "' is not a valid C++ namespace; use identifiers "
                                       "separated by ::, e.g. robots::puma");
    // An --out under a file that is not a directory fails before the work, not after it.
    for (std::filesystem::path p = std::filesystem::absolute(out_dir);; p = p.parent_path()) {
      std::error_code ec;
      const auto st = std::filesystem::status(p, ec);
      if (std::filesystem::exists(st)) {
        if (!std::filesystem::is_directory(st))
          throw symdyn::InputError({out_dir, 0, 0}, "cannot create the output directory '" +
                                                        out_dir + "': '" + p.string() +
                                                        "' is not a directory");
        break;
      }
      if (p == p.parent_path()) break;
    }
    // Progress on stderr, a line per stage and per function: on a terminal, with --progress, or
    // for a model of kProgressJoints joints or more (minutes of work); never with --quiet.
    bool progress = !quiet && (force_progress || isatty(fileno(stderr)));
    auto say = [&](const std::string& what) {
      g_stage = what.substr(std::min(what.find_first_not_of(' '), what.size()));
      if (progress) std::fprintf(stderr, "symdyn: %s\n", what.c_str());
    };
    say("loading " + load.path);
    symdyn::Model model = symdyn::load_model(load);
    print_notes(model, quiet);
    if (!quiet && model.dof() >= kProgressJoints) progress = true;
    if (ns.empty() && !symdyn::is_valid_namespace(model.name))
      throw symdyn::InputError({model.source_file, 0, 0},
                               "the model name '" + model.name +
                                   "' is not a valid C++ namespace; pass --namespace NS");
    // --identify, --identify-links: the standard parameters as symbolic parameters (identify.hpp).
    const bool unknowns = identify || !identify_links.empty();
    const std::vector<int> unknown_links = identify ? std::vector<int>{} : identify_links;
    if (unknowns) symdyn::identify::declare_unknowns(model, unknown_links);
    const symdyn::SymbolTable symbols(model);
    symdyn::SymTree tree = symdyn::build_tree(model, symbols);
    if (unknowns) tree = symdyn::identify::unknown_tree(tree, symbols, unknown_links);
    say("generating " + std::to_string(tree.dof()) + "-DOF dynamics");
    symdyn::GenerateOptions options;
    if (!functions.empty()) options.functions = symdyn::parse_function_list(functions, "--functions");
    options.regressor = regressor;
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
    const std::clock_t generate_start = std::clock();  // processor time, as the verification's
    symdyn::GeneratedModel g = symdyn::generate_model(model, symbols, tree, ns, options);
    if (!quiet)
      for (const auto& n : g.notes) std::fprintf(stderr, "%s: note: %s\n", model.source_file.c_str(), n.c_str());
    const double generate_seconds =
        static_cast<double>(std::clock() - generate_start) / CLOCKS_PER_SEC;
    // TEST ONLY: SYMDYN_TEST_INJECT_FAULT=FUNCTION perturbs that function's program, so that a
    // test sees the verification refuse the header (verify.hpp).
    const char* fault = std::getenv("SYMDYN_TEST_INJECT_FAULT");
    if (fault && *fault && !symdyn::inject_fault_for_testing(g, fault)) {
      std::fprintf(stderr, "symdyn: SYMDYN_TEST_INJECT_FAULT: '%s' is no generated program\n",
                   fault);
      return 1;
    }
    symdyn::VerifyResult verified;
    if (no_verify) {
      g.verification = "Not verified when generated (symdyn generate --no-verify).";
    } else {
      say("verifying the programs against the reference Newton-Euler");
      verified = symdyn::verify_generated(g, symbols, tree);
      if (!verified.ok) {
        std::fprintf(stderr,
                     "symdyn: verification failed for %s: %s; nothing was written. This is a bug "
                     "in symdyn: please report it with the model file and this message "
                     "(--no-verify writes the header anyway).\n",
                     model.source_file.c_str(), verified.failure.c_str());
        return 1;
      }
      g.verification = verified.banner();
    }
    g_stage = "writing the header";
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
      if (!no_verify)
        std::printf("\nverification: %.4f s, %.1f%% of the %.3f s of generation (processor time)\n",
                    verified.seconds, 100 * verified.seconds / generate_seconds, generate_seconds);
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
  } catch (const std::bad_alloc&) {
    std::cerr << "symdyn: out of memory while " << g_stage << (g_model.empty() ? "" : " of " + g_model)
              << "; generate fewer functions (--functions) or split the model\n";
    return 1;
  } catch (const std::exception& e) {
    // Every bad input is an InputError: anything else is a bug.
    std::cerr << symdyn::internal_error_message(g_stage, g_model, e.what()) << "\n";
    return 1;
  } catch (...) {
    std::cerr << symdyn::internal_error_message(g_stage, g_model, "an unknown exception") << "\n";
    return 1;
  }
}
