// KaTeX for the report, read at run time from Debian's packages (libjs-katex, fonts-katex), with
// the fonts inlined into the style sheet as base64 data: URLs so that the page needs no other
// file and no network.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "symdyn/error.hpp"
#include "symdyn/report.hpp"

namespace symdyn {

namespace {

namespace fs = std::filesystem;

const char* const kDebianKatex = "/usr/share/javascript/katex";
const char* const kDebianFonts = "/usr/share/fonts/truetype/katex";

std::string base64(const std::string& in) {
  static const char* const tab =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    out += tab[(v >> 18) & 63], out += tab[(v >> 12) & 63], out += tab[(v >> 6) & 63],
        out += tab[v & 63];
  }
  if (i < in.size()) {
    unsigned v = static_cast<unsigned char>(in[i]) << 16;
    if (i + 1 < in.size()) v |= static_cast<unsigned char>(in[i + 1]) << 8;
    out += tab[(v >> 18) & 63], out += tab[(v >> 12) & 63];
    out += i + 1 < in.size() ? tab[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

bool read_file(const fs::path& p, std::string& out) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return false;
  std::ostringstream ss;
  ss << f.rdbuf();
  out = ss.str();
  return static_cast<bool>(f) || f.eof();
}

[[noreturn]] void missing(const fs::path& p, const std::string& package, bool from_env) {
  std::string msg = "cannot read " + p.filename().string() + ", which `symdyn report` inlines into the page";
  if (from_env)
    msg += "; SYMDYN_KATEX_DIR points at a directory without it (it needs katex.min.js, "
           "katex.min.css and fonts/*.woff2); unset it to use Debian's packages";
  else
    msg += "; install the Debian package " + package + " (apt-get install libjs-katex fonts-katex)";
  throw InputError({p.string(), 0, 0}, msg);
}

}  // namespace

KatexAssets load_katex() {
  const char* env = std::getenv("SYMDYN_KATEX_DIR");
  const bool from_env = env && *env;
  const fs::path dir = from_env ? fs::path(env) : fs::path(kDebianKatex);
  KatexAssets k;
  std::string css;
  if (!read_file(dir / "katex.min.js", k.js)) missing(dir / "katex.min.js", "libjs-katex", from_env);
  if (!read_file(dir / "katex.min.css", css)) missing(dir / "katex.min.css", "libjs-katex", from_env);
  const std::string tag = "version:\"";
  const size_t v = k.js.find(tag);
  if (v != std::string::npos) k.version = k.js.substr(v + tag.size(), k.js.find('"', v + tag.size()) - v - tag.size());
  // Every @font-face's src list becomes the woff2 file alone, as a data: URL.
  std::string out;
  size_t pos = 0;
  const std::string key = "src:url(fonts/";
  for (size_t at; (at = css.find(key, pos)) != std::string::npos;) {
    const size_t name_end = css.find(')', at);
    const size_t decl_end = css.find_first_of(";}", at);
    if (name_end == std::string::npos || decl_end == std::string::npos) break;
    std::string file = css.substr(at + key.size(), name_end - at - key.size());
    if (file.size() > 6 && file.compare(file.size() - 6, 6, ".woff2") != 0)
      file = file.substr(0, file.rfind('.')) + ".woff2";
    fs::path font = dir / "fonts" / file;
    std::string bytes;
    if (!read_file(font, bytes)) {
      font = fs::path(kDebianFonts) / file;
      if (from_env || !read_file(font, bytes)) missing(dir / "fonts" / file, "fonts-katex", from_env);
    }
    out += css.substr(pos, at - pos);
    out += "src:url(data:font/woff2;base64," + base64(bytes) + ") format('woff2')";
    pos = decl_end;
  }
  out += css.substr(pos);
  k.css = out;
  return k;
}

}  // namespace symdyn
