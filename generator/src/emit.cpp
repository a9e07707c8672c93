#include "symdyn/emit.hpp"

#include <fmt/format.h>
#include <kainjow/mustache.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <cctype>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "symdyn/cpp_printer.hpp"

namespace symdyn {

extern const char* const kDynamicsTemplate;  // templates/dynamics.hpp.mustache, embedded

namespace {

constexpr size_t kColumns = 100;
// Functions of at most this many operations repeat their State overload's body in the q overload
// instead of calling it (see function_lines).
constexpr int kInlineBody = 1000;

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

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Whether `line` has `needle` where it does not continue an identifier (regex \bneedle for a
// needle that starts with a word character).
bool has_token(const std::string& line, const std::string& needle) {
  for (size_t at = line.find(needle); at != std::string::npos; at = line.find(needle, at + 1))
    if (at == 0 || !word_char(needle[0]) || !word_char(line[at - 1])) return true;
  return false;
}

bool mentions(const std::vector<std::string>& lines, std::initializer_list<std::string> needles) {
  for (const auto& l : lines)
    for (const auto& n : needles)
      if (has_token(l, n)) return true;
  return false;
}

enum class Variant {
  FromQ,      // f(q, ...): sin/cos computed here
  FromState,  // f(const State<Scalar>& x, ...): sin/cos read from a precomputed state
  Wrapper,    // f(q, ...) that fills a State with what f needs and calls the State overload
};

// One angle whose sin and cos go to `s` and `c` (C++ lvalues).
struct TrigItem {
  std::string angle, s, c;
};

// The sin and cos of every item in one call of the array overload of detail::sin_cos
// (branch-free and vectorizable for double).
std::vector<std::string> sin_cos_batch(const std::vector<TrigItem>& items) {
  std::vector<std::string> out;
  if (items.empty()) return out;
  if (items.size() == 1) {
    out.push_back(fmt::format("detail::sin_cos(Scalar({}), {}, {});", items[0].angle, items[0].s,
                              items[0].c));
    return out;
  }
  // The initializer, broken after a comma where the line would pass 100 columns (2 of indent).
  std::string line = fmt::format("const Scalar angles[{}] = {{", items.size());
  for (size_t k = 0; k < items.size(); ++k) {
    const std::string item =
        fmt::format("Scalar({})", items[k].angle) + (k + 1 < items.size() ? "," : "};");
    if (line.size() + 1 + item.size() > 98 && line.back() == ',') {
      out.push_back(line);
      line = "    " + item;
    } else {
      line += (line.back() == '{' ? "" : " ") + item;
    }
  }
  out.push_back(line);
  out.push_back(fmt::format("Scalar sines[{0}], cosines[{0}];", items.size()));
  out.push_back("detail::sin_cos(angles, sines, cosines);");
  for (size_t k = 0; k < items.size(); ++k)
    out.push_back(fmt::format("{} = sines[{}]; {} = cosines[{}];", items[k].s, k, items[k].c, k));
  return out;
}

// C++ text of joint j's angle (q[j] plus its offset) and of the angle sum ending at joint i.
std::string joint_angle(const GeneratedModel& g, int j) {
  return fmt::format("q[{}]", j) + (g.joint_offsets[j].empty() ? "" : " + " + g.joint_offsets[j]);
}
std::string sum_angle(const GeneratedModel& g, int i) {
  std::string a;
  for (const auto& run : g.sums.joints)
    if (run.back() == i)
      for (int k : run) a += (a.empty() ? "" : " + ") + joint_angle(g, k);
  return a;
}

// x.c_sum[i] and x.s_sum[i] from the joints' x.c and x.s by the addition formulas, for the sums
// `sums` (increasing, each run's shorter sums included).
std::vector<std::string> sum_formulas(const GeneratedModel& g, const std::vector<int>& sums) {
  std::vector<std::string> out;
  for (int i : sums)
    for (const auto& run : g.sums.joints) {
      if (run.back() != i) continue;
      const int before = run[run.size() - 2];  // the run so far ends at `before`
      const std::string c = g.sums.top[before] == before ? fmt::format("x.c[{}]", before)
                                                         : fmt::format("x.c_sum[{}]", before);
      const std::string s = g.sums.top[before] == before ? fmt::format("x.s[{}]", before)
                                                         : fmt::format("x.s_sum[{}]", before);
      out.push_back(fmt::format("x.c_sum[{0}] = {1}*x.c[{0}] - {2}*x.s[{0}];", i, c, s));
      out.push_back(fmt::format("x.s_sum[{0}] = {2}*x.c[{0}] + {1}*x.s[{0}];", i, c, s));
    }
  return out;
}

bool takes_q(const GeneratedFunction& f) { return f.arguments.rfind("const Scalar* q,", 0) == 0; }

// `p`'s statements, then its outputs (assigned to `outputs`), appended to `body` with the
// balanced printer: "const Vec" for the statements named in `vectors` (a LaneVariant's), "const
// Scalar" for the others.
void print_program(const Program& p, const std::vector<std::string>& outputs,
                   const std::set<std::string>& vectors, CppPrinter& pr,
                   std::vector<std::string>& body) {
  for (const Assignment& a : p.body) {
    if (!a.comment.empty()) body.push_back("// " + a.comment);
    int depth = 0;
    const std::string rhs = pr.print_scheduled(a.rhs, depth);
    body.push_back((vectors.count(a.lhs.get_name()) ? "const Vec " : "const Scalar ") +
                   a.lhs.get_name() + " = " + rhs + ";");
    pr.set_depth(a.lhs.get_name(), depth);
  }
  for (size_t k = 0; k < p.outputs.size(); ++k) {
    int depth = 0;
    body.push_back(outputs[k] + " = " + pr.print_scheduled(p.outputs[k], depth) + ";");
  }
}

// The statements of a function's body (FromState or FromQ), without its declarations of
// unused arguments.
std::vector<std::string> body_lines(const GeneratedModel& g, const GeneratedFunction& f,
                                    CppPrinter& pr, Variant variant) {
  std::set<int> joints(f.cos_joints.begin(), f.cos_joints.end());
  joints.insert(f.sin_joints.begin(), f.sin_joints.end());
  auto has = [](const std::vector<int>& v, int j) { return std::count(v.begin(), v.end(), j) > 0; };
  auto angle = [&](int j) { return joint_angle(g, j); };
  std::vector<std::string> body;
  for (int j : joints) {
    if (variant == Variant::FromState) {
      if (has(f.cos_joints, j)) body.push_back(fmt::format("const Scalar c{} = x.c[{}];", j + 1, j));
      if (has(f.sin_joints, j)) body.push_back(fmt::format("const Scalar s{} = x.s[{}];", j + 1, j));
    } else if (has(f.cos_joints, j) && has(f.sin_joints, j)) {
      body.push_back(fmt::format("Scalar s{0}, c{0};", j + 1));
      body.push_back(fmt::format("detail::sin_cos(Scalar({}), s{}, c{});", angle(j), j + 1, j + 1));
    } else {
      if (has(f.cos_joints, j)) body.push_back(fmt::format("const Scalar c{} = cos({});", j + 1, angle(j)));
      if (has(f.sin_joints, j)) body.push_back(fmt::format("const Scalar s{} = sin({});", j + 1, angle(j)));
    }
  }
  if (variant == Variant::FromState) {
    for (int i = 0; i < g.dof; ++i) {
      if (has(f.sum_cos, i))
        body.push_back(fmt::format("const Scalar c{} = x.c_sum[{}];", g.sums.label[i], i));
      if (has(f.sum_sin, i))
        body.push_back(fmt::format("const Scalar s{} = x.s_sum[{}];", g.sums.label[i], i));
    }
  } else if (!f.sum_cos.empty() || !f.sum_sin.empty()) {
    throw std::logic_error("emit: angle sums in a function without a State overload");
  }
  // Sums and products as balanced trees (CppPrinter::print_scheduled). The sines and cosines
  // (and the angle sums) count as ready after kSinCosDepth operations, about the chain of
  // detail::sin_cos.
  set_sin_cos_depths(pr, g.dof, g.sums, 0);
  if (!f.lanes.empty()) {
    // One body per vector width, chosen by the instruction set (LaneVariant).
    for (size_t v = 0; v < f.lanes.size(); ++v) {
      const LaneVariant& l = f.lanes[v];
      if (f.lanes.size() > 1)
        body.push_back(v == 0 ? "#if " + l.condition
                              : (l.condition.empty() ? "#else" : "#elif " + l.condition));
      body.push_back(fmt::format("using Vec = typename detail::Lanes<Scalar, {}>::type;", l.width));
      for (const auto& [name, lanes] : l.masks) {  // 1 in these lanes, 0 in the others
        body.push_back("Vec " + name + "{};");
        for (int k : lanes) body.push_back(fmt::format("{}[{}] = Scalar(1);", name, k));
      }
      // In the program's order: each statement followed by its vectors (the first-use order of
      // the scalar derivatives was 15% slower here, measured on the Panda).
      CppPrinter lp = pr;
      print_program(l.program, f.outputs, l.vectors, lp, body);
    }
    if (f.lanes.size() > 1) body.push_back("#endif");
  } else {
    print_program(f.program, f.outputs, {}, pr, body);
  }
  std::vector<std::string> all = f.prologue;
  all.insert(all.end(), body.begin(), body.end());
  all.insert(all.end(), f.epilogue.begin(), f.epilogue.end());
  return all;
}

CppPrinter printer(const GeneratedModel& g, const GeneratedFunction& f,
                   const std::map<std::string, std::string>& base_names, Variant variant) {
  std::map<std::string, std::string> names = base_names;
  for (const auto& [k, v] : f.names) names[k] = v;
  if (variant == Variant::FromState)
    for (int i = 0; i < g.dof; ++i) names["q" + std::to_string(i + 1)] = fmt::format("x.q[{}]", i);
  return CppPrinter(names);
}

std::vector<std::string> state_body(const GeneratedModel& g, const GeneratedFunction& f,
                                    const std::map<std::string, std::string>& base_names) {
  CppPrinter pr = printer(g, f, base_names, Variant::FromState);
  return body_lines(g, f, pr, Variant::FromState);
}

std::vector<std::string> function_lines(const GeneratedModel& g, const GeneratedFunction& f,
                                        const std::map<std::string, std::string>& base_names,
                                        Variant variant) {
  CppPrinter pr = printer(g, f, base_names, variant);
  std::set<int> joints(f.cos_joints.begin(), f.cos_joints.end());
  joints.insert(f.sin_joints.begin(), f.sin_joints.end());
  auto angle = [&](int j) { return joint_angle(g, j); };

  std::vector<std::string> lines, all;
  // f(p, x, qd, ...): the call of the State overload from the q overload.
  auto state_call = [&] {
    std::string call = f.name + "(" + std::string(g.parameters.empty() ? "" : "p, ") + "x";
    const std::string rest = f.arguments.substr(std::string("const Scalar* q").size());
    static const std::regex arg_name("\\*\\s*([A-Za-z_][A-Za-z0-9_]*)");
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), arg_name);
         it != std::sregex_iterator(); ++it)
      call += ", " + (*it)[1].str();
    return call + ");";
  };
  if (variant == Variant::Wrapper && f.full_state) {
    all = {"State<Scalar> x;", "make_state(q, x);", state_call()};
  } else if (variant == Variant::Wrapper) {
    // Only the sin/cos this function reads, then the State overload's statements (or a call to
    // it). The entries the State overload does not read are left unset.
    all.push_back("State<Scalar> x;");
    for (int j = 0; j < g.dof; ++j)
      if (!g.revolute[j]) all.push_back(fmt::format("x.q[{0}] = q[{0}];", j));
    std::vector<TrigItem> both;
    std::set<int> wrapper_joints = joints;
    wrapper_joints.insert(f.formula_joints.begin(), f.formula_joints.end());
    for (int j : wrapper_joints) {
      // A joint whose cos or sin alone is read goes through detail::sin_cos too: the kernel
      // costs less than one libm call, and the values are then those of make_state (and of a
      // SIMD scalar's sin_cos, bit for bit; symdyn/runtime/simd.hpp).
      both.push_back({angle(j), fmt::format("x.s[{}]", j), fmt::format("x.c[{}]", j)});
    }
    const auto batch = sin_cos_batch(both);
    all.insert(all.end(), batch.begin(), batch.end());
    const auto formulas = sum_formulas(g, f.formula_sums);
    all.insert(all.end(), formulas.begin(), formulas.end());
    if (f.ops.mul + f.ops.add + f.ops.div <= kInlineBody) {
      // The State overload's statements follow here instead of a call to it: the sines and
      // cosines stay in registers, whether or not the compiler would have inlined the call (in
      // a translation unit with several headers GCC stops inlining).
      const auto from_state = state_body(g, f, base_names);
      all.insert(all.end(), from_state.begin(), from_state.end());
    } else {
      all.push_back(state_call());
    }
    // A function that reads no joint variable (M of an arm whose only moving mass is on joint
    // 1, tests/data/good/massless_link.yaml) needs no State: it would be an unused variable.
    if (!mentions(std::vector<std::string>(all.begin() + 1, all.end()), {"x.", "x,", "x)"}))
      all.erase(all.begin());
  } else {
    all = body_lines(g, f, pr, variant);
  }
  // Arguments the body does not read are marked, so that -Wextra stays quiet.
  const std::string args = variant == Variant::FromState
                               ? "const State<Scalar>& x" + f.arguments.substr(std::string("const Scalar* q").size())
                               : f.arguments;
  for (const char* arg : {"q", "qd", "qdd", "tau"}) {
    const std::string a(arg), decl = "Scalar* " + a;
    bool declared = false;
    for (size_t at = args.find(decl); at != std::string::npos && !declared; at = args.find(decl, at + 1))
      declared = at + decl.size() == args.size() || !word_char(args[at + decl.size()]);
    if (declared && !mentions(all, {a + "[", a + ",", a + ")"}))
      lines.push_back(std::string("(void)") + arg + ";");
  }
  if (variant == Variant::FromState && !mentions(all, {"x.", "x,"}))
    lines.push_back("(void)x;");
  if (!g.parameters.empty() && !mentions(all, {"p.", "(p,"}))
    lines.push_back("(void)p;");
  // cos and sin also in the State overload: a function of the parameters (cos(p.alpha1)) is
  // computed in the function's body (optimize: "functions of the parameters").
  for (const char* fn : {"cos", "sin", "tan", "asin", "acos", "atan", "atan2", "sqrt", "exp",
                         "log", "pow", "abs"})
    if (mentions(all, {std::string(fn) + "("})) lines.push_back(std::string("using std::") + fn + ";");
  for (const auto& l : all)
    for (auto& w : wrap(l, 2)) lines.push_back(w);
  return lines;
}

