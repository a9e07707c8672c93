// `symdyn report`: the HTML page (see symdyn/report.hpp for what it holds and why).

#include "symdyn/report.hpp"

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <set>

#include "latex_html.hpp"
#include "svg.hpp"
#include "symdyn/codegen.hpp"
#include "symdyn/emit.hpp"
#include "symdyn/error.hpp"
#include "symdyn/identify.hpp"
#include "symdyn/inspect.hpp"
#include "symdyn/kinematics.hpp"
#include "symdyn/load.hpp"
#include "symdyn/printer.hpp"
#include "symdyn/runtime/newton_euler.hpp"
#include "symdyn/symbols.hpp"
#include "symdyn/trig.hpp"

namespace symdyn {

namespace {

using report::escape_html;
using report::fixed;
using report::Formulas;
using report::sig;

constexpr double kPi = 3.14159265358979323846;
// Above this size of the expanded `inspect --steps` LaTeX, the derivation is shown in the named
// form (see report_html).
constexpr size_t kDerivationBytes = 64 * 1024;

std::string idx(int i) { return std::to_string(i + 1); }

// Default values of symbolic parameters for the drawing and the plots.
double default_value(const std::string& name) { return name == "g" ? 9.81 : 1.0; }

// A model scalar as a table cell: a number (angles in degrees), or the expression typeset.
class Cells {
 public:
  Cells(const SymbolTable& sym, const Printer& pr, Formulas& f) : sym_(sym), pr_(pr), f_(f) {}
  std::string operator()(const Expr& e, bool angle = false) const {
    const GiNaC::ex v = sym_.parse(e, "report");
    const GiNaC::ex n = v.evalf();
    if (GiNaC::is_a<GiNaC::numeric>(n) && GiNaC::ex_to<GiNaC::numeric>(n).is_real()) {
      const double d = GiNaC::ex_to<GiNaC::numeric>(n).to_double();
      if (angle) return sig(d * 180 / kPi, 6) + "°";
      return sig(d, 6);
    }
    return f_.inline_math(angle ? pr_.print(v) + "\\ \\text{rad}" : pr_.print(v));
  }

