// The neighbour search: the multi-level grid, the Verlet list with its histories carried over, the
// spatial sort, the walls' candidates.
#include "ptdoe/dem/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

#include "engine_threads.hpp"

namespace ptdoe::dem {

using namespace detail;

std::vector<std::pair<std::size_t, std::size_t>> Engine::candidate_pairs() const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& c : pairs_) out.emplace_back(c.i, c.j);
  return out;
}

double Engine::largest_tear_off(double r_max) const {
  double tear_off = 0.0;
  for (const auto& m : models_) tear_off = std::max(tear_off, m.tear_off_factor * std::cbrt(r_max));
  return tear_off;
}

namespace {

// The bits of v (< 2^21) spread to every third bit.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

void Engine::sort_spatially(double cell, double reach) {
  const std::size_t n = p_.size();
  if (n < 2 || !(cell > 0.0)) return;
  double lo_x = p_.x[0], lo_y = p_.y[0], lo_z = p_.z[0], hi_x = lo_x, hi_y = lo_y, hi_z = lo_z;
  for (std::size_t i = 1; i < n; ++i) {
    lo_x = std::min(lo_x, p_.x[i]); lo_y = std::min(lo_y, p_.y[i]); lo_z = std::min(lo_z, p_.z[i]);
    hi_x = std::max(hi_x, p_.x[i]); hi_y = std::max(hi_y, p_.y[i]); hi_z = std::max(hi_z, p_.z[i]);
  }
  // Slabs across the axis along which the particles spread widest (a periodic axis's spread
  // counted half: a cut across it meets the wrap too), that is across the smallest cross-section:
  // threads own consecutive stretches of the order, so their cuts are planes of that section.
  // Slabs about a pair's reach thick keep the particles that a cut's far side lends to the near
  // side's pairs in a short stretch after the cut; in Morton order alone they were spread over the
  // whole far side, whose owner then had to take back a cache line of each state array for each of
  // them every step. (Poured bed, 3.9 um cells: slabs of 31 um, the reach of two median particles,
  // lent lines 105 an array; of 124 um, the largest pair's reach, 185; one thread as fast with
  // either.) The order does not depend on the thread count, so neither do the results.
  // The spread: the span of the middle half of the particles (the box's extent follows a few stray
  // particles: a settled bed with some still falling spans as much height as width, yet a cut
  // across its height meets its whole floor area).
  auto middle_half = [&](const std::vector<double>& v) {
    std::vector<double> c(v);
    const auto quarter = c.begin() + static_cast<long>(n / 4), three_quarters = c.begin() + static_cast<long>(3 * n / 4);
    std::nth_element(c.begin(), quarter, c.end());
    const double low = *quarter;
    std::nth_element(quarter, three_quarters, c.end());
    return *three_quarters - low;
  };
  const double extents[3] = {hi_x - lo_x, hi_y - lo_y, hi_z - lo_z};
  const double across[3] = {middle_half(p_.x), settings_.periodic_y ? 0.5 * middle_half(p_.y) : middle_half(p_.y), middle_half(p_.z)};
  const int widest = across[0] >= across[1] && across[0] >= across[2] ? 0 : across[1] >= across[2] ? 1 : 2;
  // Cells a little smaller than `cell`, so that the extent across the slabs spans a power of two of
  // them, and that axis's bit highest in each triple of the Morton key within a slab.
  double levels = std::ceil(std::log2(std::max(extents[widest] / cell, 1.0)));
  levels = std::min(levels, 21.0);
  const double fine = extents[widest] > 0.0 ? extents[widest] * (1.0 + 1e-12) / std::exp2(levels) : cell;
  const int slab_shift = static_cast<int>(std::ceil(std::log2(std::max(reach / fine, 1.0))));  // slab = 2^shift cells
  auto bin = [fine](double v, double lo) {
    const double b = (v - lo) / fine;
    return b > 0.0 ? static_cast<std::uint64_t>(std::min(b, 2097151.0)) : std::uint64_t{0};  // 21 bits a coordinate
  };
  // The slab axis in the top place of each triple, the others below in x, y, z order.
  int place[3];
  for (int d = 0, below = 1; d < 3; ++d) place[d] = d == widest ? 2 : below--;
  struct Keyed {
    std::uint64_t slab, key;
    std::uint32_t index;  // the last key: ties keep the old order
    bool operator<(const Keyed& o) const { return slab != o.slab ? slab < o.slab : key != o.key ? key < o.key : index < o.index; }
  };
  std::vector<Keyed> keyed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t b[3] = {bin(p_.x[i], lo_x), bin(p_.y[i], lo_y), bin(p_.z[i], lo_z)};
    const std::uint64_t key = spread_bits(b[0]) << place[0] | spread_bits(b[1]) << place[1] | spread_bits(b[2]) << place[2];
    keyed[i] = {slab_shift < 64 ? b[widest] >> slab_shift : 0, key, static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  bool unchanged = true;
  for (std::size_t k = 0; k < n && unchanged; ++k) unchanged = keyed[k].index == k;
  if (unchanged) return;
  std::vector<std::uint32_t> where(n);  // old index -> new
  for (std::size_t k = 0; k < n; ++k) where[keyed[k].index] = static_cast<std::uint32_t>(k);
  auto permute = [&](auto& v) {
    if (v.size() != n) return;  // not in use
    auto old = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = old[keyed[k].index];
  };
  for (auto* v : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz, &p_.wx, &p_.wy, &p_.wz, &p_.fx, &p_.fy, &p_.fz, &p_.tx, &p_.ty, &p_.tz,
                  &p_.radius, &p_.mass, &p_.inverse_mass, &p_.inverse_inertia, &ux_, &uy_, &uz_, &ox_, &oy_, &oz_, &built_x_, &built_y_,
                  &built_z_}) {
    permute(*v);
  }
  permute(p_.material);
  permute(p_.id);
  permute(p_.frozen);
  permute(crushed_);
  for (auto& states : wall_states_) permute(states);
  // Pairs keep i < j: a swapped pair's springs, of the slip and the rotation of i relative to j,
  // turn round.
  const bool springs = spring_rolling_any_;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    Contact& c = pairs_[k];
    c.i = where[c.i];
    c.j = where[c.j];
    if (c.i > c.j) {
      std::swap(c.i, c.j);
      PairHistory& h = histories_[k];
      h.sx = -h.sx; h.sy = -h.sy; h.sz = -h.sz;
      if (springs) { h.mx = -h.mx; h.my = -h.my; h.mz = -h.mz; }
    }
  }
  // The list and its histories in the list's new order (the ends are unique, so any sort gives
  // the same order).
  std::vector<std::uint32_t> order(pairs_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return pairs_[a].i != pairs_[b].i ? pairs_[a].i < pairs_[b].i : pairs_[a].j < pairs_[b].j;
  });
  std::vector<Contact> sorted(pairs_.size());
  std::vector<PairHistory> sorted_histories(pairs_.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted[k] = pairs_[order[k]];
    sorted_histories[k] = histories_[order[k]];
  }
  pairs_.swap(sorted);
  histories_.swap(sorted_histories);
}