// A comment's text wrapped at the column limit; the template puts the first "// " in front.
std::string wrap_comment(const std::string& text) {
  std::string out, line;
  std::istringstream paragraphs(text);
  std::string paragraph;
  bool first = true;
  while (std::getline(paragraphs, paragraph)) {
    if (paragraph.rfind("// ", 0) == 0) paragraph = paragraph.substr(3);
    std::istringstream words(paragraph);
    std::string word;
    line.clear();
    while (words >> word) {
      if (!line.empty() && 3 + line.size() + 1 + word.size() > kColumns) {
        out += (first ? "" : "\n// ") + line;
        first = false;
        line.clear();
      }
      line += (line.empty() ? "" : " ") + word;
    }
    if (!line.empty()) {
      out += (first ? "" : "\n// ") + line;
      first = false;
    }
  }
  return out;
}

// "template <class Scalar>\nvoid f(args);" wrapped at the column limit.
std::string signature(const std::string& name, const std::string& args) {
  // Two columns are kept for the " {" or ";" that follows.
  const size_t limit = kColumns - 2;
  const std::string one = "void " + name + "(" + args + ")";
  if (one.size() <= limit) return one;
  std::string out = "void " + name + "(";
  std::string line;
  size_t start = 0;
  std::vector<std::string> parts;
  while (start < args.size()) {
    size_t comma = args.find(", ", start);
    if (comma == std::string::npos) comma = args.size();
    parts.push_back(args.substr(start, comma - start));
    start = comma + 2;
  }
  line = "    ";
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string piece = parts[i] + (i + 1 < parts.size() ? "," : ")");
    if (line.size() > 4 && line.size() + 1 + piece.size() > limit) {
      out += "\n" + line;
      line = "    ";
    }
    line += (line.size() > 4 ? " " : "") + piece;
  }
  return out + "\n" + line;
}

