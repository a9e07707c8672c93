// The optimizer's pipeline: the passes in the order they run, timed one by one, and the
// ways a program is optimized (symdyn/optimize.hpp).

#include <chrono>

#include "optimizer.hpp"

namespace symdyn {

namespace opt {

const std::vector<Optimizer::Pass>& Optimizer::pipeline() {
  static const std::vector<Pass> passes = {
      {"normalize", &Optimizer::normalize},
      {"common_products", &Optimizer::common_pairs},
      {"factor", &Optimizer::factor_all},
      {"rescale", &Optimizer::rescale},
      {"rescale", &Optimizer::rescale},
      {"rescale", &Optimizer::rescale},
      {"group_coefficients", &Optimizer::group_coefficients},
      {"rescale", &Optimizer::rescale},
      {"rescale", &Optimizer::rescale},
      {"rescale_pairs", &Optimizer::rescale_pairs},
      {"inline_cancelling", &Optimizer::inline_cancelling},
      {"common_sums", &Optimizer::common_sums},
      {"fold_single_use", &Optimizer::fold_single_use},
      {"group_coefficients", &Optimizer::group_coefficients},
      {"rescale", &Optimizer::rescale},
      {"rescale", &Optimizer::rescale},
      {"rescale_pairs", &Optimizer::rescale_pairs},
      {"group_coefficients", &Optimizer::group_coefficients},
      {"rescale", &Optimizer::rescale},
      {"group_coefficients", &Optimizer::group_coefficients},
      {"eliminate_aliases", &Optimizer::eliminate_aliases},
      // Twice: what the second round inlines was only exposed by the first's rewrites.
      {"inline_absorbed", &Optimizer::inline_absorbed},
      {"common_products", &Optimizer::common_pairs},
      {"trig_relations", &Optimizer::trig_relations},
      {"group_coefficients", &Optimizer::group_coefficients},
      {"rescale", &Optimizer::rescale},
      {"group_coefficients", &Optimizer::group_coefficients},
      {"eliminate_aliases", &Optimizer::eliminate_aliases},
      {"inline_absorbed", &Optimizer::inline_absorbed},
      {"common_products", &Optimizer::common_pairs},
      {"trig_relations", &Optimizer::trig_relations},
  };
  return passes;
}

Program Optimizer::run(const std::string& prefix, const std::set<std::string>& skip, OptimizeStats* stats) {
  for (const Pass& pass : pipeline()) {
    if (skip.count(pass.name) && std::string(pass.name) != "normalize") continue;
    const bool rescaling = pass.run == &Optimizer::rescale || pass.run == &Optimizer::rescale_pairs;
    if (keys_stale_ && !rescaling) {
      rebuild_keys();
      keys_stale_ = false;
    }
    if (!stats) {
      (this->*pass.run)();
      continue;
    }
    const long before = live_cost();
    const auto t0 = std::chrono::steady_clock::now();
    (this->*pass.run)();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    stats->record(pass.name, dt, before - live_cost());
  }
  const auto t0 = std::chrono::steady_clock::now();
  Program out = emit(prefix);
  if (stats)
    stats->record("emit", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0);
  return out;
}

std::vector<std::string> Optimizer::pass_names() {
  std::vector<std::string> names;
  for (const Pass& p : pipeline()) names.push_back(p.name);
  return names;
}

}  // namespace opt

using opt::Optimizer;

void OptimizeStats::record(const std::string& pass, double seconds, long saved) {
  auto it = std::find_if(passes.begin(), passes.end(),
                         [&](const PassStats& p) { return p.name == pass; });
  if (it == passes.end()) it = passes.insert(passes.end(), PassStats{pass});
  it->runs += 1;
  it->seconds += seconds;
  it->saved += saved;
}

void OptimizeStats::merge(const OptimizeStats& other) {
  for (const PassStats& p : other.passes) {
    auto it = std::find_if(passes.begin(), passes.end(),
                           [&](const PassStats& q) { return q.name == p.name; });
    if (it == passes.end()) it = passes.insert(passes.end(), PassStats{p.name});
    it->runs += p.runs;
    it->seconds += p.seconds;
    it->saved += p.saved;
  }
  variants += other.variants;
}

std::vector<std::string> optimizer_passes() { return Optimizer::pass_names(); }

Program optimize(const Program& p, const std::string& prefix, const OptimizeOptions& opt) {
  // Which products are better distributed, and which scales are better, depends on the
  // program: every way, the cheapest kept (the first on a tie). At the default level, ways are
  // left out as programs grow (see OptimizeOptions): the grouped scores first (they win by
  // more than 2% only on small programs such as G), then distributing 2-term sums only.
  struct Way {
    bool grouped;
    size_t distribute;
  };
  const Way ways[] = {{false, 2}, {false, 3}, {true, 2}, {true, 3}};
  const size_t size = p.body.size();
  const bool max = opt.level == OptimizeLevel::Max;
  auto tried = [&](const Way& w) {
    if (max || size <= opt.all_ways_up_to) return true;
    if (w.grouped) return false;
    return size <= opt.two_ways_up_to || w.distribute == 3;
  };
  Program best;
  int best_cost = -1;
  for (const Way& w : ways) {
    if (!tried(w)) continue;
    Program candidate = Optimizer(p, w.distribute, w.grouped, opt.unit_pairs).run(prefix, opt.skip, opt.stats);
    if (opt.stats) opt.stats->variants += 1;
    const OpCount ops = count_ops(candidate);
    const int c = ops.mul + ops.add + ops.div;
    if (best_cost < 0 || c < best_cost) best = std::move(candidate), best_cost = c;
  }
  return best;
}

Program optimize(const Program& p, const std::string& prefix,
                 const std::vector<std::pair<GiNaC::ex, GiNaC::ex>>& unit_pairs) {
  OptimizeOptions opt;
  opt.unit_pairs = unit_pairs;
  opt.level = OptimizeLevel::Max;
  return optimize(p, prefix, opt);
}

}  // namespace symdyn