 private:
  const SymbolTable& sym_;
  const Printer& pr_;
  Formulas& f_;
};

std::string convention_text(const Model& m) {
  if (m.links.empty() || !m.links[0].dh) return "URDF";
  return m.convention == Convention::Modified ? "modified DH (Craig)" : "standard DH";
}

std::string joint_text(JointType t) {
  return t == JointType::Revolute ? "revolute" : t == JointType::Prismatic ? "prismatic" : "fixed";
}

// Joint ranges for the sweeps: a URDF's <limit> where it has one, else all the way round for a
// revolute joint and 0 to 1 m for a prismatic one.
struct Range {
  double lo, hi;
  bool from_file;
};

std::vector<Range> joint_ranges(const Model& model, const rt::Tree<double>& tree) {
  std::vector<Range> out;
  urdf::ModelInterfaceSharedPtr urdf;
  if (is_urdf_path(model.source_file)) {
    const auto level = console_bridge::getLogLevel();
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    try {
      urdf = urdf::parseURDFFile(model.source_file);
    } catch (const std::exception&) {
      urdf.reset();
    }
    console_bridge::setLogLevel(level);
  }
  for (const auto& b : tree.bodies) {
    Range r = b.kind == rt::JointKind::Revolute ? Range{-kPi, kPi, false} : Range{0, 1, false};
    if (urdf) {
      for (const auto& l : model.links) {
        if (l.name != b.name || l.joint_name.empty()) continue;
        const auto j = urdf->getJoint(l.joint_name);
        if (j && j->limits && j->type != urdf::Joint::CONTINUOUS && j->limits->lower < j->limits->upper)
          r = {j->limits->lower, j->limits->upper, true};
      }
    }
    out.push_back(r);
  }
  return out;
}

// ---- model section ----------------------------------------------------------------------

std::string inertial_table(const Model& model, const Cells& cell, Formulas& f) {
  bool terms = false;
  for (const auto& l : model.links) terms = terms || !l.terms.empty();
  std::string out = "<table class=\"params\">\n<tr><th>link</th><th>mass (kg)</th><th>centre of mass " +
                    f.inline_math("{}^{i}P_{C_i}") +
                    " (m)</th><th>" + f.inline_math("I_{xx}") + "</th><th>" + f.inline_math("I_{yy}") +
                    "</th><th>" + f.inline_math("I_{zz}") + "</th><th>" + f.inline_math("I_{xy}") +
                    "</th><th>" + f.inline_math("I_{xz}") + "</th><th>" + f.inline_math("I_{yz}") +
                    "</th>";
  if (terms) out += "<th>armature (kg·m² or kg)</th><th>viscous</th><th>Coulomb +, −</th>";
  out += "</tr>\n";
  for (const auto& l : model.links) {
    out += "<tr><td>" + escape_html(l.name) + "</td><td>" + cell(l.mass) + "</td><td>[" + cell(l.com[0]) +
           ", " + cell(l.com[1]) + ", " + cell(l.com[2]) + "]</td>";
    for (const Expr* e : {&l.inertia.ixx, &l.inertia.iyy, &l.inertia.izz, &l.inertia.ixy,
                          &l.inertia.ixz, &l.inertia.iyz})
      out += "<td>" + cell(*e) + "</td>";
    if (terms) {
      out += "<td>" + (l.terms.armature ? cell(*l.terms.armature) : "") + "</td><td>" +
             (l.terms.viscous ? cell(*l.terms.viscous) : "") + "</td><td>" +
             (l.terms.coulomb ? cell((*l.terms.coulomb)[0]) + ", " + cell((*l.terms.coulomb)[1]) : "") +
             "</td>";
    }
    out += "</tr>\n";
  }
  out += "</table>\n<p class=\"note\">Inertia tensors (kg·m²) are about the centre of mass, in the "
         "link frame; the centre of mass is in the link frame {i}.";
  if (terms)
    out += " Joint terms are link-side (a motor's G² J<sub>m</sub>, G² B, |G| T<sub>c</sub>); "
           "viscous in N·m·s/rad (N·s/m), Coulomb in N·m (N).";
  return out + "</p>\n";
}

std::string dh_table(const Model& model, const SymTree& tree, const Printer& pr, const Cells& cell,
                     Formulas& f) {
  const bool modified = model.convention == Convention::Modified;
  std::string out = "<table class=\"dh\">\n<tr><th>i</th><th>link</th><th>joint</th>";
  for (const char* h : modified ? std::vector<const char*>{"\\alpha_{i-1}", "a_{i-1}", "d_i", "\\theta_i"}
                                : std::vector<const char*>{"\\theta_i", "d_i", "a_i", "\\alpha_i"})
    out += "<th>" + f.inline_math(h) + "</th>";
  out += "<th>variable</th></tr>\n";
  int joint = 0;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const Link& l = model.links[i];
    const DhParams& d = *l.dh;
    std::string var;
    if (l.joint != JointType::Fixed && joint < tree.dof()) {
      const GiNaC::ex& offset = tree.bodies[joint].offset;
      const std::string q = "q_{" + std::to_string(++joint) + "}";
      std::string rhs = q;
      if (!offset.is_zero()) {
        const std::string o = pr.print(offset);
        rhs += o[0] == '-' ? " " + o : " + " + o;
      }
      var = f.inline_math((l.joint == JointType::Revolute ? "\\theta_{" : "d_{") + std::to_string(i + 1) +
                          "} = " + rhs);
    }
    out += "<tr><td>" + std::to_string(i + 1) + "</td><td>" + escape_html(l.name) + "</td><td>" +
           joint_text(l.joint) + "</td>";
    if (modified)
      out += "<td>" + cell(d.alpha, true) + "</td><td>" + cell(d.a) + "</td><td>" + cell(d.d) +
             "</td><td>" + cell(d.theta, true) + "</td>";
    else
      out += "<td>" + cell(d.theta, true) + "</td><td>" + cell(d.d) + "</td><td>" + cell(d.a) +
             "</td><td>" + cell(d.alpha, true) + "</td>";
    out += "<td>" + var + "</td></tr>\n";
  }
  out += "</table>\n<p class=\"note\">Lengths in m, angles in degrees (symbolic ones in radians). ";
  out += modified ? "Modified DH (Craig): " + f.inline_math("{}^{i-1}_{i}T = R_X(\\alpha_{i-1})\\,D_X(a_{i-1})\\,R_Z(\\theta_i)\\,D_Z(d_i)") + "."
                  : "Standard DH: " + f.inline_math("{}^{i-1}_{i}T = R_Z(\\theta_i)\\,D_Z(d_i)\\,D_X(a_i)\\,R_X(\\alpha_i)") +
                        "; the drawing and the equations use the joint frames " +
                        f.inline_math("\\{i-1\\}\\,R_Z(\\theta_i)\\,D_Z(d_i)") + ".";
  return out + "</p>\n";
}

std::string urdf_tree(const Model& model, const Cells& cell) {
  std::vector<std::vector<int>> children(model.links.size());
  std::vector<int> roots;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const int p = model.links[i].parent;
    (p < 0 ? roots : children[p]).push_back(static_cast<int>(i));
  }
  std::string out;
  std::function<void(int)> node = [&](int i) {
    const Link& l = model.links[i];
    out += "<li><b>" + escape_html(l.name) + "</b>";
    if (!l.joint_name.empty() || l.placement) {
      out += " ← joint <code>" + escape_html(l.joint_name) + "</code> (" + joint_text(l.joint) + ")";
      if (l.placement) {
        const Placement& pl = *l.placement;
        out += ", origin [" + cell(pl.p[0]) + ", " + cell(pl.p[1]) + ", " + cell(pl.p[2]) + "] m";
        if (l.joint != JointType::Fixed)
          out += ", axis [" + cell(pl.axis[0]) + ", " + cell(pl.axis[1]) + ", " + cell(pl.axis[2]) + "]";
      }
    }
    out += ", mass " + cell(l.mass) + " kg";
    if (!children[i].empty()) {
      out += "\n<ul>\n";
      for (int c : children[i]) node(c);
      out += "</ul>\n";
    }
    out += "</li>\n";
  };
  out += "<ul class=\"tree\">\n<li><b>base</b> {0}\n<ul>\n";
  for (int r : roots) node(r);
  out += "</ul></li></ul>\n<p class=\"note\">Fixed joints are merged into their parent for the "
         "dynamics (masses add, inertias combine exactly).</p>\n";
  return out;
}