// generate --regressor: num_base_parameters, base_parameter_names and the standard parameters
// names (identify.hpp); empty otherwise, so that the line it stands on stays blank.
std::string identification_block(const GeneratedModel& g) {
  if (g.base_parameter_names.empty()) return "";
  auto names = [](const std::string& decl, const std::vector<std::string>& v) {
    std::string out = decl + " = {";
    std::string line;
    for (size_t k = 0; k < v.size(); ++k) {
      const std::string item = "\"" + v[k] + "\"" + (k + 1 < v.size() ? "," : "};");
      if (line.size() + 1 + item.size() > kColumns - 4) {
        out += "\n   " + line;
        line.clear();
      }
      line += " " + item;
    }
    return out + "\n   " + line + "\n";
  };
  std::string out = "\n// Identification: tau = Y(q, qd, qdd) beta (see regressor), with beta the base parameters,\n"
                    "// Khalil and Bennis' regrouping of the standard parameters (base_parameters_from_standard).\n";
  out += fmt::format("inline constexpr int num_base_parameters = {};\n", g.base_parameter_names.size());
  out += fmt::format("inline constexpr int num_standard_parameters = {};\n",
                     g.standard_parameter_names.size());
  out += names("inline constexpr const char* base_parameter_names[num_base_parameters]",
               g.base_parameter_names);
  out += "// Per link, in Khalil's order: XX XY XZ YY YZ ZZ (inertia about the link frame origin), MX MY MZ\n"
         "// (first moment), M (mass), then Ia (armature), Fv (viscous), Fcp, Fcn (Coulomb for qd > 0,\n"
         "// qd < 0) where the model has them.\n";
  out += names("inline constexpr const char* standard_parameter_names[num_standard_parameters]",
               g.standard_parameter_names);
  return out;
}

