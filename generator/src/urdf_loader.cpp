// URDF loader (urdfdom) and URDF export of DH models. See urdf_loader.hpp.
//
// Loading is done in four passes over the file, each reporting errors at FILE:LINE:COL:
//  1. A small XML scanner of our own checks that the file is well-formed and records every
//     element with its position. urdfdom (TinyXML) reports neither lines nor which element is
//     wrong, so locations always come from this scan.
//  2. The link/joint structure is checked from the scan: names, parent and child links that
//     exist, one parent per link (no closed loops), a single connected tree.
//  3. urdfdom parses the file. Where it is needlessly strict about parts that do not enter the
//     dynamics, the text is adjusted first without moving any line (urdfdom_text): a missing
//     <limit> (Drake's iiwa benchmark file) or its effort/velocity is filled in with dummies, and
//     <visual>/<collision> (meshes, materials) are blanked out.
//  4. The selected chain or subtree becomes a Model: origins become exact placements (rotation
//     entries at round-off distance from 0 or +-1 are snapped, and each snap is reported in
//     Model::notes), axes are normalized, inertias are rotated from the inertial frame into the
//     link frame and checked like the YAML loader checks them.
//
// Numbers are written into the Model as the shortest decimal text that reads back as the same
// double, so that "0.333" stays "0.333" (and becomes the exact rational 333/1000 downstream).

#include "symdyn/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <ginac/ginac.h>
#include <urdf_model/joint.h>
#include <urdf_model/link.h>
#include <urdf_model/model.h>
#include <urdf_model/pose.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "symdyn/diagnostics.hpp"
#include "symdyn/error.hpp"
#include "symdyn/sha256.hpp"
#include "symdyn/symbols.hpp"

namespace symdyn {
namespace {

constexpr double kSnapTolerance = 1e-12;
// Attribute of <inertia> that accepts a tensor violating the triangle inequality.
constexpr const char* kAllowNonphysical = "symdyn:allow_nonphysical_inertia";

// ---------------------------------------------------------------------------------------------
// Numbers and names

// For messages.
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// k*pi/2 as text: "0", "pi/2", "-pi", "3*pi/2".
std::string right_angle_text(long k) {
  if (k == 0) return "0";
  const std::string sign = k < 0 ? "-" : "";
  const long a = k < 0 ? -k : k;
  if (a % 2 == 0) return sign + (a == 2 ? "" : std::to_string(a / 2) + "*") + "pi";
  return sign + (a == 1 ? "" : std::to_string(a) + "*") + "pi/2";
}

// Snaps a value within kSnapTolerance of 0, 1 or -1 to it exactly.
double snapped(double v) {
  if (std::abs(v) <= kSnapTolerance) return 0.0;
  if (std::abs(v - 1.0) <= kSnapTolerance) return 1.0;
  if (std::abs(v + 1.0) <= kSnapTolerance) return -1.0;
  return v;
}

// "line N: ", the prefix of a note about the element at loc (as the YAML loader's notes have).
std::string at_line(const SourceLoc& loc) {
  return loc.line > 0 ? "line " + std::to_string(loc.line) + ": " : std::string();
}

bool is_cpp_keyword(const std::string& s) {
  static const std::set<std::string> words = {"alignas",       "alignof",     "and",
                                              "and_eq",        "asm",         "auto",
                                              "bitand",        "bitor",       "bool",
                                              "break",         "case",        "catch",
                                              "char",          "char8_t",     "char16_t",
                                              "char32_t",      "class",       "compl",
                                              "concept",       "const",       "consteval",
                                              "constexpr",     "constinit",   "const_cast",
                                              "continue",      "co_await",    "co_return",
                                              "co_yield",      "decltype",    "default",
                                              "delete",        "do",          "double",
                                              "dynamic_cast",  "else",        "enum",
                                              "explicit",      "export",      "extern",
                                              "false",         "float",       "for",
                                              "friend",        "goto",        "if",
                                              "inline",        "int",         "long",
                                              "mutable",       "namespace",   "new",
                                              "noexcept",      "not",         "not_eq",
                                              "nullptr",       "operator",    "or",
                                              "or_eq",         "private",     "protected",
                                              "public",        "register",    "reinterpret_cast",
                                              "requires",      "return",      "short",
                                              "signed",        "sizeof",      "static",
                                              "static_assert", "static_cast", "struct",
                                              "switch",        "template",    "this",
                                              "thread_local",  "throw",       "true",
                                              "try",           "typedef",     "typeid",
                                              "typename",      "union",       "unsigned",
                                              "using",         "virtual",     "void",
                                              "volatile",      "wchar_t",     "while",
                                              "xor",           "xor_eq"};
  return words.count(s) > 0;
}

bool is_identifier(const std::string& s) {
  if (s.empty()) return false;
  if (!(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char ch : s)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  return true;
}

bool is_usable_identifier(const std::string& s) {
  if (!is_identifier(s) || is_cpp_keyword(s)) return false;
  if (s.find("__") != std::string::npos) return false;
  return !(s.size() >= 2 && s[0] == '_' && std::isupper(static_cast<unsigned char>(s[1])));
}

// A C++ identifier made from a robot name: "2dof planar" -> "robot_2dof_planar".
std::string identifier_from(const std::string& name) {
  std::string out;
  for (char ch : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
    const char c = ok ? ch : '_';
    if (c == '_' && !out.empty() && out.back() == '_') continue;
    out += c;
  }
  while (!out.empty() && out.front() == '_') out.erase(out.begin());
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.empty()) return "robot";
  if (std::isdigit(static_cast<unsigned char>(out[0]))) out = "robot_" + out;
  if (is_cpp_keyword(out)) out += "_robot";
  return out;
}

std::optional<std::string> closest(const std::string& word,
                                   const std::vector<std::string>& options) {
  return closest_name(word, options, std::max<size_t>(2, word.size() / 3));
}

// "a, b, c" (at most `limit` names, then "... (N in all)").
std::string name_list(const std::vector<std::string>& names, size_t limit = 8) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < limit; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > limit) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out;
}


using Mat3d = std::array<double, 9>;  // row-major

Mat3d mat_mul(const Mat3d& A, const Mat3d& B) {
  Mat3d C{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      C[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
  return C;
}
Mat3d mat_transpose(const Mat3d& A) {
  return {A[0], A[3], A[6], A[1], A[4], A[7], A[2], A[5], A[8]};
}

// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3d rpy_matrix(double r, double p, double y) {
  const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p),
               cy = std::cos(y), sy = std::sin(y);
  return {cy * cp,
          cy * sp * sr - sy * cr,
          cy * sp * cr + sy * sr,
          sy * cp,
          sy * sp * sr + cy * cr,
          sy * sp * cr - cy * sr,
          -sp,
          cp * sr,
          cp * cr};
}

// ---------------------------------------------------------------------------------------------
// A small XML scanner: well-formedness with positions, elements with their attributes.

struct XmlElement {
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attrs;
  size_t begin = 0;      // offset of '<'
  size_t start_end = 0;  // offset just past the start tag's '>'
  size_t end = 0;        // offset just past the element (its end tag, or the start tag)
  bool self_closing = false;
  int parent = -1;
  std::vector<int> children;

  const std::string* attr(const std::string& name) const {
    for (const auto& a : attrs)
      if (a.first == name) return &a.second;
    return nullptr;
  }
};

