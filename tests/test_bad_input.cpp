// Inputs that are odd but possible (issue "Trust", README "Bad input"): each either works or
// fails with exit 2 and one located `FILE:LINE:COL: error:` line that says what to change; no
// crash, no run without end, no "internal error".
//
//   * the expression reader: the same values as GiNaC's own reader (the independent oracle) on
//     well-formed input; division by zero, poles, non-real values and every resource limit as
//     located errors;
//   * the CLI on the cases (tests/data/good and tests/data/bad): a symbolic angle inside
//     a length and other functions of the parameters generate (numerics in
//     tests/codegen/trust_models.cpp), a massless link generates everything but the forward
//     dynamics, l1^1000000, 1/0 and a 400-link arm fail at once with the limit in the message;
//   * progress on stderr, and the internal-error message.
//
// The bad files are also run by test_cli's loop over tests/data/bad (one-line diagnostics).

#include <catch2/catch.hpp>
#include <ginac/ginac.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "symdyn/error.hpp"
#include "symdyn/limits.hpp"
#include "symdyn/load.hpp"
#include "symdyn/symbols.hpp"

namespace fs = std::filesystem;
using symdyn_test::ProcessResult;

namespace {

const std::string kCli = SYMDYN_CLI;
const std::string kSourceDir = SYMDYN_SOURCE_DIR;

ProcessResult run_symdyn(const std::vector<std::string>& args, double timeout_s = 60) {
  std::vector<std::string> argv = {kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  symdyn_test::ProcessOptions opt;
  opt.cwd = kSourceDir;
  opt.timeout_s = timeout_s;
  ProcessResult r = symdyn_test::run_process(argv, opt);
  if (r.timed_out) FAIL("timed out after " << timeout_s << " s: symdyn " << args.at(0) << " " << args.at(1));
  return r;
}

struct TempDir {
  std::string path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "symdyn_test_bad_input.XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path = templ;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Exit 2, nothing on stdout, one line `PATH:LINE:COL: error: ...` on stderr containing every
// part of `parts`.
void check_located_error(const ProcessResult& r, const std::string& path, int line, int col,
                         const std::vector<std::string>& parts) {
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  const std::string prefix = path + ":" + std::to_string(line) + ":" + std::to_string(col) + ": error: ";
  CHECK(r.err.rfind(prefix, 0) == 0);
  for (const auto& p : parts) CHECK(contains(r.err, p));
  CHECK_FALSE(contains(r.err, "internal error"));
}

// The library's reader on `text` with parameters x, y, z (positive symbols, as in a model).
struct Reader {
  GiNaC::possymbol x{"x"}, y{"y"}, z{"z"};
  GiNaC::symtab table{{"x", x}, {"y", y}, {"z", z}};
  GiNaC::ex read(const std::string& text) const {
    return symdyn::parse_expression(symdyn::Expr(text, {"f.yaml", 3, 7}), table, "links.l1.a");
  }
  std::string error(const std::string& text) const {
    try {
      read(text);
    } catch (const symdyn::InputError& e) {
      CHECK(e.loc().line == 3);
      CHECK(e.loc().col == 7);
      return e.what();
    }
    FAIL_CHECK("no error for '" << text << "'");
    return {};
  }
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// The expression reader

TEST_CASE("the reader gives GiNaC's own reader's values on well-formed expressions",
          "[bad_input][reader]") {
  const Reader r;
  GiNaC::symtab with_pi = r.table;
  with_pi["pi"] = GiNaC::Pi;
  GiNaC::parser ginac(with_pi, true);
  // Precedence and associativity (-x^2 = -(x^2), a/b/c = (a/b)/c), the
  // functions, pi, and nesting.
  const std::vector<std::string> cases = {
      "x", "-x^2", "2^-3", "x^(y^2)", "x/y/z", "x-y-z", "-x*y", "x*-y", "+x", "--x",
      "(x+y)^2 - x^2", "x^(1/2)", "sqrt(x)/x", "1/sqrt(2)", "sin(x)^2 + cos(x)^2",
      "atan2(y, x)", "tan(x) + asin(1/3) + acos(1/5) + atan(y)", "exp(-x) * log(y)",
      "abs(x - y)", "pi/2 - x", "cos(sin(y))*x", "2*pi*x/360", "x^(-2) + x^(-1/2)",
      "((((x))))*(((y)))", "  x +  y  ", "x*y*z/(x+y+z)", "3/4*x", "x^64", "2^64",
      "1/(x - y)", "(x + 1)^2/(x + 2)",
  };
  for (const std::string& text : cases) {
    INFO(text);
    const GiNaC::ex mine = r.read(text);
    const GiNaC::ex theirs = ginac(text);
    CHECK((mine - theirs).expand().is_zero());
  }
  // Where GiNaC's reader differs, this one reads as mathematics (and Python) do: GiNaC refuses
  // x^y^2 (here ^ is right-associative) and reads x^-2 + y as x^(-2 + y).
  CHECK(r.read("x^-2 + y") == GiNaC::pow(r.x, -2) + r.y);
  CHECK(r.read("x^y^2") == GiNaC::pow(r.x, GiNaC::pow(r.y, 2)));
  // Decimals are exact (GiNaC's reader would make floats): 0.4318 = 2159/5000, 1e-3, 2.5E+2.
  CHECK(r.read("0.4318") == GiNaC::numeric(2159, 5000));
  CHECK(r.read("1e-3") == GiNaC::numeric(1, 1000));
  CHECK(r.read("2.5E+2*x") == 250 * r.x);
  CHECK(r.read(".25") == GiNaC::numeric(1, 4));
}

TEST_CASE("division by zero is reported as such, with the divisor", "[bad_input][reader]") {
  const Reader r;
  std::string e = r.error("1/0");
  CHECK(contains(e, "field 'links.l1.a' = '1/0': division by zero in '1/0'"));
  CHECK_FALSE(contains(e, "cannot parse"));
  e = r.error("x/(2 - 2)");
  CHECK(contains(e, "division by zero in 'x/(2 - 2)' ('(2 - 2)' is 0)"));
  e = r.error("x/(y - y)");
  CHECK(contains(e, "division by zero"));
  // Zero only once multiplied out.
  e = r.error("x/((y + 1)^2 - y^2 - 2*y - 1)");
  CHECK(contains(e, "division by zero"));
  CHECK(contains(r.error("0^-1"), "division by zero"));
}

TEST_CASE("poles, 0^0 and values that are not real are located errors", "[bad_input][reader]") {
  const Reader r;
  CHECK(contains(r.error("x*tan(pi/2)"), "'tan(pi/2)' is undefined"));
  CHECK(contains(r.error("log(0)"), "'log(0)' is undefined"));
  CHECK(contains(r.error("0^0"), "is undefined"));
  CHECK(contains(r.error("x*asin(2)"), "the value of 'asin(2)' is"));
  CHECK(contains(r.error("x*asin(2)"), "not real"));
  CHECK(contains(r.error("sqrt(-1)"), "not real"));
  CHECK(contains(r.error("(-8)^(1/3)"), "the value of '(-8)^(1/3)' is"));
  CHECK(contains(r.error("log(-x)"), "a logarithm of '-x', which is negative for all values"));
  CHECK(contains(r.error("x*exp(1000)"), "the value of 'exp(1000)' is"));
  CHECK(contains(r.error("x*exp(1000)"), "out of the range of double"));
  CHECK(contains(r.error("exp(-1000)"), "out of the range of double"));
  CHECK(contains(r.error("1e-400"), "out of the range of double"));
  CHECK_NOTHROW(r.read("1e-300*x + sqrt(x - y) + log(x)"));  // real for some values
  CHECK(contains(r.error("gamma(x)"), "'gamma' is not a function"));
  CHECK(contains(r.error("sin(x, y)"), "'sin' takes 1 argument, not 2"));
  CHECK(contains(r.error("atan2(x)"), "'atan2' takes 2 arguments, not 1"));
  CHECK(contains(r.error("x y"), "cannot parse expression 'x y' (unexpected 'y' at character 3)"));
  CHECK(contains(r.error("w + 1"), "'w' is not a declared parameter"));
}

TEST_CASE("every resource limit of the reader is a located error naming the limit",
          "[bad_input][reader][limits]") {
  const Reader r;
  // exponent
  CHECK(contains(r.error("x^1000000"), "the exponent in 'x^1000000' is larger than 64, the limit"));
  CHECK(contains(r.error("x^65"), "larger than 64"));
  CHECK_NOTHROW(r.read("x^64"));
  CHECK_NOTHROW(r.read("x^-64"));
  CHECK(contains(r.error("x^(1/65)"), "a fraction with terms larger than 64"));
  CHECK(contains(r.error("(x^64)^64"), "whose exponent is beyond the limit of 64"));
  // numbers: exact bits while evaluating, then the range of double
  CHECK(contains(r.error("2^100000"), "more than 4096 bits"));
  CHECK(contains(r.error("(2^64)^64^64"), "more than 4096 bits"));
  CHECK(contains(r.error("10^400*x"), "out of the range of double"));
  CHECK(contains(r.error("1e500"), "out of the range of double"));
  CHECK_NOTHROW(r.read("1e300*x + 2^-1000"));
  // depth
  const std::string deep = std::string(150, '(') + "x" + std::string(150, ')');
  CHECK(contains(r.error(deep), "nested more than 100 levels deep"));
  CHECK(contains(r.error(std::string(200, '-') + "x"), "nested more than 100 levels deep"));
  CHECK(contains(r.error("sin(" + std::string(120, '(') + "x" + std::string(120, ')') + ")"),
                 "levels deep"));
  CHECK_NOTHROW(r.read(std::string(90, '(') + "x" + std::string(90, ')')));
  // Through numeric parameters (each one within the limit): p1 = sin(x), p2 = sin(p1), ...
  {
    GiNaC::symtab table = r.table;
    std::string error;
    for (int k = 1; k <= 300 && error.empty(); ++k) {
      const std::string prev = k == 1 ? "x" : "p" + std::to_string(k - 1);
      try {
        table["p" + std::to_string(k)] =
            symdyn::parse_expression(symdyn::Expr("sin(" + prev + ")", {"f.yaml", 4, 7}), table, "p");
      } catch (const symdyn::InputError& e) {
        error = e.what();
        CHECK(k > 150);
      }
    }
    CHECK(contains(error, "with the parameters' values it is nested more than 200 levels deep"));
  }
  // expansion
  CHECK(contains(r.error("(x + y + z + 1)^20"),
                 "multiplied out it has up to 1771 terms, more than the limit of 1000"));
  CHECK(contains(r.error("(x + y + z + 1)^10*(x + y + z + 2)^10"), "more than the limit of 1000"));
  CHECK_NOTHROW(r.read("(x + y + z + 1)^10"));  // 286 terms
  // length
  std::string longest = "x";
  while (longest.size() <= symdyn::limits::kExpressionLength) longest += " + x";
  CHECK(contains(r.error(longest), "more than the limit of 10000"));
}

// ---------------------------------------------------------------------------------------------
// The cases through the CLI

TEST_CASE("a symbolic angle inside a length and other functions of the parameters generate",
          "[bad_input][cli]") {
  TempDir dir;
  for (const std::string model : {"angle_in_length", "parameter_functions"}) {
    const ProcessResult r =
        run_symdyn({"generate", "tests/data/good/" + model + ".yaml", "--out", dir.path,
                    "--functions", "inverse_dynamics,gravity"});
    INFO(model << ": " << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    const std::string header = read_file(dir.path + "/" + model + "_dynamics.hpp");
    CHECK(contains(header, "// Functions of the parameters"));
    if (model == "angle_in_length") CHECK(contains(header, "const Scalar tp0 = cos(sin(p.l2));"));
    if (model == "parameter_functions") {
      CHECK(contains(header, "cos(p.al1)"));
      CHECK(contains(header, "sqrt(p.l1)"));
      CHECK(contains(header, "pow(p.l2, p.k)"));
      CHECK(contains(header, "using std::pow;"));
    }
  }
}

TEST_CASE("a massless link generates everything but forward_dynamics, with a note",
          "[bad_input][cli]") {
  TempDir dir;
  const std::string model = "tests/data/good/massless_link.yaml";
  const ProcessResult r = run_symdyn({"generate", model, "--out", dir.path});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err == model + ": note: joint 2 (link 'link2') moves no mass: it and every link beyond "
                         "it have zero mass, inertia and armature, so M(q) is singular for every "
                         "q and forward dynamics does not exist; forward_dynamics is not "
                         "generated (give the link a mass, an inertia or armature to get it)\n");
  const std::string header = read_file(dir.path + "/massless_link_dynamics.hpp");
  CHECK(contains(header, "void inverse_dynamics("));
  CHECK(contains(header, "void mass_matrix("));
  CHECK_FALSE(contains(header, "void forward_dynamics("));
  // --quiet: no note.
  CHECK(run_symdyn({"generate", model, "--out", dir.path, "--quiet"}).err.empty());
  // Asked for by name: a located error at the link.
  check_located_error(run_symdyn({"generate", model, "--out", dir.path, "--functions",
                                  "inverse_dynamics,forward_dynamics"}),
                      model, 18, 5, {"moves no mass", "leave forward_dynamics out of --functions"});
  // A massless middle link is fine: M stays positive definite.
  const ProcessResult middle =
      run_symdyn({"generate", "tests/data/good/massless_middle.yaml", "--out", dir.path});
  CHECK(middle.exit_code == 0);
  CHECK(middle.err.empty());
  CHECK(contains(read_file(dir.path + "/massless_middle_dynamics.hpp"), "void forward_dynamics("));
}

TEST_CASE("a point mass on its joint's axis: M singular without a motionless joint",
          "[bad_input][cli]") {
  TempDir dir;
  const std::string model = dir.path + "/on_axis.yaml";
  std::ofstream(model) << "name: on_axis\ngravity: [0, 0, -9.81]\nlinks:\n"
                          "  - name: link1\n    joint: revolute\n    mass: 1\n";
  const ProcessResult r = run_symdyn({"generate", model, "--out", dir.path});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.err, "note: pivot 1 of the LDL^T factorisation of M(q) is exactly 0"));
  CHECK_FALSE(contains(read_file(dir.path + "/on_axis_dynamics.hpp"), "void forward_dynamics("));
  const ProcessResult asked =
      run_symdyn({"generate", model, "--out", dir.path, "--functions", "forward_dynamics"});
  CHECK(asked.exit_code == 2);
  CHECK(contains(asked.err, "error: pivot 1"));
}

TEST_CASE("l1^1000000 fails at once, in inspect and in generate", "[bad_input][cli][limits]") {
  TempDir dir;
  const std::string model = "tests/data/bad/exponent_limit.yaml";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"inspect", model}, {"generate", model, "--out", dir.path}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const ProcessResult r = run_symdyn(args, 20);
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10);
    check_located_error(r, model, 24, 8, {"'l1^1000000'", "larger than 64, the limit"});
  }
  CHECK(fs::is_empty(dir.path));
}