// The lines of a function body, each indented by two spaces and ended by a newline.
std::string indented_lines(const std::vector<std::string>& lines) {
  size_t size = 0;
  for (const auto& l : lines) size += l.size() + 3;
  std::string out;
  out.reserve(size);
  for (const auto& l : lines) {
    out += "  ";
    out += l;
    out += '\n';
  }
  return out;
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
  std::string block;
  if (!g.parameters.empty()) {
    block = "// The model's symbolic parameters (SI units).\ntemplate <class Scalar>\nstruct Parameters {\n";
    for (const auto& p : g.parameters) block += "  Scalar " + p + ";\n";
    block += "};\n\n";
  }
  d.set("parameters_block", block);
  d.set("identification_block", identification_block(g));
  mu::data funcs{mu::data::type::list}, decls{mu::data::type::list}, counts{mu::data::type::list};
  const std::string params_arg = g.parameters.empty() ? "" : "const Parameters<Scalar>& p, ";
  auto add_function = [&](const GeneratedFunction& f, const std::string& args, Variant v,
                          const std::string& doc) {
    mu::data item;
    item.set("signature", signature(f.name, params_arg + args));
    item.set("doc", wrap_comment(doc));
    // The body as one string (a list of one-line items costs more to copy than to print).
    item.set("lines", indented_lines(function_lines(g, f, base_names, v)));
    funcs.push_back(std::move(item));
    mu::data decl;
    decl.set("signature", signature(f.name, params_arg + args));
    decls.push_back(decl);
  };
  for (const auto& f : g.functions) {
    mu::data count;
    count.set("padded_name", f.name + ":" + std::string(width - f.name.size() + 1, ' '));
    count.set("mul", std::to_string(f.ops.mul + f.sum_ops.mul));
    count.set("add", std::to_string(f.ops.add + f.sum_ops.add));
    count.set("div", std::to_string(f.ops.div));
    count.set("trig", std::to_string(f.ops.trig));
    count.set("sqrt", std::to_string(f.ops.sqrt));
    counts.push_back(count);
    const std::string ops =
        fmt::format("{} mul, {} add, {} div, {} sin/cos, {} sqrt.", f.ops.mul + f.sum_ops.mul,
                    f.ops.add + f.sum_ops.add, f.ops.div, f.ops.trig, f.ops.sqrt);
    if (takes_q(f)) {
      const std::string state_args =
          "const State<Scalar>& x" + f.arguments.substr(std::string("const Scalar* q").size());
      add_function(f, state_args, Variant::FromState,
                   f.doc + "\n// From a precomputed State (see make_state): " +
                       fmt::format("{} mul, {} add, {} div, {} sqrt.", f.ops.mul, f.ops.add,
                                   f.ops.div, f.ops.sqrt));
      add_function(f, f.arguments, Variant::Wrapper, f.doc + "\n// " + ops);
    } else {
      add_function(f, f.arguments, Variant::FromQ, f.doc + "\n// " + ops);
    }
  }
  d.set("counts", counts);
  bool lanes = false;
  for (const auto& f : g.functions) lanes = lanes || !f.lanes.empty();
  d.set("has_lanes", lanes ? mu::data::type::bool_true : mu::data::type::bool_false);
  d.set("has_verification",
        g.verification.empty() ? mu::data::type::bool_false : mu::data::type::bool_true);
  d.set("verification", wrap_comment(g.verification));
  std::vector<std::string> state_lines;
  auto push_state = [&](const std::string& l) { state_lines.push_back(l); };
  std::vector<int> revolute;
  for (int j = 0; j < g.dof; ++j) {
    push_state(fmt::format("x.q[{0}] = q[{0}];", j));
    if (g.revolute[j]) {
      revolute.push_back(j);
    } else {
      push_state(fmt::format("x.c[{0}] = Scalar(1);", j));
      push_state(fmt::format("x.s[{0}] = Scalar(0);", j));
    }
  }
  std::vector<TrigItem> items;
  for (int j : revolute)
    items.push_back({joint_angle(g, j), fmt::format("x.s[{}]", j), fmt::format("x.c[{}]", j)});
  // The angle sums some function reads (a function keeps its plain form where that is cheaper),
  // with the shorter sums of their runs that the addition formulas go through.
  std::set<int> formula_sums;
  for (const auto& f : g.functions) formula_sums.insert(f.formula_sums.begin(), f.formula_sums.end());
  mu::data which{mu::data::type::list};
  for (int i : formula_sums) {
    mu::data entry;
    entry.set("entry", fmt::format("c_sum[{0}], s_sum[{0}]: c{1}, s{1} of {2}", i, g.sums.label[i],
                                   sum_angle(g, i)));
    which.push_back(entry);
  }
  for (const auto& l : sin_cos_batch(items)) push_state(l);
  for (const auto& l : sum_formulas(g, {formula_sums.begin(), formula_sums.end()})) push_state(l);
  d.set("has_sums", formula_sums.empty() ? mu::data::type::bool_false : mu::data::type::bool_true);
  d.set("sum_entries", which);
  d.set("state_lines", indented_lines(state_lines));
  d.set("declarations", decls);
  d.set("functions", funcs);
  std::string out = tmpl.render(d);
  if (!tmpl.is_valid()) throw std::logic_error("template: " + tmpl.error_message());
  return out;
}

