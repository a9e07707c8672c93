#pragma once
// `symdyn report`: one self-contained HTML page per model, to look at instead of reading a
// terminal. It works offline: KaTeX (Debian's libjs-katex and fonts-katex), its fonts (as
// base64 data: URLs) and the page's own styles and script are inlined; no network fetch.
//
// The page has, in order:
//  1. the model: the DH table or the URDF tree of links and joints, with the inertial
//     parameters and their units, and an inline SVG drawing of the arm at q = 0 in two
//     orthographic projections (link frames with their axes, joint axes, centres of mass,
//     gravity);
//  2. the equations, typeset by KaTeX: the output of `inspect --format latex` (the same
//     function, so the two never disagree), converted from its LaTeX fragment to HTML; the
//     named-intermediate form where `inspect` falls back to it;
//  3. the derivation (`inspect --format latex --steps`), link by link, outward then inward, in
//     collapsible <details> sections;
//  4. the generated code's summary: the operation counts of every function (generate_model,
//     the counts `generate --stats` prints) and the model sha256 of the header banner;
//  5. plots as inline SVG, drawn by our own plotting code: each joint swept over its range with
//     the others at 0, G(q) and the diagonal of M(q) from the runtime's numeric RNEA, with
//     numeric checks (M positive definite at every swept configuration, G = dU/dq).
//  An appendix holds the LaTeX source byte for byte as `inspect --format latex` prints it.
//
// Deterministic: the same model and options give the same bytes (no timestamp, numbers printed
// with fixed precision).

#include <map>
#include <string>

#include "symdyn/model.hpp"

namespace symdyn {

struct ReportOptions {
  // Values of symbolic parameters for the drawing and the plots (which need numbers). A
  // parameter not listed here gets a documented default: `g` 9.81, every other 1 (SI units).
  std::map<std::string, double> values;
  // Samples per swept joint in the plots.
  int samples = 121;
  // `report --regressor`: the code summary adds the base-parameter formulas of `generate
  // --regressor`'s header (the same printer as `inspect --base-parameters`).
  bool regressor = false;
};

// Where the KaTeX files are read from at run time: $SYMDYN_KATEX_DIR if set, else Debian's
// /usr/share/javascript/katex (package libjs-katex), whose fonts/ is a link to
// /usr/share/fonts/truetype/katex (package fonts-katex). InputError (exit 2) naming the
// package to install when a file is missing.
struct KatexAssets {
  std::string js;    // katex.min.js
  std::string css;   // katex.min.css with every @font-face src a woff2 data: URL
  std::string version;  // "0.16.4", from the script
};
KatexAssets load_katex();

// The whole page for `model` (loaded by load_model). Throws InputError on bad options.
std::string report_html(const Model& model, const ReportOptions& options,
                        const KatexAssets& katex);

// "<name>.html", with characters other than letters, digits, '_', '-' and '.' replaced by '_'.
std::string report_file_name(const Model& model);

// Parses "NAME=VALUE" (from `--set`) into `values`; InputError on a malformed item.
void parse_report_value(const std::string& item, std::map<std::string, double>& values);

}  // namespace symdyn
