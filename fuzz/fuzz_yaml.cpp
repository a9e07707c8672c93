// libFuzzer harness: the YAML model loader (format v1) and its expression parser.
//
// Input: the text of a model file. Loads it from memory (load_yaml_model_from_string), then
// parses every field into GiNaC (SymbolTable + build_tree), the stage that turns the loader's
// expression texts into exact symbolic values. Nothing past the kinematic tree runs here (see
// fuzz_pipeline.cpp for the rest).

#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/symbols.hpp"
#include "symdyn/yaml_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;  // bigger files add nothing but time per execution
  const std::string text(reinterpret_cast<const char*>(data), size);
  symdyn_fuzz::run_expecting_input_errors_only("yaml", [&] {
    const symdyn::Model model = symdyn::load_yaml_model_from_string(text, "fuzz.yaml");
    if (model.links.size() > 16) return;
    const symdyn::SymbolTable symbols(model);
    const symdyn::SymTree tree = symdyn::build_tree(model, symbols);
    (void)tree;
  });
  return 0;
}
