// `symdyn inspect` of arms whose expanded equations are unreadable (dense rotations, 7 joints):
// the equations through named intermediates, in text, LaTeX and JSON. The CLI runs as a separate
// process (determinism across processes); the JSON's expressions are read back with GiNaC's
// strict parser, each name only after its definition, and evaluated at random states against
// the numeric RNEA: tau, M by columns and G.

#include <catch2/catch.hpp>
#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "support/process.hpp"
#include "symdyn/inspect.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/runtime/newton_euler.hpp"

using symdyn_test::ProcessResult;

namespace {

const std::string kCli = SYMDYN_CLI;
const std::string kSourceDir = SYMDYN_SOURCE_DIR;
const std::string k7R = "tests/data/good/general_7r.yaml";
const std::string kGen3 = "tests/data/urdf/kinova_gen3_7dof.urdf";
const std::string kPanda = "tests/data/urdf/panda.urdf";

ProcessResult run_symdyn(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  symdyn_test::ProcessOptions opt;
  opt.cwd = kSourceDir;
  opt.timeout_s = 60;
  ProcessResult r = symdyn_test::run_process(argv, opt);
  if (r.timed_out) FAIL("timed out: symdyn inspect " << args[1]);
  return r;
}

std::vector<std::string> args_for(const std::string& model, const std::string& format, bool steps,
                                  const std::string& tip = "") {
  std::vector<std::string> a = {"inspect", model, "--format", format, "--quiet"};
  if (!tip.empty()) a.insert(a.end(), {"--tip", tip});
  if (steps) a.push_back("--steps");
  return a;
}

// JSON structure: balanced brackets outside strings, strings closed, no control characters.
bool json_balanced(const std::string& s) {
  std::vector<char> stack;
  bool in_string = false;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
      else if (static_cast<unsigned char>(c) < 0x20) return false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (c == '{' || c == '[') stack.push_back(c == '{' ? '}' : ']');
    else if (c == '}' || c == ']') {
      if (stack.empty() || stack.back() != c) return false;
      stack.pop_back();
    }
  }
  return stack.empty() && !in_string;
}

// LaTeX structure: balanced braces, \begin/\end nested, \left/\right balanced in every row.
void check_latex(const std::string& tex) {
  long depth = 0;
  std::vector<std::string> envs;
  size_t row_start = 0;
  long left_right = 0;
  for (size_t i = 0; i < tex.size(); ++i) {
    if (tex[i] == '%') {  // comment to the end of the line
      while (i < tex.size() && tex[i] != '\n') ++i;
      continue;
    }
    if (tex[i] == '\\') {
      if (tex.compare(i, 7, "\\begin{") == 0 || tex.compare(i, 5, "\\end{") == 0) {
        const bool begin = tex[i + 1] == 'b';
        const size_t open = i + (begin ? 7 : 5), close = tex.find('}', open);
        REQUIRE(close != std::string::npos);
        const std::string name = tex.substr(open, close - open);
        if (begin) {
          envs.push_back(name);
        } else {
          REQUIRE_FALSE(envs.empty());
          CHECK(envs.back() == name);
          envs.pop_back();
        }
        i = close;
        continue;
      }
      if (tex.compare(i, 5, "\\left") == 0) ++left_right;
      if (tex.compare(i, 6, "\\right") == 0) --left_right;
      if (tex.compare(i, 2, "\\\\") == 0 || tex.compare(i, 10, "\\end{align") == 0) {
        INFO("row: " << tex.substr(row_start, std::min<size_t>(200, i - row_start)));
        CHECK(left_right == 0);
        left_right = 0;
        row_start = i;
      }
      ++i;  // the escaped character
      continue;
    }
    if (tex[i] == '{') ++depth;
    if (tex[i] == '}') {
      --depth;
      REQUIRE(depth >= 0);
    }
  }
  CHECK(depth == 0);
  CHECK(envs.empty());
}

// A random state and the numeric RNEA's tau, M (column by column) and G there.
struct Reference {
  int n = 0;
  std::vector<double> q, qd, qdd, tau, G;
  std::vector<std::vector<double>> M;  // M[i][j]
};

