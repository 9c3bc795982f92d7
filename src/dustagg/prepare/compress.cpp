#include "dustagg/prepare/compress.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <span>
#include <stdexcept>
#include <unordered_set>

#include "dustagg/prepare/aggregate_stats.hpp"
#include "dustagg/prepare/first_contact.hpp"

namespace dustagg {

namespace {

constexpr double kPhiMax = 0.7404804896930610;  // sqrt(2) pi / 6, fcc

uint64_t pair_key(int32_t a, int32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
}

std::vector<Vec3> wrapped(std::span<const Vec3> x, double L) {
  std::vector<Vec3> w(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int k = 0; k < 3; ++k) w[i][k] = x[i][k] - L * std::floor(x[i][k] / L);
  return w;
}

CompressRow make_row(const Stepper& sys) {
  const EnergyBooks e = energy_books(sys);
  const double L = sys.box().L, n = static_cast<double>(sys.particles().size());
  CompressRow r;
  r.step = sys.step_count();
  r.time = sys.time();
  r.L = L;
  r.phi = cell_filling_factor(sys.particles().size(), L, sys.params().r1);
  r.pressure = virial_pressure(sys);
  r.pressure_contacts = r.pressure - 2 * e.kinetic_translation / (3 * L * L * L);  // sum m v^2 = 2 K_trans
  r.contacts = sys.contacts().size();
  r.mean_coordination = 2.0 * static_cast<double>(r.contacts) / n;
  r.kinetic = e.kinetic();
  r.elastic = e.elastic.total();
  r.dissipated_damp = e.dissipated.damp;
  r.dissipated_total = e.dissipated.total();
  return r;
}

}  // namespace

double compressive_strength(double phi, double E_roll, double r1) {
  return E_roll / (r1 * r1 * r1) * std::pow(1.0 / phi - 1.0 / kPhiMax, -3.0);
}

double arakawa_coordination(double phi) { return 2.0 + 9.38 * std::pow(phi, 1.62); }

namespace {
// Counts non-bonded touching pairs of one cell at trial sides L; the bond set is built once. A
// sparse cell hash (cells of side >= 2 r1, sorted keys) keeps each count O(N log N) however
// large and empty the box is: the first-touch scan calls it hundreds of times at L ~ 10^3 r1.
class TouchCounter {
 public:
  TouchCounter(const Aggregate& cell, double r1) : cell_(cell), r1_(r1) {
    bonded_.reserve(2 * cell.contacts.size());
    for (const auto& p : cell.contacts.pair) bonded_.insert(pair_key(p[0], p[1]));
  }
  std::size_t operator()(double L) const {
    Box box;
    box.periodic = true;
    box.L = L;
    const std::vector<Vec3> x = wrapped(cell_.particles.x, L);
    const auto nc = static_cast<int64_t>(std::max(1.0, std::floor(L / (2 * r1_))));
    const double h = L / static_cast<double>(nc);
    auto coord = [&](double v) { return std::min<int64_t>(nc - 1, static_cast<int64_t>(v / h)); };
    auto key = [&](int64_t a, int64_t b, int64_t c) { return (((a + nc) % nc) * nc + (b + nc) % nc) * nc + (c + nc) % nc; };
    const std::size_t n = x.size();
    std::vector<std::pair<int64_t, int32_t>> order(n);
    for (std::size_t i = 0; i < n; ++i)
      order[i] = {key(coord(x[i].x), coord(x[i].y), coord(x[i].z)), static_cast<int32_t>(i)};
    std::sort(order.begin(), order.end());
    const double touch2 = 4 * r1_ * r1_;
    std::size_t count = 0;
    const int64_t reach = 1;  // neighbour cells, deduplicated below for boxes of 1 or 2 cells
    for (std::size_t i = 0; i < n; ++i) {
      const int64_t a = coord(x[i].x), b = coord(x[i].y), c = coord(x[i].z);
      std::vector<int64_t> seen;
      for (int64_t da = -reach; da <= reach; ++da)
        for (int64_t db = -reach; db <= reach; ++db)
          for (int64_t dc = -reach; dc <= reach; ++dc) {
            const int64_t k = key(a + da, b + db, c + dc);
            if (std::find(seen.begin(), seen.end(), k) != seen.end()) continue;
            seen.push_back(k);
            auto it = std::lower_bound(order.begin(), order.end(), std::pair<int64_t, int32_t>{k, -1});
            for (; it != order.end() && it->first == k; ++it) {
              const int32_t j = it->second;
              if (static_cast<std::size_t>(j) <= i) continue;
              if (norm2(box.minimum_image(x[i], x[j])) < touch2 && !bonded_.count(pair_key(static_cast<int32_t>(i), j)))
                ++count;
            }
          }
    }
    return count;
  }

