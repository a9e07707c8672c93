// Tests of the `symdyn` command-line interface, run as a separate process (see the "CLI
// contract" in the architecture notes): determinism of `inspect` across processes, the JSON
// schema, exit codes and the one-line `FILE:LINE:COL: error: ...` diagnostics, the LaTeX
// output and a golden text file for Craig's 2R arm (eq. 6.60).
//
// The library's error locations are tested in test_yaml_loader.cpp; here we test the process:
// exit code, what goes to stdout and what goes to stderr.

#include <catch2/catch.hpp>
#include <ginac/ginac.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/process.hpp"
#include "symdyn/error.hpp"
#include "symdyn/load.hpp"

namespace fs = std::filesystem;
using symdyn_test::ProcessResult;

namespace {

const std::string kCli = SYMDYN_CLI;
const std::string kSourceDir = SYMDYN_SOURCE_DIR;
const std::string kTestData = SYMDYN_TEST_DATA;

// ---------------------------------------------------------------------------------------------
// Running symdyn

std::string command_line(const std::vector<std::string>& args, const std::string& cwd) {
  std::string s = "(cd " + cwd + " && symdyn";
  for (const std::string& a : args) s += " '" + a + "'";
  return s + ")";
}

// Runs `symdyn ARGS...` in `cwd` (default: the source directory, so that the model paths in
// the output are the short relative ones, as in the golden file).
ProcessResult run_symdyn(const std::vector<std::string>& args, const std::string& cwd = kSourceDir) {
  std::vector<std::string> argv = {kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  symdyn_test::ProcessOptions opt;
  opt.cwd = cwd;
  opt.timeout_s = 60;
  ProcessResult r = symdyn_test::run_process(argv, opt);
  if (r.timed_out) FAIL("timed out: " << command_line(args, cwd));
  return r;
}

// The first run of `symdyn ARGS...` in the source directory, kept for the later tests.
const ProcessResult& first_run(const std::vector<std::string>& args) {
  static std::map<std::vector<std::string>, ProcessResult> cache;
  auto it = cache.find(args);
  if (it == cache.end()) it = cache.emplace(args, run_symdyn(args)).first;
  return it->second;
}

std::vector<std::string> inspect_args(const std::string& model, const std::string& format,
                                      bool steps) {
  std::vector<std::string> a = {"inspect", model, "--format", format};
  if (steps) a.push_back("--steps");
  return a;
}

// The robots/*.yaml models, as paths relative to the source directory, sorted.
std::vector<std::string> robot_models() {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(kSourceDir + "/robots")) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      out.push_back("robots/" + entry.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The tests/data/bad/*.yaml files, absolute paths, sorted.
std::vector<std::string> bad_models() {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(kTestData + "/bad")) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write_bytes(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Where two outputs first differ, for the failure message.
std::string first_difference(const std::string& a, const std::string& b,
                             const std::string& name_a = "run 1",
                             const std::string& name_b = "run 2") {
  const auto la = split_lines(a), lb = split_lines(b);
  const size_t n = std::max(la.size(), lb.size());
  auto clip = [](const std::string& s) { return s.size() > 400 ? s.substr(0, 400) + "..." : s; };
  for (size_t i = 0; i < n; ++i) {
    const std::string x = i < la.size() ? la[i] : "<end of output>";
    const std::string y = i < lb.size() ? lb[i] : "<end of output>";
    if (x != y)
      return "first difference on line " + std::to_string(i + 1) + ":\n  " + name_a + ": " + clip(x) +
             "\n  " + name_b + ": " + clip(y);
  }
  return "the outputs differ only in the final newline";
}

size_t count_lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

// A fresh temporary directory, removed with its contents at the end of the scope.
struct TempDir {
  std::string path;
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "symdyn_test_cli.XXXXXX").string();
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

// Checks the contract for a bad-input diagnostic: exit code 2, nothing on stdout, and one line
// on stderr of the form `PATH:LINE:COL: error: MESSAGE` or `PATH: error: MESSAGE`, where PATH
// is the path exactly as given on the command line. Returns {line, col} (0 if absent).
std::pair<int, int> check_one_line_error(const ProcessResult& r, const std::string& path) {
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(count_lines(r.err) == 1);
  CHECK_FALSE(r.err.empty());
  if (r.err.empty() || r.err.back() != '\n') {
    FAIL_CHECK("stderr does not end with a newline");
    return {0, 0};
  }
  const bool has_prefix = r.err.compare(0, path.size(), path) == 0;
  CHECK(has_prefix);
  if (!has_prefix) return {0, 0};
  static const std::regex rest(R"(^(:([0-9]+):([0-9]+))?: error: [^\n]*[^\s][^\n]*\n$)");
  std::smatch m;
  const std::string tail = r.err.substr(path.size());
  const bool ok = std::regex_match(tail, m, rest);
  CHECK(ok);
  if (!ok || !m[1].matched) return {0, 0};
  return {std::stoi(m[2].str()), std::stoi(m[3].str())};
}

// ---------------------------------------------------------------------------------------------
// A strict JSON syntax check (RFC 8259). yaml-cpp reads JSON but also accepts YAML that is not
// JSON (bare words, single quotes, comments), so the syntax is checked separately.

class JsonChecker {
 public:
  explicit JsonChecker(const std::string& text) : s_(text) {}

  // Empty if `text` is one JSON value (with optional surrounding whitespace); else the error.
  std::string check() {
    try {
      ws();
      value(0);
      ws();
      if (i_ != s_.size()) fail("trailing characters after the JSON value");
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return {};
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(what + " at offset " + std::to_string(i_) + " near '" +
                             s_.substr(i_ > 20 ? i_ - 20 : 0, 60) + "'");
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  void ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r'))
      ++i_;
  }
  void literal(const char* word) {
    for (const char* p = word; *p; ++p) expect(*p);
  }
  void value(int depth) {
    if (depth > 200) fail("nesting too deep");
    const char c = peek();
    if (c == '{') {
      ++i_;
      ws();
      if (peek() == '}') {
        ++i_;
        return;
      }
      for (;;) {
        ws();
        string();
        ws();
        expect(':');
        ws();
        value(depth + 1);
        ws();
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return;
      }
    }
    if (c == '[') {
      ++i_;
      ws();
      if (peek() == ']') {
        ++i_;
        return;
      }
      for (;;) {
        ws();
        value(depth + 1);
        ws();
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect(']');
        return;
      }
    }
    if (c == '"') return string();
    if (c == 't') return literal("true");
    if (c == 'f') return literal("false");
    if (c == 'n') return literal("null");
    if (c == '-' || (c >= '0' && c <= '9')) return number();
    fail("expected a JSON value");
  }
  void string() {
    expect('"');
    for (;;) {
      if (i_ >= s_.size()) fail("unterminated string");
      const unsigned char c = static_cast<unsigned char>(s_[i_++]);
      if (c == '"') return;
      if (c < 0x20) fail("control character in a string");
      if (c == '\\') {
        const char e = peek();
        ++i_;
        if (e == 'u') {
          for (int k = 0; k < 4; ++k, ++i_)
            if (!std::isxdigit(static_cast<unsigned char>(peek()))) fail("bad \\u escape");
        } else if (std::string("\"\\/bfnrt").find(e) == std::string::npos || e == '\0') {
          fail("bad escape");
        }
      }
    }
  }
  void digits() {
    if (!std::isdigit(static_cast<unsigned char>(peek()))) fail("expected a digit");
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++i_;
  }
  void number() {
    if (peek() == '-') ++i_;
    if (peek() == '0') {
      ++i_;
    } else {
      digits();
    }
    if (peek() == '.') {
      ++i_;
      digits();
    }
    if (peek() == 'e' || peek() == 'E') {
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      digits();
    }
  }

  const std::string& s_;
  size_t i_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Evaluating the JSON expressions numerically with GiNaC's parser (strict: only known symbols).

class Evaluator {
 public:
  Evaluator(const std::vector<std::string>& names, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> dist(0.3, 1.7);
    for (const std::string& n : names) {
      const GiNaC::symbol s(n);
      table_[n] = s;
      const double sign = (rng() & 1u) ? 1.0 : -1.0;
      // Joint variables of either sign; parameters (masses, lengths) positive.
      const bool joint = n.rfind("q", 0) == 0;
      values_[s] = GiNaC::numeric((joint ? sign : 1.0) * dist(rng));
    }
  }

  // The value of `text`; fails the test if it does not parse or is not a number.
  double operator()(const std::string& text) const {
    INFO("expression: " << (text.size() > 300 ? text.substr(0, 300) + "..." : text));
    // Only + - * / ^ ( ), names and numbers (checked by hand: std::regex recurses per
    // character and can overflow the stack on long expressions).
    const bool allowed = std::all_of(text.begin(), text.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) ||
             std::string("_ .+-*/^()").find(c) != std::string::npos;
    });
    CHECK(allowed);
    GiNaC::parser reader(table_, /*strict=*/true);
    GiNaC::ex e;
    try {
      e = reader(text);
    } catch (const std::exception& err) {
      FAIL("GiNaC cannot parse the expression: " << err.what());
    }
    const GiNaC::ex v = e.subs(values_).evalf();
    REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
    const GiNaC::numeric num = GiNaC::ex_to<GiNaC::numeric>(v);
    REQUIRE(num.is_real());
    return num.to_double();
  }

 private:
  GiNaC::symtab table_;
  GiNaC::exmap values_;
};