Reference reference(const symdyn::Model& model, unsigned seed) {
  const symdyn::rt::Tree<double> tree = symdyn::numeric_tree(model);
  Reference r;
  r.n = tree.dof();
  const size_t n = static_cast<size_t>(r.n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.5, 1.5);
  for (size_t i = 0; i < n; ++i) {
    r.q.push_back(d(rng));
    r.qd.push_back(d(rng));
    r.qdd.push_back(d(rng));
  }
  r.tau.resize(n);
  r.G.resize(n);
  symdyn::rt::rnea(tree, r.q.data(), r.qd.data(), r.qdd.data(), r.tau.data());
  const std::vector<double> zero(n, 0.0);
  symdyn::rt::rnea(tree, r.q.data(), zero.data(), zero.data(), r.G.data());
  r.M.assign(n, std::vector<double>(n));
  symdyn::rt::NewtonEulerOptions no_gravity;
  no_gravity.gravity = false;
  for (size_t j = 0; j < n; ++j) {
    std::vector<double> e(n, 0.0), col(n);
    e[j] = 1;
    symdyn::rt::rnea(tree, r.q.data(), zero.data(), e.data(), col.data(), no_gravity);
    for (size_t i = 0; i < n; ++i) r.M[i][j] = col[i];
  }
  return r;
}

// Reads the named JSON back: every intermediate is parsed (strict: only the joint variables,
// the parameters and the names defined above it) and evaluated at the reference state; tau, M
// and G must equal the RNEA's to 1e-9 relative.
void check_named_json(const std::string& json, const symdyn::Model& model, unsigned seed) {
  REQUIRE(json_balanced(json));
  const YAML::Node doc = YAML::Load(json);
  REQUIRE(doc["form"].as<std::string>() == "named");
  const Reference ref = reference(model, seed);
  const size_t n = static_cast<size_t>(ref.n);
  REQUIRE(doc["dof"].as<size_t>() == n);
  REQUIRE(doc["parameters"].size() == 0);

  GiNaC::symtab values;  // name -> its numeric value
  for (size_t i = 0; i < n; ++i) {
    values["q" + std::to_string(i + 1)] = GiNaC::numeric(ref.q[i]);
    values["qd" + std::to_string(i + 1)] = GiNaC::numeric(ref.qd[i]);
    values["qdd" + std::to_string(i + 1)] = GiNaC::numeric(ref.qdd[i]);
  }
  auto eval = [&](const std::string& text) {
    INFO("expression: " << text.substr(0, 300));
    for (char c : text)
      CHECK((std::isalnum(static_cast<unsigned char>(c)) || std::string("_ .+-*/^()").find(c) != std::string::npos));
    GiNaC::parser reader(values, /*strict=*/true);
    GiNaC::ex e;
    try {
      e = reader(text);
    } catch (const std::exception& err) {
      FAIL("GiNaC cannot parse the expression: " << err.what());
    }
    const GiNaC::ex v = e.evalf();
    REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  };
  const YAML::Node inter = doc["intermediates"];
  REQUIRE(inter.IsSequence());
  REQUIRE(inter.size() > 0);
  for (const YAML::Node& item : inter) {
    const std::string name = item["name"].as<std::string>();
    INFO("intermediate " << name);
    CHECK(values.count(name) == 0);  // each name once
    const double v = eval(item["expr"].as<std::string>());
    values[name] = GiNaC::numeric(v);
  }
  auto close = [](double got, double want, double scale) {
    return std::abs(got - want) <= 1e-9 * std::max(1.0, scale);
  };
  double tau_scale = 0, m_scale = 0, g_scale = 0;
  for (size_t i = 0; i < n; ++i) {
    tau_scale = std::max(tau_scale, std::abs(ref.tau[i]));
    g_scale = std::max(g_scale, std::abs(ref.G[i]));
    for (size_t j = 0; j < n; ++j) m_scale = std::max(m_scale, std::abs(ref.M[i][j]));
  }
  for (size_t i = 0; i < n; ++i) {
    INFO("joint " << i + 1);
    const double t = eval(doc["tau"][i].as<std::string>());
    CHECK(close(t, ref.tau[i], tau_scale));
    const double g = eval(doc["G"][i].as<std::string>());
    CHECK(close(g, ref.G[i], g_scale));
    for (size_t j = 0; j < n; ++j) {
      INFO("M column " << j + 1);
      CHECK(doc["M"][i][j].as<std::string>() == doc["M"][j][i].as<std::string>());
      CHECK(close(eval(doc["M"][i][j].as<std::string>()), ref.M[i][j], m_scale));
    }
  }
}

symdyn::Model load(const std::string& path, const std::string& tip = "") {
  symdyn::LoadOptions lo;
  lo.path = kSourceDir + "/" + path;
  lo.tip = tip;
  return symdyn::load_model(lo);
}

}  // namespace