class XmlScan {
 public:
  XmlScan(const std::string& text, std::string path) : t_(text), path_(std::move(path)) {
    line_starts_.push_back(0);
    for (size_t i = 0; i < t_.size(); ++i)
      if (t_[i] == '\n') line_starts_.push_back(i + 1);
    scan();
  }

  SourceLoc loc(size_t offset) const {
    const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const size_t line = static_cast<size_t>(it - line_starts_.begin());
    return {path_, static_cast<int>(line), static_cast<int>(offset - line_starts_[line - 1]) + 1};
  }
  SourceLoc loc_of(int element) const { return loc(elements_[element].begin); }

  const std::vector<XmlElement>& elements() const { return elements_; }
  const XmlElement& at(int i) const { return elements_[i]; }
  int root() const { return root_; }

  // First child of `element` with the tag, or -1.
  int child(int element, const std::string& tag) const {
    if (element < 0) return -1;
    for (int c : elements_[element].children)
      if (elements_[c].tag == tag) return c;
    return -1;
  }

 private:
  [[noreturn]] void fail(size_t offset, const std::string& what) const {
    throw InputError(loc(offset), "malformed XML: " + what);
  }
  bool starts(size_t i, const char* s) const {
    return t_.compare(i, std::char_traits<char>::length(s), s) == 0;
  }
  static bool name_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' ||
           static_cast<unsigned char>(c) >= 0x80;
  }
  static bool name_char(char c) {
    return name_start(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.';
  }
  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  std::string read_name(size_t& i) const {
    const size_t b = i;
    while (i < t_.size() && name_char(t_[i])) ++i;
    return t_.substr(b, i - b);
  }

  static std::string decode(const std::string& s) {
    if (s.find('&') == std::string::npos) return s;
    static const std::pair<const char*, char> entities[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
    std::string out;
    for (size_t i = 0; i < s.size();) {
      bool done = false;
      for (const auto& e : entities) {
        const size_t n = std::char_traits<char>::length(e.first);
        if (s.compare(i, n, e.first) == 0) {
          out += e.second;
          i += n;
          done = true;
          break;
        }
      }
      if (!done) out += s[i++];
    }
    return out;
  }

  void scan() {
    size_t i = 0;
    if (starts(0, "\xEF\xBB\xBF")) i = 3;
    std::vector<int> open;
    const size_t n = t_.size();
    while (i < n) {
      const size_t lt = t_.find('<', i);
      const size_t text_end = lt == std::string::npos ? n : lt;
      if (open.empty()) {
        for (size_t k = i; k < text_end; ++k)
          if (!space(t_[k]))
            fail(k, std::string("text outside the root element") +
                        (root_ >= 0 ? " (after </" + elements_[root_].tag + ">)" : "") +
                        "; everything must be inside <robot> ... </robot>");
      }
      if (lt == std::string::npos) break;
      i = lt;
      if (starts(i, "<!--")) {
        const size_t e = t_.find("-->", i + 4);
        if (e == std::string::npos) fail(i, "the comment started here is never closed; add '-->'");
        i = e + 3;
        continue;
      }
      if (starts(i, "<![CDATA[")) {
        const size_t e = t_.find("]]>", i + 9);
        if (e == std::string::npos)
          fail(i, "the CDATA section started here is never closed; add ']]>'");
        i = e + 3;
        continue;
      }
      if (starts(i, "<?")) {
        const size_t e = t_.find("?>", i + 2);
        if (e == std::string::npos)
          fail(i, "the processing instruction started here is never closed; add '?>'");
        i = e + 2;
        continue;
      }
      if (starts(i, "<!")) {
        const size_t e = t_.find('>', i + 2);
        if (e == std::string::npos)
          fail(i, "the declaration started here is never closed; add '>'");
        i = e + 1;
        continue;
      }
      if (starts(i, "</")) {
        size_t k = i + 2;
        const std::string name = read_name(k);
        while (k < n && space(t_[k])) ++k;
        if (name.empty() || k >= n || t_[k] != '>') fail(i, "bad closing tag; write it as </name>");
        if (open.empty())
          fail(i, "closing tag </" + name + "> has no matching opening tag; remove it");
        const XmlElement& top = elements_[open.back()];
        if (top.tag != name) {
          const SourceLoc o = loc(top.begin);
          fail(i, "closing tag </" + name + "> does not match <" + top.tag + "> opened on line " +
                      std::to_string(o.line) + ", column " + std::to_string(o.col) + "; close <" +
                      top.tag + "> first (add </" + top.tag + ">) or fix the tag name");
        }
        elements_[open.back()].end = k + 1;
        open.pop_back();
        i = k + 1;
        continue;
      }
      // Start tag.
      XmlElement el;
      el.begin = i;
      size_t k = i + 1;
      if (k >= n || !name_start(t_[k]))
        fail(i, "'<' must start a tag such as <link ...>; write &lt; for a literal '<'");
      el.tag = read_name(k);
      for (;;) {
        const size_t before = k;
        while (k < n && space(t_[k])) ++k;
        if (k >= n) fail(i, "the tag <" + el.tag + " started here is never closed; add '>'");
        if (t_[k] == '>') {
          ++k;
          break;
        }
        if (t_[k] == '/') {
          if (k + 1 < n && t_[k + 1] == '>') {
            el.self_closing = true;
            k += 2;
            break;
          }
          fail(k, "stray '/' in tag <" + el.tag + ">; a self-closing tag ends with '/>'");
        }
        if (!name_start(t_[k]))
          fail(k, "unexpected character '" + std::string(1, t_[k]) + "' in tag <" + el.tag +
                      ">; attributes are written name=\"value\"");
        if (k == before) fail(k, "attributes of <" + el.tag + "> must be separated by spaces");
        const size_t attr_at = k;
        const std::string an = read_name(k);
        while (k < n && space(t_[k])) ++k;
        if (k >= n || t_[k] != '=')
          fail(attr_at,
               "attribute '" + an + "' of <" + el.tag + "> has no value; write " + an + "=\"...\"");
        ++k;
        while (k < n && space(t_[k])) ++k;
        if (k >= n || (t_[k] != '"' && t_[k] != '\''))
          fail(attr_at, "the value of attribute '" + an + "' of <" + el.tag +
                            "> must be in quotes: " + an + "=\"...\"");
        const char quote = t_[k];
        const size_t vb = k + 1;
        const size_t ve = t_.find(quote, vb);
        if (ve == std::string::npos)
          fail(k, "the quoted value of attribute '" + an + "' is never closed; add " +
                      std::string(1, quote));
        const size_t lt_in = t_.find('<', vb);
        if (lt_in != std::string::npos && lt_in < ve)
          fail(k, "the value of attribute '" + an + "' of <" + el.tag +
                      "> contains '<' (an unclosed quote?); close the quote");
        if (el.attr(an))
          fail(attr_at, "attribute '" + an + "' is given twice in <" + el.tag + ">; remove one");
        el.attrs.emplace_back(an, decode(t_.substr(vb, ve - vb)));
        k = ve + 1;
      }
      el.start_end = k;
      el.end = k;  // until the end tag is seen
      const int idx = static_cast<int>(elements_.size());
      if (open.empty()) {
        if (root_ >= 0)
          fail(i, "a second top-level element <" + el.tag +
                      ">; a URDF file has one root element, <robot>");
        root_ = idx;
      } else {
        el.parent = open.back();
        elements_[open.back()].children.push_back(idx);
      }
      const bool self = el.self_closing;
      elements_.push_back(std::move(el));
      if (!self) open.push_back(idx);
      i = k;
    }
    if (!open.empty()) {
      const XmlElement& e = elements_[open.back()];
      fail(e.begin, "element <" + e.tag + "> opened here is never closed; add </" + e.tag + ">");
    }
    if (root_ < 0)
      throw InputError(
          SourceLoc{path_, 0, 0},
          "malformed XML: the file has no element; a URDF file is <robot name=\"...\"> "
          "with <link> and <joint> elements");
  }

  const std::string& t_;
  std::string path_;
  std::vector<size_t> line_starts_;
  std::vector<XmlElement> elements_;
  int root_ = -1;
};

// ---------------------------------------------------------------------------------------------
// Structure of the robot, from the scan.

struct ScanLink {
  std::string name;
  int element = -1;
  int parent_joint = -1;          // index into joints
  std::vector<int> child_joints;  // in file order
};

struct ScanJoint {
  std::string name, type, parent, child;
  int element = -1, parent_element = -1, child_element = -1;
};

struct Structure {
  std::vector<ScanLink> links;
  std::vector<ScanJoint> joints;
  std::map<std::string, int> link_index, joint_index;
  int root = -1;

  std::vector<std::string> link_names() const {
    std::vector<std::string> out;
    for (const auto& l : links) out.push_back(l.name);
    return out;
  }
};

Structure read_structure(const XmlScan& x) {
  const XmlElement& robot = x.at(x.root());
  if (robot.tag != "robot")
    throw InputError(x.loc_of(x.root()),
                     "the root element is <" + robot.tag +
                         ">; a URDF file's root element must be <robot name=\"...\">");
  Structure s;
  for (int c : robot.children) {
    const XmlElement& e = x.at(c);
    if (e.tag != "link" && e.tag != "joint") continue;
    const std::string* name = e.attr("name");
    if (!name || name->empty())
      throw InputError(x.loc_of(c), "<" + e.tag + "> without a name; add name=\"...\"");
    if (e.tag == "link") {
      if (s.link_index.count(*name))
        throw InputError(x.loc_of(c),
                         "link '" + *name + "' is declared twice (first on line " +
                             std::to_string(x.loc_of(s.links[s.link_index[*name]].element).line) +
                             "); give every link its own name");
      s.link_index[*name] = static_cast<int>(s.links.size());
      s.links.push_back({*name, c, -1, {}});
    } else {
      if (s.joint_index.count(*name))
        throw InputError(x.loc_of(c),
                         "joint '" + *name + "' is declared twice (first on line " +
                             std::to_string(x.loc_of(s.joints[s.joint_index[*name]].element).line) +
                             "); give every joint its own name");
      ScanJoint j;
      j.name = *name;
      j.element = c;
      const std::string* type = e.attr("type");
      if (!type)
        throw InputError(x.loc_of(c), "joint '" + *name +
                                          "' has no type; add type=\"revolute\" "
                                          "(or continuous, prismatic, fixed)");
      j.type = *type;
      static const std::vector<std::string> types = {"revolute", "continuous", "prismatic",
                                                     "fixed",    "floating",   "planar"};
      if (std::find(types.begin(), types.end(), j.type) == types.end()) {
        std::string msg = "joint '" + *name + "' has the unknown type '" + j.type + "'";
        if (auto guess = closest(j.type, types)) msg += " (did you mean '" + *guess + "'?)";
        throw InputError(x.loc_of(c), msg + "; use revolute, continuous, prismatic or fixed");
      }
      for (const char* side : {"parent", "child"}) {
        const int se = x.child(c, side);
        const std::string* link = se >= 0 ? x.at(se).attr("link") : nullptr;
        if (!link || link->empty())
          throw InputError(
              se >= 0 ? x.loc_of(se) : x.loc_of(c),
              "joint '" + *name + "' has no " + side + " link; add <" + side + " link=\"...\"/>");
        (std::string(side) == "parent" ? j.parent : j.child) = *link;
        (std::string(side) == "parent" ? j.parent_element : j.child_element) = se;
      }
      s.joint_index[j.name] = static_cast<int>(s.joints.size());
      s.joints.push_back(std::move(j));
    }
  }
  if (s.links.empty())
    throw InputError(x.loc_of(x.root()),
                     "the robot has no <link> elements; a URDF needs at least one link");

  const std::vector<std::string> names = s.link_names();
  for (size_t ji = 0; ji < s.joints.size(); ++ji) {
    ScanJoint& j = s.joints[ji];
    for (int side = 0; side < 2; ++side) {
      const std::string& ln = side == 0 ? j.parent : j.child;
      if (s.link_index.count(ln)) continue;
      std::string msg = "joint '" + j.name + "' refers to " + (side == 0 ? "parent" : "child") +
                        " link '" + ln + "', which is not declared; ";
      if (auto guess = closest(ln, names)) msg += "did you mean '" + *guess + "'? ";
      msg += "declare it with <link name=\"" + ln +
             "\"/> or fix the name (links: " + name_list(names) + ")";
      throw InputError(x.loc_of(side == 0 ? j.parent_element : j.child_element), msg);
    }
    if (j.parent == j.child)
      throw InputError(x.loc_of(j.child_element),
                       "joint '" + j.name + "' connects link '" + j.child +
                           "' to itself (a closed loop); fix its parent or child link");
    ScanLink& child = s.links[s.link_index[j.child]];
    if (child.parent_joint >= 0) {
      const ScanJoint& first = s.joints[child.parent_joint];
      throw InputError(x.loc_of(j.child_element),
                       "link '" + j.child + "' is the child of two joints, '" + first.name +
                           "' (line " + std::to_string(x.loc_of(first.element).line) + ") and '" +
                           j.name +
                           "': this closes a kinematic loop, which a URDF tree cannot describe "
                           "(closed loops are not supported); remove one of the two joints or give "
                           "it a new child link");
    }
    child.parent_joint = static_cast<int>(ji);
    s.links[s.link_index[j.parent]].child_joints.push_back(static_cast<int>(ji));
  }

  // Closed loops without an entry point: following parents from some link comes back to it.
  for (size_t li = 0; li < s.links.size(); ++li) {
    std::vector<int> path;
    std::set<int> seen;
    for (int cur = static_cast<int>(li); cur >= 0 && s.links[cur].parent_joint >= 0;) {
      if (seen.count(cur)) {
        std::string loop;
        const auto start = std::find(path.begin(), path.end(), cur);
        for (auto it = start; it != path.end(); ++it) loop += s.links[*it].name + " <- ";
        loop += s.links[cur].name;
        const ScanJoint& j = s.joints[s.links[cur].parent_joint];
        throw InputError(x.loc_of(j.element),
                         "the joints form a closed loop (" + loop +
                             "), which a URDF tree cannot "
                             "describe (closed loops are not supported); remove joint '" +
                             j.name + "' or another joint of the loop");
      }
      seen.insert(cur);
      path.push_back(cur);
      cur = s.link_index[s.joints[s.links[cur].parent_joint].parent];
    }
  }

  std::vector<int> roots;
  for (size_t li = 0; li < s.links.size(); ++li)
    if (s.links[li].parent_joint < 0) roots.push_back(static_cast<int>(li));
  if (roots.size() > 1) {
    const ScanLink& a = s.links[roots[0]];
    const ScanLink& b = s.links[roots[1]];
    throw InputError(x.loc_of(b.element), "links '" + a.name + "' (line " +
                                              std::to_string(x.loc_of(a.element).line) + ") and '" +
                                              b.name +
                                              "' both have no parent joint; a URDF must be one "
                                              "connected tree: connect '" +
                                              b.name + "' with a joint or remove it");
  }
  s.root = roots.empty() ? -1 : roots[0];
  return s;
}

// The text given to urdfdom, adjusted where urdfdom is needlessly strict about parts that do not
// enter the dynamics. No line moves, so urdfdom's view and our positions stay the same:
//  * a revolute or prismatic joint without <limit> gets a dummy one right after its start tag;
//  * a <limit> without effort or velocity gets effort="0" / velocity="0" after its tag name;
//  * <visual> and <collision> of links (meshes, materials, geometry) are blanked out, keeping
//    their line breaks.
std::string urdfdom_text(const std::string& text, const XmlScan& x, const Structure& s) {
  std::vector<std::pair<size_t, std::string>> inserts;
  for (const ScanJoint& j : s.joints) {
    const int le = x.child(j.element, "limit");
    if (le < 0) {
      if (j.type == "revolute" || j.type == "prismatic")  // joints have children: not self-closing
        inserts.emplace_back(x.at(j.element).start_end,
                             "<limit effort=\"0\" velocity=\"0\" lower=\"0\" upper=\"0\"/>");
      continue;
    }
    std::string missing;
    for (const char* a : {"effort", "velocity"})
      if (!x.at(le).attr(a)) missing += std::string(" ") + a + "=\"0\"";
    if (!missing.empty()) inserts.emplace_back(x.at(le).begin + 6, missing);  // after "<limit"
  }
  std::string out = text;
  for (const ScanLink& l : s.links)
    for (int c : x.at(l.element).children) {
      const XmlElement& e = x.at(c);
      if (e.tag != "visual" && e.tag != "collision") continue;
      for (size_t k = e.begin; k < e.end; ++k)
        if (out[k] != '\n' && out[k] != '\r') out[k] = ' ';
    }
  std::sort(inserts.begin(), inserts.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [pos, what] : inserts) out.insert(pos, what);
  return out;
}

// Collects urdfdom's (console_bridge's) error messages while alive.
class LogCapture : public console_bridge::OutputHandler {
 public:
  LogCapture() : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(this);
  }
  ~LogCapture() override { console_bridge::useOutputHandler(previous_); }
  LogCapture(const LogCapture&) = delete;
  LogCapture& operator=(const LogCapture&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors.push_back(text);
    else if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN)
      warnings.push_back(text);
  }
  std::vector<std::string> errors, warnings;

 private:
  console_bridge::OutputHandler* previous_;
};

