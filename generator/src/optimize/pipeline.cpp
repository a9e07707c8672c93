// The optimizer's pipeline: the passes in the order they run, timed one by one, and the
// ways a program is optimized (symdyn/optimize.hpp).

#include <chrono>
#include <functional>
#include <iterator>
#include <optional>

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

void Optimizer::run_passes(size_t from, size_t to, const std::set<std::string>& skip,
                           OptimizeStats* stats) {
  for (size_t i = from; i < to; ++i) {
    const Pass& pass = pipeline()[i];
    if (skip.count(pass.name) && std::string(pass.name) != "normalize") continue;
    if (pass.run == &Optimizer::rescale_pairs && pairs_to_skip_ > 0) {
      --pairs_to_skip_;
      continue;
    }
    if (pass.run != &Optimizer::rescale) rescale_memo_.valid = false;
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
}

Program Optimizer::finish(const std::string& prefix, OptimizeStats* stats) {
  const auto t0 = std::chrono::steady_clock::now();
  Program out = emit(prefix);
  if (stats)
    stats->record("emit", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0);
  return out;
}

size_t Optimizer::score_free_passes() {
  const auto& passes = pipeline();
  for (size_t i = 0; i < passes.size(); ++i)
    if (passes[i].run == &Optimizer::rescale) return i;  // the one pass that reads the score
  return passes.size();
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

struct OptimizeCache {
  opt::Optimizer::OrderKeys order_keys;
};

std::shared_ptr<OptimizeCache> make_optimize_cache() { return std::make_shared<OptimizeCache>(); }

namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

// ---- Functions of the parameters ----
// The normal form is polynomial: sums and products of inputs, integer powers, reciprocals. A
// model may also have non-polynomial functions of its symbolic parameters (a: l1*cos(sin(l2)),
// alpha: alpha1 -> cos(alpha1), d: sqrt(l1)). Each one whose symbols are all inputs of the
// program is named here (prefix + "p0", ...), optimized as an opaque input, and computed at the
// start of the function: `const Scalar tp0 = cos(sin(p.l2));`.
struct Opaque {
  GiNaC::exmap to_symbol;                          // expression -> its name
  std::vector<std::pair<GiNaC::symbol, ex>> defs;  // in name order
};

bool polynomial_node(const ex& e) {
  if (isa<GiNaC::numeric>(e) || isa<GiNaC::symbol>(e) || isa<GiNaC::add>(e) ||
      isa<GiNaC::mul>(e))
    return true;
  return isa<GiNaC::power>(e) && isa<GiNaC::numeric>(e.op(1)) &&
         ex_to<numeric>(e.op(1)).is_integer();
}

bool uses_any(const ex& e, const std::set<std::string>& names) {
  if (isa<GiNaC::symbol>(e)) return names.count(ex_to<GiNaC::symbol>(e).get_name()) > 0;
  for (size_t i = 0; i < e.nops(); ++i)
    if (uses_any(e.op(i), names)) return true;
  return false;
}

void find_opaque(const ex& e, const std::set<std::string>& defined,
                 std::set<ex, GiNaC::ex_is_less>& found) {
  if (polynomial_node(e)) {
    for (size_t i = 0; i < e.nops(); ++i) find_opaque(e.op(i), defined, found);
    return;
  }
  if (found.count(e) || isa<GiNaC::numeric>(GiNaC::evalf(e))) return;  // sqrt(2), cos(pi/5)
  if (uses_any(e, defined)) return;  // not of the inputs alone: normalize reports it
  found.insert(e);
}

Opaque lift_opaque(Program& p, const std::string& prefix) {
  Opaque o;
  std::set<std::string> defined;
  for (const auto& a : p.body) defined.insert(a.lhs.get_name());
  std::set<ex, GiNaC::ex_is_less> found;
  for (const auto& a : p.body) find_opaque(a.rhs, defined, found);
  for (const auto& e : p.outputs) find_opaque(e, defined, found);
  if (found.empty()) return o;
  // Named in the order of their C++ text (GiNaC's own order changes from run to run).
  const CppPrinter printer({});
  std::vector<std::pair<std::string, ex>> keyed;
  for (const ex& e : found) keyed.emplace_back(printer.print(e), e);
  std::sort(keyed.begin(), keyed.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [text, e] : keyed) {
    GiNaC::symbol name(prefix + "p" + std::to_string(o.defs.size()));
    o.to_symbol[e] = name;
    o.defs.emplace_back(name, e);
  }
  for (auto& a : p.body) a.rhs = a.rhs.subs(o.to_symbol, GiNaC::subs_options::no_pattern);
  for (auto& e : p.outputs) e = e.subs(o.to_symbol, GiNaC::subs_options::no_pattern);
  return o;
}

// The definitions of the names `out` uses, first.
void define_opaque(Program& out, const Opaque& o) {
  if (o.defs.empty()) return;
  std::set<std::string> used;
  std::function<void(const ex&)> collect = [&](const ex& e) {
    if (isa<GiNaC::symbol>(e)) used.insert(ex_to<GiNaC::symbol>(e).get_name());
    for (size_t i = 0; i < e.nops(); ++i) collect(e.op(i));
  };
  for (const auto& a : out.body) collect(a.rhs);
  for (const auto& e : out.outputs) collect(e);
  std::vector<Assignment> defs;
  for (const auto& [name, e] : o.defs)
    if (used.count(name.get_name()))
      defs.push_back({name, e, defs.empty() ? "Functions of the parameters" : ""});
  out.body.insert(out.body.begin(), defs.begin(), defs.end());
}

}  // namespace

Program optimize(const Program& input, const std::string& prefix, const OptimizeOptions& opt) {
  Program p = input;
  const Opaque opaque = lift_opaque(p, prefix);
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
  size_t best_way = 0;
  auto keep = [&](Program candidate, size_t way) {  // the cheapest; on a tie, the first in ways
    if (opt.stats) opt.stats->variants += 1;
    const OpCount ops = count_ops(candidate);
    const int c = ops.mul + ops.add + ops.div;
    if (best_cost < 0 || c < best_cost || (c == best_cost && way < best_way))
      best = std::move(candidate), best_cost = c, best_way = way;
  };
  Optimizer::OrderKeys local_keys;
  Optimizer::OrderKeys& order_keys = opt.cache ? opt.cache->order_keys : local_keys;
  // The ways that distribute alike share the passes before the first that reads the score:
  // those run once, and each way goes on from a copy (the same result as running it alone).
  const size_t shared = Optimizer::score_free_passes();
  const size_t all = Optimizer::pipeline().size();
  for (const size_t distribute : {size_t{2}, size_t{3}}) {
    std::vector<size_t> these;  // indices into ways
    for (size_t i = 0; i < std::size(ways); ++i)
      if (ways[i].distribute == distribute && tried(ways[i])) these.push_back(i);
    if (these.empty()) continue;
    Optimizer start(p, distribute, false, opt.unit_pairs, order_keys);
    if (!max && size > opt.all_ways_up_to) start.set_star_atoms(opt.star_atoms);
    if (!max && size > opt.one_rescale_pairs_above) start.skip_first_rescale_pairs();
    start.run_passes(0, shared, opt.skip, opt.stats);
    for (size_t i = 0; i < these.size(); ++i) {
      const bool last = i + 1 == these.size();  // goes on from `start` itself, not a copy
      std::optional<Optimizer> copy;
      if (!last) copy.emplace(start);
      Optimizer& way = last ? start : *copy;
      way.set_grouped_score(ways[these[i]].grouped);
      way.run_passes(shared, all, opt.skip, opt.stats);
      keep(way.finish(prefix, opt.stats), these[i]);
    }
  }
  define_opaque(best, opaque);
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
