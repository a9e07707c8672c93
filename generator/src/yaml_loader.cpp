// Loader for model format v1 (YAML DH table). See ARCHITECTURE.md "Model format v1 (YAML)".
//
// The loader stops at the first problem and throws InputError at the offending node. Scalars keep
// their exact source text (node.Scalar(), never as<double>) so that 0.4318 stays exact; every
// scalar is parsed once here with the model's SymbolTable so that later stages only ever see
// expressions that parse.
//
// DH angles (alpha and theta, in both conventions):
//  * Units. Angles are in radians unless the model says `angles: degrees` (top level; the other
//    value is `radians`, the default), which reads every alpha and theta in degrees. A single
//    value may also carry the suffix `deg` (`alpha: -90deg`, `theta: 45 deg`), whatever
//    `angles:` says. Degrees are converted exactly: the Model holds the text of value*pi/180
//    (`-90` -> `-pi/2`, `45` -> `pi/4`, `th0 deg` -> `(th0)*pi/180`, so a symbolic parameter in
//    a degree field is in degrees). Parameters themselves are never converted. Errors: `deg` on
//    any other field (or in a parameter's value), an `angles:` value other than radians/degrees,
//    and an angle in degrees that contains pi (radians written by mistake).
//  * Snapping. A numeric angle (a decimal or an expression without symbolic parameters) that
//    does not contain pi and lies within the snapping tolerance (1e-12 rad by default;
//    `--snap-angles TOL`, LoadOptions::snap_angles) of k*pi/2 is replaced by the
//    exact k*pi/2 (`1.5707963267948966` -> `pi/2`, `6.123e-17` -> `0`, `89.99999999999999deg`
//    -> `pi/2`), with a note in Model::notes. One within kNearMissTolerance (1e-3 rad) but not
//    within the tolerance is kept as written, with a note suggesting the exact form (or
//    --snap-angles). Values that are
//    already exact (`0`, `pi/2`, `pi/3`, `pi/2 + 0.1`) and symbolic ones are left alone.

#include "symdyn/yaml_loader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "symdyn/diagnostics.hpp"
#include "symdyn/error.hpp"
#include "symdyn/load.hpp"
#include "symdyn/sha256.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn {
namespace {

// ---------------------------------------------------------------------------------------------
// Small helpers

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  const auto first = static_cast<unsigned char>(s[0]);
  if (!(std::isalpha(first) || s[0] == '_')) return false;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (!(std::isalnum(c) || ch == '_')) return false;
  }
  return true;
}

bool is_cpp_keyword(const std::string& s) {
  static const std::set<std::string> words = {
      "alignas",   "alignof",      "and",         "and_eq",     "asm",          "auto",
      "bitand",    "bitor",        "bool",        "break",      "case",         "catch",
      "char",      "char8_t",      "char16_t",    "char32_t",   "class",        "compl",
      "concept",   "const",        "consteval",   "constexpr",  "constinit",    "const_cast",
      "continue",  "co_await",     "co_return",   "co_yield",   "decltype",     "default",
      "delete",    "do",           "double",      "dynamic_cast", "else",       "enum",
      "explicit",  "export",       "extern",      "false",      "float",        "for",
      "friend",    "goto",         "if",          "inline",     "int",          "long",
      "mutable",   "namespace",    "new",         "noexcept",   "not",          "not_eq",
      "nullptr",   "operator",     "or",          "or_eq",      "private",      "protected",
      "public",    "register",     "reinterpret_cast", "requires", "return",    "short",
      "signed",    "sizeof",       "static",      "static_assert", "static_cast", "struct",
      "switch",    "template",     "this",        "thread_local", "throw",      "true",
      "try",       "typedef",      "typeid",      "typename",   "union",        "unsigned",
      "using",     "virtual",      "void",        "volatile",   "wchar_t",      "while",
      "xor",       "xor_eq"};
  return words.count(s) > 0;
}

// Names reserved to the implementation: a double underscore anywhere, or _ and a capital.
bool is_implementation_reserved(const std::string& s) {
  if (s.find("__") != std::string::npos) return true;
  return s.size() >= 2 && s[0] == '_' && std::isupper(static_cast<unsigned char>(s[1]));
}

// The closest of `candidates` to `word` if it is at most 2 edits away (first one on ties).
std::optional<std::string> closest(const std::string& word,
                                   const std::vector<std::string>& candidates) {
  return closest_name(word, candidates, 2);
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (size_t i = 0; i < words.size(); ++i) out += (i ? ", " : "") + words[i];
  return out;
}

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar:
      return "the scalar '" + n.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "an empty value";
  }
}