namespace {
// The width of the name column of the --stats tables: 22, or the longest function name
// (forward_dynamics_derivatives has 28 characters).
size_t name_width(const GeneratedModel& g) {
  size_t w = 22;
  for (const auto& f : g.functions) w = std::max(w, f.name.size());
  return w;
}
}  // namespace

std::string stats_table(const GeneratedModel& g) {
  const size_t w = name_width(g);
  std::string out = fmt::format("{:<{}} {:>6} {:>6} {:>6} {:>8} {:>5}\n", "function", w, "mul",
                                "add", "div", "sin/cos", "sqrt");
  for (const auto& f : g.functions)
    out += fmt::format("{:<{}} {:>6} {:>6} {:>6} {:>8} {:>5}\n", f.name, w,
                       f.ops.mul + f.sum_ops.mul, f.ops.add + f.sum_ops.add, f.ops.div,
                       f.ops.trig, f.ops.sqrt);
  return out;
}

std::string timing_table(const GeneratedModel& g, const OptimizeStats& stats) {
  const size_t w = name_width(g);
  std::string out = fmt::format("\n{:<{}} {:>9}\n", "function", w, "seconds");
  for (const auto& f : g.functions) out += fmt::format("{:<{}} {:>9.3f}\n", f.name, w, f.seconds);
  out += fmt::format("\noptimizer passes ({} optimizer runs)\n{:<{}} {:>6} {:>9} {:>8}\n",
                     stats.variants, "pass", w, "runs", "seconds", "saved");
  double total = 0;
  long start = 0, saved = 0;
  for (const auto& p : stats.passes) {
    // normalize makes the program the others work on: what it "saves" is minus its size.
    const bool first = p.name == "normalize";
    if (first) start = -p.saved;
    else saved += p.saved;
    out += fmt::format("{:<{}} {:>6} {:>9.3f} {:>8}\n", p.name, w, p.runs, p.seconds,
                       first ? std::string("") : std::to_string(p.saved));
    total += p.seconds;
  }
  out += fmt::format("{:<{}} {:>6} {:>9.3f} {:>8}\n", "total", w, "", total, saved);
  out += fmt::format("operations, summed over the optimizer runs: {} after normalize, {} at the end\n",
                     start, start - saved);
  return out;
}