// ---- equations and derivation -------------------------------------------------------------

std::string paragraph_html(const report::Paragraph& p, Formulas& f, const std::string& level) {
  std::string out;
  if (!p.title.empty()) out += "<" + level + ">" + report::text_html(p.title, f) + "</" + level + ">\n";
  for (const auto& piece : p.pieces) out += report::piece_html(piece, f);
  for (const auto& s : p.subs) {
    out += "<h4>" + report::text_html(s.title, f) + "</h4>\n";
    for (const auto& piece : s.pieces) out += report::piece_html(piece, f);
  }
  return out;
}

bool is_derivation(const std::string& title) {
  return title.rfind("Outward iteration", 0) == 0 || title.rfind("Inward iteration", 0) == 0 ||
         title.rfind("Newton--Euler", 0) == 0;
}

// The derivation: the expanded form's outward and inward paragraphs, split into one <details>
// per link (the rows of a link start with its superscript {}^{i}); the named form's Newton-Euler
// paragraph already has a subparagraph per link and pass.
std::string derivation_html(const report::Fragment& frag, const rt::Tree<double>& tree, Formulas& f) {
  std::string out;
  for (const auto& p : frag.paragraphs) {
    if (!is_derivation(p.title)) continue;
    out += "<h3>" + report::text_html(p.title, f) + "</h3>\n";
    if (!p.subs.empty()) {
      for (const auto& piece : p.pieces) out += report::piece_html(piece, f);
      for (const auto& s : p.subs) {
        out += "<details><summary>" + report::text_html(s.title, f) + "</summary>\n";
        for (const auto& piece : s.pieces) out += report::piece_html(piece, f);
        out += "</details>\n";
      }
      continue;
    }
    const bool outward = p.title.rfind("Outward", 0) == 0;
    for (const auto& piece : p.pieces) {
      if (piece.kind != report::Piece::Display) {
        out += report::piece_html(piece, f);
        continue;
      }
      // Group the rows by link.
      std::vector<std::pair<int, std::vector<std::string>>> groups;
      for (const std::string& row : report::align_rows(piece.tex)) {
        int link = -1;
        if (row.rfind("{}^{", 0) == 0) link = std::atoi(row.c_str() + 4);
        if (groups.empty() || groups.back().first != link) groups.push_back({link, {}});
        groups.back().second.push_back(row);
      }
      for (const auto& [link, rows] : groups) {
        std::string title = link >= 1 && link <= tree.dof()
                                ? fmt::format("Link {} ({}), {}", link, tree.bodies[link - 1].name,
                                              outward ? "outward" : "inward")
                                : std::string(outward ? "outward" : "inward");
        out += "<details><summary>" + escape_html(title) + "</summary>\n" +
               f.display(report::align_block(rows)) + "</details>\n";
      }
    }
  }
  return out;
}