// Numeric value of `e` if it evaluates to a real number.
std::optional<double> numeric_value(const GiNaC::ex& e) {
  try {
    const GiNaC::ex v = e.evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(v);
    if (!n.is_real()) return std::nullopt;
    return n.to_double();
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// True when `e` is decidably negative: a negative number, or negative by GiNaC's sign rules
// (symbolic parameters are positive symbols).
bool decidably_negative(const GiNaC::ex& e) {
  if (auto v = numeric_value(e)) return *v < 0;
  return e.info(GiNaC::info_flags::negative);
}

// parse_expression reports an undeclared name; add the loader's advice and a spelling
// suggestion. Returns if `err` is another kind of error.
void rethrow_undeclared(const InputError& err, const Expr& e, const std::string& field,
                        const std::vector<std::string>& declared, const std::string& fix) {
  static const std::regex not_found("'([A-Za-z_][A-Za-z0-9_]*)' is not a declared parameter");
  const std::string what = err.what();
  std::smatch m;
  if (!std::regex_search(what, m, not_found)) return;
  const std::string name = m[1].str();
  std::string msg = "field '" + field + "' = '" + e.text + "': '" + name +
                    "' is not a declared parameter; " + fix + " (e.g. '" + name +
                    ": symbolic') or fix the spelling";
  if (auto guess = closest(name, declared)) msg += "; did you mean '" + *guess + "'?";
  throw InputError(err.loc(), msg);
}


std::string fmt_double(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// DH angles: units and snapping (see the comment at the top)

constexpr double kNearMissTolerance = 1e-3;  // rad: kept, with a note suggesting the exact form

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

// Two significant digits, for distances in messages ("3.7e-06", "0.0002").
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

std::string ex_text(const GiNaC::ex& e) {
  std::ostringstream os;
  os << e;
  return os.str();
}

// The text of r*pi for a rational r: "0", "pi", "-pi/2", "3*pi/4".
std::string pi_text(const GiNaC::numeric& r) {
  if (r.is_zero()) return "0";
  const GiNaC::numeric p = r.numer(), q = r.denom();
  std::string out = p == 1 ? "pi" : p == -1 ? "-pi" : ex_text(p) + "*pi";
  if (q != 1) out += "/" + ex_text(q);
  return out;
}

// The body of a value with the degree suffix ("-90deg", "90 deg", "(th0 + 5) deg" -> "-90",
// "90", "(th0 + 5)"), or nullopt. "l1deg" and "deg" are names, not suffixed values.
std::optional<std::string> strip_deg(const std::string& text) {
  const std::string t = trim(text);
  if (t.size() <= 3 || t.compare(t.size() - 3, 3, "deg") != 0) return std::nullopt;
  const std::string body = t.substr(0, t.size() - 3);
  // The word that "deg" ends: a number ("90deg", "1.5e1deg") or nothing ("90 deg"), not a name.
  size_t start = body.size();
  while (start > 0) {
    const char ch = body[start - 1];
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.')) break;
    --start;
  }
  if (start < body.size() && !(std::isdigit(static_cast<unsigned char>(body[start])) ||
                               body[start] == '.'))
    return std::nullopt;
  if (trim(body).empty()) return std::nullopt;
  return trim(body);
}

// True when `text` names a parameter or function ("al", "2*al", "sqrt(2)"), not only digits.
bool mentions_names(const std::string& text) {
  static const std::regex name("(^|[^0-9.A-Za-z_])[A-Za-z_]");
  return std::regex_search(text, name);
}

// The multiple k*pi/2 nearest to the numeric angle `rad` (radians) and its distance from it.
struct NearestRightAngle {
  long k = 0;
  double distance = 0;  // rad
  bool exact = false;   // rad == k*pi/2 exactly
};
NearestRightAngle nearest_right_angle(const GiNaC::ex& rad, double approx) {
  NearestRightAngle n;
  if (!(std::abs(approx) < 1e9)) {  // not an angle anyone means; nothing to suggest
    n.distance = HUGE_VAL;
    return n;
  }
  n.k = std::lround(approx / (M_PI / 2));
  const GiNaC::ex diff = (rad - GiNaC::numeric(n.k, 2) * GiNaC::Pi).expand();
  n.exact = diff.is_zero();
  n.distance = n.exact ? 0.0 : std::abs(numeric_value(diff).value_or(0.0));
  return n;
}

// ---------------------------------------------------------------------------------------------
// The loader

struct Entry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
};

class Loader {
 public:
  Loader(std::string path, double snap_angles) : path_(std::move(path)), snap_angles_(snap_angles) {}

  Model load(const std::string& text);

 private:
  // A mapping whose keys have been checked: plain scalars, no duplicates, all known.
  class MapView {
   public:
    MapView(const Loader& L, const YAML::Node& map, std::string where,
            const std::vector<std::string>& known)
        : loader_(L), map_(map), where_(std::move(where)) {
      for (const auto& kv : map) {
        const YAML::Node k = kv.first;
        if (!k.IsScalar())
          throw InputError(L.at(k), "field names must be plain words; found " + kind_of(k) +
                                        " as a key " + where_);
        const std::string name = k.Scalar();
        for (const Entry& e : entries_) {
          if (e.key == name)
            throw InputError(L.at(k), "field '" + name + "' is given twice " + where_ +
                                          " (first on line " +
                                          std::to_string(L.at(e.key_node).line) +
                                          "); remove one of them");
        }
        if (!known.empty() && std::find(known.begin(), known.end(), name) == known.end()) {
          std::string msg = "unknown field '" + name + "' " + where_;
          if (auto guess = closest(name, known))
            msg += "; did you mean '" + *guess + "'?";
          else
            msg += "; valid fields are: " + join(known);
          throw InputError(L.at(k), msg);
        }
        entries_.push_back({name, k, kv.second});
      }
    }

    const Entry* get(const std::string& key) const {
      for (const Entry& e : entries_)
        if (e.key == key) return &e;
      return nullptr;
    }

    const Entry& require(const std::string& key, const std::string& example) const {
      if (const Entry* e = get(key)) return *e;
      throw InputError(loader_.at(map_), "missing required field '" + key + "' " + where_ +
                                             "; add e.g. '" + example + "'");
    }

    const std::vector<Entry>& entries() const { return entries_; }

   private:
    const Loader& loader_;
    YAML::Node map_;
    std::string where_;
    std::vector<Entry> entries_;
  };

  SourceLoc at(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null() || m.line < 0) return SourceLoc{path_, 0, 0};
    return SourceLoc{path_, m.line + 1, m.column + 1};
  }
  // Location of an entry's value; a null value (`mass:`) has no useful mark, so use the key.
  SourceLoc value_at(const Entry& e) const {
    if (!e.value.IsDefined() || e.value.IsNull()) return at(e.key_node);
    return at(e.value);
  }

  // `label` names the field in messages ("'mass' of link 'link1'"); `field` is the path given to
  // the expression parser ("links.link1.mass").
  // The text of a scalar field, not parsed yet.
  Expr raw_scalar(const YAML::Node& value, const SourceLoc& loc, const std::string& label) const {
    if (!value.IsDefined() || value.IsNull())
      throw InputError(loc, label + " is empty; write a number or an expression");
    if (!value.IsScalar())
      throw InputError(loc, label + " must be a number or an expression, not " + kind_of(value));
    return Expr(value.Scalar(), loc);
  }
  Expr scalar(const YAML::Node& value, const SourceLoc& loc, const std::string& label,
              const std::string& field) const {
    Expr e = raw_scalar(value, loc, label);
    reject_deg(e, label);
    parse(e, field);
    return e;
  }
  Expr scalar(const Entry& e, const std::string& label, const std::string& field) const {
    return scalar(e.value, value_at(e), label, field);
  }

  template <size_t N>
  std::array<Expr, N> vec(const Entry& e, const std::string& label, const std::string& field,
                          const std::string& example) const {
    const std::string shape =
        label + " must be a sequence of " + std::to_string(N) + " scalars like " + example;
    if (!e.value.IsSequence())
      throw InputError(value_at(e), shape + ", not " + kind_of(e.value));
    if (e.value.size() != N)
      throw InputError(value_at(e), shape + ", not " + std::to_string(e.value.size()) +
                                        (e.value.size() == 1 ? " entry" : " entries"));
    std::array<Expr, N> out;
    for (size_t i = 0; i < N; ++i) {
      const YAML::Node item = e.value[i];
      const SourceLoc loc = item.IsNull() ? value_at(e) : at(item);
      const std::string idx = "[" + std::to_string(i) + "]";
      out[i] = scalar(item, loc, label + " entry " + std::to_string(i), field + idx);
    }
    return out;
  }

  // Parses with the model's symbol table.
  GiNaC::ex parse(const Expr& e, const std::string& field) const {
    try {
      return symbols_->parse(e, field);
    } catch (const InputError& err) {
      std::vector<std::string> declared;
      for (const auto& kv : symbols_->table()) declared.push_back(kv.first);
      rethrow_undeclared(err, e, field, declared, "add it under 'parameters:'");
      throw;
    }
  }

  // `deg` is for DH angles only.
  void reject_deg(const Expr& e, const std::string& label) const {
    if (auto body = strip_deg(e.text))
      throw InputError(e.loc, label + " = '" + trim(e.text) +
                                  "': the suffix 'deg' is only for the DH angles alpha and "
                                  "theta; write the value without 'deg' (e.g. '" +
                                  *body + "')");
  }
  // alpha or theta of a link: units and snapping (see the top of the file).
  Expr angle(const MapView& m, const std::string& key, const Expr& fallback,
             const std::string& label, const std::string& field,
             std::vector<std::string>& notes) const;

  void read_angles(const MapView& top);
  void read_parameters(const MapView& top, Model& model);
  Link read_link(const YAML::Node& node, size_t index, const std::vector<Link>& previous,
                 const SourceLoc& links_loc, std::vector<std::string>& notes) const;
  void check_inertia(const Inertia& I, bool skip_triangle, const SourceLoc& loc,
                     const std::string& link_label, const std::string& field) const;

  std::string path_;
  double snap_angles_;  // rad (LoadOptions::snap_angles)
  std::optional<SymbolTable> symbols_;
  bool degrees_ = false;  // `angles: degrees`
  int angles_line_ = 0;   // where `angles:` is, for messages
};

Model Loader::load(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& err) {
    SourceLoc loc{path_, 0, 0};
    if (!err.mark.is_null() && err.mark.line >= 0) {
      loc.line = err.mark.line + 1;
      loc.col = err.mark.column + 1;
    }
    throw InputError(loc, "YAML syntax error: " + err.msg +
                              "; check the indentation, colons and brackets near here");
  }

  if (!root.IsDefined() || root.IsNull())
    throw InputError(SourceLoc{path_, 0, 0},
                     "the model file is empty; it needs at least 'name', 'gravity' and 'links' "
                     "(see the model format v1)");
  if (!root.IsMap())
    throw InputError(at(root), "the top level of a model file must be a mapping with the fields "
                               "name, convention, angles, gravity, parameters, links; found " +
                                   kind_of(root));

  const MapView top(*this, root, "at the top level",
                    {"name", "convention", "angles", "gravity", "parameters", "links"});
  Model model;
  model.source_file = path_;
  model.source_sha256 = sha256_hex(text);

  // name
  {
    const Entry& e = top.require("name", "name: my_robot");
    if (!e.value.IsScalar())
      throw InputError(value_at(e), "'name' must be a C++ identifier such as 'my_robot', not " +
                                        kind_of(e.value));
    const std::string name = e.value.Scalar();
    if (!is_identifier(name))
      throw InputError(value_at(e), "'name' = '" + name +
                                        "' is not a C++ identifier; use letters, digits and '_', "
                                        "not starting with a digit (e.g. 'my_robot')");
    if (is_cpp_keyword(name) || is_implementation_reserved(name))
      throw InputError(value_at(e), "'name' = '" + name +
                                        "' is a reserved word in C++; choose another name (e.g. '" +
                                        name + "_robot')");
    model.name = name;
  }

  // convention
  if (const Entry* e = top.get("convention")) {
    const std::string valid = "use 'modified' (Craig, the default) or 'standard'";
    if (!e->value.IsScalar())
      throw InputError(value_at(*e), "'convention' must be a word, not " + kind_of(e->value) +
                                         "; " + valid);
    const std::string c = e->value.Scalar();
    if (c == "modified")
      model.convention = Convention::Modified;
    else if (c == "standard")
      model.convention = Convention::Standard;
    else
      throw InputError(value_at(*e), "unknown DH convention '" + c + "'; " + valid);
  }

  read_angles(top);

  // parameters (before any expression is parsed)
  read_parameters(top, model);

  // gravity
  {
    const Entry& e = top.require("gravity", "gravity: [0, 0, -9.81]");
    model.gravity = vec<3>(e, "'gravity'", "gravity", "[0, 0, -9.81]");
  }

  // links
  {
    const Entry& e = top.require("links", "links: [{name: link1, joint: revolute, mass: 1}]");
    if (!e.value.IsSequence())
      throw InputError(value_at(e), "'links' must be a sequence of links ('- name: link1 ...'), "
                                    "not " + kind_of(e.value));
    if (e.value.size() == 0)
      throw InputError(value_at(e), "'links' is empty; a model needs at least one link "
                                    "('- name: link1', 'joint: revolute', 'mass: ...')");
    for (size_t i = 0; i < e.value.size(); ++i)
      model.links.push_back(read_link(e.value[i], i, model.links, value_at(e), model.notes));
  }
  // The notes ("line N: ...") in file order: alpha is read before theta, wherever each is.
  std::stable_sort(model.notes.begin(), model.notes.end(),
                   [](const std::string& x, const std::string& y) {
                     return std::atoi(x.c_str() + 5) < std::atoi(y.c_str() + 5);
                   });
  return model;
}

