#include "symdyn/emit.hpp"

#include <fmt/format.h>
#include <kainjow/mustache.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "symdyn/cpp_printer.hpp"

namespace symdyn {

extern const char* const kDynamicsTemplate;  // templates/dynamics.hpp.mustache, embedded

namespace {

constexpr size_t kColumns = 100;

// Breaks a statement longer than the column limit at top-level " + " / " - ", continuing
// with four more spaces of indentation (the clang-format style of the project).
std::vector<std::string> wrap(const std::string& stmt, size_t indent) {
  if (indent + stmt.size() <= kColumns) return {stmt};
  std::vector<size_t> cuts;
  int depth = 0;
  for (size_t i = 0; i + 2 < stmt.size(); ++i) {
    const char ch = stmt[i];
    if (ch == '(' || ch == '[') ++depth;
    if (ch == ')' || ch == ']') --depth;
    if (depth == 0 && ch == ' ' && (stmt[i + 1] == '+' || stmt[i + 1] == '-') && stmt[i + 2] == ' ')
      cuts.push_back(i);
  }
  std::vector<std::string> lines;
  size_t start = 0;
  size_t width = kColumns - indent;
  while (start < stmt.size()) {
    if (stmt.size() - start <= width) {
      lines.push_back(stmt.substr(start));
      break;
    }
    size_t best = std::string::npos;
    for (size_t c : cuts)
      if (c > start && c - start <= width) best = c;
    if (best == std::string::npos) {  // no cut fits: take the next one
      for (size_t c : cuts)
        if (c > start) {
          best = c;
          break;
        }
    }
    if (best == std::string::npos) {
      lines.push_back(stmt.substr(start));
      break;
    }
    lines.push_back(stmt.substr(start, best - start));
    start = best + 1;  // the next line starts with the operator
    width = kColumns - indent - 4;
  }
  for (size_t k = 1; k < lines.size(); ++k) lines[k] = "    " + lines[k];
  return lines;
}

bool mentions(const std::vector<std::string>& lines, const std::regex& re) {
  for (const auto& l : lines)
    if (std::regex_search(l, re)) return true;
  return false;
}

std::vector<std::string> function_lines(const GeneratedModel& g, const GeneratedFunction& f,
                                        const std::map<std::string, std::string>& base_names) {
  std::map<std::string, std::string> names = base_names;
  for (const auto& [k, v] : f.names) names[k] = v;
  const CppPrinter pr(names);
  std::vector<std::string> body;
  // sin/cos once per joint, at the top.
  std::set<int> joints(f.cos_joints.begin(), f.cos_joints.end());
  joints.insert(f.sin_joints.begin(), f.sin_joints.end());
  for (int j : joints) {
    const std::string arg = fmt::format("q[{}]", j) +
                            (g.joint_offsets[j].empty() ? "" : " + " + g.joint_offsets[j]);
    const bool c = std::count(f.cos_joints.begin(), f.cos_joints.end(), j) > 0;
    const bool s = std::count(f.sin_joints.begin(), f.sin_joints.end(), j) > 0;
    if (c) body.push_back(fmt::format("const Scalar c{} = cos({});", j + 1, arg));
    if (s) body.push_back(fmt::format("const Scalar s{} = sin({});", j + 1, arg));
  }
  for (const auto& a : f.program.body) {
    if (!a.comment.empty()) body.push_back("// " + a.comment);
    body.push_back("const Scalar " + a.lhs.get_name() + " = " + pr.print(a.rhs) + ";");
  }
  for (size_t k = 0; k < f.program.outputs.size(); ++k)
    body.push_back(f.outputs[k] + " = " + pr.print(f.program.outputs[k]) + ";");

  std::vector<std::string> lines;
  std::vector<std::string> all = f.prologue;
  all.insert(all.end(), body.begin(), body.end());
  all.insert(all.end(), f.epilogue.begin(), f.epilogue.end());
  // Arguments the body does not read are marked, so that -Wextra stays quiet.
  for (const char* arg : {"q", "qd", "qdd", "tau"}) {
    const std::regex use(std::string("\\b") + arg + "\\[|\\b" + arg + ",|\\(" + arg + "\\)|\\b" + arg + "\\)");
    const std::regex declared(std::string("Scalar\\* ") + arg + "\\b");
    if (std::regex_search(f.arguments, declared) && !mentions(all, use))
      lines.push_back(std::string("(void)") + arg + ";");
  }
  if (!g.parameters.empty() && !mentions(all, std::regex("\\bp\\.|\\(p,")))
    lines.push_back("(void)p;");
  if (!joints.empty()) {
    if (!f.cos_joints.empty()) lines.push_back("using std::cos;");
    if (!f.sin_joints.empty()) lines.push_back("using std::sin;");
  }
  if (mentions(all, std::regex("\\bsqrt\\("))) lines.push_back("using std::sqrt;");
  if (mentions(all, std::regex("\\babs\\("))) lines.push_back("using std::abs;");
  for (const auto& l : all)
    for (auto& w : wrap(l, 2)) lines.push_back(w);
  return lines;
}

}  // namespace

std::string header_file_name(const GeneratedModel& g) { return g.name + "_dynamics.hpp"; }

std::string emit_header(const GeneratedModel& g) {
  namespace mu = kainjow::mustache;
  mu::mustache tmpl{std::string(kDynamicsTemplate)};
  if (!tmpl.is_valid()) throw std::logic_error("template: " + tmpl.error_message());
  tmpl.set_custom_escape([](const std::string& s) { return s; });

  const auto& base_names = g.names;
  size_t width = 0;
  for (const auto& f : g.functions) width = std::max(width, f.name.size());

  mu::data d;
  d.set("file_name", header_file_name(g));
  d.set("name", g.name);
  d.set("version", std::string(SYMDYN_VERSION));
  d.set("source_file", std::filesystem::path(g.source_file).filename().string());
  d.set("source_sha256", g.source_sha256);
  d.set("dof", std::to_string(g.dof));
  d.set("last", std::to_string(g.dof - 1));
  d.set("ns", g.ns);
  d.set("has_friction", g.has_friction ? mu::data::type::bool_true : mu::data::type::bool_false);
  d.set("has_parameters",
        g.parameters.empty() ? mu::data::type::bool_false : mu::data::type::bool_true);
  mu::data params{mu::data::type::list};
  for (const auto& p : g.parameters) {
    mu::data item;
    item.set("name", p);
    params.push_back(item);
  }
  d.set("parameters", params);
  mu::data funcs{mu::data::type::list};
  for (const auto& f : g.functions) {
    mu::data item;
    item.set("name", f.name);
    item.set("padded_name", f.name + ":" + std::string(width - f.name.size() + 1, ' '));
    item.set("doc", f.doc);
    item.set("arguments", f.arguments);
    item.set("params_arg", g.parameters.empty() ? "" : "const Parameters<Scalar>& p, ");
    item.set("mul", std::to_string(f.ops.mul));
    item.set("add", std::to_string(f.ops.add));
    item.set("div", std::to_string(f.ops.div));
    item.set("trig", std::to_string(f.ops.trig));
    item.set("sqrt", std::to_string(f.ops.sqrt));
    mu::data lines{mu::data::type::list};
    for (const auto& l : function_lines(g, f, base_names)) {
      mu::data line;
      line.set("line", l);
      lines.push_back(line);
    }
    item.set("lines", lines);
    funcs.push_back(item);
  }
  d.set("functions", funcs);
  std::string out = tmpl.render(d);
  if (!tmpl.is_valid()) throw std::logic_error("template: " + tmpl.error_message());
  return out;
}

std::string stats_table(const GeneratedModel& g) {
  std::string out = fmt::format("{:<22} {:>6} {:>6} {:>6} {:>8} {:>5}\n", "function", "mul",
                                "add", "div", "sin/cos", "sqrt");
  for (const auto& f : g.functions)
    out += fmt::format("{:<22} {:>6} {:>6} {:>6} {:>8} {:>5}\n", f.name, f.ops.mul, f.ops.add,
                       f.ops.div, f.ops.trig, f.ops.sqrt);
  return out;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = mkstemp(name.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file in '" + dir.string() + "'");
  const std::string tmp(name.data());
  size_t done = 0;
  bool ok = true;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w <= 0) {
      ok = false;
      break;
    }
    done += static_cast<size_t>(w);
  }
  ok = (::fsync(fd) == 0) && ok;
  ok = (::close(fd) == 0) && ok;
  if (ok) ok = ::chmod(tmp.c_str(), 0644) == 0;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "'");
  }
}

bool is_valid_namespace(const std::string& ns) {
  static const std::regex re("^[A-Za-z_][A-Za-z0-9_]*(::[A-Za-z_][A-Za-z0-9_]*)*$");
  if (!std::regex_match(ns, re)) return false;
  static const std::set<std::string> keywords = {
      "alignas", "alignof", "and", "asm", "auto", "bool", "break", "case", "catch", "char",
      "class", "const", "constexpr", "continue", "default", "delete", "do", "double", "else",
      "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "nullptr",
      "operator", "or", "private", "protected", "public", "register", "return", "short",
      "signed", "sizeof", "static", "struct", "switch", "template", "this", "throw", "true",
      "try", "typedef", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "while", "std"};
  size_t start = 0;
  while (start <= ns.size()) {
    const size_t end = ns.find("::", start);
    const std::string part = ns.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (keywords.count(part)) return false;
    if (end == std::string::npos) break;
    start = end + 2;
  }
  return true;
}

}  // namespace symdyn
