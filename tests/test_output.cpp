// How `symdyn generate` writes its output (issue 14, parts 4 and 5):
//   * the self-verification of the generated programs against the reference Newton-Euler: on by
//     default, recorded in the banner, byte-for-byte reproducible, skipped by --no-verify, and a
//     fault injected into any one program (the test-only SYMDYN_TEST_INJECT_FAULT) makes the run
//     refuse: exit 1, the function named, nothing written;
//   * atomic output: a failed run (bad input, failed verification) and a run killed with SIGKILL
//     leave an existing header byte-identical and no temporary file; a temporary file left by a
//     killed run is removed by the next one; an --out that cannot be written exits 2 with one
//     `PATH: error:` line.
// The library-level tests call verify_generated on generated models directly, with --functions
// subsets (forward_dynamics from the reference tau, coriolis_matrix with dM/dt from the
// reference).

#include <catch2/catch.hpp>

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "symdyn/codegen.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/symbols.hpp"
#include "symdyn/verify.hpp"

namespace fs = std::filesystem;
using symdyn_test::ProcessResult;

namespace {

const std::string kCli = SYMDYN_CLI;
const std::string kSourceDir = SYMDYN_SOURCE_DIR;

ProcessResult run_symdyn(const std::vector<std::string>& args, double timeout_s = 120) {
  std::vector<std::string> argv = {kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  symdyn_test::ProcessOptions opt;
  opt.cwd = kSourceDir;
  opt.timeout_s = timeout_s;
  return symdyn_test::run_process(argv, opt);
}

// Runs symdyn with SYMDYN_TEST_INJECT_FAULT=function.
ProcessResult run_with_fault(const std::string& function, const std::vector<std::string>& args) {
  ::setenv("SYMDYN_TEST_INJECT_FAULT", function.c_str(), 1);
  ProcessResult r = run_symdyn(args);
  ::unsetenv("SYMDYN_TEST_INJECT_FAULT");
  return r;
}

struct TempDir {
  std::string path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "symdyn_test_output.XXXXXX").string();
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
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The names in `dir`, sorted.
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The banner's verification paragraph, without the "// " of each line.
std::string verification_paragraph(const std::string& header) {
  std::istringstream in(header);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.rfind("// Verified when generated", 0) == 0 || line.rfind("// Not verified", 0) == 0)
      inside = true;
    if (inside && line == "//") break;
    if (inside) out += (out.empty() ? "" : " ") + line.substr(3);
  }
  return out;
}

// A header that is clearly not what symdyn writes, to see that a failed run leaves it alone.
const std::string kOldHeader = "// an existing header, which a failed run must leave as it is\n";

}  // namespace

TEST_CASE("generate verifies by default and records what it checked in the banner",
          "[output][verify]") {
  TempDir dir;
  const ProcessResult r = run_symdyn({"generate", "robots/puma560.yaml", "--out", dir.path});
  REQUIRE(r.exit_code == 0);
  const std::string banner = verification_paragraph(read_file(dir.path + "/puma560_dynamics.hpp"));
  INFO(banner);
  CHECK(banner.find("Verified when generated, in long double at 4 fixed pseudo-random states") == 0);
  for (const char* what :
       {"inverse_dynamics", "mass_matrix", "gravity", "coriolis_centrifugal", "coriolis_matrix",
        "craig_coriolis", "craig_centrifugal", "forward_dynamics",
        "M symmetric and positive definite", "tau = M qdd + V + G + F",
        "forward_dynamics(inverse_dynamics(qdd)) = qdd", "dM/dt - 2 C skew-symmetric",
        "Largest relative error <= 1e-"})
    CHECK(banner.find(what) != std::string::npos);

  // --no-verify says so instead.
  TempDir plain;
  const ProcessResult n =
      run_symdyn({"generate", "robots/craig_2r.yaml", "--out", plain.path, "--no-verify"});
  REQUIRE(n.exit_code == 0);
  CHECK(verification_paragraph(read_file(plain.path + "/craig_2r_dynamics.hpp")) ==
        "Not verified when generated (symdyn generate --no-verify).");

  // Symbolic parameters: the banner says which values were used.
  TempDir sym;
  REQUIRE(run_symdyn({"generate", "robots/craig_2r.yaml", "--out", sym.path}).exit_code == 0);
  CHECK(verification_paragraph(read_file(sym.path + "/craig_2r_dynamics.hpp"))
            .find("the symbolic parameters were set to fixed values in [0.5, 1.5]") !=
        std::string::npos);
}