std::vector<std::string> string_list(const YAML::Node& node, const std::string& key) {
  const YAML::Node n = node[key];
  INFO("key '" << key << "'");
  REQUIRE(n.IsSequence());
  std::vector<std::string> out;
  for (const YAML::Node& item : n) {
    REQUIRE(item.IsScalar());
    out.push_back(item.as<std::string>());
  }
  return out;
}

// A rows x cols matrix of expression strings.
std::vector<std::vector<std::string>> string_matrix(const YAML::Node& node, const std::string& key,
                                                    size_t rows, size_t cols) {
  const YAML::Node n = node[key];
  INFO("matrix '" << key << "' must be " << rows << " x " << cols);
  REQUIRE(n.IsSequence());
  REQUIRE(n.size() == rows);
  std::vector<std::vector<std::string>> out;
  for (const YAML::Node& row : n) {
    REQUIRE(row.IsSequence());
    REQUIRE(row.size() == cols);
    std::vector<std::string> r;
    for (const YAML::Node& item : row) {
      REQUIRE(item.IsScalar());
      r.push_back(item.as<std::string>());
    }
    out.push_back(r);
  }
  return out;
}

// The LaTeX structure checks: balanced braces (outside comments, ignoring \{ and \}),
// properly nested \begin/\end, and \left/\right balanced within every row of an align
// (LaTeX cannot break a line inside a \left...\right pair).
void check_latex_structure(const std::string& tex) {
  std::string body;
  for (const std::string& line : split_lines(tex)) {
    std::string l;
    for (size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size()) {
        l += line[i];
        l += line[++i];
        continue;
      }
      if (line[i] == '%') break;  // a comment
      l += line[i];
    }
    body += l + "\n";
  }

  long depth = 0;
  bool went_negative = false;
  for (size_t i = 0; i < body.size(); ++i) {
    if (body[i] == '\\') {
      ++i;  // skip the escaped character (\{, \}, \\ ...)
      continue;
    }
    if (body[i] == '{') ++depth;
    if (body[i] == '}' && --depth < 0) went_negative = true;
  }
  CHECK(depth == 0);
  CHECK_FALSE(went_negative);

  // (std::regex recurses per character and overflows the stack on the long --steps lines,
  // so the scanning below is done by hand.)
  auto is_letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  // Occurrences of the control word `word` (e.g. "\\left"), not followed by a letter.
  auto count_word = [&](const std::string& text, const std::string& word) {
    long n = 0;
    for (size_t p = text.find(word); p != std::string::npos; p = text.find(word, p + 1)) {
      const size_t after = p + word.size();
      if (after >= text.size() || !is_letter(text[after])) ++n;
    }
    return n;
  };

  std::vector<std::string> stack;
  std::vector<std::string> align_bodies;
  std::vector<size_t> align_starts;
  for (size_t p = body.find('\\'); p != std::string::npos; p = body.find('\\', p + 1)) {
    const bool begin = body.compare(p, 7, "\\begin{") == 0;
    const bool end = body.compare(p, 5, "\\end{") == 0;
    if (!begin && !end) {
      ++p;  // skip the escaped character, so that "\\\\end" is not read as "\\end"
      continue;
    }
    const size_t open = p + (begin ? 7 : 5);
    const size_t close = body.find('}', open);
    REQUIRE(close != std::string::npos);
    const std::string name = body.substr(open, close - open);
    if (begin) {
      stack.push_back(name);
      if (name == "align*") align_starts.push_back(close + 1);
    } else {
      INFO("\\end{" << name << "}");
      REQUIRE_FALSE(stack.empty());
      CHECK(stack.back() == name);
      stack.pop_back();
      if (name == "align*" && !align_starts.empty()) {
        align_bodies.push_back(body.substr(align_starts.back(), p - align_starts.back()));
        align_starts.pop_back();
      }
    }
    p = close;
  }
  CHECK(stack.empty());

  for (const std::string& rows : align_bodies) {
    size_t start = 0;
    for (;;) {
      const size_t end = rows.find("\\\\", start);
      const std::string row = rows.substr(start, end == std::string::npos ? end : end - start);
      INFO("align row: " << (row.size() > 300 ? row.substr(0, 300) + "..." : row));
      CHECK(count_word(row, "\\left") == count_word(row, "\\right"));
      if (end == std::string::npos) break;
      start = end + 2;
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 1. Determinism

TEST_CASE("inspect is deterministic across processes for every robot, format and --steps",
          "[cli][determinism]") {
  const std::vector<std::string> robots = robot_models();
  REQUIRE(robots.size() >= 5);
  for (const std::string& model : robots) {
    for (const std::string format : {"text", "latex", "json"}) {
      for (const bool steps : {false, true}) {
        const std::vector<std::string> args = inspect_args(model, format, steps);
        INFO(command_line(args, kSourceDir));
        const ProcessResult& r1 = first_run(args);
        const ProcessResult r2 = run_symdyn(args);
        CHECK(r1.exit_code == 0);
        CHECK(r1.err.empty());
        CHECK_FALSE(r1.out.empty());
        CHECK(r2.exit_code == 0);
        CHECK(r2.err.empty());
        INFO((r1.out == r2.out ? std::string() : first_difference(r1.out, r2.out)));
        CHECK(r1.out == r2.out);
      }
    }
  }
}

TEST_CASE("the default format is text", "[cli]") {
  for (const std::string& model : robot_models()) {
    INFO(model);
    const ProcessResult r = run_symdyn({"inspect", model});
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
    CHECK(r.out == first_run(inspect_args(model, "text", false)).out);
  }
}

// ---------------------------------------------------------------------------------------------
// 2. JSON

TEST_CASE("inspect --format json is valid JSON with the documented keys and shapes",
          "[cli][json]") {
  for (const std::string& model : robot_models()) {
    for (const bool steps : {false, true}) {
      const std::vector<std::string> args = inspect_args(model, "json", steps);
      INFO(command_line(args, kSourceDir));
      const ProcessResult& r = first_run(args);
      REQUIRE(r.exit_code == 0);

      const std::string syntax_error = JsonChecker(r.out).check();
      INFO("JSON syntax: " << syntax_error);
      REQUIRE(syntax_error.empty());
      CHECK(r.out.back() == '\n');

      YAML::Node doc;
      try {
        doc = YAML::Load(r.out);
      } catch (const YAML::Exception& e) {
        FAIL("yaml-cpp cannot read the JSON: " << e.what());
      }
      REQUIRE(doc.IsMap());
      for (const char* key : {"name", "dof", "q", "qd", "qdd", "parameters", "tau", "M", "B", "C", "G"}) {
        INFO("key '" << key << "'");
        CHECK(doc[key].IsDefined());
      }
      if (steps) {
        CHECK(doc["steps"].IsSequence());
      } else {
        CHECK_FALSE(doc["steps"].IsDefined());
      }

      REQUIRE(doc["name"].IsScalar());
      CHECK(std::regex_match(doc["name"].as<std::string>(), std::regex("^[A-Za-z_][A-Za-z0-9_]*$")));
      REQUIRE(doc["dof"].IsScalar());
      const int dof = doc["dof"].as<int>();
      REQUIRE(dof >= 1);
      const size_t n = static_cast<size_t>(dof);

      const auto q = string_list(doc, "q"), qd = string_list(doc, "qd"), qdd = string_list(doc, "qdd");
      const auto params = string_list(doc, "parameters");
      REQUIRE(q.size() == n);
      REQUIRE(qd.size() == n);
      REQUIRE(qdd.size() == n);
      for (size_t i = 0; i < n; ++i) {
        CHECK(q[i] == "q" + std::to_string(i + 1));
        CHECK(qd[i] == "qd" + std::to_string(i + 1));
        CHECK(qdd[i] == "qdd" + std::to_string(i + 1));
      }
      std::set<std::string> names(q.begin(), q.end());
      names.insert(qd.begin(), qd.end());
      names.insert(qdd.begin(), qdd.end());
      for (const std::string& p : params) {
        INFO("parameter " << p);
        CHECK(std::regex_match(p, std::regex("^[A-Za-z_][A-Za-z0-9_]*$")));
        CHECK(names.insert(p).second);  // no clash with the joint variables, no duplicates
      }

      const auto tau = string_list(doc, "tau");
      const auto G = string_list(doc, "G");
      REQUIRE(tau.size() == n);
      REQUIRE(G.size() == n);
      const auto M = string_matrix(doc, "M", n, n);
      const auto B = string_matrix(doc, "B", n, n * (n - 1) / 2);
      const auto C = string_matrix(doc, "C", n, n);
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j) CHECK(M[i][j] == M[j][i]);

      if (steps) continue;  // the expressions are the same as without --steps (checked below)

      // tau = M qdd + B [qd_j qd_k, j < k] + C [qd_j^2] + G, at two random points. The
      // expressions use only + - * / ^ ( ), functions and the listed symbols (strict parser).
      const std::vector<std::string> all_names(names.begin(), names.end());
      for (const unsigned seed : {1u, 2u}) {
        INFO("random point " << seed);
        const Evaluator eval(all_names, seed);
        std::vector<double> vqd(n), vqdd(n);
        for (size_t j = 0; j < n; ++j) {
          vqd[j] = eval(qd[j]);
          vqdd[j] = eval(qdd[j]);
        }
        for (size_t i = 0; i < n; ++i) {
          INFO("tau[" << i << "]");
          double sum = eval(G[i]), scale = std::abs(sum);
          for (size_t j = 0; j < n; ++j) {
            const double m = eval(M[i][j]) * vqdd[j], c = eval(C[i][j]) * vqd[j] * vqd[j];
            sum += m + c;
            scale += std::abs(m) + std::abs(c);
          }
          size_t col = 0;
          for (size_t j = 0; j < n; ++j) {
            for (size_t k = j + 1; k < n; ++k, ++col) {
              const double b = eval(B[i][col]) * vqd[j] * vqd[k];
              sum += b;
              scale += std::abs(b);
            }
          }
          const double t = eval(tau[i]);
          CHECK(t == Approx(sum).margin(1e-9 * (1.0 + scale)));
        }
      }
    }
  }
}

TEST_CASE("inspect --format json --steps adds the steps and changes nothing else", "[cli][json]") {
  for (const std::string& model : robot_models()) {
    INFO(model);
    const ProcessResult& plain = first_run(inspect_args(model, "json", false));
    const ProcessResult& steps = first_run(inspect_args(model, "json", true));
    REQUIRE(plain.exit_code == 0);
    REQUIRE(steps.exit_code == 0);
    const YAML::Node a = YAML::Load(plain.out), b = YAML::Load(steps.out);
    for (const auto& kv : a) {
      const std::string key = kv.first.as<std::string>();
      INFO("key " << key);
      REQUIRE(b[key].IsDefined());
      CHECK(YAML::Dump(kv.second) == YAML::Dump(b[key]));
    }
    REQUIRE(b["steps"].IsSequence());
    const size_t dof = a["dof"].as<size_t>();
    CHECK(b["steps"].size() == dof);
    // The inward iteration's joint torque of link i is tau_i.
    for (size_t i = 0; i < b["steps"].size() && i < dof; ++i) {
      const YAML::Node step = b["steps"][i];
      REQUIRE(step.IsMap());
      CHECK(step["link"].as<size_t>() == i + 1);
      if (step["tau"].IsScalar()) CHECK(step["tau"].as<std::string>() == a["tau"][i].as<std::string>());
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 3. Bad input

TEST_CASE("every bad model file exits 2 with one `PATH:LINE:COL: error:` line on stderr",
          "[cli][errors]") {
  const std::vector<std::string> files = bad_models();
  REQUIRE(files.size() >= 30);
  for (const std::string& path : files) {
    const ProcessResult r = run_symdyn({"inspect", path});
    INFO("symdyn inspect " << path << "\nstderr: " << r.err);
    const auto [line, col] = check_one_line_error(r, path);

    // The process prints exactly the library's diagnostic.
    std::string expected;
    try {
      symdyn::LoadOptions opt;
      opt.path = path;
      symdyn::load_model(opt);
      FAIL_CHECK("the library loads " << path << " without an error");
    } catch (const symdyn::InputError& e) {
      expected = e.formatted() + "\n";
    }
    CHECK(r.err == expected);

    // The location is inside the file (LINE and COL are 1-based; COL may be one past the end).
    if (line > 0) {
      const auto lines = split_lines(read_bytes(path));
      CHECK(line <= static_cast<int>(lines.size()));
      if (line <= static_cast<int>(lines.size()))
        CHECK(col <= static_cast<int>(lines[static_cast<size_t>(line - 1)].size()) + 1);
    } else {
      // Only a file without any content may lack a line number.
      CHECK(fs::file_size(path) == 0);
    }

    // The format and --steps do not matter: the same diagnostic, nothing on stdout.
    const ProcessResult j = run_symdyn({"inspect", path, "--format", "json", "--steps"});
    CHECK(j.exit_code == 2);
    CHECK(j.out.empty());
    CHECK(j.err == r.err);
  }
}

TEST_CASE("the diagnostic names the model path exactly as it was given", "[cli][errors]") {
  const std::string file = "unknown_field.yaml";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {kSourceDir, "tests/data/bad/" + file},
      {kTestData + "/bad", file},
      {kTestData + "/bad", "./" + file},
      {kTestData + "/bad", "../bad//" + file},
      {kSourceDir, kTestData + "/bad/" + file},
  };
  for (const auto& [cwd, path] : cases) {
    INFO(command_line({"inspect", path}, cwd));
    const ProcessResult r = run_symdyn({"inspect", path}, cwd);
    const auto [line, col] = check_one_line_error(r, path);
    CHECK(line == 7);
    CHECK(col == 5);
    CHECK(r.err.find("unknown field 'mas'") != std::string::npos);
  }
}

TEST_CASE("a missing model file or a directory exits 2 with one error line", "[cli][errors]") {
  const TempDir tmp;
  SECTION("missing file") {
    const std::string path = tmp.path + "/does_not_exist.yaml";
    const ProcessResult r = run_symdyn({"inspect", path});
    INFO("stderr: " << r.err);
    check_one_line_error(r, path);
    CHECK(r.err.rfind(path + ": error: ", 0) == 0);
    CHECK(r.err.find("does not exist") != std::string::npos);
  }
  SECTION("missing file, relative path") {
    const ProcessResult r = run_symdyn({"inspect", "robots/no_such_robot.yaml"});
    INFO("stderr: " << r.err);
    check_one_line_error(r, "robots/no_such_robot.yaml");
    CHECK(r.err.rfind("robots/no_such_robot.yaml: error: ", 0) == 0);
    CHECK(r.err.find("does not exist") != std::string::npos);
  }
  SECTION("a directory") {
    const ProcessResult r = run_symdyn({"inspect", tmp.path});
    INFO("stderr: " << r.err);
    check_one_line_error(r, tmp.path);
  }
}

TEST_CASE("usage errors exit 2 and print nothing on stdout", "[cli][usage]") {
  const std::vector<std::vector<std::string>> cases = {
      {},                                                          // no subcommand
      {"--bogus"},                                                 // unknown flag
      {"frobnicate", "robots/craig_2r.yaml"},                      // unknown subcommand
      {"inspect"},                                                 // missing MODEL
      {"inspect", "--steps"},                                      // missing MODEL
      {"inspect", "--format", "json"},                             // missing MODEL
      {"inspect", "robots/craig_2r.yaml", "--format", "pdf"},      // unknown format
      {"inspect", "robots/craig_2r.yaml", "--format"},             // --format without a value
      {"inspect", "robots/craig_2r.yaml", "--bogus"},              // unknown flag
      {"inspect", "robots/craig_2r.yaml", "robots/puma560.yaml"},  // two models
  };
  for (const auto& args : cases) {
    INFO(command_line(args, kSourceDir));
    const ProcessResult r = run_symdyn(args);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK_FALSE(r.err.empty());
  }
}

TEST_CASE("generate --functions writes only the named functions, and bad lists exit 2",
          "[cli][generate]") {
  TempDir dir;
  const ProcessResult r = run_symdyn({"generate", "robots/puma560.yaml", "--out", dir.path,
                                      "--functions", "gravity,mass_matrix", "--stats"});
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir.path + "/puma560_dynamics.hpp");
  const std::string header((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(header.find("void gravity(") != std::string::npos);
  CHECK(header.find("void mass_matrix(") != std::string::npos);
  CHECK(header.find("void friction(") != std::string::npos);  // the model declares friction
  for (const char* absent : {"void inverse_dynamics(", "void coriolis_matrix(",
                             "void craig_coriolis(", "void forward_dynamics("})
    CHECK(header.find(absent) == std::string::npos);
  // --stats lists the functions written, with the per-pass table after them.
  CHECK(r.out.find("gravity ") != std::string::npos);
  CHECK(r.out.find("inverse_dynamics ") == std::string::npos);
  CHECK(r.out.find("optimizer passes") != std::string::npos);

  const std::vector<std::vector<std::string>> bad = {
      {"--functions", "gravity,coriolis"},           // unknown name
      {"--functions", ","},                          // no name
      {"--optimize", "fast"},                        // unknown level
      {"--skip-pass", "normalize"},                  // a pass that cannot be left out
      {"--skip-pass", "rescal"},                     // not a pass
  };
  for (const auto& extra : bad) {
    std::vector<std::string> args = {"generate", "robots/craig_2r.yaml", "--out", dir.path};
    args.insert(args.end(), extra.begin(), extra.end());
    INFO(command_line(args, kSourceDir));
    const ProcessResult e = run_symdyn(args);
    CHECK(e.exit_code == 2);
    CHECK(e.out.empty());
    CHECK_FALSE(e.err.empty());
  }
  // friction for a model that declares none is a located error, and nothing is written.
  TempDir empty;
  const ProcessResult f = run_symdyn({"generate", "robots/craig_2r.yaml", "--out", empty.path,
                                      "--functions", "friction"});
  check_one_line_error(f, "robots/craig_2r.yaml");
  CHECK(f.err.find("declares no friction") != std::string::npos);
  CHECK(fs::is_empty(empty.path));
}

TEST_CASE("--help exits 0 and --version prints `symdyn VERSION`", "[cli][usage]") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--help"}, {"-h"}, {"inspect", "--help"}}) {
    INFO(command_line(args, kSourceDir));
    const ProcessResult r = run_symdyn(args);
    CHECK(r.exit_code == 0);
    CHECK(r.err.empty());
    CHECK(r.out.find("Usage") != std::string::npos);
  }
  const ProcessResult inspect_help = run_symdyn({"inspect", "--help"});
  CHECK(inspect_help.out.find("--format") != std::string::npos);
  CHECK(inspect_help.out.find("--steps") != std::string::npos);
  CHECK(inspect_help.out.find("MODEL") != std::string::npos);

  const ProcessResult v = run_symdyn({"--version"});
  CHECK(v.exit_code == 0);
  CHECK(v.err.empty());
  CHECK(v.out == std::string("symdyn ") + SYMDYN_VERSION + "\n");
  CHECK(std::regex_match(v.out, std::regex(R"(^symdyn [0-9]+\.[0-9]+\.[0-9]+\n$)")));
}

// ---------------------------------------------------------------------------------------------
// 4. URDF-only options

TEST_CASE("URDF-only options on a YAML model exit 2 with an error", "[cli][errors]") {
  const std::string model = "robots/craig_2r.yaml";
  const std::vector<std::vector<std::string>> options = {
      {"--tip", "x"}, {"--base", "x"}, {"--name", "x"}, {"--gravity", "0,0,-9.81"}};
  for (const auto& opt : options) {
    std::vector<std::string> args = {"inspect", model};
    args.insert(args.end(), opt.begin(), opt.end());
    INFO(command_line(args, kSourceDir));
    const ProcessResult r = run_symdyn(args);
    INFO("stderr: " << r.err);
    check_one_line_error(r, model);
    CHECK(r.err.find("URDF") != std::string::npos);
  }
}

// ---------------------------------------------------------------------------------------------
// 5. LaTeX

TEST_CASE("the LaTeX output is well-formed", "[cli][latex]") {
  SECTION("craig_2r") {
    const ProcessResult& r = first_run(inspect_args("robots/craig_2r.yaml", "latex", false));
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("\\begin{align*}") != std::string::npos);
    CHECK(r.out.find("\\tau_{1}") != std::string::npos);
    CHECK(r.out.find("\\tau_{2}") != std::string::npos);
    CHECK(r.out.find("\\tau_{3}") == std::string::npos);
    check_latex_structure(r.out);
  }
  SECTION("every robot, with and without --steps") {
    for (const std::string& model : robot_models()) {
      for (const bool steps : {false, true}) {
        INFO(command_line(inspect_args(model, "latex", steps), kSourceDir));
        const ProcessResult& r = first_run(inspect_args(model, "latex", steps));
        REQUIRE(r.exit_code == 0);
        // pdflatex without inputenc/unicode-math needs plain ASCII.
        CHECK(std::all_of(r.out.begin(), r.out.end(),
                          [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
        check_latex_structure(r.out);
      }
    }
  }
}

TEST_CASE("the LaTeX output of craig_2r compiles with pdflatex", "[cli][latex]") {
  const std::string pdflatex = symdyn_test::find_executable("pdflatex");
  if (pdflatex.empty()) {
    WARN("pdflatex is not on PATH; skipping the LaTeX compile check");
    return;
  }
  const ProcessResult& r = first_run(inspect_args("robots/craig_2r.yaml", "latex", false));
  REQUIRE(r.exit_code == 0);
  const TempDir tmp;
  write_bytes(tmp.path + "/eom.tex", "\\documentclass{article}\n\\usepackage{amsmath}\n"
                                     "\\begin{document}\n" +
                                         r.out + "\n\\end{document}\n");
  symdyn_test::ProcessOptions opt;
  opt.cwd = tmp.path;
  opt.timeout_s = 60;
  const ProcessResult tex = symdyn_test::run_process(
      {pdflatex, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "eom.tex"}, opt);
  INFO("pdflatex output:\n" << tex.out << tex.err);
  CHECK(tex.exit_code == 0);
  CHECK(fs::exists(tmp.path + "/eom.pdf"));
}

// ---------------------------------------------------------------------------------------------
// 6. Golden text output: Craig, Introduction to Robotics, eq. (6.60)

TEST_CASE("the text output of craig_2r matches the golden file (Craig eq. 6.60)",
          "[cli][golden]") {
  const std::string golden_path = kTestData + "/golden/craig_2r.txt";
  REQUIRE(fs::exists(golden_path));
  const std::string golden = read_bytes(golden_path);
  const ProcessResult r = run_symdyn({"inspect", "robots/craig_2r.yaml"});
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  INFO((r.out == golden ? std::string() : first_difference(golden, r.out, "golden", "output")));
  CHECK(r.out == golden);
}

// ---------------------------------------------------------------------------------------------
// A diagnostic that quotes a multi-line scalar from the model must still be one
// `FILE:LINE:COL: error: ...` line (InputError::formatted escapes control characters).

TEST_CASE("Diagnostics that quote a multi-line scalar stay on one line", "[cli][errors]") {
  const TempDir tmp;
  const std::vector<std::pair<std::string, std::string>> files = {
      {"top_scalar.yaml", "first line\n\nsecond line\n"},
      {"name_newline.yaml",
       "name: \"a\\nb\"\ngravity: [0, 0, -9.81]\nlinks:\n  - {name: link1, joint: revolute, "
       "mass: 1}\n"},
      {"joint_newline.yaml",
       "name: arm\ngravity: [0, 0, -9.81]\nlinks:\n  - name: link1\n    joint: \"rot\\nary\"\n"
       "    mass: 1\n"},
  };
  for (const auto& [name, text] : files) {
    const std::string path = tmp.path + "/" + name;
    write_bytes(path, text);
    const ProcessResult r = run_symdyn({"inspect", path});
    INFO("model:\n" << text << "stderr:\n" << r.err);
    check_one_line_error(r, path);
  }
}

TEST_CASE("inspect prints a joint's offset as a fraction of pi, with its sign", "[cli][inspect]") {
  // Expected lines written by hand from the table: 30 degrees = pi/6, -90deg = -pi/2,
  // 2*pi/3, -12.5 degrees = -5 pi/72; a prismatic joint's d offset and a decimal theta with a
  // minus sign; a symbolic offset as it is.
  const TempDir tmp;
  const std::string path = tmp.path + "/offsets.yaml";
  write_bytes(path, R"(name: offsets
parameters: {th0: symbolic}
gravity: [0, 0, -9.81]
links:
  - {name: l1, joint: revolute, alpha: 0, a: 0, d: 0, theta: 30deg, mass: 2, com: [0.1, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: l2, joint: revolute, alpha: pi/2, a: 0.3, d: 0, theta: -90deg, mass: 1, com: [0.1, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: l3, joint: revolute, alpha: 0, a: 0.3, d: 0, theta: 2*pi/3, mass: 1, com: [0.1, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: l4, joint: prismatic, alpha: pi/2, a: 0.3, d: -0.1, theta: 0, mass: 1, com: [0.1, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: l5, joint: revolute, alpha: 0, a: 0.2, d: 0, theta: -0.25, mass: 1, com: [0.1, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: l6, joint: revolute, alpha: 0, a: 0.2, d: 0, theta: -12.5deg, mass: 1, com: [0.1, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
  - {name: l7, joint: revolute, alpha: pi/2, a: 0.2, d: 0, theta: th0, mass: 1, com: [0.1, 0, 0], inertia: {ixx: 0.01, iyy: 0.01, izz: 0.01}}
)");
  const ProcessResult r = run_symdyn({"inspect", path});
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  // The lines right after the header's "symbolic parameters:" line.
  std::vector<std::string> offsets;
  bool header_done = false;
  for (const std::string& line : split_lines(r.out)) {
    if (header_done && line.find(" = θ") == std::string::npos && line.find(" = q") == std::string::npos)
      break;
    if (header_done) offsets.push_back(line);
    if (line.rfind("symbolic parameters:", 0) == 0) header_done = true;
  }
  CHECK(offsets == std::vector<std::string>{"θ₁ = θ₁ + π/6", "θ₂ = θ₂ − π/2", "θ₃ = θ₃ + 2π/3",
                                            "d₄ = q₄ − 0.1", "θ₅ = θ₅ − 0.25",
                                            "θ₆ = θ₆ − 5π/72", "θ₇ = θ₇ + th₀"});
  // LaTeX says the same after its abbreviations (it said nothing of the offsets before), in the
  // expanded form and in the named one.
  const std::string latex_offsets =
      "\\noindent Joint offsets: $\\theta_{1} = \\theta_{1} + \\frac{\\pi}{6},\\; \\theta_{2} = "
      "\\theta_{2} - \\frac{\\pi}{2},\\; \\theta_{3} = \\theta_{3} + \\frac{2\\pi}{3},\\; d_{4} = q_{4} "
      "- 0.1,\\; \\theta_{5} = \\theta_{5} - 0.25,\\; \\theta_{6} = \\theta_{6} - \\frac{5\\pi}{72},\\; "
      "\\theta_{7} = \\theta_{7} + \\mathrm{th}_{0}$.";
  const ProcessResult l = run_symdyn({"inspect", path, "--format", "latex"});
  INFO("stderr: " << l.err);
  REQUIRE(l.exit_code == 0);
  auto lines = split_lines(l.out);
  CHECK(std::count(lines.begin(), lines.end(), latex_offsets) == 1);
  // The named form (this model's expanded form passes 1,000 terms): theta 0.2, d 0.1.
  const ProcessResult n = run_symdyn({"inspect", kTestData + "/good/general_angles.yaml", "--format", "latex"});
  REQUIRE(n.exit_code == 0);
  lines = split_lines(n.out);
  REQUIRE(lines.size() > 2);
  CHECK(lines[1].rfind("% Equations through named intermediates", 0) == 0);
  CHECK(std::count(lines.begin(), lines.end(),
                   "\\noindent Joint offsets: $\\theta_{3} = \\theta_{3} + 0.2,\\; d_{4} = q_{4} + 0.1$.") == 1);
}