TEST_CASE("1/0 is a division by zero, not a parse error", "[bad_input][cli]") {
  const std::string model = "tests/data/bad/division_by_zero.yaml";
  const ProcessResult r = run_symdyn({"inspect", model});
  check_located_error(r, model, 25, 8, {"field 'links.link2.a' = '1/0': division by zero"});
  CHECK_FALSE(contains(r.err, "cannot parse"));
}

TEST_CASE("a model file whose name does not say URDF or YAML: xacro, renamed URDF, other YAML",
          "[bad_input][cli]") {
  TempDir dir;
  auto copy = [&](const std::string& from, const std::string& name) {
    const std::string to = dir.path + "/" + name;
    fs::copy_file(kSourceDir + "/" + from, to);
    return to;
  };
  auto unlocated = [](const ProcessResult& r, const std::string& path) {
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.rfind(path + ": error: ", 0) == 0);
    CHECK_FALSE(contains(r.err, "internal error"));
    CHECK_FALSE(contains(r.err, "syntax error"));  // not the YAML reader's complaint about XML
  };
  // A xacro file (here the Panda's URDF under a .urdf.xacro name): expand it first.
  const std::string xacro = copy("tests/data/urdf/panda.urdf", "panda.urdf.xacro");
  ProcessResult r = run_symdyn({"inspect", xacro});
  unlocated(r, xacro);
  CHECK(contains(r.err, "xacro " + xacro + " > robot.urdf"));
  // A URDF under a name the loader reads as YAML: rename it.
  const std::string txt = copy("tests/data/urdf/panda.urdf", "panda.txt");
  r = run_symdyn({"generate", txt, "--out", dir.path + "/out"});
  unlocated(r, txt);
  CHECK(contains(r.err, "looks like XML"));
  CHECK(contains(r.err, "rename it to end in .urdf"));
  CHECK_FALSE(fs::exists(dir.path + "/out/panda_dynamics.hpp"));
  // A YAML error in a file not named .yaml says how the file was read; in a .yaml file it does
  // not.
  const std::string notes = dir.path + "/notes.md";
  std::ofstream(notes) << "# notes\nlinks: [a: b: c]\n";
  r = run_symdyn({"inspect", notes});
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind(notes + ":2:", 0) == 0);
  CHECK(contains(r.err,
                 "(the file was read as a YAML DH table: names not ending in .urdf or .xml are)"));
  const std::string yaml = dir.path + "/notes.yaml";
  fs::copy_file(notes, yaml);
  r = run_symdyn({"inspect", yaml});
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind(yaml + ":2:", 0) == 0);
  CHECK_FALSE(contains(r.err, "was read as"));
  // A DH table without an extension is still read as YAML.
  const std::string plain = copy("robots/craig_2r.yaml", "craig_2r");
  r = run_symdyn({"inspect", plain});
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "Equations of motion:"));
}

