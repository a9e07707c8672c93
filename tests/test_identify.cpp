// Identification (issue 12), library and CLI level: the grouping formulas of the planar 2R arm
// against the hand derivation (exactly, symbolically), the PUMA 560's count against the literature,
// and `symdyn inspect --base-parameters` in its three formats. The generated regressor is checked
// numerically in tests/codegen/regressor*.cpp.
#include <catch2/catch.hpp>

#include <ginac/ginac.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "support/process.hpp"
#include "symdyn/identify.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/yaml_loader.hpp"

namespace {

const std::string kCli = SYMDYN_CLI;
std::string robot(const std::string& name) {
  return std::string(SYMDYN_SOURCE_DIR) + "/robots/" + name + ".yaml";
}

struct Analysis {
  symdyn::Model model;
  symdyn::identify::BaseParameters bp;
  std::map<std::string, GiNaC::ex> standard;  // name -> symbol
  GiNaC::symtab params;
};

Analysis analyse(const std::string& path) {
  Analysis a;
  a.model = symdyn::load_yaml_model(path);
  const symdyn::SymbolTable sym(a.model);
  a.bp = symdyn::identify::base_parameters(a.model, sym, symdyn::build_tree(a.model, sym));
  for (const auto& s : a.bp.standard) a.standard[s.name] = s.symbol;
  a.params = sym.table();
  return a;
}

}  // namespace

TEST_CASE("planar 2R: the grouping formulas equal the hand derivation exactly", "[identify]") {
  // Hand derivation in tests/codegen/regressor_identify.cpp: ZZR1 = ZZ1 + l1^2 M2,
  // MXR1 = MX1 + l1 M2, and MY1, ZZ2, MX2, MY2 alone; XX, XY, XZ, YY, YZ, MZ of both links and
  // M1 have no effect.
  const Analysis a = analyse(robot("craig_2r"));
  const auto& s = a.standard;
  const GiNaC::ex l1 = a.params.at("l1");
  const std::map<std::string, GiNaC::ex> want = {
      {"ZZR1", s.at("ZZ1") + l1 * l1 * s.at("M2")}, {"MXR1", s.at("MX1") + l1 * s.at("M2")},
      {"MY1", s.at("MY1")}, {"ZZ2", s.at("ZZ2")}, {"MX2", s.at("MX2")}, {"MY2", s.at("MY2")}};
  REQUIRE(a.bp.base.size() == want.size());
  for (const auto& b : a.bp.base) {
    INFO(b.name);
    REQUIRE(want.count(b.name) == 1);
    CHECK((b.formula - want.at(b.name)).expand().is_zero());
  }
  std::vector<std::string> eliminated, grouped;
  for (int k : a.bp.eliminated) eliminated.push_back(a.bp.standard[k].name);
  for (int k : a.bp.grouped) grouped.push_back(a.bp.standard[k].name);
  CHECK(eliminated == std::vector<std::string>{"XX1", "XY1", "XZ1", "YY1", "YZ1", "MZ1", "M1",
                                               "XX2", "XY2", "XZ2", "YY2", "YZ2", "MZ2"});
  CHECK(grouped == std::vector<std::string>{"M2"});
}

TEST_CASE("PUMA 560: 36 inertial base parameters, the classical count", "[identify]") {
  // Khalil and Dombre, "Modeling, Identification and Control of Robots" (2002), sec. 12.5: the
  // PUMA-like 6R arm (axes 2 and 3 parallel, joint 1 vertical) has 36 base inertial parameters;
  // with armature and friction: + Ia3..Ia6 (Ia1 and Ia2 group with ZZR1 and ZZR2) + 3 x 6 friction.
  const Analysis rigid = analyse(robot("puma560_akb"));
  CHECK(rigid.bp.base.size() == 36);
  const Analysis full = analyse(robot("puma560"));
  CHECK(full.bp.base.size() == 36 + 4 + 18);
  std::map<std::string, std::string> names;
  for (const auto& b : full.bp.base) names[b.name] = b.name;
  CHECK(names.count("ZZR1"));
  CHECK(names.count("ZZR2"));
  CHECK(!names.count("Ia1"));
  CHECK(!names.count("Ia2"));
  CHECK(names.count("Ia3"));
}