 private:
  const Aggregate& cell_;
  double r1_;
  std::unordered_set<uint64_t> bonded_;
};
}  // namespace

std::size_t new_touching_pairs(const Aggregate& cell, double L, double r1) { return TouchCounter(cell, r1)(L); }

Aggregate make_initial_cell(const Aggregate& agg, double r1) {
  if (agg.box.periodic) throw std::invalid_argument("make_initial_cell expects an open aggregate");
  if (agg.size() == 0) throw std::invalid_argument("cannot compress an empty aggregate");
  Vec3 lo = agg.particles.x[0], hi = lo;
  for (const Vec3& p : agg.particles.x)
    for (int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], p[k]); hi[k] = std::max(hi[k], p[k]); }
  double L = 0;
  for (int k = 0; k < 3; ++k) L = std::max(L, hi[k] - lo[k]);
  L += 2 * r1;  // 6.1: largest extent plus one monomer diameter
  Aggregate cell = agg;
  translate(cell, Vec3{r1, r1, r1} - lo);  // into [0, L0)^3
  for (Vec3& v : cell.particles.v) v = {};
  for (Vec3& w : cell.particles.omega) w = {};
  TouchCounter touching(cell, r1);
  while (touching(L) > 0) L *= 1.01;
  cell.box.periodic = true;
  cell.box.L = L;
  cell.box.Ldot = 0;
  return cell;
}

double first_image_contact_side(const Aggregate& cell, double r1) {
  const double L0 = cell.box.L;
  if (new_touching_pairs(cell, L0, r1) > 0) return L0;  // already touching: nothing to skip
  // As L falls from L0 the image of the aggregate displaced by L s moves rigidly along -s: a
  // ballistic approach, solved exactly by the first-contact search of docs/physics.md 5.2 (B = the
  // image at L0, e = -s/|s|, travel tau, so L = L0 - tau/|s|). The first touch is the largest L
  // over the shifts; |s_k| <= 2 covers every L above a quarter of the aggregate's extent.
  double best = 0;
  const std::span<const Vec3> x = cell.particles.x;
  std::vector<Vec3> image(x.size());
  for (int sx = -2; sx <= 2; ++sx)
    for (int sy = -2; sy <= 2; ++sy)
      for (int sz = -2; sz <= 2; ++sz) {
        const Vec3 sv(sx, sy, sz);
        // +s and -s give the same pairs (i, j) and (j, i): keep the lexicographically positive one.
        if (sx < 0 || (sx == 0 && (sy < 0 || (sy == 0 && sz <= 0)))) continue;
        for (std::size_t i = 0; i < x.size(); ++i) image[i] = x[i] + L0 * sv;
        const double len = norm(sv);
        const auto hit = first_contact(x, image, -sv / len, r1);
        if (hit) best = std::max(best, L0 - hit->s / len);
      }
  // Just above the touching side, so the first step of the dynamics makes the contact.
  const double L1 = best * (1 + 1e-9);
  return L1 > 4 * r1 ? std::min(L1, L0) : L0;
}