TEST_CASE("a --snap-angles outside 0 to 0.01 rad is a usage error; the library refuses it too",
          "[bad_input][cli]") {
  for (const std::string bad : {"0.5", "-1e-5", "abc", "1e-2x"}) {
    const ProcessResult r = run_symdyn({"inspect", "robots/craig_2r.yaml", "--snap-angles", bad});
    INFO(bad << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(contains(r.err, "--snap-angles"));
    CHECK_FALSE(contains(r.err, "internal error"));
  }
  CHECK(run_symdyn({"inspect", "robots/craig_2r.yaml", "--snap-angles", "1e-4"}).exit_code == 0);
  symdyn::LoadOptions opt;
  CHECK(opt.snap_angles == 1e-12);
  opt.path = kSourceDir + "/robots/craig_2r.yaml";
  opt.snap_angles = 0.02;
  CHECK_THROWS_AS(symdyn::load_model(opt), symdyn::InputError);
}

TEST_CASE("a 400-link arm is refused at the link beyond the limit, and --max-joints raises it",
          "[bad_input][cli][limits]") {
  TempDir dir;
  const std::string model = "tests/data/bad/planar_400.yaml";
  const auto t0 = std::chrono::steady_clock::now();
  check_located_error(run_symdyn({"generate", model, "--out", dir.path}, 30), model, 909, 5,
                      {"link 'link101' is moving joint 101 of 400", "more than the limit of 100",
                       "pass --max-joints 400"});
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 10);
  // The limit is an option: craig_2r has 2 joints.
  check_located_error(run_symdyn({"inspect", "robots/craig_2r.yaml", "--max-joints", "1"}),
                      "robots/craig_2r.yaml", 23, 5,
                      {"link 'link2' is moving joint 2 of 2", "limit of 1", "--max-joints 2"});
  CHECK(run_symdyn({"inspect", "robots/craig_2r.yaml", "--max-joints", "2"}).exit_code == 0);
  CHECK(run_symdyn({"inspect", "robots/craig_2r.yaml", "--max-joints", "0"}).exit_code == 2);
  // The library's default is the documented limit.
  symdyn::LoadOptions opt;
  CHECK(opt.max_joints == 100);
  opt.path = kSourceDir + "/" + model;
  CHECK_THROWS_AS(symdyn::load_model(opt), symdyn::InputError);
  opt.max_joints = 400;
  CHECK(symdyn::load_model(opt).dof() == 400);
}