TEST_CASE("the verified header is byte-for-byte the same in two processes", "[output][verify]") {
  // The functions of the header contract (the whole header), then every function (the
  // verification paragraph: the derivative functions are checked too).
  const std::string contract =
      "inverse_dynamics,mass_matrix,gravity,coriolis_centrifugal,coriolis_matrix,craig_coriolis,"
      "craig_centrifugal,forward_dynamics";
  for (const std::string robot : {"lecture_2link", "stanford_arm"}) {
    INFO(robot);
    const std::string file = "/" + robot + "_dynamics.hpp";
    TempDir a, b, c, d;
    const std::string model = "robots/" + robot + ".yaml";
    REQUIRE(run_symdyn({"generate", model, "--out", a.path, "--functions", contract}).exit_code == 0);
    REQUIRE(run_symdyn({"generate", model, "--out", b.path, "--functions", contract}).exit_code == 0);
    CHECK(read_file(a.path + file) == read_file(b.path + file));
    REQUIRE(run_symdyn({"generate", model, "--out", c.path}).exit_code == 0);
    REQUIRE(run_symdyn({"generate", model, "--out", d.path}).exit_code == 0);
    const std::string first = verification_paragraph(read_file(c.path + file));
    CHECK(first.find("gravity_derivatives") != std::string::npos);
    CHECK(first == verification_paragraph(read_file(d.path + file)));
  }
}

TEST_CASE("a fault injected into any one program makes generate refuse and write nothing",
          "[output][verify]") {
  TempDir good;
  REQUIRE(run_symdyn({"generate", "robots/craig_2r.yaml", "--out", good.path}).exit_code == 0);
  const std::string good_header = read_file(good.path + "/craig_2r_dynamics.hpp");
  for (const std::string f :
       {"inverse_dynamics", "mass_matrix", "gravity", "coriolis_centrifugal", "coriolis_matrix",
        "craig_coriolis", "craig_centrifugal", "forward_dynamics", "inverse_dynamics_derivatives",
        "gravity_derivatives", "forward_dynamics_derivatives"}) {
    INFO(f);
    TempDir dir;
    write_file(dir.path + "/craig_2r_dynamics.hpp", kOldHeader);
    const ProcessResult r =
        run_with_fault(f, {"generate", "robots/craig_2r.yaml", "--out", dir.path});
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("symdyn: verification failed for robots/craig_2r.yaml: " + f, 0) == 0);
    CHECK(r.err.find("relative error") != std::string::npos);
    CHECK(r.err.find("nothing was written") != std::string::npos);
    CHECK(read_file(dir.path + "/craig_2r_dynamics.hpp") == kOldHeader);
    CHECK(listing(dir.path) == std::vector<std::string>{"craig_2r_dynamics.hpp"});
    // The hook really changes the emitted program: with --no-verify the header differs.
    TempDir unchecked;
    const ProcessResult u = run_with_fault(
        f, {"generate", "robots/craig_2r.yaml", "--out", unchecked.path, "--no-verify"});
    REQUIRE(u.exit_code == 0);
    const std::string faulty = read_file(unchecked.path + "/craig_2r_dynamics.hpp");
    TempDir plain;
    REQUIRE(run_symdyn({"generate", "robots/craig_2r.yaml", "--out", plain.path, "--no-verify"})
                .exit_code == 0);
    CHECK(faulty != read_file(plain.path + "/craig_2r_dynamics.hpp"));
  }
  // With friction, angle sums and the prologue of forward_dynamics (PUMA 560).
  for (const std::string f : {"inverse_dynamics", "forward_dynamics"}) {
    TempDir dir;
    const ProcessResult r =
        run_with_fault(f, {"generate", "robots/puma560.yaml", "--out", dir.path});
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.err.rfind("symdyn: verification failed for robots/puma560.yaml: " + f, 0) == 0);
    CHECK(listing(dir.path).empty());
  }
  // A name that is no generated program is an error of the test itself.
  TempDir dir;
  const ProcessResult r =
      run_with_fault("friction", {"generate", "robots/craig_2r.yaml", "--out", dir.path});
  CHECK(r.exit_code == 1);
  CHECK(listing(dir.path).empty());
}