namespace {

// The multi-level grid of a neighbour build. Levels by radius: level k holds radii in
// [r_min 2^k, r_min 2^(k+1)), each with its own grid of cells one largest-diameter-plus-reach
// wide, so small particles search small cells; y split into whole cells of the period when it is
// periodic.
struct Grid {
  double h = 1.0;
  double hy = 1.0;  // the y cell size (the period split into whole cells when y is periodic)
  long nx = 1, ny = 1, nz = 1;
  std::vector<std::uint32_t> start, items;  // each cell's particles: items[start[c] .. start[c + 1])
};
struct LevelGrids {
  std::vector<int> level;  // each particle's
  int levels = 1;
  std::vector<double> level_r_max;
  Vec3 lo, hi;
  bool periodic = false;
  std::vector<Grid> grid;  // one per level

  LevelGrids(const Particles& p, double r_min, double extra, bool periodic_y, double low_y, double high_y);
  // Calls visit(q) for every particle q in the cells that particle `i` reaches on its own level
  // and the larger ones (on its own level only q > i: each pair once), `extra` beyond touching.
  template <class Visit>
  void visit_near(const Particles& p, std::size_t i, double extra, Visit&& visit) const;
  long cell_x(const Grid& g, double x) const { return std::clamp(static_cast<long>(std::floor((x - lo.x) / g.h)), 0L, g.nx - 1); }
  long cell_z(const Grid& g, double z) const { return std::clamp(static_cast<long>(std::floor((z - lo.z) / g.h)), 0L, g.nz - 1); }
  long cell_y(const Grid& g, double y) const {
    const long c = static_cast<long>(std::floor((y - lo.y) / g.hy));
    if (!periodic) return std::clamp(c, 0L, g.ny - 1);
    return ((c % g.ny) + g.ny) % g.ny;
  }
};

LevelGrids::LevelGrids(const Particles& p, double r_min, double extra, bool periodic_y, double low_y, double high_y)
    : periodic(periodic_y) {
  const std::size_t n = p.size();
  level.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    level[i] = std::max(0, static_cast<int>(std::floor(std::log2(p.radius[i] / r_min))));
    levels = std::max(levels, level[i] + 1);
  }
  level_r_max.assign(static_cast<std::size_t>(levels), 0.0);
  for (std::size_t i = 0; i < n; ++i) level_r_max[static_cast<std::size_t>(level[i])] = std::max(level_r_max[static_cast<std::size_t>(level[i])], p.radius[i]);
  lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  hi = {-lo.x, -lo.y, -lo.z};
  for (std::size_t i = 0; i < n; ++i) {
    lo = {std::min(lo.x, p.x[i]), std::min(lo.y, p.y[i]), std::min(lo.z, p.z[i])};
    hi = {std::max(hi.x, p.x[i]), std::max(hi.y, p.y[i]), std::max(hi.z, p.z[i])};
  }
  if (periodic) {
    lo.y = low_y;
    hi.y = high_y;
  }
  grid.resize(static_cast<std::size_t>(levels));
  for (int l = 0; l < levels; ++l) {
    Grid& g = grid[static_cast<std::size_t>(l)];
    if (level_r_max[static_cast<std::size_t>(l)] == 0.0) continue;
    g.h = 2.0 * level_r_max[static_cast<std::size_t>(l)] + extra;
    // Cap the cell count: a sparse cloud spread over a large box uses bigger cells.
    for (;;) {
      g.nx = static_cast<long>((hi.x - lo.x) / g.h) + 1;
      g.ny = periodic ? std::max(1L, static_cast<long>((hi.y - lo.y) / g.h)) : static_cast<long>((hi.y - lo.y) / g.h) + 1;
      g.hy = periodic ? (hi.y - lo.y) / static_cast<double>(g.ny) : g.h;
      g.nz = static_cast<long>((hi.z - lo.z) / g.h) + 1;
      if (g.nx * g.ny * g.nz <= std::max<long>(64, 8 * static_cast<long>(n))) break;
      g.h *= 1.5;
    }
    const std::size_t cells = static_cast<std::size_t>(g.nx * g.ny * g.nz);
    g.start.assign(cells + 1, 0);
    std::vector<std::uint32_t> cell(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (level[i] != l) continue;
      const long c = cell_x(g, p.x[i]) + g.nx * (cell_y(g, p.y[i]) + g.ny * cell_z(g, p.z[i]));
      cell[i] = static_cast<std::uint32_t>(c);
      ++g.start[static_cast<std::size_t>(c) + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
    g.items.resize(g.start[cells]);
    std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      if (level[i] == l) g.items[fill[cell[i]]++] = static_cast<std::uint32_t>(i);
    }
  }
}


template <class Visit>
void LevelGrids::visit_near(const Particles& p, std::size_t i, double extra, Visit&& visit) const {
  for (int l = level[i]; l < levels; ++l) {
    const Grid& g = grid[static_cast<std::size_t>(l)];
    if (g.start.empty()) continue;
    const double reach = p.radius[i] + level_r_max[static_cast<std::size_t>(l)] + extra;
    const long x0 = cell_x(g, p.x[i] - reach), x1 = cell_x(g, p.x[i] + reach);
    long y0 = 0, y1 = 0;
    if (periodic) {
      // Cells by unwrapped index; each wrapped cell is visited once even when the reach spans the period.
      y0 = static_cast<long>(std::floor((p.y[i] - reach - lo.y) / g.hy));
      y1 = static_cast<long>(std::floor((p.y[i] + reach - lo.y) / g.hy));
      if (y1 - y0 + 1 >= g.ny) {
        y0 = 0;
        y1 = g.ny - 1;
      }
    } else {
      y0 = cell_y(g, p.y[i] - reach);
      y1 = cell_y(g, p.y[i] + reach);
    }
    const long z0 = cell_z(g, p.z[i] - reach), z1 = cell_z(g, p.z[i] + reach);
    for (long cz = z0; cz <= z1; ++cz) {
      for (long cyu = y0; cyu <= y1; ++cyu) {
        // Wrapped by a division only beyond the box's cells (most rows lie within: the division
        // for every row was the build's costliest instruction).
        const long cy = periodic && (cyu < 0 || cyu >= g.ny) ? ((cyu % g.ny) + g.ny) % g.ny : cyu;
        for (long cx = x0; cx <= x1; ++cx) {
          const std::size_t c = static_cast<std::size_t>(cx + g.nx * (cy + g.ny * cz));
          for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
            const std::uint32_t q = g.items[k];
            if (l == level[i] && q <= i) continue;
            visit(q);
          }
        }
      }
    }
  }
}

}  // namespace