TEST_CASE("the limits accept every bundled robot, every good model and the 50-joint chain",
          "[bad_input][limits]") {
  for (const auto& entry : fs::directory_iterator(kSourceDir + "/robots")) {
    if (entry.path().extension() != ".yaml") continue;
    symdyn::LoadOptions opt;
    opt.path = entry.path().string();
    INFO(opt.path);
    CHECK_NOTHROW(symdyn::load_model(opt));
  }
  for (const auto& entry : fs::directory_iterator(kSourceDir + "/tests/data/good")) {
    symdyn::LoadOptions opt;
    opt.path = entry.path().string();
    INFO(opt.path);
    CHECK_NOTHROW(symdyn::load_model(opt));
  }
  // scripts/scale_chains.sh goes up to 50 joints.
  CHECK(symdyn::limits::kJoints >= 50);
}

// ---------------------------------------------------------------------------------------------
// Progress and internal errors

TEST_CASE("generate prints progress with --progress or for a big model, never with --quiet",
          "[bad_input][cli][progress]") {
  TempDir dir;
  const ProcessResult quiet = run_symdyn({"generate", "robots/craig_2r.yaml", "--out", dir.path});
  CHECK(quiet.err.empty());  // not a terminal, small model
  const ProcessResult r =
      run_symdyn({"generate", "robots/craig_2r.yaml", "--out", dir.path, "--progress"});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.rfind("symdyn: loading robots/craig_2r.yaml\nsymdyn: generating 2-DOF dynamics\n", 0) == 0);
  CHECK(contains(r.err, "symdyn:   regrouping the inertial parameters of 2 links\n"));
  CHECK(contains(r.err, "symdyn:   generating inverse_dynamics (1/"));
  CHECK(contains(r.err, "symdyn:   generating forward_dynamics ("));
  CHECK(contains(r.err, "symdyn: wrote " + dir.path + "/craig_2r_dynamics.hpp\n"));
  CHECK(run_symdyn({"generate", "robots/craig_2r.yaml", "--out", dir.path, "--progress", "--quiet"})
            .err.empty());
  // 25 joints (>= 20): on by default; one quick function.
  const ProcessResult big = run_symdyn({"generate", "tests/data/urdf_synthetic/chain25.urdf",
                                        "--out", dir.path, "--functions", "gravity"});
  INFO(big.err);
  CHECK(big.exit_code == 0);
  CHECK(contains(big.err, "symdyn: generating 25-DOF dynamics\n"));
  CHECK(contains(big.err, "symdyn:   generating gravity (1/1)\n"));
}

TEST_CASE("an internal error names the stage and the model and says how to report it",
          "[bad_input][errors]") {
  const std::string m = symdyn::internal_error_message(
      "generating inverse_dynamics (1/9)", "robots/x.yaml", "optimize: something impossible");
  CHECK(m == "symdyn: internal error while generating inverse_dynamics (1/9) of robots/x.yaml: "
             "optimize: something impossible; this is a bug in symdyn: please report it with the "
             "model file and this message");
}