void Loader::read_angles(const MapView& top) {
  const Entry* e = top.get("angles");
  if (!e) return;
  const std::vector<std::string> valid = {"radians", "degrees"};
  const std::string use = "use 'radians' (the default) or 'degrees'";
  if (!e->value.IsScalar())
    throw InputError(value_at(*e), "'angles' must be the word 'radians' or 'degrees', not " +
                                       kind_of(e->value) + "; " + use);
  const std::string unit = e->value.Scalar();
  if (unit == "degrees")
    degrees_ = true;
  else if (unit != "radians") {
    std::string msg = "unknown angle unit '" + unit + "' for 'angles'; " + use;
    if (auto guess = closest(unit, valid)) msg += " (did you mean '" + *guess + "'?)";
    throw InputError(value_at(*e), msg);
  }
  angles_line_ = at(e->key_node).line;
}

Expr Loader::angle(const MapView& m, const std::string& key, const Expr& fallback,
                   const std::string& label, const std::string& field,
                   std::vector<std::string>& notes) const {
  const Entry* entry = m.get(key);
  if (!entry) return fallback;
  const Expr written = raw_scalar(entry->value, value_at(*entry), "'" + key + "' of " + label);
  const SourceLoc& loc = written.loc;
  const std::string text = trim(written.text);
  const std::optional<std::string> body = strip_deg(text);
  const bool degrees = body.has_value() || degrees_;
  const Expr value_text(body ? *body : written.text, loc);
  const GiNaC::ex v = parse(value_text, field);

  // "line 12: alpha of link 'link2' = 1.5707963267948966"; a parameter's value is shown too.
  std::string shown = "line " + std::to_string(loc.line) + ": " + key + " of " + label + " = " +
                      text;
  if (degrees && !body) shown += " (in degrees)";
  const std::optional<double> num = numeric_value(v);
  if (num && mentions_names(value_text.text) && !v.has(GiNaC::Pi))
    shown += " (= " + number_text(*num) + (degrees ? " degrees)" : ")");

  GiNaC::ex rad = v;  // the value in radians
  Expr exact = written;
  if (degrees) {
    if (v.has(GiNaC::Pi)) {
      std::string in_deg;
      const GiNaC::ex ratio = (v / GiNaC::Pi).normal();
      if (GiNaC::is_a<GiNaC::numeric>(ratio) && GiNaC::ex_to<GiNaC::numeric>(ratio).is_rational())
        in_deg = ex_text(ratio * 180);
      const std::string what = "'" + key + "' of " + label + " = '" + text + "' contains pi";
      if (body)
        throw InputError(loc, what + " but is marked 'deg'; write the angle in degrees without "
                                     "pi" + (in_deg.empty() ? "" : " ('" + in_deg + "deg')") +
                                  ", or drop 'deg' to give it in radians");
      throw InputError(loc, what + ", but 'angles: degrees' (line " +
                                std::to_string(angles_line_) +
                                ") reads DH angles in degrees, so this looks like radians by "
                                "mistake; write it in degrees without pi" +
                                (in_deg.empty() ? "" : " ('" + in_deg + "')") +
                                ", or set 'angles: radians'");
    }
    rad = v * GiNaC::Pi / 180;
    if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_rational())
      exact = Expr(pi_text(GiNaC::ex_to<GiNaC::numeric>(v) / 180), loc);
    else
      exact = Expr("(" + value_text.text + ")*pi/180", loc);
    if (!num) {
      notes.push_back(shown + " is converted to " + exact.text +
                      " radians; the parameters in it are in degrees");
      return exact;
    }
  } else if (!num || v.has(GiNaC::Pi) || v.is_zero()) {
    return written;  // symbolic, or written with pi, or exactly 0: as given
  }
  if (!degrees && std::abs(*num) >= 15 && std::fmod(std::abs(*num), 15.0) == 0)
    // 90, -90, 180, 45 ... in radians: a table typed in degrees without 'angles: degrees'.
    // Allowed (it is a number of radians), but said.
    notes.push_back(shown + " is read in radians (" + number_text(*num) +
                    " rad); if the table is in degrees, add 'angles: degrees' to the model (or "
                    "write " +
                    text + (mentions_names(text) ? " deg)" : "deg)"));

  const NearestRightAngle n = nearest_right_angle(rad, degrees ? *num * M_PI / 180 : *num);
  if (n.exact) return exact;
  const std::string target_rad = pi_text(GiNaC::numeric(n.k, 2));
  const std::string target_deg = std::to_string(90 * n.k);
  const std::string target =
      degrees ? target_deg + " degrees (" + target_rad + ")" : target_rad;
  if (n.distance <= snap_angles_) {
    notes.push_back(shown + " snapped to " + target);
    return Expr(target_rad, loc);
  }
  if (n.distance <= kNearMissTolerance) {
    const std::string distance =
        degrees ? short_number(n.distance * 180 / M_PI) + " degrees" : short_number(n.distance);
    const std::string suggestion = degrees ? target_deg + (body ? "deg" : "") : target_rad;
    notes.push_back(shown + " is " + distance + " from " + target + "; write " + suggestion +
                    " if that is what you mean (or pass --snap-angles " + snap_angles_hint(n.distance) +
                    ")");
  }
  return exact;
}

