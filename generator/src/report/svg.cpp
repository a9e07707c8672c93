#include "svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "symdyn/printer.hpp"
#include "symdyn/runtime/newton_euler.hpp"

namespace symdyn::report {

namespace {

using V3 = std::array<double, 3>;

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"};

V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
V3 times(double k, const V3& a) { return {k * a[0], k * a[1], k * a[2]}; }
double dot3(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross3(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
V3 column(const std::array<double, 9>& R, int c) { return {R[c], R[3 + c], R[6 + c]}; }

// An orthographic view: screen right and screen up as unit vectors of {0}.
struct View {
  std::string caption;
  V3 right, up;
  double x(const V3& p) const { return dot3(p, right); }
  double y(const V3& p) const { return dot3(p, up); }
};

std::string axis_name(const V3& v) {
  // v is +-e_k.
  for (int k = 0; k < 3; ++k)
    if (std::fabs(v[k]) > 0.5) return std::string(v[k] > 0 ? "+" : "−") + "XYZ"[k] + "₀";
  return "?";
}

}  // namespace

std::string escape_html(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s = s.substr(1);
  return s;
}

std::string sig(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

std::vector<Pose> forward_kinematics(const rt::Tree<double>& tree, const std::vector<double>& q) {
  std::vector<Pose> out(tree.bodies.size());
  for (size_t i = 0; i < tree.bodies.size(); ++i) {
    const auto& b = tree.bodies[i];
    rt::Mat3<double> R;
    rt::Vec3<double> P;
    rt::joint_transform(b, rt::joint_position(b, q[i]), R, P);
    if (b.parent < 0) {
      out[i].o = P;
      out[i].R = R;
    } else {
      const Pose& p = out[b.parent];
      out[i].o = add(p.o, rt::mul(p.R, P));
      out[i].R = rt::mul(p.R, R);
    }
  }
  return out;
}

std::string arm_drawing(const rt::Tree<double>& tree) {
  const int n = tree.dof();
  const std::vector<Pose> pose = forward_kinematics(tree, std::vector<double>(n, 0.0));
  std::vector<V3> com(n);
  double mmax = 0;
  for (int i = 0; i < n; ++i) {
    com[i] = add(pose[i].o, rt::mul(pose[i].R, tree.bodies[i].com));
    mmax = std::max(mmax, tree.bodies[i].mass);
  }
  // "Up" is against gravity (z without gravity); the front view looks across it, the top view
  // down along it.
  int up_axis = 2;
  double up_sign = 1;
  double gmax = 0;
  for (int k = 0; k < 3; ++k)
    if (std::fabs(tree.gravity[k]) > gmax) gmax = std::fabs(tree.gravity[k]), up_axis = k;
  if (gmax > 0) up_sign = tree.gravity[up_axis] > 0 ? -1 : 1;
  const int a = up_axis == 0 ? 1 : 0;
  V3 e_up{0, 0, 0}, e_a{0, 0, 0};
  e_up[up_axis] = up_sign;
  e_a[a] = 1;
  View front{"", e_a, e_up};
  front.caption = "front: seen from " + axis_name(cross3(e_a, e_up)) + ", " + axis_name(e_a) +
                  " to the right, " + axis_name(e_up) + " up";
  View top{"", e_a, cross3(e_up, e_a)};
  top.caption = "top: seen from " + axis_name(e_up) + ", " + axis_name(e_a) + " to the right, " +
                axis_name(top.up) + " up";

  // Size: the axes get a length relative to the arm's extent; both views share one scale.
  double extent = 0;
  std::vector<V3> points{{0, 0, 0}};
  for (int i = 0; i < n; ++i) points.push_back(pose[i].o), points.push_back(com[i]);
  for (const V3& p : points) extent = std::max(extent, std::sqrt(dot3(p, p)));
  if (extent < 1e-9) extent = 1;
  const double La = 0.12 * extent;  // frame axis length
  const double size = 340, margin = 34;
  double span = 0;
  struct Box { double x0, x1, y0, y1; };
  std::vector<Box> boxes;
  for (const View* v : {&front, &top}) {
    Box b{1e300, -1e300, 1e300, -1e300};
    for (const V3& p : points) {
      b.x0 = std::min(b.x0, v->x(p)), b.x1 = std::max(b.x1, v->x(p));
      b.y0 = std::min(b.y0, v->y(p)), b.y1 = std::max(b.y1, v->y(p));
    }
    b.x0 -= 1.6 * La, b.x1 += 1.6 * La, b.y0 -= 1.6 * La, b.y1 += 1.6 * La;
    span = std::max({span, b.x1 - b.x0, b.y1 - b.y0});
    boxes.push_back(b);
  }
  const double scale = (size - 2 * margin) / span;
  // Each view is as large as its content at the common scale (a flat arm gives a low view).

  std::string out;
  int vi = 0;
  for (const View* v : {&front, &top}) {
    const Box& b = boxes[vi++];
    const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1);
    const double w = size;
    const double h = std::max(150.0, std::min(size, scale * (b.y1 - b.y0) + 2 * margin));
    auto X = [&](const V3& p) { return w / 2 + scale * (v->x(p) - cx); };
    auto Y = [&](const V3& p) { return h / 2 - scale * (v->y(p) - cy); };
    auto line = [&](const V3& p, const V3& q, const std::string& attrs) {
      return fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>\n", fixed(X(p), 1),
                         fixed(Y(p), 1), fixed(X(q), 1), fixed(Y(q), 1), attrs);
    };
    out += fmt::format(
        "<figure class=\"view\"><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" "
        "height=\"{1}\" viewBox=\"0 0 {0} {1}\" role=\"img\" aria-label=\"{2}\">\n"
        "<rect x=\"0.5\" y=\"0.5\" width=\"{3}\" height=\"{4}\" fill=\"#fcfcfc\" stroke=\"#ccc\"/>\n",
        fixed(w, 0), fixed(h, 0), escape_html(v->caption), fixed(w - 1, 0), fixed(h - 1, 0));
    // Base: a hatched ground mark under {0}.
    const V3 o0{0, 0, 0};
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"16\" height=\"8\" fill=\"#bbb\"/>\n",
                       fixed(X(o0) - 8, 1), fixed(Y(o0) + 2, 1));
    // Links, frame origin to frame origin.
    for (int i = 0; i < n; ++i) {
      const int p = tree.bodies[i].parent;
      out += line(p < 0 ? o0 : pose[p].o, pose[i].o,
                  "stroke=\"#9a9a9a\" stroke-width=\"5\" stroke-linecap=\"round\"");
    }
    // Joint axes: dashed, through the frame origin.
    for (int i = 0; i < n; ++i) {
      const V3 ax = rt::mul(pose[i].R, tree.bodies[i].axis);
      out += line(add(pose[i].o, times(-1.5 * La, ax)), add(pose[i].o, times(1.5 * La, ax)),
                  "stroke=\"#e69500\" stroke-width=\"1.5\" stroke-dasharray=\"5,3\"");
    }
    // Frames {0} and {i}: x red, y green, z blue; an axis along the line of sight is a dot.
    auto frame = [&](const V3& o, const std::array<double, 9>& R, double len) {
      static const char* const colors[] = {"#d62728", "#2ca02c", "#1f4fd6"};
      for (int k = 0; k < 3; ++k) {
        const V3 e = column(R, k);
        const V3 tip = add(o, times(len, e));
        const double dx = X(tip) - X(o), dy = Y(tip) - Y(o);
        if (std::hypot(dx, dy) < 0.15 * len * scale)
          out += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"2.5\" fill=\"none\" stroke=\"{}\"/>\n",
                             fixed(X(o), 1), fixed(Y(o), 1), colors[k]);
        else
          out += line(o, tip, fmt::format("stroke=\"{}\" stroke-width=\"2\"", colors[k]));
      }
    };
    frame(o0, {1, 0, 0, 0, 1, 0, 0, 0, 1}, 0.8 * La);
    for (int i = 0; i < n; ++i) frame(pose[i].o, pose[i].R, La);
    // Centres of mass: discs with area proportional to the mass, joined to their frame.
    for (int i = 0; i < n; ++i) {
      if (tree.bodies[i].mass <= 0) continue;
      out += line(pose[i].o, com[i], "stroke=\"#555\" stroke-width=\"1\" stroke-dasharray=\"2,2\"");
      const double r = 3 + 6 * std::sqrt(mmax > 0 ? tree.bodies[i].mass / mmax : 0);
      out += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"#333\" fill-opacity=\"0.75\" stroke=\"#fff\" "
          "stroke-width=\"1\"><title>centre of mass of link {} ({} kg)</title></circle>\n",
          fixed(X(com[i]), 1), fixed(Y(com[i]), 1), fixed(r, 1), i + 1, sig(tree.bodies[i].mass));
    }
    // Frame labels, stacked where origins coincide in this view.
    std::vector<std::pair<double, double>> placed;
    for (int i = -1; i < n; ++i) {
      const V3& o = i < 0 ? o0 : pose[i].o;
      double lx = X(o) + 5, ly = Y(o) - 5;
      for (bool moved = true; moved;) {
        moved = false;
        for (const auto& [px, py] : placed)
          if (std::fabs(px - lx) < 18 && std::fabs(py - ly) < 10) ly -= 11, moved = true;
      }
      placed.emplace_back(lx, ly);
      out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" fill=\"#222\">{{{}}}</text>\n",
                         fixed(lx, 1), fixed(ly, 1), i + 1);
    }
    // Gravity, in the corner.
    const double gx = v->x(tree.gravity), gy = v->y(tree.gravity);
    const double gl = std::hypot(gx, gy);
    if (gl > 1e-12 * std::max(1.0, gmax)) {
      const double ux = gx / gl, uy = -gy / gl;  // screen direction
      const double x0 = 28, y0 = 30, L = 20;
      out += fmt::format(
          "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#444\" stroke-width=\"2\" "
          "marker-end=\"url(#arrow)\"/>\n<text x=\"{}\" y=\"{}\" font-size=\"12\" "
          "font-style=\"italic\">g</text>\n",
          fixed(x0 - ux * L / 2, 1), fixed(y0 - uy * L / 2, 1), fixed(x0 + ux * L / 2, 1),
          fixed(y0 + uy * L / 2, 1), fixed(x0 + 14, 1), fixed(y0 + 4, 1));
    } else if (gmax > 0) {
      out += "<text x=\"14\" y=\"34\" font-size=\"12\"><tspan font-style=\"italic\">g</tspan> "
             "⊙ (along the line of sight)</text>\n";
    }
    out += "</svg><figcaption>" + escape_html(v->caption) + "</figcaption></figure>\n";
  }
  // One marker definition for the gravity arrows (ids are page-wide).
  return "<svg width=\"0\" height=\"0\" style=\"position:absolute\" aria-hidden=\"true\"><defs>"
         "<marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"6\" "
         "markerHeight=\"6\" orient=\"auto\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#444\"/>"
         "</marker></defs></svg>\n<div class=\"views\">\n" +
         out + "</div>\n";
}