// ---------------------------------------------------------------------------------------------
// The loader proper.

class UrdfLoader {
 public:
  UrdfLoader(const LoadOptions& o, const std::string& text)
      : o_(o), text_(text), scan_(text_, o.path), s_(read_structure(scan_)) {}

  Model load();

 private:
  SourceLoc file_loc() const { return {o_.path, 0, 0}; }
  SourceLoc loc_of(int element) const { return element >= 0 ? scan_.loc_of(element) : file_loc(); }
  int link_child(int link, const std::string& tag) const {
    return scan_.child(s_.links[link].element, tag);
  }

  urdf::ModelInterfaceSharedPtr parse_with_urdfdom(Model& out) const;
  std::vector<int> select(int base, int tip) const;  // links below base, parents first
  void add_link(int li, const std::map<int, int>& model_index, Model& model) const;
  std::array<Expr, 9> rotation(const std::string& rpy_text, const SourceLoc& loc,
                               const std::string& what, Mat3d& R, Model& model) const;
  void mass_properties(int li, const urdf::Link& link, Link& out, Model& model) const;

  const LoadOptions& o_;
  std::string text_;
  XmlScan scan_;
  Structure s_;
  urdf::ModelInterfaceSharedPtr urdf_;
};

urdf::ModelInterfaceSharedPtr UrdfLoader::parse_with_urdfdom(Model& out) const {
  const std::string adjusted = urdfdom_text(text_, scan_, s_);
  urdf::ModelInterfaceSharedPtr model;
  std::vector<std::string> messages;
  {
    LogCapture capture;
    try {
      model = urdf::parseURDF(adjusted);
    } catch (const std::exception& e) {
      capture.errors.push_back(e.what());
      model.reset();
    }
    messages = capture.errors;
    for (const auto& w : capture.warnings) out.notes.push_back("urdfdom: " + w);
  }
  // urdfdom sometimes logs an error and goes on without the element (an <inertial> whose <mass>
  // has no value is dropped, and with it the link's mass): any error is fatal here.
  if (model && messages.empty()) return model;
  // Locate the first message that names a joint or link "[name]"; otherwise point at <robot>.
  SourceLoc loc = scan_.loc_of(scan_.root());
  bool located = false;
  std::string why;
  for (std::string m : messages) {
    while (!m.empty() && (m.back() == '.' || m.back() == ' ' || m.back() == '\n')) m.pop_back();
    why += (why.empty() ? "" : "; ") + m;
    if (located) continue;
    for (size_t b = m.find('['); b != std::string::npos; b = m.find('[', b + 1)) {
      const size_t e = m.find(']', b);
      if (e == std::string::npos) break;
      const std::string name = m.substr(b + 1, e - b - 1);
      if (auto it = s_.joint_index.find(name); it != s_.joint_index.end()) {
        loc = scan_.loc_of(s_.joints[it->second].element);
        located = true;
        break;
      }
      if (auto it = s_.link_index.find(name); it != s_.link_index.end()) {
        loc = scan_.loc_of(s_.links[it->second].element);
        located = true;
        break;
      }
    }
  }
  if (why.empty()) why = "no reason given";
  throw InputError(loc, "urdfdom could not read the robot: " + why +
                            "; fix the element named in the message (see the URDF specification)");
}