void Loader::read_parameters(const MapView& top, Model& model) {
  const Entry* e = top.get("parameters");
  if (e && !e->value.IsNull()) {
    if (!e->value.IsMap())
      throw InputError(value_at(*e), "'parameters' must be a mapping of names to 'symbolic' or a "
                                     "value (e.g. 'l1: symbolic', 'g: 9.81'), not " +
                                         kind_of(e->value));
    const MapView params(*this, e->value, "in 'parameters'", {});
    for (const Entry& entry : params.entries()) {
      Parameter p;
      p.name = entry.key;
      p.loc = at(entry.key_node);
      if (!is_identifier(p.name) || is_cpp_keyword(p.name) || is_implementation_reserved(p.name))
        throw InputError(p.loc, "parameter name '" + p.name +
                                    "' is not a usable C++ identifier; use letters, digits and "
                                    "'_', not starting with a digit and not a C++ keyword");
      const YAML::Node& v = entry.value;
      const std::string label = "parameter '" + p.name + "'";
      if (!v.IsDefined() || v.IsNull())
        throw InputError(p.loc, label + " has no value; write 'symbolic' or a number");
      if (!v.IsScalar())
        throw InputError(value_at(entry), label + " must be 'symbolic' or a number or an "
                                          "expression in earlier parameters, not " + kind_of(v));
      if (v.Scalar() != "symbolic") {
        p.value = Expr(v.Scalar(), at(v));
        if (auto body = strip_deg(v.Scalar()))
          throw InputError(p.value->loc,
                           label + " = '" + trim(v.Scalar()) +
                               "': the suffix 'deg' is only for the DH angles alpha and theta; "
                               "give the parameter without it ('" + p.name + ": " + *body +
                               "') and write the angle field in degrees ('alpha: " + p.name +
                               " deg' or 'angles: degrees')");
      }
      model.parameters.push_back(std::move(p));
    }
  }
  // Checks names (reserved, duplicates) and parses numeric values in declaration order.
  try {
    symbols_.emplace(model);
  } catch (const InputError& err) {
    std::vector<std::string> earlier;
    for (const Parameter& p : model.parameters) {
      if (p.value && p.value->loc.line == err.loc().line && p.value->loc.col == err.loc().col)
        rethrow_undeclared(err, *p.value, "parameters." + p.name, earlier,
                           "a parameter's value may use only parameters declared above it; "
                           "declare it earlier");
      earlier.push_back(p.name);
    }
    throw;
  }
}