// ---- generated code ----------------------------------------------------------------------

// report --regressor: the base-parameter formulas of `generate --regressor`'s header, from the
// same printer as `inspect --base-parameters --format latex`, read back like the equations.
std::string base_parameters_section(const Model& model, bool regressor, Formulas& f) {
  if (!regressor) return "";
  const report::Fragment frag =
      report::parse_fragment(identify::print_base_parameters(model, identify::Format::Latex));
  std::string out = "<h3>Base parameters (<code>symdyn generate --regressor</code>)</h3>\n";
  for (const auto& piece : frag.preamble) out += report::piece_html(piece, f);
  for (const auto& p : frag.paragraphs) {
    if (!p.title.empty()) out += "<h4>" + report::text_html(p.title, f) + "</h4>\n";
    for (const auto& piece : p.pieces) out += report::piece_html(piece, f);
    for (const auto& sub : p.subs) {
      out += "<h4>" + report::text_html(sub.title, f) + "</h4>\n";
      for (const auto& piece : sub.pieces) out += report::piece_html(piece, f);
    }
  }
  return out;
}

std::string code_html(const Model& model, const GeneratedModel& g, bool regressor, Formulas& f) {
  std::string out = "<table class=\"ops\">\n<tr><th>function</th><th>mul</th><th>add</th><th>div</th>"
                    "<th>sin/cos</th><th>sqrt</th></tr>\n";
  for (const auto& fn : g.functions)
    out += fmt::format("<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                       fn.name, fn.ops.mul + fn.sum_ops.mul, fn.ops.add + fn.sum_ops.add, fn.ops.div,
                       fn.ops.trig, fn.ops.sqrt);
  out += "</table>\n";
  out += "<p class=\"note\">Operations of each function from q (what <code>symdyn generate --stats</code> "
         "prints and the header's banner states).</p>\n";
  out += "<dl class=\"facts\">\n";
  out += "<dt>header</dt><dd><code>" + escape_html(header_file_name(g)) + "</code>, namespace <code>" +
         escape_html(g.ns) + "</code>, written by <code>symdyn generate " +
         escape_html(model.source_file) + " --out DIR</code></dd>\n";
  out += "<dt>generator</dt><dd>symdyn " SYMDYN_VERSION "</dd>\n";
  out += "<dt>model file</dt><dd><code>" +
         escape_html(std::filesystem::path(model.source_file).filename().string()) + "</code></dd>\n";
  out += "<dt>model sha256</dt><dd><code id=\"sha256\">" + escape_html(g.source_sha256) + "</code></dd>\n";
  out += "</dl>\n";
  return out + base_parameters_section(model, regressor, f);
}

// ---- plots --------------------------------------------------------------------------------