TEST_CASE("a general 7R arm is printed through named intermediates in every format",
          "[inspect][named]") {
  for (const bool steps : {false, true}) {
    for (const std::string format : {"text", "latex", "json"}) {
      INFO("format " << format << (steps ? " --steps" : ""));
      const auto t0 = std::chrono::steady_clock::now();
      const ProcessResult r = run_symdyn(args_for(k7R, format, steps));
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      REQUIRE(r.exit_code == 0);
      CHECK(r.err.empty());
      CHECK(seconds < 20);  // the fallback is chosen early, not after minutes of expansion
      REQUIRE_FALSE(r.out.empty());
      CHECK(r.out.back() == '\n');
      if (format == "text") {
        CHECK(r.out.find("\nequations through named intermediates: the expanded form has more "
                         "than 1000 terms") != std::string::npos);
        CHECK(r.out.find("\nτ₁ = ") != std::string::npos);
        CHECK(r.out.find("\nG₇ = ") != std::string::npos);
        CHECK(r.out.find("\nM₁₇ = ") != std::string::npos);
        CHECK(r.out.find("ω̇₃x = ") != std::string::npos);
        CHECK((r.out.find("\nlink 3 (l3), outward:\n") != std::string::npos) == steps);
      } else if (format == "latex") {
        CHECK(r.out.find("% Equations through named intermediates") != std::string::npos);
        CHECK(r.out.find("\\tau_{7} &= ") != std::string::npos);
        check_latex(r.out);
      } else {
        CHECK(json_balanced(r.out));
        check_named_json(r.out, load(k7R), 1);
      }
    }
  }
}

TEST_CASE("the Kinova Gen3 and the Panda are printed through named intermediates",
          "[inspect][named]") {
  for (const std::string format : {"text", "latex", "json"}) {
    INFO("format " << format);
    const ProcessResult r = run_symdyn(args_for(kGen3, format, false));
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.empty());
    if (format == "latex") check_latex(r.out);
    if (format == "json") {
      check_named_json(r.out, load(kGen3), 2);
      check_named_json(r.out, load(kGen3), 3);
    }
    if (format == "text") CHECK(r.out.find("\nR₂zx = ") != std::string::npos);  // dense rotations
  }
  const ProcessResult p = run_symdyn(args_for(kPanda, "json", true, "panda_link8"));
  REQUIRE(p.exit_code == 0);
  check_named_json(p.out, load(kPanda, "panda_link8"), 4);
}

TEST_CASE("the named form is byte-identical across processes", "[inspect][named][determinism]") {
  for (const std::string& model : {k7R, kGen3})
    for (const std::string format : {"text", "latex", "json"})
      for (const bool steps : {false, true}) {
        if (model == kGen3 && steps && format != "text") continue;
        const auto args = args_for(model, format, steps);
        INFO(model << " " << format << (steps ? " --steps" : ""));
        const ProcessResult a = run_symdyn(args), b = run_symdyn(args);
        REQUIRE(a.exit_code == 0);
        REQUIRE(b.exit_code == 0);
        CHECK(a.out == b.out);
      }
}

TEST_CASE("the named form of small models, when requested, is the same dynamics",
          "[inspect][named]") {
  // The library's named form of models that are printed expanded: puma560 (standard DH, motor
  // inertia), the Stanford arm (a prismatic joint), a UR5 URDF.
  for (const auto& [path, tip] : std::vector<std::pair<std::string, std::string>>{
           {"robots/puma560.yaml", ""}, {"robots/stanford_arm.yaml", ""},
           {"tests/data/urdf/ur5.urdf", ""}}) {
    INFO(path);
    const symdyn::Model model = load(path, tip);
    symdyn::InspectOptions opt;
    opt.format = symdyn::InspectFormat::Json;
    opt.named_above = 0;
    for (const bool steps : {false, true}) {
      opt.steps = steps;
      const std::string json = symdyn::inspect(model, opt);
      CHECK(json.find("\"form_reason\": \"requested\"") != std::string::npos);
      check_named_json(json, model, 5);
    }
  }
}

TEST_CASE("models below the threshold keep the expanded form", "[inspect][named]") {
  for (const std::string model : {"robots/puma560.yaml", "robots/craig_2r.yaml"}) {
    const ProcessResult r = run_symdyn(args_for(model, "text", false));
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("named intermediates") == std::string::npos);
    CHECK(r.out.find("\nB(q), Coriolis matrix") != std::string::npos);
  }
}