std::vector<int> UrdfLoader::select(int base, int tip) const {
  std::vector<int> out;
  if (tip >= 0) {
    for (int cur = tip; cur != base;) {
      out.push_back(cur);
      cur = s_.link_index.at(s_.joints[s_.links[cur].parent_joint].parent);
    }
    std::reverse(out.begin(), out.end());
    return out;
  }
  // Depth-first, children in file order.
  std::function<void(int)> visit = [&](int li) {
    for (int j : s_.links[li].child_joints) {
      const int child = s_.link_index.at(s_.joints[j].child);
      out.push_back(child);
      visit(child);
    }
  };
  visit(base);
  return out;
}

std::array<Expr, 9> UrdfLoader::rotation(const std::string& rpy_text, const SourceLoc& loc,
                                         const std::string& what, Mat3d& R, Model& model) const {
  double rpy[3] = {0, 0, 0};
  if (!rpy_text.empty()) {
    std::istringstream in(rpy_text);
    for (double& v : rpy) {
      if (!(in >> v))
        throw InputError(
            loc, what + ": rpy=\"" + rpy_text + "\" must be three numbers (roll pitch yaw)");
    }
  }
  // An angle beyond round-off from k*pi/2 but within --snap-angles of it becomes k*pi/2 (the
  // rotation entries then snap below); one within 1e-3 that does not gets a note saying how to.
  static const char* const axis[3] = {"roll", "pitch", "yaw"};
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(rpy[i]) < 1e9)) continue;
    const double k = std::round(rpy[i] / (M_PI / 2));
    const double distance = std::abs(rpy[i] - k * (M_PI / 2));
    if (distance <= kSnapTolerance) continue;  // round-off: the entries' snap mends it
    const std::string target = right_angle_text(static_cast<long>(k));
    if (distance <= o_.snap_angles) {
      model.notes.push_back(at_line(loc) + what + ": rpy " + axis[i] + " " + number_text(rpy[i]) +
                            " snapped to " + target + " (--snap-angles " +
                            short_number(o_.snap_angles) + ")");
      rpy[i] = k * (M_PI / 2);
    } else if (distance <= 1e-3) {
      model.notes.push_back(at_line(loc) + what + ": rpy " + axis[i] + " " + number_text(rpy[i]) +
                            " is " + short_number(distance) + " from " + target +
                            "; --snap-angles " + snap_angles_hint(distance) +
                            " makes it exact (sparser, faster code)");
    }
  }
  R = rpy_matrix(rpy[0], rpy[1], rpy[2]);
  // The entries that round-off moved from 0 or +-1 (most rotations written in rpy have some):
  // one note per origin, "R[0][1] = -2.22e-16, R[2][0] = 6.37e-17 snapped to 0; R[1][1] = ...
  // snapped to 1", the entries grouped by the value they snap to.
  std::vector<std::pair<std::string, std::string>> snaps;  // (target, "R[i][j] = v, ...")
  std::array<Expr, 9> out;
  for (int k = 0; k < 9; ++k) {
    const double v = snapped(R[k]);
    if (v != R[k]) {
      const std::string target = number_text(v);
      const std::string entry =
          "R[" + std::to_string(k / 3) + "][" + std::to_string(k % 3) + "] = " + short_number(R[k]);
      auto it = std::find_if(snaps.begin(), snaps.end(),
                             [&](const auto& g) { return g.first == target; });
      if (it == snaps.end())
        snaps.emplace_back(target, entry);
      else
        it->second += ", " + entry;
    }
    R[k] = v;
    out[k] = Expr(number_text(v), loc);
  }
  if (!snaps.empty()) {
    std::string note = at_line(loc) + what + ": ";
    for (size_t g = 0; g < snaps.size(); ++g)
      note += (g ? "; " : "") + snaps[g].second + " snapped to " + snaps[g].first;
    model.notes.push_back(note);
  }
  return out;
}