void Engine::build_neighbours() {
  const auto start = Clock::now();
  const std::size_t n = p_.size();
  // Reach beyond touching: the skin, plus the JKR tear-off distance of the largest pair.
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0.0;
  for (double r : p_.radius) {
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  const double extra = settings_.skin + largest_tear_off(r_max);
  shared_material_ = n > 0 ? p_.material[0] : -1;
  for (std::size_t i = 1; i < n && shared_material_ >= 0; ++i) {
    if (p_.material[i] != shared_material_) shared_material_ = -1;
  }
  if (settings_.sort_every > 0 && builds_ % settings_.sort_every == 0 && n > 1) {
    std::vector<double> radii(p_.radius);
    std::nth_element(radii.begin(), radii.begin() + static_cast<long>(n / 2), radii.end());
    sort_spatially(2.0 * r_min + extra, 2.0 * radii[n / 2] + extra);
  }

  const LevelGrids grids(p_, r_min, extra, settings_.periodic_y, settings_.period_low_y, settings_.period_high_y);
  // Each thread searches a static share of the particles and sorts what it finds by the thread
  // whose range of i (an even share) the pair falls in; each thread then joins the pairs of its
  // range into the list in (i, j) order, caches their tear-off distances and carries their
  // histories over. The list does not depend on which thread found a pair.
  const int threads = std::max(1, settings_.threads);
  const std::size_t parts = static_cast<std::size_t>(threads);
  // The buffers persist from build to build (taken fresh, their pages cost the system's page
  // faults and the histories' zeroing, serially, a few per cent of a bed's run).
  std::vector<std::vector<std::vector<FoundPair>>>& found_by = found_by_;
  found_by.resize(parts);
  for (auto& by : found_by) {
    by.resize(parts);
    for (auto& part : by) part.clear();
  }
  std::vector<std::size_t> range_start(parts + 1), range_pairs(parts + 1, 0);
  for (std::size_t u = 0; u <= parts; ++u) range_start[u] = n * u / parts;
  std::vector<std::vector<std::size_t>> first_of(parts);  // per range: where each i's pairs start
  std::vector<Contact>& found = spare_pairs_;
  std::vector<PairHistory>& found_histories = spare_histories_;  // the histories carried over beside them
  const std::vector<Contact>& old = pairs_;
  const long count = static_cast<long>(n);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
  auto& mine = found_by[static_cast<std::size_t>(omp_get_thread_num())];
  for (auto& part : mine) part.reserve(2 * (old.size() + n) / (parts * parts) + 16);
#pragma omp for schedule(static)
  for (long pp = 0; pp < count; ++pp) {
    const std::size_t p = static_cast<std::size_t>(pp);
    grids.visit_near(p_, p, extra, [&](std::uint32_t q) {
      const double dx = p_.x[q] - p_.x[p], dy = wrap_dy(p_.y[q] - p_.y[p]), dz = p_.z[q] - p_.z[p];
      const double cut = p_.radius[p] + p_.radius[q] + extra;
      if (dx * dx + dy * dy + dz * dz < cut * cut) {
        const std::size_t i = std::min<std::size_t>(p, q);
        std::size_t u = 0;
        while (i >= range_start[u + 1]) ++u;
        mine[u].push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(std::max<std::size_t>(p, q))});
      }
    });
  }
  // (The loop's end waits for every thread.) Counted into one bucket per i of the range, each
  // bucket (a few pairs) then sorted by j: linear where a comparison sort of the whole list took
  // a tenth of the build.
  for (const std::size_t u : ThreadParts(threads)) {
    const std::size_t begin = range_start[u], end = range_start[u + 1];
    std::vector<std::size_t>& first = first_of[u];
    first.assign(end - begin + 1, 0);
    for (std::size_t t = 0; t < parts; ++t) {
      for (const FoundPair& e : found_by[t][u]) ++first[e.i - begin + 1];
    }
    for (std::size_t i = begin; i < end; ++i) first[i - begin + 1] += first[i - begin];
    range_pairs[u + 1] = first[end - begin];
  }