TEST_CASE("verify_generated checks --functions subsets against the reference",
          "[output][verify]") {
  symdyn::LoadOptions load;
  load.path = kSourceDir + "/robots/puma560.yaml";
  const symdyn::Model model = symdyn::load_model(load);
  const symdyn::SymbolTable symbols(model);
  const symdyn::SymTree tree = symdyn::build_tree(model, symbols);
  // forward_dynamics alone: tau from the reference; coriolis_matrix alone: dM/dt from the
  // reference Newton-Euler in dual numbers.
  for (const std::string f : {"forward_dynamics", "coriolis_matrix"}) {
    INFO(f);
    symdyn::GenerateOptions options;
    options.functions = {f};
    symdyn::GeneratedModel g = symdyn::generate_model(model, symbols, tree, "", options);
    const symdyn::VerifyResult ok = symdyn::verify_generated(g, symbols, tree);
    INFO(ok.failure);
    CHECK(ok.ok);
    CHECK(ok.worst < 1e-15);
    const std::string banner = ok.banner();
    CHECK(banner.find(f == "coriolis_matrix" ? "dM/dt - 2 C skew-symmetric"
                                             : "forward_dynamics(tau(qdd)) = qdd") !=
          std::string::npos);
    REQUIRE(symdyn::inject_fault_for_testing(g, f));
    const symdyn::VerifyResult bad = symdyn::verify_generated(g, symbols, tree);
    CHECK_FALSE(bad.ok);
    CHECK(bad.failure.rfind(f, 0) == 0);
  }
}