void UrdfLoader::mass_properties(int li, const urdf::Link& link, Link& out, Model& model) const {
  const SourceLoc link_loc = loc_of(s_.links[li].element);
  const Expr zero("0", link_loc);
  out.mass = zero;
  out.com = {zero, zero, zero};
  out.inertia = Inertia{zero, zero, zero, zero, zero, zero};
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  const int ie = link_child(li, "inertial");
  const int me = scan_.child(ie, "mass"), te = scan_.child(ie, "inertia"),
            oe = scan_.child(ie, "origin");
  const SourceLoc mloc = loc_of(me >= 0 ? me : ie), tloc = loc_of(te >= 0 ? te : ie),
                  oloc = loc_of(oe >= 0 ? oe : ie);
  const std::string label = "link '" + link.name + "'";
  if (!std::isfinite(in.mass) || in.mass < 0)
    throw InputError(mloc, "the mass of " + label + " is " + short_number(in.mass) +
                               "; a mass must be a number >= 0");
  const double I6[6] = {in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz};
  for (double v : I6)
    if (!std::isfinite(v))
      throw InputError(tloc, "the inertia of " + label + " is not a finite number");

  // Check the tensor as written (eigenvalues do not depend on the frame).
  const std::array<std::array<double, 3>, 3> A = {
      {{in.ixx, in.ixy, in.ixz}, {in.ixy, in.iyy, in.iyz}, {in.ixz, in.iyz, in.izz}}};
  double scale = 0;
  for (double v : I6) scale = std::max(scale, std::abs(v));
  if (scale > 0) {
    const auto ev = symmetric_eigenvalues(A);
    const double tol = 1e-12 * scale;
    const std::string moments = "principal moments " + short_number(ev[0]) + ", " +
                                short_number(ev[1]) + ", " + short_number(ev[2]);
    if (ev[0] < -tol)
      throw InputError(tloc,
                       "the inertia of " + label + " is not positive semi-definite (" + moments +
                           " include a negative one); check the signs and sizes of ixx, iyy, izz "
                           "and of the products ixy, ixz, iyz");
    // Massless links with rotor inertia are accepted (as the YAML loader does), and so are
    // published parameter sets that the file marks explicitly (the YAML loader's
    // allow_nonphysical_inertia; export_urdf writes the attribute).
    const std::string* allow = te >= 0 ? scan_.at(te).attr(kAllowNonphysical) : nullptr;
    if (in.mass > 0 && ev[2] > ev[0] + ev[1] + tol && !(allow && *allow == "true"))
      throw InputError(tloc,
                       "the inertia of " + label + " is not physically possible: " + moments +
                           " violate the triangle inequality (the largest must not exceed the sum "
                           "of the other two); check ixx, iyy, izz, or, for a published parameter "
                           "set known to violate it, add " +
                           kAllowNonphysical + "=\"true\" to its <inertia>");
  }

  // Rotate from the inertial frame into the link frame: I_link = R I R^T.
  std::string rpy;
  if (oe >= 0)
    if (const std::string* r = scan_.at(oe).attr("rpy")) rpy = *r;
  Mat3d R;
  rotation(rpy, oloc, label + " inertial origin", R, model);
  const Mat3d I = {in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz};
  const bool identity = R == Mat3d{1, 0, 0, 0, 1, 0, 0, 0, 1};
  const Mat3d IL = identity ? I : mat_mul(mat_mul(R, I), mat_transpose(R));
  out.mass = Expr(number_text(in.mass), mloc);
  const urdf::Vector3& c = in.origin.position;
  out.com = {Expr(number_text(c.x), oloc), Expr(number_text(c.y), oloc),
             Expr(number_text(c.z), oloc)};
  out.inertia = Inertia{Expr(number_text(IL[0]), tloc),
                        Expr(number_text(IL[4]), tloc),
                        Expr(number_text(IL[8]), tloc),
                        Expr(number_text(0.5 * (IL[1] + IL[3])), tloc),
                        Expr(number_text(0.5 * (IL[2] + IL[6])), tloc),
                        Expr(number_text(0.5 * (IL[5] + IL[7])), tloc)};
}