namespace {

// The compression loop from a cursor; `first_row` writes the log row of the starting state.
StepTimers run_compression(System&& state, const CompressOptions& opt, const CompressCallbacks& cb, CompressCursor& cur,
                           bool first_row, bool* interrupted) {
  if (!(opt.strain_rate > 0) || !(opt.dt > 0)) throw std::invalid_argument("strain rate and dt must be positive");
  const std::unique_ptr<Stepper> stepper = cb.backend ? cb.backend(std::move(state)) : std::make_unique<System>(std::move(state));
  Stepper& sys = *stepper;
  StepTimers driver_time;  // the driver's own share: analysis and output
  auto timers = [&] {
    StepTimers t = sys.step_timers();
    t.analysis += driver_time.analysis;
    t.output += driver_time.output;
    return t;
  };
  const double r1 = sys.params().r1;
  const std::size_t n = sys.particles().size();
  std::vector<double> targets = opt.targets;
  std::sort(targets.begin(), targets.end());
  if (interrupted) *interrupted = false;

  const auto log_steps = std::max<int64_t>(1, std::llround(opt.log_every / opt.dt));
  const double t_begin = sys.time();
  auto log_row = [&] {
    if (!cb.log) return;
    CompressRow row;
    {
      ScopedTimer timer(driver_time.analysis);
      row = make_row(sys);
    }
    ScopedTimer timer(driver_time.output);
    cb.log(row);
  };
  auto emit = [&](double remaining) {
    log_row();
    if (cb.progress)
      cb.progress({sys.time(), cell_filling_factor(n, sys.box().L, r1), sys.box().L, remaining, sys.time() - t_begin});
    ScopedTimer timer(driver_time.output);
    if (cb.checkpoint) cb.checkpoint(sys, cur, false);
  };
  // Between pieces of steps: true when a stop was asked for (the checkpoint is then written).
  auto stopping = [&] {
    if (!cb.stop || !cb.stop()) return false;
    ScopedTimer timer(driver_time.output);
    if (cb.checkpoint) cb.checkpoint(sys, cur, true);
    if (interrupted) *interrupted = true;
    return true;
  };
  auto remaining_time = [&](double L, std::size_t next) {
    const double L_last = cell_side_for(n, targets.back(), r1);
    return std::log(L / L_last) / opt.strain_rate + opt.hold_time * static_cast<double>(targets.size() - next);
  };
  // Steps to the next log row, at most kCompressStopPoll (a stop is answered within them).
  auto piece = [&](int64_t left) {
    return std::min({kCompressStopPoll, log_steps - sys.step_count() % log_steps, left});
  };

  if (first_row) emit(remaining_time(sys.box().L, cur.next));
  for (; cur.next < targets.size(); ++cur.next) {
    const double L_target = cell_side_for(n, targets[cur.next], r1);
    if (cur.held < 0) {
      // L(t) = L_s exp(-C_v (t - t_s)) evaluated from the step count (no drift), clamped to hit
      // the target side exactly on the step that crosses it, where the approach ends.
      auto side_at = [&](int64_t k) {
        const double L = cur.L_start * std::exp(-opt.strain_rate * opt.dt * static_cast<double>(k));
        return L < L_target ? L_target : L;
      };
      while (sys.box().L > L_target) {
        int64_t steps = piece(kCompressStopPoll);
        for (int64_t m = 1; m < steps; ++m)
          if (!(side_at(cur.k + m) > L_target)) { steps = m; break; }
        const int64_t k0 = cur.k;
        sys.run_with_box(steps, [&](int64_t m) {
          const double L = side_at(k0 + m);
          return std::pair{L, -opt.strain_rate * L};
        });
        cur.k += steps;
        if (sys.step_count() % log_steps == 0) emit(remaining_time(sys.box().L, cur.next));
        if (stopping()) return timers();
      }
      cur.held = 0;
    }
    if (opt.hold_time > 0) {
      sys.set_box(L_target, 0.0);
      const auto hold_steps = std::llround(opt.hold_time / opt.dt);
      while (cur.held < hold_steps) {
        const int64_t steps = piece(hold_steps - cur.held);
        sys.run(steps);
        cur.held += steps;
        if (sys.step_count() % log_steps == 0)
          emit(remaining_time(L_target, cur.next) - opt.hold_time * static_cast<double>(cur.held) / hold_steps);
        if (stopping()) return timers();
      }
    }
    log_row();
    {
      ScopedTimer timer(driver_time.output);
      if (cb.snapshot) cb.snapshot(targets[cur.next], sys);
    }
    cur.L_start = sys.box().L;
    cur.k = 0;
    cur.held = -1;
  }
  return timers();
}

}  // namespace

StepTimers compress_cell(Aggregate cell, const ContactParams& params, const CompressOptions& opt,
                   const CompressCallbacks& cb, double start_time, int64_t start_step, bool* interrupted) {
  if (!cell.box.periodic) throw std::invalid_argument("compress_cell needs a periodic cell");
  const double r1 = params.r1;
  const double phi0 = cell_filling_factor(cell.size(), cell.box.L, r1);
  for (double t : opt.targets)
    if (!(t > phi0 && t < kPhiMax)) throw std::invalid_argument("targets must lie between the cell's filling factor and 0.74");
  if (opt.fast_approach) {
    const double L1 = first_image_contact_side(cell, r1);
    cell.box.L = L1;
    for (Vec3& p : cell.particles.x)
      for (int k = 0; k < 3; ++k) p[k] -= L1 * std::floor(p[k] / L1);
  }
  ContactParams p = params;
  p.damping = opt.damping;
  sort_for_locality(cell, r1);
  System sys = make_system(std::move(cell), p, opt.dt);
  sys.restore_clock(start_time, start_step);
  CompressCursor cur;
  cur.L_start = sys.box().L;
  return run_compression(std::move(sys), opt, cb, cur, true, interrupted);
}

StepTimers continue_compression(System& sys, const CompressOptions& opt, const CompressCallbacks& cb, CompressCursor cur,
                                bool* interrupted) {
  return run_compression(std::move(sys), opt, cb, cur, false, interrupted);
}

}  // namespace dustagg