#pragma omp barrier
#pragma omp single
  {
    for (std::size_t v = 0; v < parts; ++v) range_pairs[v + 1] += range_pairs[v];
    found.resize(range_pairs[parts]);  // (what was there is written over below)
    found_histories.resize(range_pairs[parts]);
  }
  for (const std::size_t u : ThreadParts(threads)) {
    const std::size_t begin = range_start[u];
    std::vector<std::size_t>& first = first_of[u];
    Contact* out = found.data() + range_pairs[u];
    for (std::size_t t = 0; t < parts; ++t) {
      for (const FoundPair& e : found_by[t][u]) out[first[e.i - begin]++] = Contact{e.i, e.j};
    }
    const std::size_t size = range_pairs[u + 1] - range_pairs[u];
    for (std::size_t a = 0, b = 0; a < size; a = b) {
      for (b = a + 1; b < size && out[b].i == out[a].i; ++b) {}
      std::sort(out + a, out + b, [](const Contact& x, const Contact& y) { return x.j < y.j; });
    }
    const std::span<Contact> range(out, size);
    PairHistory* out_histories = found_histories.data() + range_pairs[u];
    std::fill(out_histories, out_histories + size, PairHistory{});
    cache_tear_off(range, std::span<PairHistory>(out_histories, size));
    // Carry every surviving pair's history over (both lists are sorted).
    std::size_t k = static_cast<std::size_t>(std::lower_bound(old.begin(), old.end(), begin, [](const Contact& c, std::size_t i) { return c.i < i; }) - old.begin());
    for (std::size_t e = 0; e < size; ++e) {
      const Contact& c = range[e];
      while (k < old.size() && (old[k].i < c.i || (old[k].i == c.i && old[k].j < c.j))) ++k;
      if (k < old.size() && old[k].i == c.i && old[k].j == c.j) {
        range[e] = old[k];
        out_histories[e] = histories_[k];
      }
    }
  }
  }
  pairs_.swap(found);
  histories_.swap(found_histories);
  pair_cut_.clear();
  built_x_ = p_.x;
  built_y_ = p_.y;
  built_z_ = p_.z;
  ++builds_;
  timings_.neighbour_s += seconds_since(start);
  build_wall_candidates();
}