Link Loader::read_link(const YAML::Node& node, size_t index, const std::vector<Link>& previous,
                       const SourceLoc& links_loc, std::vector<std::string>& notes) const {
  const std::string ordinal = "link #" + std::to_string(index + 1);
  if (!node.IsMap())  // an empty entry has no mark of its own: point at the sequence
    throw InputError(node.IsNull() ? links_loc : at(node), ordinal + " in 'links' must be a mapping (name, joint, mass, ...), "
                               "not " + kind_of(node));

  // Name first, so that every later message can say which link it is about.
  std::string where = "in " + ordinal;
  {
    const YAML::Node n = node["name"];
    if (n.IsDefined() && n.IsScalar()) where = "in link '" + n.Scalar() + "'";
  }
  static const std::vector<std::string> known = {
      "name", "joint", "alpha", "a", "d", "theta", "mass", "com", "inertia",
      "armature", "viscous", "coulomb", "motor", "allow_nonphysical_inertia"};
  const MapView m(*this, node, where, known);

  Link link;
  link.loc = at(node);
  link.parent = static_cast<int>(index) - 1;

  {
    const Entry& e = m.require("name", "name: link" + std::to_string(index + 1));
    if (!e.value.IsScalar() || e.value.Scalar().empty())
      throw InputError(value_at(e), "'name' of " + ordinal + " must be a non-empty word, not " +
                                        kind_of(e.value));
    link.name = e.value.Scalar();
    for (const Link& other : previous) {
      if (other.name == link.name)
        throw InputError(value_at(e), "link name '" + link.name + "' is used twice (first on line " +
                                          std::to_string(other.loc.line) +
                                          "); give every link its own name");
    }
  }
  const std::string label = "link '" + link.name + "'";
  const std::string path = "links." + link.name;
  auto of = [&](const std::string& f) { return "'" + f + "' of " + label; };

  {
    const Entry& e = m.require("joint", "joint: revolute");
    const std::vector<std::string> valid = {"revolute", "prismatic", "fixed"};
    if (!e.value.IsScalar())
      throw InputError(value_at(e), of("joint") + " must be one of " + join(valid) + ", not " +
                                        kind_of(e.value));
    const std::string j = e.value.Scalar();
    if (j == "revolute")
      link.joint = JointType::Revolute;
    else if (j == "prismatic")
      link.joint = JointType::Prismatic;
    else if (j == "fixed")
      link.joint = JointType::Fixed;
    else {
      std::string msg = "unknown joint type '" + j + "' in " + label + "; use one of: " +
                        join(valid);
      if (auto guess = closest(j, valid)) msg += " (did you mean '" + *guess + "'?)";
      throw InputError(value_at(e), msg);
    }
  }

  // DH row; absent entries are 0, located at the link.
  const Expr zero("0", link.loc);
  auto optional_scalar = [&](const MapView& map, const std::string& key, const Expr& fallback,
                             const std::string& lbl, const std::string& field) {
    if (const Entry* e = map.get(key)) return scalar(*e, lbl, field);
    return fallback;
  };
  DhParams dh;
  dh.alpha = angle(m, "alpha", zero, label, path + ".alpha", notes);
  dh.a = optional_scalar(m, "a", zero, of("a"), path + ".a");
  dh.d = optional_scalar(m, "d", zero, of("d"), path + ".d");
  dh.theta = angle(m, "theta", zero, label, path + ".theta", notes);
  link.dh = dh;

  // Mass.
  {
    const Entry& e = m.require("mass", "mass: 1.0");
    link.mass = scalar(e, of("mass"), path + ".mass");
    if (decidably_negative(parse(link.mass, path + ".mass")))
      throw InputError(link.mass.loc, of("mass") + " = '" + link.mass.text +
                                          "' is negative; a mass must be >= 0");
  }

  // Centre of mass.
  if (const Entry* e = m.get("com"))
    link.com = vec<3>(*e, of("com"), path + ".com", "[x, y, z]");
  else
    link.com = {zero, zero, zero};

  // Inertia about the COM.
  link.inertia = Inertia{zero, zero, zero, zero, zero, zero};
  if (const Entry* e = m.get("inertia")) {
    if (!e->value.IsMap())
      throw InputError(value_at(*e), of("inertia") + " must be a mapping like {ixx: .., iyy: .., "
                                                     "izz: .., ixy: 0, ixz: 0, iyz: 0}, not " +
                                         kind_of(e->value));
    const MapView im(*this, e->value, "in 'inertia' of " + label,
                     {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
    const Expr izero("0", at(e->value));
    auto req = [&](const std::string& k) {
      return scalar(im.require(k, k + ": 0"), of("inertia." + k), path + ".inertia." + k);
    };
    auto opt = [&](const std::string& k) {
      return optional_scalar(im, k, izero, of("inertia." + k), path + ".inertia." + k);
    };
    link.inertia.ixx = req("ixx");
    link.inertia.iyy = req("iyy");
    link.inertia.izz = req("izz");
    link.inertia.ixy = opt("ixy");
    link.inertia.ixz = opt("ixz");
    link.inertia.iyz = opt("iyz");
    // Published identified parameter sets sometimes violate the triangle inequality (the PUMA
    // 560 "consensus" link 3); the user must say so explicitly to load them.
    bool allow = false;
    if (const Entry* a = m.get("allow_nonphysical_inertia")) {
      const std::string v = a->value.IsScalar() ? a->value.Scalar() : "";
      if (v != "true" && v != "false")
        throw InputError(value_at(*a), of("allow_nonphysical_inertia") + " must be true or false");
      allow = v == "true";
    }
    const bool massless = parse(link.mass, path + ".mass").is_zero();
    check_inertia(link.inertia, massless || allow, at(e->value), label, path + ".inertia");
  }

  // Link-side joint terms.
  const Entry* armature = m.get("armature");
  const Entry* viscous = m.get("viscous");
  const Entry* coulomb = m.get("coulomb");
  if (armature) link.terms.armature = scalar(*armature, of("armature"), path + ".armature");
  if (viscous) link.terms.viscous = scalar(*viscous, of("viscous"), path + ".viscous");
  if (coulomb)
    link.terms.coulomb = vec<2>(*coulomb, of("coulomb"), path + ".coulomb", "[Fc_pos, Fc_neg]");

  // Motor-side block, converted to the link side: G^2 Jm, G^2 B, |G| Tc.
  if (const Entry* e = m.get("motor")) {
    if (!e->value.IsMap())
      throw InputError(value_at(*e), of("motor") + " must be a mapping like {inertia: Jm, "
                                                   "gear_ratio: G, viscous: B, coulomb: [Tc_pos, "
                                                   "Tc_neg]}, not " +
                                         kind_of(e->value));
    const SourceLoc mloc = at(e->value);
    const MapView mm(*this, e->value, "in 'motor' of " + label,
                     {"inertia", "gear_ratio", "viscous", "coulomb"});
    const std::string mpath = path + ".motor";
    const Expr G = scalar(mm.require("gear_ratio", "gear_ratio: 100"), of("motor.gear_ratio"),
                          mpath + ".gear_ratio");
    auto both = [&](const Entry* link_side, const std::string& key) {
      const Entry* motor_side = mm.get(key);
      if (link_side && motor_side)
        throw InputError(at(motor_side->key_node),
                         label + " gives both '" + link_side->key + "' (line " +
                             std::to_string(at(link_side->key_node).line) + ") and 'motor." + key +
                             "'; give the quantity once, on the link side or on the motor side");
      return motor_side;
    };
    const Entry* jm = both(armature, "inertia");
    const Entry* b = both(viscous, "viscous");
    const Entry* tc = both(coulomb, "coulomb");
    const std::string g = "(" + G.text + ")";
    if (jm) {
      const Expr Jm = scalar(*jm, of("motor.inertia"), mpath + ".inertia");
      link.terms.armature = Expr(g + "^2*(" + Jm.text + ")", mloc);
      parse(*link.terms.armature, path + ".armature (from motor)");
    }
    if (b) {
      const Expr B = scalar(*b, of("motor.viscous"), mpath + ".viscous");
      link.terms.viscous = Expr(g + "^2*(" + B.text + ")", mloc);
      parse(*link.terms.viscous, path + ".viscous (from motor)");
    }
    if (tc) {
      const auto T = vec<2>(*tc, of("motor.coulomb"), mpath + ".coulomb", "[Tc_pos, Tc_neg]");
      std::array<Expr, 2> c;
      for (size_t i = 0; i < 2; ++i) {
        c[i] = Expr("abs(" + G.text + ")*(" + T[i].text + ")", mloc);
        parse(c[i], path + ".coulomb[" + std::to_string(i) + "] (from motor)");
      }
      link.terms.coulomb = c;
    }
  }
  return link;
}

void Loader::check_inertia(const Inertia& I, bool skip_triangle, const SourceLoc& loc,
                           const std::string& link_label, const std::string& field) const {
  const GiNaC::ex xx = parse(I.ixx, field + ".ixx"), yy = parse(I.iyy, field + ".iyy"),
                  zz = parse(I.izz, field + ".izz"), xy = parse(I.ixy, field + ".ixy"),
                  xz = parse(I.ixz, field + ".ixz"), yz = parse(I.iyz, field + ".iyz");
  const std::vector<std::pair<const Expr*, GiNaC::ex>> diag = {
      {&I.ixx, xx}, {&I.iyy, yy}, {&I.izz, zz}};
  const char* names[] = {"ixx", "iyy", "izz"};
  for (size_t i = 0; i < 3; ++i) {
    if (decidably_negative(diag[i].second))
      throw InputError(diag[i].first->loc,
                       "'inertia." + std::string(names[i]) + "' of " + link_label + " = '" +
                           diag[i].first->text +
                           "' is negative; moments of inertia about the COM must be >= 0");
  }

  const std::optional<double> v[6] = {numeric_value(xx), numeric_value(yy), numeric_value(zz),
                                      numeric_value(xy), numeric_value(xz), numeric_value(yz)};
  for (const auto& x : v)
    if (!x) return;  // symbolic: nothing more is decidable here
  // The tensor as written: [[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]].
  const std::array<std::array<double, 3>, 3> A = {{{*v[0], *v[3], *v[4]},
                                                   {*v[3], *v[1], *v[5]},
                                                   {*v[4], *v[5], *v[2]}}};
  double scale = 0;
  for (const auto& x : v) scale = std::max(scale, std::abs(*x));
  if (scale == 0) return;
  const std::array<double, 3> ev = symmetric_eigenvalues(A);  // ascending
  const double tol = 1e-12 * scale;
  const std::string moments =
      "principal moments " + fmt_double(ev[0]) + ", " + fmt_double(ev[1]) + ", " +
      fmt_double(ev[2]);
  if (ev[0] < -tol)
    throw InputError(loc, "'inertia' of " + link_label + " is not physically possible: " +
                              moments + " include a negative one; check the signs of the "
                                        "products of inertia ixy, ixz, iyz and their size");
  // A massless link with rotational inertia is a lumped rotor, not a rigid body: published
  // models use it (PUMA 560 link 1: mass 0, Izz 0.35 only), so the triangle inequality is
  // required of bodies with mass only, unless the link opts out.
  if (!skip_triangle && ev[2] > ev[0] + ev[1] + tol)
    throw InputError(loc, "'inertia' of " + link_label + " is not physically possible: " +
                              moments + " violate the triangle inequality (the largest must not "
                                        "exceed the sum of the other two); check ixx, iyy, izz, or, "
                                        "for a published parameter set known to violate it, add "
                                        "'allow_nonphysical_inertia: true' to the link");
}

}  // namespace

Model load_yaml_model_from_string(const std::string& text, const std::string& path,
                                  int max_joints, double snap_angles) {
  Loader loader(path, snap_angles);
  Model m = loader.load(text);
  check_joint_count(m, max_joints);
  return m;
}

Model load_yaml_model(const std::string& path, int max_joints, double snap_angles) {
  const SourceLoc loc{path, 0, 0};
  std::error_code ec;
  const std::filesystem::path p(path);
  if (!std::filesystem::exists(p, ec))
    throw InputError(loc, "model file '" + path + "' does not exist; check the path");
  if (std::filesystem::is_directory(p, ec))
    throw InputError(loc, "'" + path + "' is a directory, not a model file; give the .yaml file");
  std::ifstream in(p, std::ios::binary);
  if (!in)
    throw InputError(loc, "cannot open model file '" + path + "'; check its permissions");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad())
    throw InputError(loc, "cannot read model file '" + path + "'; check its permissions");
  return load_yaml_model_from_string(bytes.str(), path, max_joints, snap_angles);
}

}  // namespace symdyn
