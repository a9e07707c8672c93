#pragma once
// The LaTeX fragment that `symdyn inspect --format latex` prints, read back into its parts
// (paragraphs, subparagraphs, text with inline math, align* blocks), so that the report shows
// exactly that content with KaTeX: the equations on the page and in the terminal come from the
// same printer and cannot disagree.

#include <string>
#include <vector>

namespace symdyn::report {

// Every formula of the page goes through one Formulas object, which counts them: the test
// checks that KaTeX made one .katex element per formula written.
class Formulas {
 public:
  // <span class="tex">...</span>, typeset inline.
  std::string inline_math(const std::string& tex);
  // <div class="tex d">...</div>, typeset in display mode.
  std::string display(const std::string& tex);
  int count() const { return count_; }

 private:
  int count_ = 0;
};

struct Piece {
  enum Kind { Text, Display } kind = Text;
  std::string tex;  // Text: LaTeX text with $...$ math; Display: a whole \begin{align*} block
};

struct Subparagraph {
  std::string title;  // LaTeX text
  std::vector<Piece> pieces;
};

struct Paragraph {
  std::string title;          // LaTeX text (may be empty: `\paragraph{}`)
  std::vector<Piece> pieces;  // before the first subparagraph
  std::vector<Subparagraph> subs;
};

struct Fragment {
  std::vector<Piece> preamble;  // before the first \paragraph (the abbreviations)
  std::vector<Paragraph> paragraphs;
};

// Parses the output of inspect's LaTeX printers (comment lines are dropped).
Fragment parse_fragment(const std::string& latex);

// LaTeX text (with $...$ math and the escapes \_ \# \$ \% \& \{ \}, -- and ---) as HTML.
std::string text_html(const std::string& tex, Formulas& f);

// A piece as HTML: a <p> of text or a display formula.
std::string piece_html(const Piece& p, Formulas& f);

// The rows of an align* block (without the environment), split at the top-level row breaks
// `\\` + newline; a row's own line breaks (`\\` followed by `  &\quad`) stay inside it.
std::vector<std::string> align_rows(const std::string& block);

// \begin{align*} rows \end{align*}.
std::string align_block(const std::vector<std::string>& rows);

}  // namespace symdyn::report