TEST_CASE("inspect --base-parameters prints text, LaTeX and JSON", "[identify][cli]") {
  using symdyn_test::run_process;
  const auto text = run_process({kCli, "inspect", robot("craig_2r"), "--base-parameters"});
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("ZZR1 = ZZ1 + l₁² M2\n") != std::string::npos);
  CHECK(text.out.find("eliminated, no effect on any torque (13): XX1 XY1") != std::string::npos);
  const auto latex =
      run_process({kCli, "inspect", robot("craig_2r"), "--base-parameters", "--format", "latex"});
  CHECK(latex.exit_code == 0);
  CHECK(latex.out.find("\\mathrm{ZZR}_{1} &= \\mathrm{ZZ}_{1} + l_{1}^{2}\\,\\mathrm{M}_{2}") !=
        std::string::npos);
  const auto json =
      run_process({kCli, "inspect", robot("puma560"), "--base-parameters", "--format", "json"});
  CHECK(json.exit_code == 0);
  CHECK(json.out.find("\"num_base_parameters\": 58") != std::string::npos);
  CHECK(json.out.find("{\"name\": \"ZZR2\", \"link\": 2, \"formula\": \"ZZ2 + Ia2 + ") !=
        std::string::npos);
  // Deterministic, and a bad model fails as every command does.
  CHECK(run_process({kCli, "inspect", robot("puma560"), "--base-parameters", "--format", "json"}).out ==
        json.out);
  const auto bad = run_process({kCli, "inspect", std::string(SYMDYN_TEST_DATA) + "/no_such.yaml",
                                "--base-parameters"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err.find("error:") != std::string::npos);
}

TEST_CASE("generate --identify-links makes only those links' parameters unknown", "[identify][cli]") {
  using symdyn_test::run_process;
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("symdyn_identify_links_" + std::to_string(::getpid())))
          .string();
  const auto r = run_process({kCli, "generate", robot("puma560"), "--out", dir, "--identify-links",
                              "5,6", "--functions", "inverse_dynamics", "--regressor"});
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/puma560_dynamics.hpp");
  const std::string header((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(header.find("  Scalar XX5;\n") != std::string::npos);
  CHECK(header.find("  Scalar Fcn6;\n") != std::string::npos);
  CHECK(header.find("  Scalar XX4;\n") == std::string::npos);
  CHECK(header.find("void base_parameters(const Parameters<Scalar>& p, Scalar* beta)") !=
        std::string::npos);
  const auto bad = run_process({kCli, "generate", robot("puma560"), "--out", dir,
                                "--identify-links", "7"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("error: --identify-links 7: the model's links are numbered 1..6") !=
        std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a dependency found numerically is folded in, also with symbolic geometry", "[identify]") {
  // Joint 1 vertical (gravity along z0), joint 2 perpendicular to it at a symbolic distance l1:
  // ZZ2's column is qdd2 in row 2 only (omega2 has no z2 part from qd1, and z1 . (omega2 x z2) =
  // 0), the armature's column too, so Ia2 joins ZZ2 (Khalil's rule for a second joint
  // perpendicular to a first one parallel to gravity). The coefficient, 1, does not depend on l1:
  // the same at two draws of it.
  const std::string yaml = R"(name: symgeo
gravity: [0, 0, -9.81]
parameters:
  l1: symbolic
links:
  - {name: link1, joint: revolute, alpha: 0, a: 0, d: 0, theta: 0, mass: 1, com: [0.1, 0, 0],
     inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: link2, joint: revolute, alpha: pi/2, a: l1, d: 0, theta: 0, mass: 1,
     com: [0.1, 0.02, 0], inertia: {ixx: 0.01, iyy: 0.02, izz: 0.03}, armature: 0.5}
)";
  const symdyn::Model model = symdyn::load_yaml_model_from_string(yaml, "symgeo.yaml");
  const symdyn::SymbolTable sym(model);
  const auto bp = symdyn::identify::base_parameters(model, sym, symdyn::build_tree(model, sym));
  std::map<std::string, GiNaC::ex> standard, formula;
  for (const auto& s : bp.standard) standard[s.name] = s.symbol;
  for (const auto& b : bp.base) formula[b.name] = b.formula;
  CHECK(bp.numerically_grouped == 1);
  CHECK(bp.base.size() == 8);
  REQUIRE(formula.count("ZZR2"));
  CHECK((formula.at("ZZR2") - standard.at("ZZ2") - standard.at("Ia2")).expand().is_zero());
  const GiNaC::ex l1 = sym.table().at("l1");
  REQUIRE(formula.count("ZZR1"));
  CHECK((formula.at("ZZR1") - standard.at("ZZ1") - standard.at("YY2") - l1 * l1 * standard.at("M2"))
            .expand()
            .is_zero());
}
