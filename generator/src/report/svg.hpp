#pragma once
// The report's own small SVG drawing code (src/report/): the arm at q = 0 in orthographic
// projections, and line plots. Every number is printed with a fixed precision, so the same
// input gives the same bytes.

#include <array>
#include <string>
#include <vector>

#include "symdyn/runtime/tree.hpp"

namespace symdyn::report {

// Text for SVG/HTML: & < > " escaped.
std::string escape_html(const std::string& s);

// Fixed-precision number ("%.*f"), with -0 printed as 0.
std::string fixed(double v, int decimals);
// A readable number with `digits` significant digits ("%.*g"), -0 as 0.
std::string sig(double v, int digits = 4);

// World pose of each body frame {i} at joint positions q (0-based bodies).
struct Pose {
  std::array<double, 3> o{};  // origin in {0}
  std::array<double, 9> R{};  // ^0R_i, row-major
};
std::vector<Pose> forward_kinematics(const rt::Tree<double>& tree, const std::vector<double>& q);

// The arm at q = 0: two projections (front, with "up" against gravity, and top), each an <svg>
// element: links from frame origin to frame origin, every frame's x, y, z axes (red, green,
// blue), the joint axes (dashed), the centres of mass (discs sized by mass) and gravity.
std::string arm_drawing(const rt::Tree<double>& tree);

struct Series {
  std::string label;  // legend text (Unicode)
  std::vector<double> y;
};

struct Plot {
  std::string title;   // above the plot
  std::string xlabel;  // under the x axis
  std::string ylabel;  // beside the y axis
  std::vector<double> x;
  double x_step = 0;  // x tick spacing; 0: chosen (1, 2 or 5 times a power of ten)
  std::vector<Series> series;
};

// A line plot with nice ticks (1, 2, 5 times a power of ten), grid and legend, as one <svg>.
std::string line_plot(const Plot& plot);

}  // namespace symdyn::report