std::string plots_html(const Model& model, const rt::Tree<double>& tree,
                       const std::map<std::string, double>& values, int samples) {
  const int n = tree.dof();
  const std::vector<Range> ranges = joint_ranges(model, tree);
  std::string out;
  // Potential energy U(q) = -sum m_i g . p_Ci, for the check G = dU/dq.
  auto potential = [&](const std::vector<double>& q) {
    const auto pose = report::forward_kinematics(tree, q);
    double U = 0;
    for (int i = 0; i < n; ++i) {
      const auto c = rt::mul(pose[i].R, tree.bodies[i].com);
      const std::array<double, 3> p{pose[i].o[0] + c[0], pose[i].o[1] + c[1], pose[i].o[2] + c[2]};
      U -= tree.bodies[i].mass * rt::dot(tree.gravity, p);
    }
    return U;
  };
  rt::NewtonEulerOptions no_gravity;
  no_gravity.gravity = false;
  const std::vector<double> zero(n, 0.0);
  double min_pivot = 1e300, max_g = 0, max_dU = 0;
  bool pd = true;
  std::string not_pd;
  std::string plots;
  for (int j = 0; j < n; ++j) {
    const bool rev = tree.bodies[j].kind == rt::JointKind::Revolute;
    report::Plot G, M;
    const std::string qj = "q" + subscript(idx(j));
    G.title = fmt::format("G(q), {} swept, other joints at 0", qj);
    M.title = fmt::format("diagonal of M(q), {} swept", qj);
    G.xlabel = M.xlabel = qj + (rev ? " (degrees)" : " (m)");
    const double span_deg = (ranges[j].hi - ranges[j].lo) * 180 / kPi;
    if (rev) G.x_step = M.x_step = span_deg >= 270 ? 90 : span_deg >= 90 ? 45 : 0;
    G.ylabel = "G (N·m, or N for a prismatic joint)";
    M.ylabel = "Mᵢᵢ (kg·m², or kg)";
    for (int i = 0; i < n; ++i) {
      const bool ri = tree.bodies[i].kind == rt::JointKind::Revolute;
      G.series.push_back({"G" + subscript(idx(i)) + (ri ? " N·m" : " N"), {}});
      M.series.push_back({"M" + subscript(idx(i) + idx(i)) + (ri ? " kg·m²" : " kg"), {}});
    }
    for (int k = 0; k < samples; ++k) {
      const double x = ranges[j].lo + (ranges[j].hi - ranges[j].lo) * k / (samples - 1);
      std::vector<double> q(n, 0.0);
      q[j] = x;
      G.x.push_back(rev ? x * 180 / kPi : x);
      std::vector<double> g(n), Mm(n * n);
      rt::rnea(tree, q.data(), zero.data(), zero.data(), g.data());
      for (int c = 0; c < n; ++c) {
        std::vector<double> e(n, 0.0), col(n);
        e[c] = 1;
        rt::rnea(tree, q.data(), zero.data(), e.data(), col.data(), no_gravity);
        for (int r = 0; r < n; ++r) Mm[r * n + c] = col[r];
      }
      for (int i = 0; i < n; ++i) {
        G.series[i].y.push_back(g[i]);
        M.series[i].y.push_back(Mm[i * n + i]);
        max_g = std::max(max_g, std::fabs(g[i]));
        // dU/dq_i by central differences.
        const double h = 1e-6;
        std::vector<double> qp = q, qm = q;
        qp[i] += h, qm[i] -= h;
        max_dU = std::max(max_dU, std::fabs((potential(qp) - potential(qm)) / (2 * h) - g[i]));
      }
      // Cholesky of the symmetrized M: positive definite iff every pivot is positive.
      std::vector<double> L(n * n, 0.0);
      for (int c = 0; c < n && pd; ++c) {
        double d = 0.5 * (Mm[c * n + c] + Mm[c * n + c]);
        for (int k2 = 0; k2 < c; ++k2) d -= L[c * n + k2] * L[c * n + k2];
        min_pivot = std::min(min_pivot, d);
        if (!(d > 0)) {
          pd = false;
          not_pd = fmt::format("{} = {}", qj, rev ? sig(x * 180 / kPi) + "°" : sig(x) + " m");
          break;
        }
        L[c * n + c] = std::sqrt(d);
        for (int r = c + 1; r < n; ++r) {
          double s = 0.5 * (Mm[r * n + c] + Mm[c * n + r]);
          for (int k2 = 0; k2 < c; ++k2) s -= L[r * n + k2] * L[c * n + k2];
          L[r * n + c] = s / L[c * n + c];
        }
      }
    }
    M.x = G.x;
    plots += "<div class=\"plots\">\n" + report::line_plot(G) + report::line_plot(M) + "</div>\n";
  }
  const int configs = n * samples;
  out += "<ul class=\"checks\">\n";
  if (pd)
    out += fmt::format("<li class=\"ok\">M(q) is positive definite at all {} swept configurations "
                       "(smallest Cholesky pivot {}).</li>\n", configs, sig(min_pivot));
  else
    out += "<li class=\"bad\">M(q) is NOT positive definite at " + escape_html(not_pd) +
           " (other joints at 0): check the masses and inertias.</li>\n";
  const double rel = max_dU / std::max(1.0, max_g);
  out += fmt::format("<li class=\"{}\">G(q) = ∂U/∂q, with U = −Σ mᵢ g·p<sub>Cᵢ</sub> the potential "
                     "energy, at all {} swept configurations: largest difference {} (central "
                     "differences; max |G| = {}).</li>\n",
                     rel < 1e-5 ? "ok" : "bad", configs, sig(max_dU, 2), sig(max_g));
  out += "</ul>\n";
  std::string range_note = "Each joint is swept over ";
  bool any_file = false;
  for (const auto& r : ranges) any_file = any_file || r.from_file;
  range_note += any_file ? "its URDF limits (−180° to 180° for a joint without, 0 to 1 m for a prismatic one)"
                         : "−180° to 180° (revolute) or 0 to 1 m (prismatic)";
  range_note += fmt::format(", {} samples, the other joints at 0; G(q) from the numeric "
                            "Newton–Euler with q̇ = q̈ = 0, Mᵢᵢ with q̇ = 0, q̈ = eᵢ and no gravity "
                            "(armature included).", samples);
  out += "<p class=\"note\">" + escape_html(range_note);
  if (!values.empty()) {
    out += " Symbolic parameters are set to ";
    bool first = true;
    for (const auto& p : model.parameters) {
      if (!p.symbolic()) continue;
      out += (first ? "" : ", ") + escape_html(p.name) + " = " + sig(values.at(p.name), 6);
      first = false;
    }
    out += " (SI units; defaults g = 9.81, others 1; change them with <code>--set NAME=VALUE</code>).";
  }
  out += "</p>\n";
  return out + plots;
}