void UrdfLoader::add_link(int li, const std::map<int, int>& model_index, Model& model) const {
  const ScanLink& sl = s_.links[li];
  const ScanJoint& sj = s_.joints[sl.parent_joint];
  const urdf::JointConstSharedPtr joint = urdf_->getJoint(sj.name);
  const urdf::LinkConstSharedPtr link = urdf_->getLink(sl.name);
  if (!joint || !link)
    throw InputError(loc_of(sj.element), "internal: urdfdom lost joint '" + sj.name + "'");
  const SourceLoc jloc = loc_of(sj.element);
  const std::string jlabel = "joint '" + sj.name + "'";

  Link out;
  out.name = sl.name;
  out.joint_name = sj.name;
  out.loc = loc_of(sl.element);
  const int parent_link = s_.link_index.at(sj.parent);
  const auto pit = model_index.find(parent_link);
  out.parent = pit == model_index.end() ? -1 : pit->second;

  switch (joint->type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      out.joint = JointType::Revolute;
      break;
    case urdf::Joint::PRISMATIC:
      out.joint = JointType::Prismatic;
      break;
    case urdf::Joint::FIXED:
      out.joint = JointType::Fixed;
      break;
    case urdf::Joint::FLOATING:
    case urdf::Joint::PLANAR:
      throw InputError(jloc,
                       jlabel + " is of type '" + sj.type +
                           "', which symdyn does not support (fixed-base robots only: revolute, "
                           "continuous, prismatic and fixed joints); choose --base below it "
                           "or a --tip that excludes it");
    default:
      throw InputError(jloc, jlabel + " has the unknown type '" + sj.type +
                                 "'; use revolute, continuous, prismatic or fixed");
  }
  if (joint->mimic && out.joint != JointType::Fixed) {
    const int me = scan_.child(sj.element, "mimic");
    throw InputError(
        loc_of(me >= 0 ? me : sj.element),
        jlabel + " mimics joint '" + joint->mimic->joint_name +
            "'; mimic joints (dependent coordinates) are not supported; select a chain "
            "that excludes it, e.g. --tip " +
            sj.parent + ", or remove the <mimic> element to treat it as an independent joint");
  }

  Placement pl;
  const int oe = scan_.child(sj.element, "origin");
  const SourceLoc oloc = loc_of(oe >= 0 ? oe : sj.element);
  std::string rpy;
  if (oe >= 0)
    if (const std::string* r = scan_.at(oe).attr("rpy")) rpy = *r;
  Mat3d R;
  pl.R = rotation(rpy, oloc, jlabel + " origin", R, model);
  const urdf::Vector3& p = joint->parent_to_joint_origin_transform.position;
  pl.p = {Expr(number_text(p.x), oloc), Expr(number_text(p.y), oloc), Expr(number_text(p.z), oloc)};

  const int ae = scan_.child(sj.element, "axis");
  const SourceLoc aloc = loc_of(ae >= 0 ? ae : sj.element);
  if (out.joint == JointType::Fixed) {
    pl.axis = {Expr("0", aloc), Expr("0", aloc), Expr("0", aloc)};
  } else {
    const double a[3] = {joint->axis.x, joint->axis.y, joint->axis.z};
    const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(norm > 1e-9) || !std::isfinite(norm))
      throw InputError(aloc, jlabel + " has the axis (" + short_number(a[0]) + ", " +
                                 short_number(a[1]) + ", " + short_number(a[2]) +
                                 "), which has no direction; give a nonzero "
                                 "axis such as <axis xyz=\"0 0 1\"/>");
    for (int k = 0; k < 3; ++k) {
      const double u = a[k] / norm;
      const double v = snapped(u);
      if (v != u)
        model.notes.push_back(at_line(aloc) + jlabel + " axis[" + std::to_string(k) +
                              "] = " + short_number(u) + " snapped to " + number_text(v));
      pl.axis[k] = Expr(number_text(v), aloc);
    }
  }
  out.placement = pl;
  mass_properties(li, *link, out, model);
  if (joint->dynamics && (joint->dynamics->damping != 0 || joint->dynamics->friction != 0)) {
    const double damping = joint->dynamics->damping, friction = joint->dynamics->friction;
    const int de = scan_.child(sj.element, "dynamics");
    const SourceLoc dloc = loc_of(de >= 0 ? de : sj.element);
    const std::string written = "<dynamics damping=\"" + number_text(damping) + "\" friction=\"" +
                                number_text(friction) + "\">";
    if (!o_.urdf_friction || out.joint == JointType::Fixed) {
      model.notes.push_back(at_line(dloc) + jlabel + ": " + written + " ignored (" +
                            (out.joint == JointType::Fixed
                                 ? "a fixed joint does not move)"
                                 : "rigid-body dynamics; --urdf-friction loads it as joint "
                                   "friction)"));
    } else {
      if (!(damping >= 0) || !(friction >= 0) || !std::isfinite(damping) ||
          !std::isfinite(friction))
        throw InputError(dloc, jlabel + ": " + written +
                                   " cannot be joint friction: damping (viscous, N m s/rad or "
                                   "N s/m) and friction (Coulomb, N m or N) must be finite and "
                                   "not negative");
      std::string what;
      if (damping != 0) {
        out.terms.viscous = Expr(number_text(damping), dloc);
        what = "viscous friction " + number_text(damping);
      }
      if (friction != 0) {
        out.terms.coulomb = std::array<Expr, 2>{Expr(number_text(friction), dloc),
                                                Expr(number_text(-friction), dloc)};
        what += (what.empty() ? "" : " and ") + std::string("Coulomb friction +-") +
                number_text(friction);
      }
      model.notes.push_back(at_line(dloc) + jlabel + ": " + written + " loaded as " + what +
                            " (--urdf-friction)");
    }
  }
  model.links.push_back(std::move(out));
}

Model UrdfLoader::load() {
  Model model;
  model.source_file = o_.path;
  model.source_sha256 = sha256_hex(text_);
  model.convention = Convention::Modified;

  // Options that do not need urdfdom first.
  if (!o_.gravity.empty()) {
    if (o_.gravity.size() != 3)
      throw InputError(file_loc(),
                       "--gravity needs 3 values X,Y,Z (e.g. --gravity 0,0,-9.81), not " +
                           std::to_string(o_.gravity.size()));
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(o_.gravity[k]))
        throw InputError(file_loc(), "--gravity values must be finite numbers");
      model.gravity[k] = Expr(number_text(o_.gravity[k]), file_loc());
    }
  } else {
    model.gravity = {Expr("0", file_loc()), Expr("0", file_loc()), Expr("-9.81", file_loc())};
  }
  if (!o_.name.empty() && !is_usable_identifier(o_.name))
    throw InputError(file_loc(),
                     "--name '" + o_.name +
                         "' is not a usable C++ identifier; use letters, digits and '_', "
                         "not starting with a digit and not a C++ keyword (e.g. my_robot)");

  urdf_ = parse_with_urdfdom(model);
  model.name = o_.name.empty() ? identifier_from(urdf_->getName()) : o_.name;

  const std::vector<std::string> names = s_.link_names();
  auto find_link = [&](const std::string& name, const char* option) {
    const auto it = s_.link_index.find(name);
    if (it != s_.link_index.end()) return it->second;
    std::string msg = std::string("unknown ") + option + " link '" + name + "'";
    if (auto guess = closest(name, names)) msg += " (did you mean '" + *guess + "'?)";
    msg += "; links in this file: " + name_list(names);
    throw InputError(file_loc(), msg);
  };
  const int base = o_.base.empty() ? s_.root : find_link(o_.base, "--base");
  const int tip = o_.tip.empty() ? -1 : find_link(o_.tip, "--tip");
  const std::string& base_name = s_.links[base].name;
  if (tip >= 0) {
    bool below = false;
    std::vector<std::string> ancestors;
    for (int cur = tip; s_.links[cur].parent_joint >= 0;) {
      cur = s_.link_index.at(s_.joints[s_.links[cur].parent_joint].parent);
      ancestors.push_back(s_.links[cur].name);
      if (cur == base) {
        below = true;
        break;
      }
    }
    if (tip == base)
      throw InputError(
          loc_of(s_.links[tip].element),
          "--tip '" + o_.tip + "' is the base link itself; choose a tip below '" + base_name + "'");
    if (!below)
      throw InputError(
          loc_of(s_.links[tip].element),
          "--tip '" + o_.tip + "' is not below the base '" + base_name + "'" +
              (ancestors.empty() ? std::string(" (it is the root of the file)")
                                 : " (its ancestors are " + name_list(ancestors) + ")") +
              "; choose a tip in the subtree of '" + base_name + "' or another --base");
  }

  const std::vector<int> selected = select(base, tip);
  std::map<int, int> model_index;
  for (int li : selected) {
    add_link(li, model_index, model);
    model_index[li] = static_cast<int>(model.links.size()) - 1;
  }
  // A chain leaves out everything that is not on it, as KDL's getChain does; say so when a
  // rigidly attached (fixed-joint) body with mass is left out.
  if (tip >= 0) {
    const std::set<int> chosen(selected.begin(), selected.end());
    std::function<double(int)> fixed_mass = [&](int li) {
      const urdf::LinkConstSharedPtr l = urdf_->getLink(s_.links[li].name);
      double m = l && l->inertial ? l->inertial->mass : 0.0;
      for (int j : s_.links[li].child_joints)
        if (s_.joints[j].type == "fixed") m += fixed_mass(s_.link_index.at(s_.joints[j].child));
      return m;
    };
    for (int li : selected)
      for (int j : s_.links[li].child_joints) {
        const int child = s_.link_index.at(s_.joints[j].child);
        if (chosen.count(child) || s_.joints[j].type != "fixed") continue;
        const double m = fixed_mass(child);
        if (m > 0)
          model.notes.push_back(at_line(loc_of(s_.links[child].element)) + "link '" +
                                s_.links[child].name + "' (mass " + short_number(m) +
                                ", fixed to '" + s_.links[li].name +
                                "') is not on the chain and is left out; use --tip " +
                                s_.links[child].name + " to include it");
      }
  }
  if (model.dof() == 0) {
    const std::string what = tip >= 0 ? "the chain from '" + base_name + "' to '" + o_.tip + "'"
                                      : "the tree below '" + base_name + "'";
    throw InputError(loc_of(s_.links[tip >= 0 ? tip : base].element),
                     what +
                         " has no moving joints (revolute, continuous or prismatic); choose "
                         "another --base or --tip");
  }
  return model;
}

