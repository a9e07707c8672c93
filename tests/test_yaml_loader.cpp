// Tests of the YAML model loader (format v1) and of sha256_hex.
//
// The line and column numbers below are those of the files in tests/data/good and
// tests/data/bad; keep them in step when editing those files.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "symdyn/codegen.hpp"
#include "symdyn/emit.hpp"
#include "symdyn/error.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/model.hpp"
#include "symdyn/sha256.hpp"
#include "symdyn/symbols.hpp"
#include "symdyn/yaml_loader.hpp"

using namespace symdyn;

namespace {

std::string data(const std::string& rel) { return std::string(SYMDYN_TEST_DATA) + "/" + rel; }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

double value(const SymbolTable& t, const Expr& e) {
  const GiNaC::ex v = t.parse(e, "test").evalf();
  REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

bool same(const SymbolTable& t, const Expr& e, const GiNaC::ex& expected) {
  return (t.parse(e, "test") - expected).expand().is_zero();
}

const GiNaC::ex& param(const SymbolTable& t, const std::string& name) {
  return t.table().at(name);
}

// Loads `path` and returns the InputError it must throw.
InputError load_error(const std::string& path) {
  try {
    load_yaml_model(path);
  } catch (const InputError& err) {
    return err;
  }
  FAIL("expected symdyn::InputError from " << path);
  return InputError({}, "");
}

InputError string_error(const std::string& text) {
  try {
    load_yaml_model_from_string(text, "inline.yaml");
  } catch (const InputError& err) {
    return err;
  }
  FAIL("expected symdyn::InputError from:\n" << text);
  return InputError({}, "");
}

std::string with_inertia(const std::string& inertia) {
  return "name: arm\ngravity: [0, 0, -9.81]\nlinks:\n  - name: link1\n    joint: revolute\n"
         "    mass: 1\n    inertia: " +
         inertia + "\n";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// SHA-256

TEST_CASE("sha256_hex matches the standard test vectors", "[sha256]") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("sha256_hex pads correctly around block boundaries", "[sha256]") {
  const std::vector<std::pair<size_t, std::string>> vectors = {
      {55, "9f4390f8d30c2dd92ec9f095b65e2b9ae9b0a925a5258e241c9f1e910f734318"},
      {56, "b35439a4ac6f0948b6d6f9e3c6af0f5f590ce20f1bde7090ef7970686ec6738a"},
      {63, "7d3e74a05d7db15bce4ad9ec0658ea98e3f06eeecf16b4c6fff2da457ddc2f34"},
      {64, "ffe054fe7ae0cb6dc65c3af9b61d5209f439851db43d0ba5997337df154668eb"},
      {65, "635361c48bb9eab14198e76ea8ab7f1a41685d6ad62aa9146d301d4f17eb0ae0"},
      {119, "31eba51c313a5c08226adf18d4a359cfdfd8d2e816b13f4af952f7ea6584dcfb"},
      {120, "2f3d335432c70b580af0e8e1b3674a7c020d683aa5f73aaaedfdc55af904c21c"},
  };
  for (const auto& [n, hex] : vectors) {
    INFO(n << " bytes");
    CHECK(sha256_hex(std::string(n, 'a')) == hex);
  }
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  CHECK(sha256_hex(all) == "40aff2e9d2d8922e47afd4648e6967497158785fbd1da870e7110266bf944880");
}

// ---------------------------------------------------------------------------------------------
// Good models

TEST_CASE("a complete model loads with its fields, locations and parameters", "[yaml]") {
  const std::string path = data("good/two_link.yaml");
  const Model m = load_yaml_model(path);
  const SymbolTable t(m);

  CHECK(m.name == "two_link");
  CHECK(m.convention == Convention::Standard);
  CHECK(m.source_file == path);
  CHECK(m.source_sha256 == sha256_hex(read_bytes(path)));
  CHECK(m.source_sha256.size() == 64);
  CHECK(m.notes.empty());

  SECTION("gravity keeps text and location") {
    CHECK(m.gravity[0].text == "0");
    CHECK(m.gravity[2].text == "-g");
    CHECK(m.gravity[2].loc.file == path);
    CHECK(m.gravity[2].loc.line == 4);
    CHECK(m.gravity[2].loc.col == 17);
    CHECK(value(t, m.gravity[2]) == Approx(-9.81));
  }

  SECTION("parameters in declaration order") {
    REQUIRE(m.parameters.size() == 5);
    const std::vector<std::string> names = {"l1", "m1", "g", "l2", "Jm"};
    for (size_t i = 0; i < names.size(); ++i) {
      CHECK(m.parameters[i].name == names[i]);
      CHECK(m.parameters[i].loc.line == static_cast<int>(6 + i));
      CHECK(m.parameters[i].loc.col == 3);
    }
    CHECK(m.parameters[0].symbolic());
    CHECK(m.parameters[1].symbolic());
    REQUIRE_FALSE(m.parameters[2].symbolic());
    CHECK(m.parameters[2].value->text == "9.81");
    CHECK(m.parameters[2].value->loc.line == 8);
    CHECK(m.parameters[2].value->loc.col == 6);
    CHECK(m.parameters[3].value->text == "0.4318");  // exact source text, not a double
    CHECK(m.parameters[4].value->text == "2e-4");
    CHECK(m.has_symbolic_parameters());
    CHECK(t.parameter_names() == std::vector<std::string>{"l1", "m1"});
  }

  SECTION("links: chain, joints, DH rows") {
    REQUIRE(m.links.size() == 3);
    CHECK(m.dof() == 2);
    CHECK(m.links[0].name == "link1");
    CHECK(m.links[1].name == "link2");
    CHECK(m.links[2].name == "tool");
    CHECK(m.links[0].joint == JointType::Revolute);
    CHECK(m.links[1].joint == JointType::Prismatic);
    CHECK(m.links[2].joint == JointType::Fixed);
    for (int i = 0; i < 3; ++i) {
      CHECK(m.links[i].parent == i - 1);
      CHECK(m.links[i].joint_name.empty());
      CHECK(m.links[i].dh.has_value());
      CHECK_FALSE(m.links[i].placement.has_value());
    }
    CHECK(m.links[0].loc.line == 12);
    CHECK(m.links[0].loc.col == 5);
    CHECK(m.links[1].loc.line == 23);
    CHECK(m.links[2].loc.line == 33);

    const DhParams& dh = *m.links[0].dh;
    CHECK(dh.alpha.text == "pi/2");
    CHECK(dh.alpha.loc.line == 14);
    CHECK(dh.alpha.loc.col == 12);
    CHECK(same(t, dh.alpha, GiNaC::Pi / 2));
    CHECK(dh.a.text == "l1");
    CHECK(same(t, dh.a, param(t, "l1")));
    CHECK(dh.d.text == "0.4318");
    CHECK(dh.d.loc.line == 16);
    CHECK(same(t, dh.d, GiNaC::numeric(2159, 5000)));  // exact
    CHECK(dh.theta.text == "0");                       // default

    CHECK(m.links[1].dh->theta.text == "-pi/2");
    CHECK(m.links[1].dh->theta.loc.line == 25);
    CHECK(m.links[2].dh->a.text == "l2");
    CHECK(value(t, m.links[2].dh->a) == Approx(0.4318));
  }

  SECTION("mass, com and inertia") {
    const Link& l1 = m.links[0];
    CHECK(l1.mass.text == "m1");
    CHECK(l1.mass.loc.line == 17);
    CHECK(l1.mass.loc.col == 11);
    CHECK(l1.com[0].text == "-l1/2");
    CHECK(l1.com[0].loc.line == 18);
    CHECK(l1.com[0].loc.col == 11);
    CHECK(l1.com[2].text == "sqrt(2)/2");  // a quoted string expression
    CHECK(value(t, l1.com[2]) == Approx(std::sqrt(2.0) / 2));
    CHECK(l1.inertia.ixx.text == "0.1");
    CHECK(l1.inertia.ixx.loc.line == 19);
    CHECK(l1.inertia.ixx.loc.col == 20);
    CHECK(l1.inertia.izz.text == "0.25");
    CHECK(l1.inertia.ixy.text == "0.01");
    CHECK(l1.inertia.ixz.text == "0");  // default
    CHECK(l1.inertia.iyz.text == "0");

    const Link& l2 = m.links[1];
    CHECK(l2.mass.text == "2");
    CHECK(l2.com[0].text == "0");  // default com
    CHECK(same(t, l2.inertia.ixx, param(t, "m1") * GiNaC::pow(param(t, "l1"), 2)));

    const Link& tool = m.links[2];
    CHECK(tool.mass.text == "0");
    CHECK(tool.inertia.ixx.text == "0");  // the whole inertia key is absent
    CHECK(tool.inertia.iyz.text == "0");
  }

  SECTION("link-side joint terms") {
    const JointTerms& j = m.links[0].terms;
    REQUIRE(j.armature.has_value());
    CHECK(j.armature->text == "0.5");
    CHECK(j.armature->loc.line == 20);
    REQUIRE(j.viscous.has_value());
    CHECK(j.viscous->text == "1.5");
    REQUIRE(j.coulomb.has_value());
    CHECK((*j.coulomb)[0].text == "0.2");
    CHECK((*j.coulomb)[1].text == "-0.3");
    CHECK((*j.coulomb)[1].loc.line == 22);
    CHECK((*j.coulomb)[1].loc.col == 20);
    CHECK(j.has_friction());
    CHECK(m.links[2].terms.empty());
  }

  SECTION("motor-side terms are converted to the link side") {
    const JointTerms& j = m.links[1].terms;
    REQUIRE(j.armature.has_value());
    REQUIRE(j.viscous.has_value());
    REQUIRE(j.coulomb.has_value());
    CHECK(j.armature->text == "(-50)^2*(Jm)");
    CHECK(value(t, *j.armature) == Approx(2500 * 2e-4));
    CHECK(value(t, *j.viscous) == Approx(2500 * 1e-3));
    CHECK(value(t, (*j.coulomb)[0]) == Approx(50 * 0.01));   // |G| Tc+
    CHECK(value(t, (*j.coulomb)[1]) == Approx(50 * -0.02));  // |G| Tc-
    // Located at the motor block.
    CHECK(j.armature->loc.line == 29);
    CHECK(j.armature->loc.col == 7);
    CHECK((*j.coulomb)[1].loc.line == 29);
  }
}

TEST_CASE("a minimal model takes the documented defaults", "[yaml]") {
  const Model m = load_yaml_model(data("good/minimal.yaml"));
  CHECK(m.name == "minimal");
  CHECK(m.convention == Convention::Modified);
  CHECK(m.parameters.empty());
  CHECK_FALSE(m.has_symbolic_parameters());
  REQUIRE(m.links.size() == 1);
  const Link& l = m.links[0];
  CHECK(l.parent == -1);
  CHECK(l.dh->alpha.text == "0");
  CHECK(l.dh->a.text == "0");
  CHECK(l.dh->d.text == "0");
  CHECK(l.dh->theta.text == "0");
  for (const Expr& c : l.com) CHECK(c.text == "0");
  for (const Expr* e : {&l.inertia.ixx, &l.inertia.iyy, &l.inertia.izz, &l.inertia.ixy,
                        &l.inertia.ixz, &l.inertia.iyz})
    CHECK(e->text == "0");
  CHECK(l.terms.empty());
  CHECK(l.mass.text == "1");
  CHECK(m.dof() == 1);
}

TEST_CASE("load_yaml_model_from_string uses the given path in locations", "[yaml]") {
  const std::string text = read_bytes(data("good/minimal.yaml"));
  const Model m = load_yaml_model_from_string(text, "robots/minimal.yaml");
  CHECK(m.source_file == "robots/minimal.yaml");
  CHECK(m.source_sha256 == sha256_hex(text));
  CHECK(m.links[0].mass.loc.file == "robots/minimal.yaml");
  CHECK(m.links[0].mass.loc.line == 7);
}

TEST_CASE("physically possible inertias are accepted", "[yaml][inertia]") {
  // A thin rod and a thin disc sit exactly on the triangle inequality.
  CHECK_NOTHROW(load_yaml_model_from_string(with_inertia("{ixx: 0, iyy: 1, izz: 1}"), "a"));
  CHECK_NOTHROW(load_yaml_model_from_string(with_inertia("{ixx: 1, iyy: 1, izz: 2}"), "a"));
  CHECK_NOTHROW(load_yaml_model_from_string(with_inertia("{ixx: 0.1, iyy: 0.1, izz: 0.2}"), "a"));
  // A box (1 x 2 x 3, mass 12) rotated by 30 degrees about z: principal moments 13, 10, 5.
  // ixx = 13 c^2 + 10 s^2, iyy = 13 s^2 + 10 c^2, ixy = -(13 - 10) s c.
  CHECK_NOTHROW(load_yaml_model_from_string(
      with_inertia("{ixx: 12.25, iyy: 10.75, izz: 5, ixy: -3*sqrt(3)/4}"), "a"));
  // Symbolic entries: nothing decidable is wrong.
  CHECK_NOTHROW(load_yaml_model_from_string(
      "name: arm\ngravity: [0, 0, -9.81]\nparameters: {Ia: symbolic, Ib: symbolic}\nlinks:\n"
      "  - {name: link1, joint: revolute, mass: 1, inertia: {ixx: Ia, iyy: Ib, izz: Ia-Ib}}\n",
      "a"));
  // A product of inertia too large for the moments: principal moments -0.5, 2, 2.5.
  const InputError err = string_error(with_inertia("{ixx: 1, iyy: 1, izz: 2, ixy: 1.5}"));
  CHECK(std::string(err.what()).find("negative") != std::string::npos);
  CHECK(err.loc().line == 7);
}

TEST_CASE("inline errors", "[yaml][errors]") {
  SECTION("parameters that are not a mapping") {
    const InputError err =
        string_error("name: arm\ngravity: [0, 0, -9.81]\nparameters: []\nlinks: [{}]\n");
    CHECK(std::string(err.what()).find("'parameters' must be a mapping") != std::string::npos);
    CHECK(err.loc().line == 3);
    CHECK(err.loc().col == 13);
  }
  SECTION("a symbolic parameter named like a C++ keyword") {
    const InputError err = string_error(
        "name: arm\ngravity: [0, 0, -9.81]\nparameters:\n  int: symbolic\nlinks: []\n");
    CHECK(std::string(err.what()).find("'int'") != std::string::npos);
    CHECK(err.loc().line == 4);
    CHECK(err.loc().col == 3);
  }
  SECTION("joint variables may not appear in model fields") {
    const InputError err = string_error(
        "name: arm\ngravity: [0, 0, -9.81]\nlinks:\n  - {name: l, joint: revolute, mass: q1}\n");
    CHECK(std::string(err.what()).find("q1") != std::string::npos);
    CHECK(err.loc().line == 4);
  }
  SECTION("the first error is reported") {
    const InputError err = string_error(
        "name: arm\ngravity: [0, 0, -9.81]\nlinks:\n  - {name: a, joint: revolute, mass: -1}\n"
        "  - {name: b, joint: screw, mass: 1}\n");
    CHECK(std::string(err.what()).find("'mass' of link 'a'") != std::string::npos);
    CHECK(err.loc().line == 4);
  }
}

// ---------------------------------------------------------------------------------------------
// Bad files: one per case, each pointing at the offending node.

namespace {
struct BadCase {
  const char* file;
  int line;
  int col;
  std::vector<std::string> mentions;  // substrings the message must contain
};

const std::vector<BadCase>& bad_cases() {
  static const std::vector<BadCase> cases = {
      {"syntax_error.yaml", 7, 10, {"YAML syntax error"}},
      {"top_level_sequence.yaml", 2, 1, {"top level", "mapping"}},
      {"empty.yaml", 0, 0, {"empty", "name", "gravity", "links"}},
      {"missing_name.yaml", 2, 1, {"missing required field 'name'", "add e.g."}},
      {"missing_gravity.yaml", 2, 1, {"missing required field 'gravity'", "[0, 0, -9.81]"}},
      {"missing_links.yaml", 2, 1, {"missing required field 'links'"}},
      {"missing_mass.yaml", 5, 5, {"missing required field 'mass'", "link 'link1'"}},
      {"missing_izz.yaml", 8, 14, {"missing required field 'izz'", "inertia", "link 'link1'"}},
      {"unknown_field.yaml", 7, 5,
       {"unknown field 'mas' in link 'link1'; did you mean 'mass'?"}},
      {"unknown_top_field.yaml", 3, 1, {"unknown field 'gravty'", "did you mean 'gravity'?"}},
      {"unknown_field_far.yaml", 8, 5, {"unknown field 'colour'", "valid fields are", "mass"}},
      {"duplicate_key.yaml", 8, 5, {"'mass' is given twice", "line 7"}},
      {"duplicate_link.yaml", 8, 11, {"link name 'link1' is used twice", "line 5"}},
      {"com_scalar.yaml", 8, 10, {"'com' of link 'link1'", "sequence of 3", "scalar '3'"}},
      {"links_map.yaml", 4, 8, {"'links' must be a sequence", "mapping"}},
      {"link_not_map.yaml", 5, 5, {"link #1", "must be a mapping"}},
      {"zero_links.yaml", 4, 8, {"'links' is empty", "at least one link"}},
      {"unknown_joint.yaml", 6, 12,
       {"unknown joint type 'rotary'", "revolute, prismatic, fixed"}},
      {"bad_convention.yaml", 3, 13, {"'craig'", "modified", "standard"}},
      {"bad_expression.yaml", 7, 12, {"links.link1.alpha", "pi/*2", "cannot parse"}},
      {"undeclared_parameter.yaml", 9, 11,
       {"links.link1.mass", "'m3' is not a declared parameter", "parameters:",
        "did you mean 'm1'?"}},
      {"gravity_undeclared.yaml", 3, 17, {"gravity[2]", "'g' is not a declared parameter"}},
      {"parameter_bad_value.yaml", 5, 6, {"parameters.g", "9.81 m/s^2"}},
      {"parameter_forward_reference.yaml", 5, 6,
       {"parameters.g", "'g0'", "declared above", "declare it earlier"}},
      {"reserved_parameter.yaml", 6, 3, {"'q1'", "reserved", "rename"}},
      {"empty_mass.yaml", 7, 5, {"'mass' of link 'link1' is empty"}},
      {"negative_mass.yaml", 7, 11, {"'mass' of link 'link1'", "-2.5", "negative", ">= 0"}},
      {"negative_mass_symbolic.yaml", 9, 11, {"'mass' of link 'link1'", "-m1", "negative"}},
      {"inertia_negative_moment.yaml", 8, 14,
       {"'inertia' of link 'link1'", "not physically possible", "negative", "ixy"}},
      {"inertia_triangle.yaml", 9, 7,
       {"'inertia' of link 'link1'", "not physically possible", "triangle inequality"}},
      {"inertia_symbolic_negative.yaml", 10, 38,
       {"'inertia.izz' of link 'link1'", "-I1", "negative"}},
      {"bad_name.yaml", 2, 7, {"'name'", "'2r-arm'", "not a C++ identifier"}},
      {"keyword_name.yaml", 2, 7, {"'name'", "'class'", "reserved word"}},
      {"gravity_two.yaml", 3, 10, {"'gravity'", "sequence of 3", "2 entries"}},
      {"gravity_scalar.yaml", 3, 10, {"'gravity'", "sequence of 3", "scalar '-9.81'"}},
      {"coulomb_one.yaml", 8, 14, {"'coulomb' of link 'link1'", "sequence of 2", "1 entry"}},
      {"both_viscous.yaml", 11, 7,
       {"link 'link1'", "both 'viscous' (line 8) and 'motor.viscous'"}},
      {"motor_no_gear.yaml", 8, 12, {"missing required field 'gear_ratio'", "'motor'"}},
      {"deg_on_length.yaml", 8, 8,
       {"'a' of link 'link1' = '0.4318deg'", "only for the DH angles alpha and theta",
        "without 'deg' (e.g. '0.4318')"}},
      {"deg_in_parameter.yaml", 5, 10,
       {"parameter 'twist' = '-90deg'", "only for the DH angles", "'twist: -90'",
        "'alpha: twist deg' or 'angles: degrees'"}},
      {"angles_unknown.yaml", 3, 9,
       {"unknown angle unit 'degree' for 'angles'", "'radians' (the default) or 'degrees'",
        "did you mean 'degrees'?"}},
      {"degrees_with_pi.yaml", 12, 12,
       {"'alpha' of link 'link2' = '-pi/2' contains pi", "'angles: degrees' (line 3)",
        "radians by mistake", "without pi ('-90')", "'angles: radians'"}},
      {"deg_suffix_with_pi.yaml", 7, 12,
       {"'theta' of link 'link1' = 'pi/4 deg' contains pi but is marked 'deg'", "('45deg')",
        "drop 'deg'"}},
      // Issue "Trust": bad numbers and resource limits (test_bad_input.cpp has more).
      {"exponent_limit.yaml", 24, 8, {"'l1^1000000'", "larger than 64, the limit"}},
      {"division_by_zero.yaml", 25, 8, {"links.link2.a", "division by zero in '1/0'"}},
      {"division_by_zero_symbolic.yaml", 11, 8, {"division by zero", "is 0)"}},
      {"planar_400.yaml", 909, 5,
       {"link 'link101'", "400 moving joints", "limit of 100", "--max-joints 400"}},
      {"expression_too_deep.yaml", 11, 8, {"nested more than 100 levels deep"}},
      {"expansion_limit.yaml", 11, 8, {"1771 terms", "limit of 1000"}},
      {"number_too_large.yaml", 11, 8, {"out of the range of double"}},
      {"number_bits_limit.yaml", 11, 8, {"more than 4096 bits"}},
      {"unknown_function.yaml", 11, 8, {"'gamma' is not a function"}},
      {"pole.yaml", 11, 8, {"'tan(pi/2)' is undefined"}},
      {"not_real_function.yaml", 11, 8, {"'asin(2)'", "not real"}},
  };
  return cases;
}
}  // namespace

TEST_CASE("every bad file is rejected at the offending node", "[yaml][errors]") {
  for (const BadCase& c : bad_cases()) {
    const std::string path = data(std::string("bad/") + c.file);
    INFO(path);
    const InputError err = load_error(path);
    INFO(err.formatted());
    CHECK(err.loc().file == path);
    CHECK(err.loc().line == c.line);
    CHECK(err.loc().col == c.col);
    const std::string what = err.what();
    for (const std::string& s : c.mentions) {
      INFO("message should mention: " << s);
      CHECK(what.find(s) != std::string::npos);
    }
    std::string prefix = path;
    if (c.line > 0) prefix += ":" + std::to_string(c.line) + ":" + std::to_string(c.col);
    CHECK(err.formatted() == prefix + ": error: " + what);
  }
}

TEST_CASE("every file in tests/data/bad has a case", "[yaml][errors]") {
  // Guards against a bad file that nobody checks.
  std::set<std::string> listed;
  for (const BadCase& c : bad_cases()) listed.insert(c.file);
  for (const auto& entry : std::filesystem::directory_iterator(data("bad"))) {
    const std::string name = entry.path().filename().string();
    INFO(name);
    CHECK(listed.count(name) == 1);
  }
}

TEST_CASE("a missing file or a directory is reported at the path", "[yaml][errors]") {
  const std::string path = data("bad/does_not_exist.yaml");
  const InputError err = load_error(path);
  CHECK(err.loc().file == path);
  CHECK(err.loc().line == 0);
  CHECK(std::string(err.what()).find("does not exist") != std::string::npos);
  CHECK(err.formatted() == path + ": error: " + err.what());

  const InputError dir = load_error(data("bad"));
  CHECK(dir.loc().line == 0);
  CHECK(std::string(dir.what()).find("directory") != std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// DH angles as people write them: doubles printed by a toolbox, degrees, near misses.

namespace {

// A 3-joint arm whose DH angles are filled in; `top` goes before `links:` (e.g. "angles: degrees").
std::string arm3(const std::string& alpha2, const std::string& theta2, const std::string& alpha3,
                 const std::string& top = "", const std::string& convention = "modified",
                 const std::string& al = "1.5707963267948966") {
  return "name: arm3\n"  // line 1
         "convention: " +
         convention +
         "\n"                        // 2
         "gravity: [0, 0, -9.81]\n"  // 3
         "parameters: {l2: symbolic, th0: symbolic, al: " +
         al + "}\n"                           // 4
         + (top.empty() ? "" : top + "\n") +  // 5 if given
         "links:\n"
         "  - name: l1\n"
         "    joint: revolute\n"
         "    d: 0.3\n"
         "    mass: 2\n"
         "    com: [0, 0, -0.1]\n"
         "    inertia: {ixx: 0.02, iyy: 0.02, izz: 0.01}\n"
         "  - name: l2\n"
         "    joint: revolute\n"
         "    alpha: " +
         alpha2 +
         "\n"  // line 14 (15 with `top`)
         "    a: 0.05\n"
         "    theta: " +
         theta2 +
         "\n"  // 16 (17)
         "    mass: 1.5\n"
         "    com: [l2, 0, 0]\n"
         "    inertia: {ixx: 0.005, iyy: 0.03, izz: 0.03}\n"
         "  - name: l3\n"
         "    joint: revolute\n"
         "    alpha: " +
         alpha3 +
         "\n"  // 22 (23)
         "    a: 0.4\n"
         "    mass: 1\n"
         "    com: [0.15, 0, 0]\n"
         "    inertia: {ixx: 0.003, iyy: 0.01, izz: 0.01}\n";
}

Model load_text(const std::string& text) { return load_yaml_model_from_string(text, "arm3.yaml"); }

std::string all_notes(const Model& m) {
  std::string out;
  for (const auto& n : m.notes) out += n + "\n";
  return out;
}

// The DH angles of `a` and `b` are the same exact values and, but for `except`, the same texts;
// the other DH fields are the same texts.
void check_same_dh(const Model& a, const Model& b, const std::string& except = "") {
  REQUIRE(a.links.size() == b.links.size());
  const SymbolTable ta(a), tb(b);
  for (size_t i = 0; i < a.links.size(); ++i) {
    INFO("link " << a.links[i].name);
    const DhParams& x = *a.links[i].dh;
    const DhParams& y = *b.links[i].dh;
    if (x.alpha.text != except) CHECK(x.alpha.text == y.alpha.text);
    if (x.theta.text != except) CHECK(x.theta.text == y.theta.text);
    CHECK(ta.parse(x.alpha, "a").is_equal(tb.parse(y.alpha, "b")));
    CHECK(ta.parse(x.theta, "a").is_equal(tb.parse(y.theta, "b")));
    CHECK(x.a.text == y.a.text);
    CHECK(x.d.text == y.d.text);
  }
}

std::string angle_text(const std::string& value, const std::string& top = "") {
  const Model m = load_text(arm3(value, "0", "0", top));
  return m.links[1].dh->alpha.text;
}

// The generated header without the lines that name the model file or its hash.
std::string header_of(const std::string& text, double snap_angles = 1e-12) {
  const Model model = load_yaml_model_from_string(text, "arm3.yaml", limits::kJoints, snap_angles);
  const SymbolTable symbols(model);
  const SymTree tree = build_tree(model, symbols);
  const std::string header = emit_header(generate_model(model, symbols, tree, ""));
  std::istringstream in(header);
  std::string out, line;
  while (std::getline(in, line))
    if (line.find("arm3.yaml") == std::string::npos && line.find("sha256") == std::string::npos)
      out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("DH angles within 1e-12 of a multiple of pi/2 snap to it exactly, with a note",
          "[yaml][angles]") {
  SECTION("a PUMA table with the angles as a toolbox prints them is the exact table") {
    const std::string path = data("equivalent/puma560_decimal.yaml");
    const Model decimal = load_yaml_model(path);
    const Model exact = load_yaml_model(std::string(SYMDYN_SOURCE_DIR) + "/robots/puma560.yaml");
    check_same_dh(decimal, exact, "0.0");  // exact already: kept as written
    CHECK(exact.notes.empty());
    const std::vector<std::string> expected = {
        "line 14: alpha of link 'link1' = 1.5707963267948966 snapped to pi/2",
        "line 21: theta of link 'link2' = -6.123233995736766e-17 snapped to 0",
        "line 24: alpha of link 'link2' = 6.123233995736766e-17 snapped to 0",
        "line 33: alpha of link 'link3' = -1.5707963267948966 snapped to -pi/2",
        "line 43: alpha of link 'link4' = 1.5707963267948966 snapped to pi/2",
        "line 52: alpha of link 'link5' = -1.5707963267948966 snapped to -pi/2"};
    CHECK(decimal.notes == expected);  // in file order; 'alpha: 0.0' of link6 is exact: no note
  }
  SECTION("any multiple of pi/2, in both conventions") {
    for (const std::string conv : {"modified", "standard"}) {
      INFO(conv);
      const Model m = load_text(arm3("3.141592653589793", "-1.5707963267948966",
                                     "4.71238898038469", "", conv));
      const SymbolTable t(m);
      CHECK(m.links[1].dh->alpha.text == "pi");
      CHECK(m.links[1].dh->theta.text == "-pi/2");
      CHECK(m.links[2].dh->alpha.text == "3*pi/2");
      CHECK(t.parse(m.links[1].dh->alpha, "x").is_equal(GiNaC::Pi));
      CHECK(t.parse(m.links[1].dh->theta, "x").is_equal(-GiNaC::Pi / 2));
      CHECK(t.parse(m.links[2].dh->alpha, "x").is_equal(3 * GiNaC::Pi / 2));
      CHECK(all_notes(m) ==
            "line 14: alpha of link 'l2' = 3.141592653589793 snapped to pi\n"
            "line 16: theta of link 'l2' = -1.5707963267948966 snapped to -pi/2\n"
            "line 22: alpha of link 'l3' = 4.71238898038469 snapped to 3*pi/2\n");
    }
    CHECK(angle_text("-3.141592653589793") == "-pi");
    CHECK(angle_text("6.283185307179586") == "2*pi");
    CHECK(angle_text("6.123e-17") == "0");
    CHECK(angle_text("-1e-13") == "0");
    CHECK(angle_text("3.14159265358979/2") == "pi/2");  // a numeric expression
    CHECK(angle_text("1e300") == "1e300");                 // no multiple of pi/2 to speak of
  }
  SECTION("a numeric parameter used as an angle snaps too; the parameter is not changed") {
    const Model m = load_text(arm3("al", "0", "-al"));
    CHECK(m.links[1].dh->alpha.text == "pi/2");
    CHECK(m.links[2].dh->alpha.text == "-pi/2");
    CHECK(m.parameters[2].value->text == "1.5707963267948966");
    CHECK(all_notes(m) ==
          "line 14: alpha of link 'l2' = al (= 1.5707963267948966) snapped to pi/2\n"
          "line 22: alpha of link 'l3' = -al (= -1.5707963267948966) snapped to -pi/2\n");
  }
  SECTION("whole multiples of 15 above 15 in radians: probably degrees, said in a note") {
    const Model m = load_text(arm3("90", "-180", "45"));
    CHECK(m.links[1].dh->alpha.text == "90");  // kept: a number of radians is allowed
    CHECK(m.links[1].dh->theta.text == "-180");
    CHECK(all_notes(m) ==
          "line 14: alpha of link 'l2' = 90 is read in radians (90 rad); if the table is in "
          "degrees, add 'angles: degrees' to the model (or write 90deg)\n"
          "line 16: theta of link 'l2' = -180 is read in radians (-180 rad); if the table is in "
          "degrees, add 'angles: degrees' to the model (or write -180deg)\n"
          "line 22: alpha of link 'l3' = 45 is read in radians (45 rad); if the table is in "
          "degrees, add 'angles: degrees' to the model (or write 45deg)\n");
    // In degrees, or below 15, or not a multiple of 15: no such note.
    CHECK(load_text(arm3("90", "-180", "45", "angles: degrees")).notes.size() == 0);
    CHECK(load_text(arm3("90deg", "0", "0")).notes.size() == 0);
    CHECK(load_text(arm3("2", "-3", "10")).notes.size() == 0);
    CHECK(load_text(arm3("100", "0", "0")).notes.size() == 0);
    // A numeric parameter: its value is shown, and the suffix is written apart from the name.
    CHECK(all_notes(load_text(arm3("2*al", "0", "0", "", "modified", "90"))) ==
          "line 14: alpha of link 'l2' = 2*al (= 180) is read in radians (180 rad); if the table "
          "is in degrees, add 'angles: degrees' to the model (or write 2*al deg)\n");
  }
  SECTION("exact values are left alone, without a note") {
    for (const std::string v : {"0", "0.0", "-0", "pi/2", "-pi/2", "pi", "2*pi/4", "pi/3",
                                "pi/2 + 1e-15", "0.3", "-2.5", "sqrt(2)"}) {
      INFO(v);
      const Model m = load_text(arm3(v, v, "0"));
      CHECK(m.links[1].dh->alpha.text == v);
      CHECK(m.links[1].dh->theta.text == v);
      CHECK(m.notes.empty());
    }
  }
  SECTION("symbolic angles are left alone, without a note") {
    for (const std::string v : {"th0", "-th0", "th0 + 1.5707963267948966", "2*th0"}) {
      INFO(v);
      const Model m = load_text(arm3(v, v, "0"));
      CHECK(m.links[1].dh->alpha.text == v);
      CHECK(m.links[1].dh->theta.text == v);
      CHECK(m.notes.empty());
    }
  }
  SECTION("other fields are not snapped") {
    const Model m = load_text(arm3("0", "0", "0") + "    d: 1.5707963267948966\n");
    CHECK(m.links[2].dh->d.text == "1.5707963267948966");
    CHECK(m.notes.empty());
  }
}

TEST_CASE("a DH angle close to a multiple of pi/2 is kept, with a note suggesting it",
          "[yaml][angles]") {
  const Model m = load_text(arm3("1.5708", "0.0001", "3.1416"));
  CHECK(m.links[1].dh->alpha.text == "1.5708");
  CHECK(m.links[1].dh->theta.text == "0.0001");
  CHECK(m.links[2].dh->alpha.text == "3.1416");
  CHECK(all_notes(m) ==
        "line 14: alpha of link 'l2' = 1.5708 is 3.7e-06 from pi/2; write pi/2 if that is what "
        "you mean (or pass --snap-angles 1e-05)\n"
        "line 16: theta of link 'l2' = 0.0001 is 0.0001 from 0; write 0 if that is what you mean "
        "(or pass --snap-angles 1e-04)\n"
        "line 22: alpha of link 'l3' = 3.1416 is 7.3e-06 from pi; write pi if that is what you "
        "mean (or pass --snap-angles 1e-05)\n");
  const SymbolTable t(m);
  CHECK(t.parse(m.links[1].dh->alpha, "x").is_equal(GiNaC::numeric(7854, 5000)));

  SECTION("1.571 is 2e-4 away; 1.6 and 0.01 are far enough not to be a slip") {
    const Model n = load_text(arm3("1.571", "1.6", "0.01"));
    CHECK(all_notes(n) ==
          "line 14: alpha of link 'l2' = 1.571 is 0.0002 from pi/2; write pi/2 if that is what "
          "you mean (or pass --snap-angles 1e-03)\n");
  }
  SECTION("in degrees, the distance and the suggestion are in degrees") {
    const Model d = load_text(arm3("89.99", "-90.01deg", "0", "angles: degrees"));
    CHECK(d.links[1].dh->alpha.text == "8999*pi/18000");
    CHECK(d.links[1].dh->theta.text == "-9001*pi/18000");
    CHECK(all_notes(d) ==
          "line 15: alpha of link 'l2' = 89.99 (in degrees) is 0.01 degrees from 90 degrees "
          "(pi/2); write 90 if that is what you mean (or pass --snap-angles 1e-03)\n"
          "line 17: theta of link 'l2' = -90.01deg is 0.01 degrees from -90 degrees (-pi/2); "
          "write -90deg if that is what you mean (or pass --snap-angles 1e-03)\n");
  }
}

TEST_CASE("DH angles in degrees: 'angles: degrees' or the suffix 'deg'", "[yaml][angles]") {
  SECTION("Craig's PUMA in degrees is the PUMA in radians") {
    const Model deg = load_yaml_model(data("equivalent/puma560_deg.yaml"));
    const Model rad = load_yaml_model(std::string(SYMDYN_SOURCE_DIR) + "/robots/puma560.yaml");
    check_same_dh(deg, rad);
    CHECK(deg.notes.empty());  // an exact conversion is not worth a note
  }
  SECTION("angles: degrees converts every alpha and theta exactly") {
    const Model m = load_text(arm3("-90", "45", "30", "angles: degrees"));
    const SymbolTable t(m);
    CHECK(m.links[1].dh->alpha.text == "-pi/2");
    CHECK(m.links[1].dh->theta.text == "pi/4");
    CHECK(m.links[2].dh->alpha.text == "pi/6");
    CHECK(t.parse(m.links[1].dh->alpha, "x").is_equal(-GiNaC::Pi / 2));
    CHECK(t.parse(m.links[1].dh->theta, "x").is_equal(GiNaC::Pi / 4));
    CHECK(m.links[0].dh->alpha.text == "0");
    CHECK(m.links[1].dh->a.text == "0.05");  // lengths are not angles
    CHECK(m.notes.empty());
    CHECK(angle_text("180", "angles: degrees") == "pi");
    CHECK(angle_text("-270", "angles: degrees") == "-3*pi/2");
    CHECK(angle_text("0", "angles: degrees") == "0");
    CHECK(angle_text("12.5", "angles: degrees") == "5*pi/72");
    CHECK(angle_text("al", "angles: degrees") != "al");  // parameters are converted where used
  }
  SECTION("angles: radians is the default") {
    CHECK(angle_text("1", "angles: radians") == "1");
    CHECK(angle_text("pi/2", "angles: radians") == "pi/2");
  }
  SECTION("the suffix deg works in any DH angle field, with or without angles: degrees") {
    const Model m = load_text(arm3("-90deg", "45 deg", "90deg"));
    CHECK(m.links[1].dh->alpha.text == "-pi/2");
    CHECK(m.links[1].dh->theta.text == "pi/4");
    CHECK(m.links[2].dh->alpha.text == "pi/2");
    CHECK(m.notes.empty());
    CHECK(angle_text("-90deg", "angles: degrees") == "-pi/2");
    CHECK(angle_text("(30 + 15)deg") == "pi/4");
    CHECK(angle_text("-90deg", "angles: radians") == "-pi/2");
  }
  SECTION("decimal degrees at round-off distance snap, with a note") {
    const Model m = load_text(arm3("89.99999999999999", "-90.00000000000001deg", "0",
                                   "angles: degrees"));
    CHECK(m.links[1].dh->alpha.text == "pi/2");
    CHECK(m.links[1].dh->theta.text == "-pi/2");
    CHECK(all_notes(m) ==
          "line 15: alpha of link 'l2' = 89.99999999999999 (in degrees) snapped to 90 degrees "
          "(pi/2)\n"
          "line 17: theta of link 'l2' = -90.00000000000001deg snapped to -90 degrees (-pi/2)\n");
  }
  SECTION("a symbolic angle in degrees is converted, and the note says its unit") {
    const Model m = load_text(arm3("0", "th0 deg", "0"));
    CHECK(m.links[1].dh->theta.text == "(th0)*pi/180");
    const SymbolTable t(m);
    const GiNaC::ex th0 = param(t, "th0");
    CHECK(same(t, m.links[1].dh->theta, th0 * GiNaC::Pi / 180));
    CHECK(all_notes(m) == "line 16: theta of link 'l2' = th0 deg is converted to (th0)*pi/180 "
                          "radians; the parameters in it are in degrees\n");
  }
  SECTION("a name ending in deg is a name") {
    const std::string text =
        "name: arm\ngravity: [0, 0, -9.81]\nparameters: {twist_deg: symbolic}\nlinks:\n"
        "  - {name: l1, joint: revolute, alpha: twist_deg, mass: 1}\n";
    const Model m = load_yaml_model_from_string(text, "inline.yaml");
    CHECK(m.links[0].dh->alpha.text == "twist_deg");
    CHECK(m.notes.empty());
  }
}

TEST_CASE("misused degrees are errors at the value", "[yaml][angles][errors]") {
  SECTION("deg on fields that are not DH angles") {
    struct Case {
      std::string text;
      int line, col;
      std::string mentions;
    };
    const std::string head = "name: arm\ngravity: [0, 0, -9.81]\nlinks:\n  - name: l1\n"
                             "    joint: revolute\n";  // lines 1-5
    const std::vector<Case> cases = {
        {head + "    mass: 2deg\n", 6, 11, "'mass' of link 'l1' = '2deg'"},
        {head + "    mass: 1\n    d: 90 deg\n", 7, 8, "'d' of link 'l1' = '90 deg'"},
        {head + "    mass: 1\n    com: [0, 90deg, 0]\n", 7, 14,
         "'com' of link 'l1' entry 1 = '90deg'"},
        {head + "    mass: 1\n    inertia: {ixx: 1, iyy: 1, izz: 1deg}\n", 7, 36,
         "'inertia.izz' of link 'l1' = '1deg'"},
        {"name: arm\ngravity: [0, 0, -9.81deg]\nlinks:\n  - {name: l1, joint: revolute, mass: 1}\n",
         2, 17, "'gravity' entry 2 = '-9.81deg'"},
    };
    for (const Case& c : cases) {
      const InputError err = string_error(c.text);
      INFO(err.formatted());
      CHECK(err.loc().line == c.line);
      CHECK(err.loc().col == c.col);
      const std::string what = err.what();
      CHECK(what.find(c.mentions) != std::string::npos);
      CHECK(what.find("the suffix 'deg' is only for the DH angles alpha and theta") !=
            std::string::npos);
    }
  }
  SECTION("angles: must be radians or degrees") {
    const InputError err = string_error(arm3("0", "0", "0", "angles: [degrees]"));
    CHECK(err.loc().line == 5);
    CHECK(std::string(err.what()).find("'angles' must be the word 'radians' or 'degrees'") !=
          std::string::npos);
    const InputError rad = string_error(arm3("0", "0", "0", "angles: rad"));
    CHECK(rad.loc().line == 5);
    CHECK(std::string(rad.what()).find("unknown angle unit 'rad'") != std::string::npos);
  }
  SECTION("pi in an angle that is read in degrees, also through a parameter") {
    const InputError err = string_error(
        "name: arm\nangles: degrees\ngravity: [0, 0, -9.81]\nparameters: {tw: pi/2}\nlinks:\n"
        "  - name: l1\n    joint: revolute\n    alpha: tw\n    mass: 1\n");
    CHECK(err.loc().line == 8);
    CHECK(err.loc().col == 12);
    CHECK(std::string(err.what()) ==
          "'alpha' of link 'l1' = 'tw' contains pi, but 'angles: degrees' (line 2) reads DH "
          "angles in degrees, so this looks like radians by mistake; write it in degrees without "
          "pi ('90'), or set 'angles: radians'");
  }
}

TEST_CASE("decimal and degree DH angles generate the same header as the exact ones",
          "[yaml][angles][codegen]") {
  const std::string exact = header_of(arm3("pi/2", "-pi/2", "pi"));
  CHECK(exact.find("arm3") != std::string::npos);
  CHECK(header_of(arm3("1.5707963267948966", "-1.5707963267948966", "3.141592653589793")) ==
        exact);
  CHECK(header_of(arm3("90", "-90", "180", "angles: degrees")) == exact);
  CHECK(header_of(arm3("90deg", "-90 deg", "180.00000000000003deg")) == exact);
  CHECK(header_of(arm3("al", "-al", "2*al")) == exact);
  // and a near miss is a different robot
  CHECK(header_of(arm3("1.5708", "-pi/2", "pi")) != exact);
}

TEST_CASE("DH angles with --snap-angles: truncated values within the tolerance give the exact header",
          "[yaml][angles][codegen]") {
  const std::string exact = header_of(arm3("pi/2", "-pi/2", "pi"));
  const std::string truncated = arm3("1.5708", "-1.5708", "3.1416");
  CHECK(header_of(truncated) != exact);  // 3.7e-06 and 7.3e-06 rad: beyond the default 1e-12
  CHECK(header_of(truncated, 1e-5) == exact);
  const Model m = load_yaml_model_from_string(truncated, "arm3.yaml", limits::kJoints, 1e-5);
  CHECK(all_notes(m) ==
        "line 14: alpha of link 'l2' = 1.5708 snapped to pi/2\n"
        "line 16: theta of link 'l2' = -1.5708 snapped to -pi/2\n"
        "line 22: alpha of link 'l3' = 3.1416 snapped to pi\n");
  // A tolerance below the distance keeps the value, and the note names the one that would do.
  const Model kept = load_yaml_model_from_string(arm3("1.5708", "0", "0"), "arm3.yaml",
                                                 limits::kJoints, 1e-6);
  CHECK(kept.links[1].dh->alpha.text == "1.5708");
  CHECK(all_notes(kept).find("(or pass --snap-angles 1e-05)") != std::string::npos);
}