namespace {

// Ticks at multiples of 1, 2 or 5 times a power of ten, about `target` of them over [lo, hi].
std::vector<double> nice_ticks(double lo, double hi, int target, int& decimals) {
  const double raw = (hi - lo) / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) {
      step = m * p;
      break;
    }
  decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    t.push_back(std::fabs(v) < 1e-9 * step ? 0.0 : v);
  return t;
}

}  // namespace

std::string line_plot(const Plot& plot) {
  const double W = 560, H = 300, left = 70, right = 110, top = 26, bottom = 44;
  const double pw = W - left - right, ph = H - top - bottom;
  double x0 = plot.x.front(), x1 = plot.x.back();
  double y0 = 1e300, y1 = -1e300;
  for (const auto& s : plot.series)
    for (double v : s.y) y0 = std::min(y0, v), y1 = std::max(y1, v);
  // A flat curve (a constant, or all zero) gets a visible band around it.
  const double mag = std::max(std::fabs(y0), std::fabs(y1));
  if (y1 - y0 <= 1e-9 * std::max(mag, 1e-300)) {
    const double pad = mag > 0 ? 0.1 * mag : 1.0;
    y0 -= pad, y1 += pad;
  } else {
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad, y1 += pad;
  }
  if (y0 > 0 && y0 < 0.3 * (y1 - y0)) y0 = 0;  // show 0 when it is near: M > 0 at a glance
  auto X = [&](double x) { return left + pw * (x - x0) / (x1 - x0); };
  auto Y = [&](double y) { return top + ph * (1 - (y - y0) / (y1 - y0)); };

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" role=\"img\" aria-label=\"{2}\">\n"
      "<text x=\"{3}\" y=\"16\" font-size=\"13\" font-weight=\"bold\">{2}</text>\n",
      fixed(W, 0), fixed(H, 0), escape_html(plot.title), fixed(left, 0));
  int xd = 0, yd = 0;
  std::vector<double> xticks = nice_ticks(x0, x1, 6, xd);
  if (plot.x_step > 0) {
    xticks.clear();
    for (double v = std::ceil(x0 / plot.x_step - 1e-9) * plot.x_step; v <= x1 + 1e-9 * plot.x_step; v += plot.x_step)
      xticks.push_back(std::fabs(v) < 1e-9 * plot.x_step ? 0.0 : v);
    xd = 0;
  }
  for (double t : xticks) {
    out += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#e5e5e5\"/>\n"
                       "<text x=\"{0}\" y=\"{3}\" font-size=\"11\" text-anchor=\"middle\">{4}</text>\n",
                       fixed(X(t), 1), fixed(top, 1), fixed(top + ph, 1), fixed(top + ph + 14, 1),
                       fixed(t, xd));
  }
  for (double t : nice_ticks(y0, y1, 5, yd)) {
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\"/>\n"
        "<text x=\"{4}\" y=\"{5}\" font-size=\"11\" text-anchor=\"end\">{6}</text>\n",
        fixed(left, 1), fixed(Y(t), 1), fixed(left + pw, 1), t == 0 ? "#999" : "#e5e5e5",
        fixed(left - 5, 1), fixed(Y(t) + 4, 1), fixed(t, yd));
  }
  out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n",
                     fixed(left, 1), fixed(top, 1), fixed(pw, 1), fixed(ph, 1));
  out += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"12\" text-anchor=\"middle\">{}</text>\n",
                     fixed(left + pw / 2, 1), fixed(H - 8, 1), escape_html(plot.xlabel));
  out += fmt::format(
      "<text x=\"14\" y=\"{0}\" font-size=\"12\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 14 {0})\">{1}</text>\n",
      fixed(top + ph / 2, 1), escape_html(plot.ylabel));
  for (size_t k = 0; k < plot.series.size(); ++k) {
    const auto& s = plot.series[k];
    const char* color = kPalette[k % (sizeof kPalette / sizeof *kPalette)];
    std::string pts;
    for (size_t j = 0; j < plot.x.size() && j < s.y.size(); ++j)
      pts += (j ? " " : "") + fixed(X(plot.x[j]), 1) + "," + fixed(Y(s.y[j]), 1);
    out += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\" points=\"{}\"/>\n",
                       color, pts);
    const double ly = top + 12 + 16 * static_cast<double>(k);
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2.5\"/>\n"
        "<text x=\"{4}\" y=\"{5}\" font-size=\"12\">{6}</text>\n",
        fixed(left + pw + 10, 1), fixed(ly, 1), fixed(left + pw + 28, 1), color,
        fixed(left + pw + 32, 1), fixed(ly + 4, 1), escape_html(s.label));
  }
  return out + "</svg>\n";
}

}  // namespace symdyn::report