std::string read_file(const std::string& path) {
  const SourceLoc loc{path, 0, 0};
  std::error_code ec;
  const std::filesystem::path p(path);
  if (!std::filesystem::exists(p, ec))
    throw InputError(loc, "URDF file '" + path + "' does not exist; check the path");
  if (std::filesystem::is_directory(p, ec))
    throw InputError(loc, "'" + path + "' is a directory, not a URDF file; give the .urdf file");
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(loc, "cannot open URDF file '" + path + "'; check its permissions");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad())
    throw InputError(loc, "cannot read URDF file '" + path + "'; check its permissions");
  return bytes.str();
}

// ---------------------------------------------------------------------------------------------
// Export

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string comment_safe(std::string s) {
  for (size_t p; (p = s.find("--")) != std::string::npos;) s.replace(p, 2, "- -");
  return s;
}

// URDF rpy of a rotation matrix (R = Rz(y) Ry(p) Rx(r)).
std::array<double, 3> matrix_rpy(const Mat3d& R) {
  const double r20 = std::clamp(R[6], -1.0, 1.0);
  if (std::abs(r20) < 1.0 - 1e-12) {
    return {std::atan2(R[7], R[8]), std::asin(-r20), std::atan2(R[3], R[0])};
  }
  // Gimbal lock: pitch = -+pi/2, yaw folded into roll.
  const double half_pi = std::acos(0.0);
  if (r20 < 0) return {std::atan2(R[1], R[4]), half_pi, 0.0};
  return {std::atan2(-R[1], R[4]), -half_pi, 0.0};
}

class Exporter {
 public:
  explicit Exporter(const Model& m) : m_(m), sym_(m) {}
  std::string run();

 private:
  GiNaC::ex parse(const Expr& e, const std::string& field) const { return sym_.parse(e, field); }
  double num(const GiNaC::ex& e, const Expr& src, const std::string& field) const {
    const GiNaC::ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
      throw InputError(src.loc, field + " = '" + src.text +
                                    "' is not a number; URDF export needs numeric parameters only");
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  }
  double num(const Expr& e, const std::string& field) const {
    return num(parse(e, field), e, field);
  }
  std::string unique(const std::string& want) {
    std::string name = want;
    for (int k = 2; used_.count(name); ++k) name = want + "_" + std::to_string(k);
    used_.insert(name);
    return name;
  }
  static std::string triple(double a, double b, double c) {
    return number_text(a) + " " + number_text(b) + " " + number_text(c);
  }
  void joint(std::ostringstream& os, const std::string& name, JointType type,
             const std::string& parent, const std::string& child, const std::array<double, 3>& xyz,
             const std::array<double, 3>& rpy, const Link* terms_of) const;
  void link(std::ostringstream& os, const std::string& name, const Link* mass_of) const;

  const Model& m_;
  SymbolTable sym_;
  std::set<std::string> used_;
};

void Exporter::joint(std::ostringstream& os, const std::string& name, JointType type,
                     const std::string& parent, const std::string& child,
                     const std::array<double, 3>& xyz, const std::array<double, 3>& rpy,
                     const Link* terms_of) const {
  const char* t = type == JointType::Fixed       ? "fixed"
                  : type == JointType::Prismatic ? "prismatic"
                                                 : "continuous";
  os << "  <joint name=\"" << xml_escape(name) << "\" type=\"" << t << "\">\n";
  os << "    <parent link=\"" << xml_escape(parent) << "\"/>\n";
  os << "    <child link=\"" << xml_escape(child) << "\"/>\n";
  os << "    <origin xyz=\"" << triple(xyz[0], xyz[1], xyz[2]) << "\" rpy=\""
     << triple(rpy[0], rpy[1], rpy[2]) << "\"/>\n";
  if (type != JointType::Fixed) os << "    <axis xyz=\"0 0 1\"/>\n";
  if (type == JointType::Prismatic)
    os << "    <!-- the DH model has no joint limits; placeholder values -->\n"
          "    <limit effort=\"0\" velocity=\"0\" lower=\"-1000000\" upper=\"1000000\"/>\n";
  if (terms_of) {
    const JointTerms& jt = terms_of->terms;
    const std::string f = "link '" + terms_of->name + "' ";
    if (jt.viscous || jt.coulomb) {
      os << "    <dynamics damping=\""
         << number_text(jt.viscous ? num(*jt.viscous, f + "viscous") : 0.0) << "\"";
      if (jt.coulomb)
        os << " friction=\"" << number_text(num((*jt.coulomb)[0], f + "coulomb[0]")) << "\"";
      os << "/>\n";
      if (jt.coulomb)
        os << "    <!-- symdyn: Coulomb friction "
           << number_text(num((*jt.coulomb)[0], f + "coulomb[0]")) << " / "
           << number_text(num((*jt.coulomb)[1], f + "coulomb[1]"))
           << " (qd > 0 / qd < 0); URDF has one symmetric value -->\n";
    }
    if (jt.armature)
      os << "    <!-- symdyn: armature " << number_text(num(*jt.armature, f + "armature"))
         << " (link side) is not representable in URDF and is omitted -->\n";
  }
  os << "  </joint>\n";
}

