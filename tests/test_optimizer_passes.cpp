// Every pass of the optimizer's pipeline earns its place: on a bundled robot, a function
// optimized by the whole pipeline costs fewer operations than the same function optimized with
// that one pass left out (OptimizeOptions::skip). Each pass is checked on a function where it is
// known to matter, at OptimizeLevel::Max so that the comparison does not depend on how many ways
// a program of that size is tried. The values of the full pipeline's programs are checked
// against the runtime RNEA and KDL elsewhere (codegen_contract, test_newton_euler).
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "symdyn/codegen.hpp"
#include "symdyn/load.hpp"
#include "symdyn/optimize.hpp"

namespace {

// mul + add + div of `function` of the robot, optimized with `skip` left out.
int operations(const std::string& robot, const std::string& function,
               const std::set<std::string>& skip,
               symdyn::OptimizeLevel level = symdyn::OptimizeLevel::Max) {
  symdyn::LoadOptions load;
  load.path = std::string(SYMDYN_SOURCE_DIR) + "/robots/" + robot + ".yaml";
  const symdyn::Model model = symdyn::load_model(load);
  const symdyn::SymbolTable sym(model);
  symdyn::GenerateOptions opt;
  opt.functions = {function};
  opt.level = level;
  opt.skip_passes = skip;
  const auto g = symdyn::generate_model(model, sym, symdyn::build_tree(model, sym), "", opt);
  // (friction comes along on a model that declares it)
  auto f = std::find_if(g.functions.begin(), g.functions.end(),
                        [&](const auto& fn) { return fn.name == function; });
  REQUIRE(f != g.functions.end());
  return f->ops.mul + f->ops.add + f->ops.div + f->sum_ops.mul + f->sum_ops.add;
}

struct Case {
  const char* pass;
  const char* robot;
  const char* function;
};

}  // namespace

TEST_CASE("optimizer: the pipeline lists every pass, and normalize first") {
  const auto names = symdyn::optimizer_passes();
  REQUIRE(!names.empty());
  CHECK(names.front() == "normalize");
  for (const char* pass : {"common_products", "factor", "rescale", "rescale_pairs",
                           "group_coefficients", "inline_cancelling", "common_sums",
                           "fold_single_use", "eliminate_aliases", "inline_absorbed",
                           "trig_relations"})
    CHECK(std::find(names.begin(), names.end(), pass) != names.end());
}

TEST_CASE("optimizer: each pass saves operations where it matters") {
  // Measured when the passes were split into files (full pipeline -> without the pass):
  // common_products PUMA AKB tau 295 -> 357, factor Craig 2R tau 32 -> 37, rescale PUMA AKB M
  // 202 -> 212, rescale_pairs Stanford C 1282 -> 1313, group_coefficients Stanford tau
  // 220 -> 231, inline_cancelling Craig 2R C 15 -> 17, common_sums PUMA AKB tau 295 -> 301,
  // fold_single_use PUMA AKB tau 295 -> 310, eliminate_aliases Craig 2R C 3 -> 5 (centrifugal),
  // inline_absorbed PUMA AKB tau 295 -> 312, trig_relations PUMA AKB tau 295 -> 302.
  const Case cases[] = {
      {"common_products", "puma560_akb", "inverse_dynamics"},
      {"factor", "craig_2r", "inverse_dynamics"},
      {"rescale", "puma560_akb", "mass_matrix"},
      {"rescale_pairs", "stanford_arm", "coriolis_matrix"},
      {"group_coefficients", "stanford_arm", "inverse_dynamics"},
      {"inline_cancelling", "craig_2r", "coriolis_matrix"},
      {"common_sums", "puma560_akb", "inverse_dynamics"},
      {"fold_single_use", "puma560_akb", "inverse_dynamics"},
      {"eliminate_aliases", "craig_2r", "craig_centrifugal"},
      {"inline_absorbed", "puma560_akb", "inverse_dynamics"},
      {"trig_relations", "puma560_akb", "inverse_dynamics"},
  };
  for (const Case& c : cases) {
    INFO(c.pass << " on " << c.robot << " " << c.function);
    const int with = operations(c.robot, c.function, {});
    const int without = operations(c.robot, c.function, {c.pass});
    CHECK(with < without);
  }
}

TEST_CASE("optimizer: a skipped pass is not run, and the default level tries fewer ways") {
  symdyn::Program p;
  const GiNaC::symbol a("a"), b("b"), x("x");
  p.outputs = {3 * a * x + 3 * b * x};
  symdyn::OptimizeStats stats;
  symdyn::OptimizeOptions opt;
  opt.stats = &stats;
  opt.skip = {"factor"};
  symdyn::optimize(p, "t", opt);
  for (const auto& s : stats.passes) CHECK(s.name != "factor");
  CHECK(stats.variants == 4);  // a one-line program: every way
  // A chain of statements t_i = t_(i-1) b + a.
  auto chain = [&](size_t statements) {
    symdyn::Program q;
    for (size_t i = 0; i < statements; ++i) {
      const GiNaC::symbol t("t" + std::to_string(i));
      q.body.push_back({t, i == 0 ? GiNaC::ex(a * x) : GiNaC::ex(q.body.back().lhs * b + a), ""});
    }
    q.outputs = {q.body.back().lhs};
    return q;
  };
  // Above two_ways_up_to statements, one way only.
  symdyn::OptimizeStats big_stats;
  symdyn::OptimizeOptions big_opt;
  big_opt.stats = &big_stats;
  symdyn::optimize(chain(opt.two_ways_up_to + 1), "t", big_opt);
  CHECK(big_stats.variants == 1);
  // Above one_rescale_pairs_above statements, rescale_pairs runs once instead of twice.
  auto pairs_runs = [&](size_t statements, size_t above) {
    symdyn::OptimizeStats st;
    symdyn::OptimizeOptions o;
    o.stats = &st;
    o.one_rescale_pairs_above = above;
    symdyn::optimize(chain(statements), "t", o);
    for (const auto& ps : st.passes)
      if (ps.name == "rescale_pairs") return ps.runs;
    return 0;
  };
  CHECK(pairs_runs(300, 1000) == 2);
  CHECK(pairs_runs(300, 299) == 1);
}

TEST_CASE("optimizer: the default level stays within 2% of max where its budgets cost the most") {
  // The default level tries fewer ways and smaller rescale_pairs stars on large programs
  // (OptimizeOptions). Measured: the PUMA 560 AKB's coriolis_matrix 1686 against 1667 (the star
  // budget), its forward_dynamics 685 against 676 (the ways), the PUMA 560's
  // inverse_dynamics_derivatives 1358 against 1342.
  const Case cases[] = {
      {"", "puma560_akb", "coriolis_matrix"},
      {"", "puma560_akb", "forward_dynamics"},
      {"", "puma560", "inverse_dynamics_derivatives"},
  };
  for (const Case& c : cases) {
    INFO(c.robot << " " << c.function);
    const int by_default = operations(c.robot, c.function, {}, symdyn::OptimizeLevel::Default);
    const int max = operations(c.robot, c.function, {}, symdyn::OptimizeLevel::Max);
    CHECK(by_default * 100 <= max * 102);
  }
}
