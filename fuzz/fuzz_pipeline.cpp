// libFuzzer harness: the whole pipeline on small YAML models, in memory: load, symbolic
// Newton-Euler (every function of the header contract), optimize, emit the header text, and
// the `inspect` text for models of at most two links.
//
// Size cap, so that each execution stays fast under ASan (scripts/fuzz.sh: a 60 s timeout):
// inputs above 4 KB and models with more than 3 links are skipped before anything expensive
// runs. Models of one or two links get every function of the contract; three-link models get
// `--functions inverse_dynamics,mass_matrix,gravity`, since the other functions of a symbolic
// 3-link arm take 20 s and more under ASan (tests/data/good/parameter_functions.yaml: 22 s with
// all of them, 9.6 s with forward_dynamics added to these three, 7 s with these three).

#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "symdyn/codegen.hpp"
#include "symdyn/emit.hpp"
#include "symdyn/inspect.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/symbols.hpp"
#include "symdyn/yaml_loader.hpp"

namespace {
constexpr size_t kMaxInputBytes = 4 * 1024;
constexpr size_t kMaxLinks = 3;
constexpr size_t kMaxLinksAllFunctions = 2;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > kMaxInputBytes) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  symdyn_fuzz::run_expecting_input_errors_only("pipeline", [&] {
    const symdyn::Model model = symdyn::load_yaml_model_from_string(text, "fuzz.yaml");
    if (model.links.size() > kMaxLinks) return;
    const symdyn::SymbolTable symbols(model);
    const symdyn::SymTree tree = symdyn::build_tree(model, symbols);
    // The CLI's namespace check comes before generation; an invalid name is an InputError there.
    const std::string ns = symdyn::is_valid_namespace(model.name) ? "" : "fuzz_model";
    symdyn::GenerateOptions options;
    if (model.links.size() > kMaxLinksAllFunctions)
      options.functions = {"inverse_dynamics", "mass_matrix", "gravity"};
    const symdyn::GeneratedModel g = symdyn::generate_model(model, symbols, tree, ns, options);
    const std::string header = symdyn::emit_header(g);
    if (header.empty()) __builtin_trap();
    if (model.links.size() <= 2) {
      const std::string eqs = symdyn::inspect(model, symdyn::InspectOptions{});
      (void)eqs;
    }
  });
  return 0;
}
