// Pass "inline_cancelling": cancellations hidden behind a name are undone.

#include "optimizer.hpp"

namespace symdyn::opt {

// ---- 4d. cancellation hidden by a name: with t7 = t6 - t5, t5 + t7 is t6. A term k * atom of
// a sum is replaced by the atom's terms where that makes the sum cheaper. ----
void Optimizer::inline_cancelling() {
  for_each_sum([&](Poly& p, const std::string&, int self) {
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& [m, k] : p) {
        if (m.size() != 1 || m[0] == self || atoms_[m[0]].kind != Atom::Kind::Sum) continue;
        if (inline_delta(p, m[0]) < 0) {
          p = inlined(p, m[0]);
          changed = true;
          break;
        }
      }
    }
  });
}

}  // namespace symdyn::opt