namespace {

// The temporary files of write_file_atomically: ".NAME.tmp-PID-XXXXXX" next to NAME.
std::string temporary_prefix(const std::string& file) { return "." + file + ".tmp-"; }

// Removes the temporary files that a killed run left next to `file` in `dir`: those whose
// process no longer exists.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::string& file) {
  namespace fs = std::filesystem;
  const std::string prefix = temporary_prefix(file);
  std::error_code ec;
  std::vector<fs::path> stale;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // PID-XXXXXX
    const size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || dash > 9 || rest.size() != dash + 7 ||
        rest.find_first_not_of("0123456789") != dash)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    if (::kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(it->path());
  }
  for (const auto& p : stale) fs::remove(p, ec);
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string file = target.filename().string();
  remove_stale_temporaries(dir, file);
  std::string tmpl =
      (dir / (temporary_prefix(file) + std::to_string(::getpid()) + "-XXXXXX")).string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  // SIGINT, SIGTERM and SIGHUP wait until the temporary file is renamed or removed, so that they
  // leave either the old file or the new one and no temporary (SIGKILL cannot wait: the next run
  // removes what it leaves).
  sigset_t block, previous;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGHUP);
  sigprocmask(SIG_BLOCK, &block, &previous);
  const int fd = mkstemp(name.data());
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    sigprocmask(SIG_SETMASK, &previous, nullptr);
    throw std::runtime_error("cannot create a temporary file in '" + dir.string() + "': " + why);
  }
  const std::string tmp(name.data());
  size_t done = 0;
  int error = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error = w < 0 ? errno : ENOSPC;
      break;
    }
    done += static_cast<size_t>(w);
  }
  if (::fsync(fd) != 0 && !error) error = errno;
  if (::close(fd) != 0 && !error) error = errno;
  if (!error && ::chmod(tmp.c_str(), 0644) != 0) error = errno;
  if (!error && std::rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error) std::remove(tmp.c_str());
  sigprocmask(SIG_SETMASK, &previous, nullptr);
  if (error) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(error));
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
