#include "latex_html.hpp"

#include <sstream>

#include "svg.hpp"

namespace symdyn::report {

namespace {

bool starts_with(const std::string& s, const std::string& p, size_t at = 0) {
  return s.compare(at, p.size(), p) == 0;
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// The argument of `\cmd{...}` starting at `open` (the brace), with nested braces; `end` is set
// after the closing brace.
std::string braced(const std::string& s, size_t open, size_t& end) {
  int depth = 0;
  for (size_t i = open; i < s.size(); ++i) {
    if (s[i] == '\\') {
      ++i;
      continue;
    }
    if (s[i] == '{') ++depth;
    if (s[i] == '}' && --depth == 0) {
      end = i + 1;
      return s.substr(open + 1, i - open - 1);
    }
  }
  end = s.size();
  return s.substr(open + 1);
}

}  // namespace

std::string Formulas::inline_math(const std::string& tex) {
  ++count_;
  return "<span class=\"tex\">" + escape_html(tex) + "</span>";
}

std::string Formulas::display(const std::string& tex) {
  ++count_;
  return "<div class=\"tex d\">" + escape_html(tex) + "</div>\n";
}

Fragment parse_fragment(const std::string& latex) {
  Fragment out;
  std::istringstream in(latex);
  std::string line;
  auto add = [&](Piece p) {
    if (out.paragraphs.empty()) out.preamble.push_back(std::move(p));
    else if (!out.paragraphs.back().subs.empty()) out.paragraphs.back().subs.back().pieces.push_back(std::move(p));
    else out.paragraphs.back().pieces.push_back(std::move(p));
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '%') continue;
    if (starts_with(line, "\\begin{align*}")) {
      std::string block = line + "\n";
      while (std::getline(in, line)) {
        block += line + "\n";
        if (starts_with(line, "\\end{align*}")) break;
      }
      block.pop_back();
      add({Piece::Display, block});
      continue;
    }
    if (starts_with(line, "\\paragraph{")) {
      size_t end = 0;
      Paragraph p;
      p.title = braced(line, line.find('{'), end);
      out.paragraphs.push_back(p);
      const std::string rest = trim(line.substr(end));
      if (!rest.empty()) add({Piece::Text, rest});
      continue;
    }
    if (starts_with(line, "\\subparagraph{")) {
      size_t end = 0;
      Subparagraph s;
      s.title = braced(line, line.find('{'), end);
      if (out.paragraphs.empty()) out.paragraphs.push_back({});
      out.paragraphs.back().subs.push_back(s);
      const std::string rest = trim(line.substr(end));
      if (!rest.empty()) add({Piece::Text, rest});
      continue;
    }
    std::string text = line;
    if (starts_with(text, "\\noindent")) text = trim(text.substr(9));
    add({Piece::Text, text});
  }
  return out;
}

std::string text_html(const std::string& tex, Formulas& f) {
  std::string out, plain;
  auto flush = [&] {
    out += escape_html(plain);
    plain.clear();
  };
  for (size_t i = 0; i < tex.size(); ++i) {
    const char ch = tex[i];
    if (ch == '\\' && i + 1 < tex.size() && std::string("_#$%&{}").find(tex[i + 1]) != std::string::npos) {
      plain += tex[++i];
    } else if (ch == '$') {
      size_t j = i + 1;
      while (j < tex.size() && !(tex[j] == '$' && tex[j - 1] != '\\')) ++j;
      flush();
      out += f.inline_math(tex.substr(i + 1, j - i - 1));
      i = j;
    } else if (starts_with(tex, "{?}", i)) {
      plain += '?';
      i += 2;
    } else if (starts_with(tex, "---", i)) {
      plain += "—";
      i += 2;
    } else if (starts_with(tex, "--", i)) {
      plain += "–";
      i += 1;
    } else if (ch == '~') {
      plain += "\u00a0";
    } else if (ch == '{' || ch == '}') {
      // grouping braces of text mode print nothing
    } else {
      plain += ch;
    }
  }
  flush();
  return out;
}

std::string piece_html(const Piece& p, Formulas& f) {
  if (p.kind == Piece::Display) return f.display(p.tex);
  return "<p>" + text_html(p.tex, f) + "</p>\n";
}

std::vector<std::string> align_rows(const std::string& block) {
  std::string body = block;
  const std::string begin = "\\begin{align*}\n", end = "\\end{align*}";
  if (starts_with(body, begin)) body = body.substr(begin.size());
  const size_t e = body.rfind(end);
  if (e != std::string::npos) body = body.substr(0, e);
  std::vector<std::string> rows;
  const std::string brk = "\\\\\n";
  size_t pos = 0;
  while (pos < body.size()) {
    size_t at = body.find(brk, pos);
    const std::string seg = body.substr(pos, at == std::string::npos ? std::string::npos : at - pos);
    if (starts_with(seg, "  &\\quad") && !rows.empty())
      rows.back() += " \\\\\n" + seg;
    else
      rows.push_back(seg);
    if (at == std::string::npos) break;
    pos = at + brk.size();
  }
  for (auto& r : rows) {
    while (!r.empty() && (r.back() == '\n' || r.back() == ' ')) r.pop_back();
  }
  while (!rows.empty() && trim(rows.back()).empty()) rows.pop_back();
  return rows;
}

std::string align_block(const std::vector<std::string>& rows) {
  std::string out = "\\begin{align*}\n";
  for (size_t k = 0; k < rows.size(); ++k) out += rows[k] + (k + 1 < rows.size() ? " \\\\\n" : "\n");
  return out + "\\end{align*}";
}

}  // namespace symdyn::report