TEST_CASE("a singular M is verified without the checks that need it inverted, and says so",
          "[output][verify]") {
  // Link 2 of tests/data/good/massless_link.yaml moves no mass: M(q) is singular everywhere.
  TempDir dir;
  const ProcessResult r =
      run_symdyn({"generate", "tests/data/good/massless_link.yaml", "--out", dir.path, "--quiet",
                  "--functions", "inverse_dynamics,mass_matrix,gravity,coriolis_centrifugal"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string banner =
      verification_paragraph(read_file(dir.path + "/massless_link_dynamics.hpp"));
  INFO(banner);
  CHECK(banner.find("the values of inverse_dynamics, mass_matrix, gravity, coriolis_centrifugal; "
                    "M symmetric; tau = M qdd + V + G.") != std::string::npos);
  CHECK(banner.find("M is not safely positive definite at the verification states (a massless "
                    "chain, or parameter values that are not physical), so positive "
                    "definiteness is not checked.") != std::string::npos);
}

TEST_CASE("a model real only for some parameter values is verified at values where it is real",
          "[output][verify]") {
  // a: sqrt(l1 - l2) is NaN at the first fixed parameter set (l1 < l2 there); the verifier
  // tries the next sets instead of calling the NaN reference a bug. A model that is real for
  // no value tried is generated with a note instead of a verification.
  TempDir dir;
  const ProcessResult r = run_symdyn(
      {"generate", "tests/data/good/sqrt_difference.yaml", "--out", dir.path, "--quiet"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string banner =
      verification_paragraph(read_file(dir.path + "/sqrt_difference_dynamics.hpp"));
  INFO(banner);
  CHECK(banner.find("Verified when generated") != std::string::npos);
  CHECK(banner.find("Largest relative error <= 1e-") != std::string::npos);
}

TEST_CASE("generate --identify is verified with the standard parameters as the reference's",
          "[output][verify]") {
  // The bodies are then moments about the link origins (has_moments): the reference runs in the
  // first-moments form, with the same values for XX1 .. as the programs.
  const std::vector<std::string> args = {"generate", "robots/craig_2r.yaml", "--identify",
                                         "--functions",
                                         "inverse_dynamics,inverse_dynamics_derivatives"};
  TempDir dir;
  std::vector<std::string> ok = args;
  ok.insert(ok.end(), {"--out", dir.path});
  const ProcessResult r = run_symdyn(ok);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(verification_paragraph(read_file(dir.path + "/craig_2r_dynamics.hpp"))
            .find("the values of inverse_dynamics, inverse_dynamics_derivatives;") !=
        std::string::npos);
  TempDir bad;
  std::vector<std::string> faulty = args;
  faulty.insert(faulty.end(), {"--out", bad.path});
  const ProcessResult f = run_with_fault("inverse_dynamics", faulty);
  CHECK(f.exit_code == 1);
  CHECK(listing(bad.path).empty());
}

TEST_CASE("error_bound prints a power-of-ten bound", "[output][verify]") {
  CHECK(symdyn::error_bound(0) == "0");
  CHECK(symdyn::error_bound(3e-17) == "<= 1e-16");
  CHECK(symdyn::error_bound(2e-3) == "<= 1e-2");
}

TEST_CASE("a failed generate leaves an existing header byte-identical", "[output][atomic]") {
  TempDir models, out;
  const std::string model = models.path + "/craig_2r.yaml";
  fs::copy_file(kSourceDir + "/robots/craig_2r.yaml", model);
  write_file(out.path + "/craig_2r_dynamics.hpp", kOldHeader);
  // Bad input: a negative mass (exit 2).
  std::string text = read_file(model);
  const size_t at = text.find("mass: m2");
  REQUIRE(at != std::string::npos);
  text.replace(at, 8, "mass: -1");
  write_file(model, text);
  const ProcessResult r = run_symdyn({"generate", model, "--out", out.path});
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind(model + ":", 0) == 0);
  CHECK(read_file(out.path + "/craig_2r_dynamics.hpp") == kOldHeader);
  CHECK(listing(out.path) == std::vector<std::string>{"craig_2r_dynamics.hpp"});
  // A good run replaces it, and leaves no temporary file.
  fs::copy_file(kSourceDir + "/robots/craig_2r.yaml", model, fs::copy_options::overwrite_existing);
  REQUIRE(run_symdyn({"generate", model, "--out", out.path}).exit_code == 0);
  CHECK(read_file(out.path + "/craig_2r_dynamics.hpp") != kOldHeader);
  CHECK(listing(out.path) == std::vector<std::string>{"craig_2r_dynamics.hpp"});
}

TEST_CASE("a generate killed with SIGKILL leaves an existing header byte-identical",
          "[output][atomic]") {
  TempDir out;
  write_file(out.path + "/GEN3_URDF_V12_dynamics.hpp", kOldHeader);
  // The Kinova Gen3 takes about 2 s to generate (the PUMA 560 AKB, used before, now finishes in
  // 0.4 s): killed after 0.5 s, in the middle of it.
  const ProcessResult r = run_symdyn(
      {"generate", "tests/data/urdf/kinova_gen3_7dof.urdf", "--out", out.path, "--quiet"}, 0.5);
  REQUIRE(r.timed_out);
  CHECK(r.term_signal == SIGKILL);
  CHECK(read_file(out.path + "/GEN3_URDF_V12_dynamics.hpp") == kOldHeader);
  CHECK(listing(out.path) == std::vector<std::string>{"GEN3_URDF_V12_dynamics.hpp"});
}

TEST_CASE("the next run removes a temporary file that a killed run left", "[output][atomic]") {
  TempDir out;
  // A process that is gone: a child that has exited and been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  REQUIRE(child > 0);
  ::waitpid(child, nullptr, 0);
  const std::string stale = ".craig_2r_dynamics.hpp.tmp-" + std::to_string(child) + "-Ab3dE9";
  // One of a process that still runs (this one) is left alone, and so are other files.
  const std::string live = ".craig_2r_dynamics.hpp.tmp-" + std::to_string(::getpid()) + "-Zz9yX8";
  write_file(out.path + "/" + stale, "half a header");
  write_file(out.path + "/" + live, "another run's header, being written");
  write_file(out.path + "/notes.txt", "mine");
  REQUIRE(run_symdyn({"generate", "robots/craig_2r.yaml", "--out", out.path}).exit_code == 0);
  CHECK(listing(out.path) ==
        std::vector<std::string>{live, "craig_2r_dynamics.hpp", "notes.txt"});
}

TEST_CASE("an --out that cannot be written exits 2 with one error line", "[output][atomic]") {
  TempDir dir;
  write_file(dir.path + "/file", "a regular file");
  struct Case {
    std::vector<std::string> args;
    std::string path;  // where the error is located
  };
  const std::vector<Case> cases = {
      // under /proc nothing can be created, not even by root
      {{"generate", "robots/craig_2r.yaml", "--out", "/proc/symdyn_test_out"}, "/proc/symdyn_test_out"},
      // under a regular file (checked before the work)
      {{"generate", "robots/craig_2r.yaml", "--out", dir.path + "/file/sub"}, dir.path + "/file/sub"},
      {{"generate", "robots/craig_2r.yaml", "--out", dir.path + "/file"}, dir.path + "/file"},
      {{"export", "robots/puma560.yaml", "--out", "/proc/symdyn_test.urdf"}, "/proc/symdyn_test.urdf"},
      {{"export", "robots/puma560.yaml", "--out", dir.path + "/file/x.urdf"}, dir.path + "/file/x.urdf"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = run_symdyn(c.args);
    INFO(c.path << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind(c.path + ": error: ", 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(read_file(dir.path + "/file") == "a regular file");
  // The header's own name taken by a directory: exit 2, the directory untouched, no temporary.
  TempDir out;
  fs::create_directory(out.path + "/craig_2r_dynamics.hpp");
  write_file(out.path + "/craig_2r_dynamics.hpp/keep", "x");
  const ProcessResult r = run_symdyn({"generate", "robots/craig_2r.yaml", "--out", out.path});
  INFO(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind(out.path + "/craig_2r_dynamics.hpp: error: cannot write", 0) == 0);
  CHECK(listing(out.path) == std::vector<std::string>{"craig_2r_dynamics.hpp"});
  CHECK(read_file(out.path + "/craig_2r_dynamics.hpp/keep") == "x");
}

namespace {

// The body of the definition of `function`'s overload whose parameters start with `params`.
std::string definition_body(const std::string& header, const std::string& function,
                            const std::string& params) {
  const std::string start = "void " + function + "(";
  // The definition, not the declaration: an occurrence followed by "{" before any ";", its
  // parameters (on the same line or the next) starting with `params`.
  auto matches = [&](size_t at) {
    size_t p = header.find_first_not_of(" \n", at + start.size());
    return header.compare(p, params.size(), params) == 0 &&
           header.find('{', at) < header.find(';', at);
  };
  size_t at = header.find(start);
  while (at != std::string::npos && !matches(at)) at = header.find(start, at + 1);
  if (at == std::string::npos) return "";
  at = header.find("{\n", at);
  return header.substr(at + 2, header.find("\n}\n", at) - at - 2);
}

// Its statements, one per entry (a long one is wrapped over several lines), comments left out.
std::vector<std::string> statements_of(const std::string& body) {
  std::vector<std::string> out;
  std::istringstream in(body);
  std::string pending;
  for (std::string line; std::getline(in, line);) {
    const size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos || line.compare(first, 2, "//") == 0) continue;
    if (line[first] == '#') {  // a directive is an entry of its own
      out.push_back(line.substr(first));
      continue;
    }
    pending += (pending.empty() ? "" : " ") + line.substr(first);
    if (line.back() == ';') {
      out.push_back(pending);
      pending.clear();
    }
  }
  return out;
}

}  // namespace

// inverse_dynamics_derivatives computes on vectors of outputs (derivatives.hpp, lane_jacobian,
// reverse mode): one body per vector width, chosen by the instruction set, each of them tau's
// statements in tau's order, then the adjoint vectors; every vector is defined before it is
// read, and every entry of dtau_dq and dtau_dqd is written once, from a lane the vector has.
TEST_CASE("inverse_dynamics_derivatives has one body per vector width, tau's statements in order",
          "[output]") {
  const std::string header = read_file(kSourceDir + "/generated/puma560_dynamics.hpp");
  const auto tau =
      statements_of(definition_body(header, "inverse_dynamics", "const State<Scalar>& x"));
  const auto body = statements_of(definition_body(header, "inverse_dynamics_derivatives",
                                                  "const State<Scalar>& x, const Scalar* qd"));
  REQUIRE(tau.size() > 100);
  REQUIRE(!body.empty());
  // tau's temporaries in its order.
  const std::regex scalar_def("^const Scalar (t[0-9]+) = (.*);$");
  std::vector<std::string> tau_temps;
  for (const auto& st : tau) {
    std::smatch m;
    if (std::regex_match(st, m, scalar_def)) tau_temps.push_back(m[1]);
  }
  const std::regex vec_def("^const Vec (r[0-9]+) = (.*);$"), unit("^Vec (r[0-9]+)\\{\\};$"),
      lanes("^using Vec = typename detail::Lanes<Scalar, ([0-9]+)>::type;$"),
      out("^(dtau_dqd?)\\[([0-9]+)\\] = (.*);$"), vec_read("\\b(r[0-9]+)(\\[([0-9]+)\\])?");
  const std::vector<std::string> directives = {"#if defined(__AVX512F__)", "#elif defined(__AVX__)",
                                               "#else", "#endif"};
  const int widths[] = {8, 4, 2};
  size_t k = 0;
  while (k < body.size() && body[k] != directives[0]) ++k;  // after the sin and cos
  for (int v = 0; v < 3; ++v) {
    INFO("variant " << v);
    REQUIRE(k < body.size());
    CHECK(body[k] == directives[static_cast<size_t>(v)]);
    ++k;
    std::smatch m;
    REQUIRE(std::regex_match(body[k], m, lanes));
    const int width = std::stoi(m[1]);
    CHECK(width == widths[v]);
    ++k;
    std::set<std::string> vectors;
    std::vector<std::string> temps;
    std::map<std::string, int> written;
    // Reverse mode: no statement of tau's comes after the first vector statement.
    bool after_vectors = false;
    int tau_after_vectors = 0;
    for (; k < body.size() && body[k][0] != '#'; ++k) {
      const std::string& st = body[k];
      if (std::regex_match(st, m, unit)) {
        vectors.insert(m[1]);
        continue;
      }
      std::string rhs;
      if (std::regex_match(st, m, vec_def)) {
        rhs = m[2];
        vectors.insert(m[1]);
        after_vectors = true;
      } else if (std::regex_match(st, m, scalar_def)) {
        rhs = m[2];
        temps.push_back(m[1]);
        if (after_vectors &&
            std::find(tau_temps.begin(), tau_temps.end(), m[1].str()) != tau_temps.end())
          ++tau_after_vectors;
      } else if (std::regex_match(st, m, out)) {
        rhs = m[3];
        ++written[m[1].str() + "[" + m[2].str() + "]"];
      } else {
        continue;  // "r3[3] = Scalar(1);" of a unit vector
      }
      for (auto it = std::sregex_iterator(rhs.begin(), rhs.end(), vec_read);
           it != std::sregex_iterator(); ++it) {
        INFO(st);
        const std::string name = (*it)[1];
        if (name == m[1]) continue;
        CHECK(vectors.count(name) == 1);
        if ((*it)[3].matched) CHECK(std::stoi((*it)[3]) < width);
      }
    }
    CHECK(after_vectors);
    CHECK(tau_after_vectors == 0);
    // Every entry once.
    CHECK(written.size() == 2 * 36);
    for (const auto& [entry, times] : written) CHECK(times == 1);
    // tau's temporaries that are kept, in tau's order (the others are the derivatives' own).
    std::vector<std::string> kept;
    for (const auto& t : temps)
      if (std::find(tau_temps.begin(), tau_temps.end(), t) != tau_temps.end()) kept.push_back(t);
    CHECK(kept.size() > tau_temps.size() / 2);
    CHECK(std::is_sorted(kept.begin(), kept.end(), [&](const std::string& a, const std::string& b) {
      return std::find(tau_temps.begin(), tau_temps.end(), a) <
             std::find(tau_temps.begin(), tau_temps.end(), b);
    }));
  }
  REQUIRE(k < body.size());
  CHECK(body[k] == directives[3]);
  // Two joints: the narrowest vector holds both outputs, so there is one body.
  const std::string two = read_file(kSourceDir + "/generated/craig_2r_dynamics.hpp");
  const std::string two_body = definition_body(
      two, "inverse_dynamics_derivatives", "const Parameters<Scalar>& p, const State<Scalar>& x");
  REQUIRE(!two_body.empty());
  CHECK(two_body.find('#') == std::string::npos);
  CHECK(two_body.find("using Vec = typename detail::Lanes<Scalar, 2>::type;") != std::string::npos);
}