void Exporter::link(std::ostringstream& os, const std::string& name, const Link* l) const {
  if (!l) {
    os << "  <link name=\"" << xml_escape(name) << "\"/>\n";
    return;
  }
  const std::string f = "link '" + l->name + "' ";
  const double mass = num(l->mass, f + "mass");
  const double c[3] = {num(l->com[0], f + "com"), num(l->com[1], f + "com"),
                       num(l->com[2], f + "com")};
  const Inertia& I = l->inertia;
  const double in[6] = {num(I.ixx, f + "ixx"), num(I.ixy, f + "ixy"), num(I.ixz, f + "ixz"),
                        num(I.iyy, f + "iyy"), num(I.iyz, f + "iyz"), num(I.izz, f + "izz")};
  bool empty = mass == 0 && c[0] == 0 && c[1] == 0 && c[2] == 0;
  for (double v : in) empty = empty && v == 0;
  if (empty) {
    os << "  <link name=\"" << xml_escape(name) << "\"/>\n";
    return;
  }
  os << "  <link name=\"" << xml_escape(name) << "\">\n"
     << "    <inertial>\n"
     << "      <origin xyz=\"" << triple(c[0], c[1], c[2]) << "\" rpy=\"0 0 0\"/>\n"
     << "      <mass value=\"" << number_text(mass) << "\"/>\n"
     << "      <inertia ixx=\"" << number_text(in[0]) << "\" ixy=\"" << number_text(in[1])
     << "\" ixz=\"" << number_text(in[2]) << "\" iyy=\"" << number_text(in[3]) << "\" iyz=\""
     << number_text(in[4]) << "\" izz=\"" << number_text(in[5]) << "\"";
  // A published parameter set that violates the triangle inequality (loaded from YAML with
  // allow_nonphysical_inertia) is marked so that loading the URDF back accepts it.
  const auto ev = symmetric_eigenvalues(
      {{{in[0], in[1], in[2]}, {in[1], in[3], in[4]}, {in[2], in[4], in[5]}}});
  double scale = 0;
  for (double v : in) scale = std::max(scale, std::abs(v));
  if (mass > 0 && ev[2] > ev[0] + ev[1] + 1e-12 * scale)
    os << " " << kAllowNonphysical << "=\"true\"";
  os << "/>\n"
     << "    </inertial>\n"
     << "  </link>\n";
}

std::string Exporter::run() {
  const SourceLoc file{m_.source_file, 0, 0};
  if (m_.has_symbolic_parameters()) {
    std::vector<std::string> names;
    for (const auto& p : m_.parameters)
      if (p.symbolic()) names.push_back(p.name);
    throw InputError(names.empty() ? file : m_.parameters.front().loc,
                     "URDF export needs numeric parameters; symbolic: " + name_list(names) +
                         "; give them values under 'parameters:' (e.g. '" + names.front() +
                         ": 0.5')");
  }
  for (const Link& l : m_.links)
    if (!l.dh)
      throw InputError(l.loc,
                       "link '" + l.name + "' has no DH row; URDF export takes a DH (YAML) model");
  for (size_t i = 0; i < m_.links.size(); ++i)
    if (m_.links[i].parent != static_cast<int>(i) - 1)
      throw InputError(m_.links[i].loc, "URDF export takes a serial DH chain");

  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n";
  os << "<!-- Generated by symdyn " << SYMDYN_VERSION << " from "
     << comment_safe(std::filesystem::path(m_.source_file).filename().string()) << " (sha256 "
     << m_.source_sha256 << ").\n";
  os << "     DH convention: "
     << (m_.convention == Convention::Modified ? "modified (Craig)" : "standard")
     << ". Each joint moves about/along z of its child link frame.\n";
  const double g[3] = {num(m_.gravity[0], "gravity[0]"), num(m_.gravity[1], "gravity[1]"),
                       num(m_.gravity[2], "gravity[2]")};
  os << "     Gravity (not part of URDF): " << triple(g[0], g[1], g[2]) << " -->\n";
  os << "<robot name=\"" << xml_escape(m_.name) << "\" xmlns:symdyn=\"urn:symdyn\">\n";

  for (const Link& l : m_.links) used_.insert(l.name);
  std::string parent = unique("base_link");
  link(os, parent, nullptr);

  for (size_t i = 0; i < m_.links.size(); ++i) {
    const Link& l = m_.links[i];
    const std::string f = "link '" + l.name + "' ";
    const GiNaC::ex alpha = parse(l.dh->alpha, f + "alpha"), a = parse(l.dh->a, f + "a"),
                    d = parse(l.dh->d, f + "d"), theta = parse(l.dh->theta, f + "theta");
    const double alpha_v = num(alpha, l.dh->alpha, f + "alpha"), a_v = num(a, l.dh->a, f + "a"),
                 d_v = num(d, l.dh->d, f + "d"), theta_v = num(theta, l.dh->theta, f + "theta");
    // sin/cos evaluated exactly first, so that alpha = pi/2 gives exact 0 and 1.
    const double ca = num(GiNaC::cos(alpha), l.dh->alpha, f + "cos(alpha)"),
                 sa = num(GiNaC::sin(alpha), l.dh->alpha, f + "sin(alpha)"),
                 ct = num(GiNaC::cos(theta), l.dh->theta, f + "cos(theta)"),
                 st = num(GiNaC::sin(theta), l.dh->theta, f + "sin(theta)");
    const std::string jname =
        unique(l.joint_name.empty() ? "joint" + std::to_string(i + 1) : l.joint_name);
    if (m_.convention == Convention::Modified) {
      // ^{i-1}_iT = Rx(alpha) Dx(a) Rz(theta) Dz(d) = [that at q = 0] Rz(q) or Dz(q): the whole
      // constant transform is the origin, the joint is about/along z of {i}.
      const std::array<double, 3> xyz = {a_v, -sa * d_v, ca * d_v};
      std::array<double, 3> rpy;
      if (theta_v == 0)
        rpy = {alpha_v, 0, 0};
      else if (alpha_v == 0)
        rpy = {0, 0, theta_v};
      else
        rpy = matrix_rpy({ct, -st, 0, ca * st, ca * ct, -sa, sa * st, sa * ct, ca});
      joint(os, jname, l.joint, parent, l.name, xyz, rpy, &l);
      link(os, l.name, &l);
      parent = l.name;
    } else {
      // ^{i-1}_iT = Rz(theta) Dz(d) Dx(a) Rx(alpha). The joint moves about/along z_{i-1}, so the
      // moving child is the joint frame J_i = {i-1} Rz(theta) Dz(d) (massless) and the DH frame
      // {i} = J_i Dx(a) Rx(alpha) hangs from it by a fixed joint, carrying the link's mass as
      // given. Loading merges the fixed link into J_i.
      const std::string jframe = unique(l.name + "_joint_frame");
      joint(os, jname, l.joint, parent, jframe, {0, 0, d_v}, {0, 0, theta_v}, &l);
      link(os, jframe, nullptr);
      joint(os, unique(jname + "_dh"), JointType::Fixed, jframe, l.name, {a_v, 0, 0},
            {alpha_v, 0, 0}, nullptr);
      link(os, l.name, &l);
      parent = l.name;
    }
  }
  os << "</robot>\n";
  return os.str();
}

}  // namespace

Model load_urdf_model(const LoadOptions& o) {
  return load_urdf_model_from_string(read_file(o.path), o);
}

Model load_urdf_model_from_string(const std::string& text, const LoadOptions& o) {
  UrdfLoader loader(o, text);
  return loader.load();
}

std::string export_urdf(const Model& model) {
  Exporter e(model);
  return e.run();
}

}  // namespace symdyn
