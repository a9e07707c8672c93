// libFuzzer harness: the URDF loader (our XML scan, urdfdom, chain and tree selection, fixed-joint
// lumping, rotation snapping).
//
// Input: the text of a URDF file, loaded from memory (load_urdf_model_from_string) as the whole
// tree. For small models the kinematic tree is built as well (SymbolTable + build_tree), which
// parses every placement and inertia the loader produced. A text with a <dynamics> element is
// loaded a second time with --urdf-friction (LoadOptions::urdf_friction), which reads it.

#include <cstddef>
#include <cstdint>
#include <string>

#include "harness.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/symbols.hpp"
#include "symdyn/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 32 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto load = [&](bool friction) {
    symdyn_fuzz::run_expecting_input_errors_only("urdf", [&] {
      symdyn::LoadOptions options;
      options.path = "fuzz.urdf";
      options.urdf_friction = friction;
      const symdyn::Model model = symdyn::load_urdf_model_from_string(text, options);
      if (model.links.size() > 16) return;
      const symdyn::SymbolTable symbols(model);
      const symdyn::SymTree tree = symdyn::build_tree(model, symbols);
      (void)tree;
    });
  };
  load(false);
  if (text.find("<dynamics") != std::string::npos) load(true);
  return 0;
}
