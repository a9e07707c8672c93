#pragma once
// Operation-count optimisation of a straight-line program, after the customized Newton-Euler.
//
// Every value is brought to a sum of products of atoms (inputs and named temporaries) with
// numeric coefficients; then passes rewrite the sums. Each pass is one file in
// generator/src/optimize/, and pipeline.cpp lists the order they run in (several run more than
// once); `generate --stats` prints the time and the savings of each.
//   normalize           the normal form: temporaries used once fuse into their user, so numeric
//                       factors fold and short linear combinations distribute; a sum that is a
//                       factor of a product, or is used more than once, is named (leading
//                       coefficient pulled out, so proportional sums share one temporary);
//                       cos^2 + sin^2 = 1 where a sum gets shorter by it
//   common_products     the pair of atoms in the most monomials is named, repeatedly (CSE
//                       across every output of the function)
//   factor              a x + a y + ... -> a (x + y + ...) where that saves multiplications
//   rescale             a named sum is kept as lambda times a sum whose coefficients, and those
//                       of its uses, are mostly +-1 or equal
//   rescale_pairs       the same for a sum and its neighbours scaled together
//   group_coefficients  equal coefficients share one multiplication: k (a + b - c)
//   inline_cancelling   cancellations behind a name are undone (t5 + (t6 - t5) = t6)
//   common_sums         a pair of terms recurring in several sums is named
//   fold_single_use     a sum used once goes back into its user when the user then factors
//   eliminate_aliases   a sum that is k times another atom is replaced by it
//   inline_absorbed     a sum used only as a term of other sums goes back into all of them
//                       where that costs no more (t8 = 40.3 s2 + t6 into sums that have t6)
//   trig_relations      cos^2 + sin^2 = 1 between named squares, where a named two-term sum
//                       then takes two terms
//   emit                dead code goes; the order follows the original statements so the
//                       "Link i" comments stay
// A program is optimized up to four ways (products with 2- or 3-term sums distributed, two
// scores for the scales) and the cheapest result kept (OptimizeLevel).
// All decisions depend only on the program's order and names, never on GiNaC's hash order, so
// the result is the same on every run.

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "symdyn/program.hpp"

namespace symdyn {

// What each pass of the pipeline took and saved, summed over its runs (a pass runs several
// times per program, and once per way the program is optimized).
struct PassStats {
  std::string name;
  int runs = 0;
  double seconds = 0;
  long saved = 0;  // operations, as the program would be emitted before and after the pass
};

struct OptimizeStats {
  std::vector<PassStats> passes;  // in the order they first ran; "emit" last
  int variants = 0;               // optimizer runs (ways x programs)
  void record(const std::string& pass, double seconds, long saved);
  void merge(const OptimizeStats& other);
};

// The optimizer runs a program four ways (scale scores plain or grouped, sums of up to 2 or 3
// terms distributed into products) and keeps the cheapest result.
enum class OptimizeLevel {
  Default,  // four ways up to all_ways_up_to statements, two up to two_ways_up_to, one above;
            // smaller rescale_pairs stars above all_ways_up_to (star_atoms)
  Max,      // four ways for every program
};

// What the optimizer learns about expressions that every program of one model shares (the
// printed text that orders the operands of a sum or product): made once per model and given to
// each optimize() call, it saves printing the same expression again. Results do not depend on
// it.
struct OptimizeCache;
std::shared_ptr<OptimizeCache> make_optimize_cache();

struct OptimizeOptions {
  // (c, s) input symbols with c^2 + s^2 = 1 (the cosine and sine of one angle).
  std::vector<std::pair<GiNaC::ex, GiNaC::ex>> unit_pairs;
  OptimizeLevel level = OptimizeLevel::Default;
  size_t all_ways_up_to = 120;  // G of every arm measured, tau and V of 6-joint arms
  size_t two_ways_up_to = 200;  // tau of 7-joint arms; above: M, q'', C, B and the derivatives
  // rescale_pairs also scales each sum together with all its neighbours (a "star"). Above
  // all_ways_up_to statements, only stars of at most this many sums: the large ones cost the
  // most and change the fewest operations (no function measured grows by more than 1.2%).
  size_t star_atoms = 4;
  // Above this many statements, the first of the two rescale_pairs runs is left out: it costs
  // the most time there, and the second run finds most of what it would. The generator sets it
  // for the Coriolis matrices and the derivatives only (codegen.cpp: no function of the arms
  // measured grows by more than 1.5%; the M of a 50-joint chain would grow 3.6%).
  size_t one_rescale_pairs_above = 1000;
  std::set<std::string> skip;       // passes left out (tests: a pass against the pipeline without it)
  OptimizeStats* stats = nullptr;   // per-pass time and savings, when given
  std::shared_ptr<OptimizeCache> cache;  // shared between the programs of a model; or null
};

// The names of the pipeline's passes, in the order they run (with repeats).
std::vector<std::string> optimizer_passes();

Program optimize(const Program& p, const std::string& prefix, const OptimizeOptions& options);

// Every way, every pass (OptimizeLevel::Max). `unit_pairs` as in OptimizeOptions.
Program optimize(const Program& p, const std::string& prefix = "t",
                 const std::vector<std::pair<GiNaC::ex, GiNaC::ex>>& unit_pairs = {});

}  // namespace symdyn