const char* const kStyle = R"(
body { font-family: "DejaVu Sans", "Helvetica Neue", Arial, sans-serif; margin: 0 auto; max-width: 1180px; padding: 0 18px 40px; color: #1b1b1b; line-height: 1.45; }
h1 { font-size: 1.6em; margin: 18px 0 4px; }
h2 { border-bottom: 2px solid #ddd; padding-bottom: 3px; margin-top: 34px; }
h3 { margin: 20px 0 6px; } h4 { margin: 14px 0 4px; }
nav a { margin-right: 14px; }
table { border-collapse: collapse; margin: 8px 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: left; vertical-align: middle; }
th { background: #f3f3f3; }
table.ops td:not(:first-child), table.ops th:not(:first-child) { text-align: right; }
.note { color: #555; font-size: 0.9em; }
.tex.d { overflow-x: auto; overflow-y: hidden; padding: 2px 0; }
.views, .plots { display: flex; flex-wrap: wrap; gap: 14px; }
figure.view { margin: 0; } figure.view figcaption { font-size: 0.85em; color: #555; }
details { border: 1px solid #ddd; border-radius: 4px; margin: 6px 0; padding: 2px 10px; }
summary { cursor: pointer; font-weight: bold; padding: 3px 0; }
ul.tree, ul.tree ul { list-style: none; padding-left: 18px; } ul.tree li { margin: 2px 0; }
ul.checks li.ok::marker { content: "✔ "; color: #2a8a2a; } ul.checks li.bad { color: #b00; font-weight: bold; }
ul.checks li.bad::marker { content: "✘ "; }
dl.facts { display: grid; grid-template-columns: max-content auto; gap: 2px 14px; }
dl.facts dt { font-weight: bold; } dl.facts dd { margin: 0; }
.katex-error { color: #b00; white-space: pre-wrap; }
pre.latex { white-space: pre-wrap; font-size: 0.8em; background: #f7f7f7; padding: 8px; }
)";

// Typesets the .tex elements; a formula KaTeX refuses is shown as its source in a .katex-error
// span (with the message as its title), so that the tests and the reader see it. Formulas
// inside a closed <details> (the derivation: most of a 6-joint arm's formulas) are typeset when
// it is first opened, so that the page shows at once.
const char* const kRender = R"JS(
(function () {
  var ok = 0, bad = 0;
  function typeset(root) {
    var els = root.querySelectorAll(".tex:not(.done)");
    for (var i = 0; i < els.length; ++i) {
      var el = els[i], tex = el.textContent;
      var closed = el.closest("details:not([open])");
      if (closed && closed !== root) continue;
      el.classList.add("done");
      try {
        katex.render(tex, el, {displayMode: el.classList.contains("d"), throwOnError: true,
                               maxExpand: 100000, strict: "error"});
        ++ok;
      } catch (e) {
        el.textContent = "";
        var s = document.createElement("span");
        s.className = "katex-error";
        s.title = String(e);
        s.textContent = tex;
        el.appendChild(s);
        ++bad;
      }
    }
    document.documentElement.setAttribute("data-katex-rendered", String(ok));
    document.documentElement.setAttribute("data-katex-errors", String(bad));
  }
  typeset(document);
  var ds = document.querySelectorAll("details");
  for (var i = 0; i < ds.length; ++i)
    ds[i].addEventListener("toggle", function (e) { if (e.target.open) typeset(e.target); });
})();
)JS";

}  // namespace

void parse_report_value(const std::string& item, std::map<std::string, double>& values) {
  const size_t eq = item.find('=');
  const std::string name = eq == std::string::npos ? "" : item.substr(0, eq);
  const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
  char* end = nullptr;
  const double v = value.empty() ? 0 : std::strtod(value.c_str(), &end);
  if (name.empty() || value.empty() || !end || *end != '\0' || !std::isfinite(v))
    throw InputError({"--set", 0, 0}, "'" + item +
                                          "' is not NAME=VALUE with a number, e.g. --set l1=0.5");
  values[name] = v;
}

std::string report_file_name(const Model& model) {
  std::string name = model.name.empty() ? "model" : model.name;
  for (char& ch : name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) ch = '_';
  return name + ".html";
}

std::string report_html(const Model& model, const ReportOptions& options, const KatexAssets& katex) {
  // Values of the symbolic parameters for the drawing and the plots.
  std::map<std::string, double> values;
  std::set<std::string> symbolic;
  for (const auto& p : model.parameters)
    if (p.symbolic()) symbolic.insert(p.name), values[p.name] = default_value(p.name);
  for (const auto& [name, v] : options.values) {
    if (!symbolic.count(name)) {
      std::string known;
      for (const auto& s : symbolic) known += (known.empty() ? "" : ", ") + s;
      throw InputError({"--set", 0, 0},
                       "'" + name + "' is not a symbolic parameter of '" + model.name + "'" +
                           (known.empty() ? " (it has none)" : "; its symbolic parameters are " + known));
    }
    values[name] = v;
  }

  const SymbolTable symbols(model);
  const SymTree tree = build_tree(model, symbols);
  const rt::Tree<double> num = numeric_tree(model, values);
  const Presentation pres(tree, symbols, inertial_parameters(model, symbols));
  const Printer pr(Style::Latex, pres.names());
  Formulas f;
  const Cells cell(symbols, pr, f);

  InspectOptions io;
  io.format = InspectFormat::Latex;
  const std::string latex = inspect(model, io);
  io.steps = true;
  std::string latex_steps = inspect(model, io);
  // A 6-joint arm's expanded derivation is several hundred KB of LaTeX (the PUMA 560's 360 KB:
  // its forces and moments are long polynomials), which takes KaTeX a long while to typeset;
  // past kDerivationBytes the page shows the derivation through named intermediates, which
  // `inspect` prints for large models (each quantity named once, over the previous ones).
  const size_t expanded_steps_bytes = latex_steps.size();
  const bool named_steps = expanded_steps_bytes > kDerivationBytes &&
                           latex_steps.find("% Equations through named intermediates") == std::string::npos;
  if (named_steps) {
    io.named_above = 0;
    latex_steps = inspect(model, io);
  }
  const report::Fragment eqs = report::parse_fragment(latex);
  const report::Fragment steps = report::parse_fragment(latex_steps);

  const std::string ns = is_valid_namespace(model.name) ? model.name : "robot";
  const GeneratedModel g = generate_model(model, symbols, tree, ns);

  const int n = tree.dof();
  std::string body;
  body += "<h1>" + escape_html(model.name) + "</h1>\n";
  body += fmt::format("<p>{} DOF, {}, from <code>{}</code>. Generated by <code>symdyn report</code> "
                      "(symdyn {}, KaTeX {}).</p>\n",
                      n, convention_text(model), escape_html(model.source_file), SYMDYN_VERSION,
                      escape_html(katex.version));
  body += "<nav><a href=\"#model\">Model</a><a href=\"#equations\">Equations</a>"
          "<a href=\"#derivation\">Derivation</a><a href=\"#code\">Generated code</a>"
          "<a href=\"#plots\">Plots</a><a href=\"#latex\">LaTeX source</a></nav>\n";

  // 1. The model.
  body += "<h2 id=\"model\">Model</h2>\n<dl class=\"facts\">\n";
  std::string joints;
  for (int i = 0; i < n; ++i)
    joints += (i ? ", " : "") + f.inline_math("q_{" + idx(i) + "}") + " " +
              (num.bodies[i].kind == rt::JointKind::Revolute ? "revolute" : "prismatic");
  body += "<dt>joints</dt><dd>" + joints + "</dd>\n";
  body += "<dt>gravity</dt><dd>[" + cell(model.gravity[0]) + ", " + cell(model.gravity[1]) + ", " +
          cell(model.gravity[2]) + "] m/s² in {0}</dd>\n";
  if (!symbolic.empty()) {
    std::string ps;
    for (const auto& p : model.parameters)
      if (p.symbolic())
        ps += (ps.empty() ? "" : ", ") + f.inline_math(pr.print(GiNaC::ex_to<GiNaC::symbol>(symbols.table().at(p.name))));
    body += "<dt>symbolic parameters</dt><dd>" + ps + "</dd>\n";
  }
  body += "</dl>\n";
  if (!model.links.empty() && model.links[0].dh) {
    body += "<h3>DH table</h3>\n" + dh_table(model, tree, pr, cell, f);
  } else {
    body += "<h3>Tree of links and joints</h3>\n" + urdf_tree(model, cell);
  }
  body += "<h3>Inertial parameters</h3>\n" + inertial_table(model, cell, f);
  body += "<h3>The arm at q = 0</h3>\n" + report::arm_drawing(num);
  body += "<p class=\"note\">Link frames {i} with their x (red), y (green) and z (blue) axes; joint "
          "axes dashed orange; centres of mass as discs (area proportional to the mass), dotted to "
          "their frame; grey bars join the frame origins; the arrow is gravity. An axis along the "
          "line of sight is a small circle.";
  if (!symbolic.empty()) body += " Symbolic parameters take the values given under Plots.";
  body += "</p>\n";

  // 2. The equations.
  body += "<h2 id=\"equations\">Equations</h2>\n";
  body += "<p class=\"note\">The output of <code>symdyn inspect " + escape_html(model.source_file) +
          " --format latex</code>, typeset.</p>\n";
  for (const auto& p : eqs.preamble) body += report::piece_html(p, f);
  for (const auto& p : eqs.paragraphs) body += paragraph_html(p, f, "h3");

  // 3. The derivation.
  body += "<h2 id=\"derivation\">Derivation</h2>\n";
  body += "<p class=\"note\">Newton–Euler link by link, outward then inward, as <code>symdyn "
          "inspect --format latex --steps</code> prints it; open a link to see its quantities.";
  if (named_steps)
    body += fmt::format(" The expanded derivation is {} KB of LaTeX, too long to read (and slow to "
                        "typeset); it is shown here through named intermediates, the form "
                        "<code>inspect</code> prints for large models: each quantity is named once, "
                        "over the names before it.", (expanded_steps_bytes + 512) / 1024);
  body += "</p>\n";
  body += derivation_html(steps, num, f);

  // 4. The generated code.
  body += "<h2 id=\"code\">Generated code</h2>\n" + code_html(model, g, options.regressor, f);

  // 5. Plots.
  body += "<h2 id=\"plots\">Plots</h2>\n" + plots_html(model, num, values, std::max(options.samples, 2));

  // Appendix: the LaTeX source as inspect prints it.
  body += "<h2 id=\"latex\">LaTeX source</h2>\n<details><summary>symdyn inspect " +
          escape_html(model.source_file) +
          " --format latex (an amsmath fragment)</summary>\n<pre class=\"latex\" id=\"latex-source\">" +
          escape_html(latex) + "</pre>\n</details>\n";

  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<meta name=\"generator\" content=\"symdyn " SYMDYN_VERSION "\">\n";
  page += fmt::format("<meta name=\"symdyn-formulas\" content=\"{}\">\n", f.count());
  page += "<title>" + escape_html(model.name) + ": symdyn report</title>\n";
  page += "<style>\n" + katex.css + "\n</style>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  page += body;
  page += "<script>\n" + katex.js + "\n</script>\n<script>" + kRender + "</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace symdyn
