#pragma once
// C++ expression printer for generated code (never GiNaC's csrc printer).
//
//  * numbers print as `Scalar(v)` with the shortest decimal that reads back as the same double;
//  * x^2 prints as `x*x`, x^-1 as a division, sqrt(x) as `sqrt(x)`;
//  * operands are sorted by their printed text, so the output is deterministic.
//
// `print_scheduled` prints for speed rather than for reading. A sum or product of k operands
// becomes a balanced tree of k - 1 operations instead of a left-to-right chain: the two operands
// that are ready first are combined first, as in Huffman's algorithm, with a symbol's readiness
// its `depth` (the length of the chain of operations that computes it, set with `set_depth`).
// The number of operations is the same; the longest chain through a function gets shorter, so
// an out-of-order CPU can overlap more of it. Compilers keep the tree as written
// (floating-point addition is not associative).

#include <ginac/ginac.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace symdyn {

// The depth a sine or cosine of detail::sin_cos counts as: about the length of its chain.
constexpr int kSinCosDepth = 12;

class CppPrinter {
 public:
  // `names`: symbol name -> C++ text (e.g. "qd1" -> "qd[0]", "l1" -> "p.l1").
  explicit CppPrinter(std::map<std::string, std::string> names) : names_(std::move(names)) {}
  std::string print(const GiNaC::ex& e) const;
  // The balanced form (see above); `depth` receives the expression's depth.
  std::string print_scheduled(const GiNaC::ex& e, int& depth) const;
  int depth(const GiNaC::ex& e) const;  // print_scheduled's depth, without printing
  void set_depth(const std::string& symbol, int depth) { depth_[symbol] = depth; }

 private:
  struct Node {
    std::string text;  // of the magnitude when `negative`
    int depth = 0;
    bool negative = false;
    char op = 0;  // 0 for an operand, '+', '*' or '/'
  };
  Node schedule(const GiNaC::ex& e) const;
  static Node huffman(std::vector<Node> nodes,
                      const std::function<Node(const Node&, const Node&)>& combine);
  std::string signed_text(const Node& n) const;
  struct Term {
    std::string text;
    bool negative = false;
  };
  Term term(const GiNaC::ex& e) const;
  std::string factor(const GiNaC::ex& e) const;  // parenthesised when needed
  std::string number(const GiNaC::numeric& n) const;
  const std::string& decimal(double v) const;  // format_double(v), remembered
  std::map<std::string, std::string> names_;
  std::map<std::string, int> depth_;
  // The text of each non-integer printed so far, by the bits of its double (which alone decide
  // it): the search for the shortest round-trip form runs once per value.
  mutable std::unordered_map<uint64_t, std::string> decimals_;
};

}  // namespace symdyn