void Engine::cache_tear_off(std::span<const Contact> pairs, std::span<PairHistory> histories) const {
  // The tear-off distance of each cohesive pair, once per build rather than every step.
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Contact& c = pairs[k];
    const PairModel& m = model(p_.material[c.i], p_.material[c.j]);
    if (m.cohesion == Cohesion::jkr) histories[k].tear_off = static_cast<float>(m.tear_off_factor * std::cbrt(p_.radius[c.i] * p_.radius[c.j] / (p_.radius[c.i] + p_.radius[c.j])));
  }
}

void Engine::build_wall_candidates() {
  const auto start = Clock::now();
  // Within reach: radius + skin + wall skin + the largest tear-off distance. A particle moves at
  // most half the skin from the pair build, so at most the skin from this build; the wall may move
  // the wall skin before the next one: the list stays complete in between.
  double r_max = 0.0;
  for (double r : p_.radius) r_max = std::max(r_max, r);
  const double extra = settings_.skin + settings_.wall_skin + largest_tear_off(r_max);
  const std::size_t n = p_.size();
  wall_candidates_.assign(walls_.size(), {});
  built_wall_offset_.clear();
  // Each thread tests a contiguous share of the particles (static schedule: shares in thread
  // order), so the joined list is in particle order, as a serial pass leaves it.
  const int threads = std::max(1, settings_.threads);
  std::vector<std::vector<std::uint32_t>> share(static_cast<std::size_t>(threads));
  const long count = static_cast<long>(n);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
    std::vector<std::uint32_t>& mine = share[static_cast<std::size_t>(omp_get_thread_num())];
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const Wall& wall = walls_[w];
      const Vec3 origin = wall.origin_at(time_);
      auto& states = wall_states_[w];
      mine.clear();
#pragma omp for schedule(static)
      for (long ii = 0; ii < count; ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (wall.touch_from(origin, p_.position(i), p_.radius[i] + extra)) mine.push_back(static_cast<std::uint32_t>(i));
        else states[i] = WallState{};
      }
#pragma omp single
      {
        for (const auto& part : share) wall_candidates_[w].insert(wall_candidates_[w].end(), part.begin(), part.end());
        built_wall_offset_.push_back(wall.motion().offset(time_));
      }
    }
  }
  timings_.neighbour_s += seconds_since(start);
}

}  // namespace ptdoe::dem
