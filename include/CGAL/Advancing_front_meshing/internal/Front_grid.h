// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FRONT_GRID_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FRONT_GRID_H

#include <CGAL/Advancing_front_meshing/internal/float_bounds.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

// a hint to bring the cache line of address p into the cache (no effect on the results)
#if defined(__GNUC__) || defined(__clang__)
#define CGAL_AFM_PREFETCH(p) __builtin_prefetch(p)
#else
#define CGAL_AFM_PREFETCH(p) ((void)(p))
#endif

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// Open-addressing hash table (linear probing, Fibonacci hashing) from cell keys to slots of a
// grid's cell storage: about three times faster than std::unordered_map here, where finds
// dominate and most probed cells are empty. Two cells whose 64-bit keys collide share a slot,
// which only adds items that the box test rejects. Key and slot share one entry (one cache
// line per probe).
class Grid_cell_map {
public:
  static constexpr std::uint32_t none = 0xffffffffu;
  std::size_t size() const { return size_; }
  void clear() {
    entries_.clear();
    size_ = 0;
    shift_ = 64;
    filter_.clear();
  }
  std::uint32_t find(std::uint64_t key) const {
    if (size_ == 0 || !(filter_[filter_word(key)] & filter_bit(key)))
      return none;
    return probe(key);
  }
  // may `key` be present (the filter's answer; false: it is absent)? When it may, the cache
  // line of its first probe is requested, so that a following find() does not wait for it.
  bool prefetch(std::uint64_t key) const {
    if (size_ == 0 || !(filter_[filter_word(key)] & filter_bit(key)))
      return false;
    CGAL_AFM_PREFETCH(&entries_[index(key)]);
    return true;
  }
  // find() for a key that passed the filter
  std::uint32_t probe(std::uint64_t key) const {
    const std::size_t mask = entries_.size() - 1;
    for (std::size_t i = index(key);; i = (i + 1) & mask) {
      const Entry& e = entries_[i];
      if (e.slot == none)
        return none;
      if (e.key == key)
        return e.slot;
    }
  }
  // the slot of `key`, inserted with `slot` if absent
  std::uint32_t& find_or_insert(std::uint64_t key, std::uint32_t slot) {
    if (filter_.empty())
      filter_.assign(kFilterWords, 0);
    if (2 * (size_ + 1) > entries_.size())
      grow();
    const std::size_t mask = entries_.size() - 1;
    std::size_t i = index(key);
    for (; entries_[i].slot != none; i = (i + 1) & mask)
      if (entries_[i].key == key)
        return entries_[i].slot;
    entries_[i].key = key;
    entries_[i].slot = slot;
    ++size_;
    filter_[filter_word(key)] |= filter_bit(key);
    return entries_[i].slot;
  }
  template <class F>
  void for_each(F&& f) const {
    for (const Entry& e : entries_)
      if (e.slot != none)
        f(e.slot);
  }

private:
  struct Entry {
    std::uint64_t key;
    std::uint32_t slot;
  };
  // A bit per hashed cell key (keys are never removed): most probed cells are empty, and
  // this 8 KB filter answers for them from the cache instead of a probe of the table.
  static constexpr std::size_t kFilterWords = 1024;
  static std::size_t filter_word(std::uint64_t key) {
    return static_cast<std::size_t>((key * 0xD6E8FEB86659FD93ull) >> 54);
  }
  static std::uint64_t filter_bit(std::uint64_t key) {
    return std::uint64_t(1) << ((key * 0xD6E8FEB86659FD93ull) >> 48 & 63);
  }
  std::size_t index(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void grow() {
    std::vector<Entry> old;
    old.swap(entries_);
    const std::size_t cap = old.empty() ? 64 : 2 * old.size();
    entries_.assign(cap, Entry{0, none});
    shift_ = 64;
    for (std::size_t c = cap; c > 1; c >>= 1)
      --shift_;
    size_ = 0;
    for (const Entry& e : old)
      if (e.slot != none)
        find_or_insert(e.key, e.slot);
  }
  std::vector<std::uint64_t> filter_; // kFilterWords once the first key is inserted
  std::vector<Entry> entries_;
  std::size_t size_ = 0;
  int shift_ = 64;
};

// floor(x) as a long, for |x| < 2^62 (std::floor is a library call without SSE4.1)
inline long grid_floor(double x) {
  const long c = static_cast<long>(x); // truncation towards zero
  return (static_cast<double>(c) > x) ? c - 1 : c;
}

// The parts shared by the multi-level hash grids below (Front_grid, Overlap_grid): the levels,
// the cell keys, the coarse cells and the cell walk of a query on one level.
namespace grid_cells {

#ifdef CGAL_AFM_PROFILE_TRIANGULATOR
struct Probe_counters {
  std::uint64_t queries = 0, levels = 0, probes = 0, items = 0, scans = 0, coarse = 0;
};
inline Probe_counters& probe_counters() {
  static Probe_counters c;
  return c;
}
#define CGAL_AFM_GRID_COUNT(name, n) (grid_cells::probe_counters().name += (n))
#else
#define CGAL_AFM_GRID_COUNT(name, n) ((void)0)
#endif

constexpr int kLevels = 48;
constexpr long kCoarse = 8; // fine cells per coarse cell and dimension

// the level k of an item of size `size`: the smallest k with unit 2^k >= size (0 for
// size <= unit), at most kLevels - 1
inline int level_of(double size, double unit) {
  if (!(size > unit))
    return 0;
  int e;
  const double m = std::frexp(size / unit, &e); // size/unit = m * 2^e, m in [0.5, 1)
  int k = (m == 0.5) ? e - 1 : e;
  return k < kLevels ? k : kLevels - 1;
}
// the coarse cell of a fine cell coordinate (floor division)
inline long coarse(long c) { return c >= 0 ? c / kCoarse : -((-c + kCoarse - 1) / kCoarse); }
inline std::uint64_t cell_key(long x, long y, long z) {
  std::uint64_t h = static_cast<std::uint64_t>(x) * 0xC2B2AE3D27D4EB4Full;
  h ^= static_cast<std::uint64_t>(y) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  h ^= static_cast<std::uint64_t>(z) * 0x27D4EB2F165667C5ull + (h << 6) + (h >> 2);
  return h;
}

// Calls visit(slot) for the storage slot of every occupied cell (x, y, z) of a level in the
// closed coordinate range [lo, hi], in lexicographic (x, y, z) order. When the range covers
// more cells than the level holds, every cell of the level instead (the caller's box test
// rejects the others); when it covers more than 8 cells (mostly empty, e.g. on a level of
// items much smaller than the query), only the fine cells within the coarse cells of
// `coarse_level` that exist and for which occupied(coarse slot) holds.
//
// `storage[slot]` is the vector of items of a slot. The cells are looked up in batches: the
// hash entries of a batch are requested from memory first, then found, then the item vectors
// of the occupied ones are requested, and only then visited, in the same order. The table
// entries and item vectors of nearby cells lie far apart in memory, and a query meets a cache
// miss at each of them: requested together, the misses overlap instead of following one
// another. The visits and their order are those of a cell-by-cell walk.
template <class Storage, class Occupied, class Visit>
inline void visit_cells(const Grid_cell_map& level, const Grid_cell_map& coarse_level,
                        const long (&lo)[3], const long (&hi)[3], const Storage& storage,
                        const Occupied& occupied, const Visit& visit) {
  const double ncells =
      double(hi[0] - lo[0] + 1) * double(hi[1] - lo[1] + 1) * double(hi[2] - lo[2] + 1);
  CGAL_AFM_GRID_COUNT(levels, 1);
  if (ncells > double(level.size())) {
    CGAL_AFM_GRID_COUNT(scans, 1);
    level.for_each(visit);
    return;
  }
  constexpr int kBatch = 32;
  std::uint64_t keys[kBatch];
  std::uint32_t slots[kBatch];
  int n = 0;
  auto flush = [&]() {
    int m = 0;
    for (int i = 0; i < n; ++i) // (keys the filter rejects are absent: dropped here)
      if (level.prefetch(keys[i]))
        keys[m++] = keys[i];
    int k = 0;
    for (int i = 0; i < m; ++i) {
      const std::uint32_t slot = level.probe(keys[i]);
      if (slot != Grid_cell_map::none) {
        slots[k++] = slot;
        CGAL_AFM_PREFETCH(&storage[slot]);
      }
    }
    for (int i = 0; i < k; ++i)
      CGAL_AFM_PREFETCH(storage[slots[i]].data());
    for (int i = 0; i < k; ++i)
      visit(slots[i]);
    n = 0;
  };
  auto visit_range = [&](const long* a, const long* b) {
    for (long x = a[0]; x <= b[0]; ++x)
      for (long y = a[1]; y <= b[1]; ++y)
        for (long z = a[2]; z <= b[2]; ++z) {
          CGAL_AFM_GRID_COUNT(probes, 1);
          keys[n++] = cell_key(x, y, z);
          if (n == kBatch)
            flush();
        }
  };
  if (ncells <= 8) {
    visit_range(lo, hi);
    flush();
    return;
  }
  long clo[3], chi[3];
  for (int d = 0; d < 3; ++d) {
    clo[d] = coarse(lo[d]);
    chi[d] = coarse(hi[d]);
  }
  for (long x = clo[0]; x <= chi[0]; ++x)
    for (long y = clo[1]; y <= chi[1]; ++y)
      for (long z = clo[2]; z <= chi[2]; ++z) {
        const std::uint32_t cslot = coarse_level.find(cell_key(x, y, z));
        CGAL_AFM_GRID_COUNT(coarse, 1);
        if (cslot == Grid_cell_map::none || !occupied(cslot))
          continue;
        const long c[3] = {x, y, z};
        long a[3], b[3];
        for (int d = 0; d < 3; ++d) {
          a[d] = (std::max)(lo[d], c[d] * kCoarse);
          b[d] = (std::min)(hi[d], c[d] * kCoarse + kCoarse - 1);
        }
        visit_range(a, b);
      }
  flush();
}

} // namespace grid_cells

// A multi-level hash grid of axis-aligned boxes (the triangulator's front-edge fences, output
// triangles and output vertices), answering "which boxes overlap this box?".
//
// An item of size s (at least the largest side of its box; the caller may pass more, e.g. to
// put points at the level of their guidance value) is stored at the level k with
// unit * 2^k >= s, in the cell of size `cell_factor * unit * 2^k` that holds its box center. A
// query visits, on every non-empty level, the cells whose centers may belong to an overlapping
// box (the query box grown by half the level's item size), and tests the items' boxes, stored
// in the cells, before calling back: far items cost a few float comparisons in contiguous
// memory, not an access to the caller's data. Boxes are kept in float, rounded outwards, so the
// test never rejects a box that overlaps (it may accept one that touches within a float ulp;
// the caller's exact tests decide). Because the guidance field is Lipschitz, the items near a
// point have comparable sizes and only a few levels are populated near any query (only the
// levels that hold items are visited).
//
// Items are small non-negative ids. insert() of an id already present moves it (its old box is
// removed), remove() deletes it: removal is immediate (swap with the last item of its cell), so
// queries never meet dead items.
class Front_grid {
public:
  typedef std::array<double, 6> Box; // xmin, ymin, zmin, xmax, ymax, zmax

  explicit Front_grid(double unit = 1.0, double cell_factor = 4.0)
      : unit_(unit), cell_factor_(cell_factor) {
    level_count_.fill(0);
    compute_level_sizes();
  }

  void reset(double unit, const std::array<double, 3>& origin, double cell_factor = 4.0) {
    unit_ = unit;
    origin_ = origin;
    cell_factor_ = cell_factor;
    compute_level_sizes();
    for (auto& m : cells_)
      m.clear();
    for (auto& m : coarse_)
      m.clear();
    cells_storage_.clear();
    coarse_counts_.clear();
    where_.clear();
    level_count_.fill(0);
  }

  // stores `box` for `id` (replacing its previous box, if any); `size` >= the box's largest side
  void insert(int id, const Box& box, double size) {
    remove(id);
    const int k = level_of(size);
    const double cs = cell_size(k);
    const long cx = coord(0.5 * (box[0] + box[3]), 0, cs),
               cy = coord(0.5 * (box[1] + box[4]), 1, cs),
               cz = coord(0.5 * (box[2] + box[5]), 2, cs);
    const std::uint32_t slot =
        cells_[k].find_or_insert(cell_key(cx, cy, cz),
                                 static_cast<std::uint32_t>(cells_storage_.size()));
    if (slot == cells_storage_.size())
      cells_storage_.emplace_back();
    const std::uint32_t cslot =
        coarse_[k].find_or_insert(cell_key(coarse(cx), coarse(cy), coarse(cz)),
                                  static_cast<std::uint32_t>(coarse_counts_.size()));
    if (cslot == coarse_counts_.size())
      coarse_counts_.push_back(0);
    ++coarse_counts_[cslot];
    std::vector<Item>& items = cells_storage_[slot];
    Item it;
    for (int d = 0; d < 3; ++d) {
      it.lo[d] = float_round_down(box[d]);
      it.hi[d] = float_round_up(box[d + 3]);
    }
    it.id = id;
    if (static_cast<std::size_t>(id) >= where_.size())
      where_.resize(static_cast<std::size_t>(id) + 1, Where{none, 0, 0, 0});
    where_[id] = Where{slot, static_cast<std::uint32_t>(items.size()), cslot, k};
    items.push_back(it);
    ++level_count_[k];
  }

  void remove(int id) {
    if (id < 0 || static_cast<std::size_t>(id) >= where_.size() || where_[id].slot == none)
      return;
    const Where w = where_[id];
    std::vector<Item>& items = cells_storage_[w.slot];
    if (w.index + 1 != items.size()) {
      items[w.index] = items.back();
      where_[items[w.index].id].index = w.index;
    }
    items.pop_back();
    --coarse_counts_[w.coarse];
    --level_count_[w.level];
    where_[id].slot = none;
  }

  // calls f(id) for every item whose box may overlap the closed box `q` (every one that does,
  // and a few that miss it by a float ulp). Only items inserted with a size in
  // [min_size, max_size] are needed (the caller may know it, e.g. from the Lipschitz bound of
  // the guidance field): the levels that cannot hold such an item are skipped.
  // f must not insert or remove items. When f accepts (id, const float* lo, const float* hi),
  // it also gets the stored (float, outward-rounded) box of the item, which contains its box:
  // a caller can reject an item from it without touching its own data.
  template <class F>
  void query(const Box& q, F&& f, double min_size = 0,
             double max_size = std::numeric_limits<double>::infinity()) const {
    float qlo[3], qhi[3];
    for (int d = 0; d < 3; ++d) {
      qlo[d] = float_round_down(q[d]);
      qhi[d] = float_round_up(q[d + 3]);
    }
    CGAL_AFM_GRID_COUNT(queries, 1);
    auto visit = [&](const std::vector<Item>& items) {
      CGAL_AFM_GRID_COUNT(items, items.size());
      for (const Item& it : items) // (non-short-circuit: one branch per item)
        if ((it.lo[0] <= qhi[0]) & (it.hi[0] >= qlo[0]) & (it.lo[1] <= qhi[1]) &
            (it.hi[1] >= qlo[1]) & (it.lo[2] <= qhi[2]) & (it.hi[2] >= qlo[2])) {
          if constexpr (std::is_invocable_v<F&, int, const float*, const float*>)
            f(it.id, it.lo, it.hi);
          else
            f(it.id);
        }
    };
    for (int k = 0; k < kLevels; ++k) {
      if (level_count_[k] == 0)
        continue;
      // level k holds the sizes in (unit 2^(k-1), unit 2^k] (level 0: [0, unit])
      const double level_max = level_max_[k];
      const double level_min = k == 0 ? 0.0 : 0.5 * level_max;
      if (k < kLevels - 1 && (level_max < min_size || level_min > max_size))
        continue;
      const double cs = cell_size(k);
      // the center of a box of side <= level_max overlapping q is within level_max / 2 of q
      const double h = 0.5 * level_max * (1 + 1e-12);
      long lo[3], hi[3];
      for (int d = 0; d < 3; ++d) {
        lo[d] = coord(q[d] - h, d, cs);
        hi[d] = coord(q[d + 3] + h, d, cs);
      }
      grid_cells::visit_cells(
          cells_[k], coarse_[k], lo, hi, cells_storage_,
          [&](std::uint32_t cslot) { return coarse_counts_[cslot] != 0; },
          [&](std::uint32_t slot) { visit(cells_storage_[slot]); });
    }
  }

private:
  static constexpr int kLevels = grid_cells::kLevels;
  static constexpr std::uint32_t none = 0xffffffffu;
  typedef Grid_cell_map Cell_map;

  struct Item {
    float lo[3], hi[3];
    int id;
  };
  struct Where {
    std::uint32_t slot, index, coarse;
    int level;
  };

  int level_of(double size) const { return grid_cells::level_of(size, unit_); }
  static long coarse(long c) { return grid_cells::coarse(c); }
  double cell_size(int k) const { return cell_size_[k]; }
  void compute_level_sizes() {
    for (int k = 0; k < kLevels; ++k) {
      level_max_[k] = unit_ * std::ldexp(1.0, k);
      cell_size_[k] = cell_factor_ * unit_ * std::ldexp(1.0, k);
    }
  }
  long coord(double x, int d, double cs) const {
    return grid_floor((x - origin_[d]) / cs);
  }
  static std::uint64_t cell_key(long x, long y, long z) { return grid_cells::cell_key(x, y, z); }

  double unit_;
  double cell_factor_;
  std::array<double, 3> origin_{{0, 0, 0}};
  std::array<Cell_map, kLevels> cells_;
  // per level, the number of items in each coarse cell (kCoarse^3 fine cells), so that a query
  // skips the empty regions of a level without probing their fine cells
  std::array<Cell_map, kLevels> coarse_;
  std::vector<std::uint32_t> coarse_counts_;
  std::vector<std::vector<Item>> cells_storage_; // the items of the occupied cells
  std::vector<Where> where_;                     // id -> (cell slot, index), slot none if absent
  std::array<long, kLevels> level_count_; // the number of items stored at each level
  std::array<double, kLevels> level_max_, cell_size_; // unit 2^k and cell_factor unit 2^k
};


// A multi-level hash grid for boxes that are inserted once and never moved or removed (the
// triangulator's output triangles and output vertices). Unlike Front_grid, an item is stored
// in every cell of its level that its box overlaps, with cells about as large as the level's
// items (`cell_factor` * unit * 2^k, cell_factor >= 1): a query visits only the cells that
// overlap the query box itself, not a region grown by the items' size, so it tests far fewer
// boxes. An item met in several cells is reported once (a per-item stamp of the last query).
// The cells of a box are taken from its double box, for insertion and queries alike: the cell
// coordinate is a monotone function of a point's coordinate, so a point common to an item's
// box and the query box lies in a cell of both, and every overlapping item is found.
class Overlap_grid {
public:
  typedef std::array<double, 6> Box; // xmin, ymin, zmin, xmax, ymax, zmax

  void reset(double unit, const std::array<double, 3>& origin, double cell_factor = 1.0) {
    unit_ = unit;
    origin_ = origin;
    for (int k = 0; k < kLevels; ++k) {
      level_max_[k] = unit_ * std::ldexp(1.0, k);
      inv_cell_[k] = 1.0 / (cell_factor * unit_ * std::ldexp(1.0, k));
      cells_[k].clear();
      coarse_[k].clear();
    }
    storage_.clear();
    seen_.clear();
    stamp_ = 0;
    level_count_.fill(0);
  }

  // stores `box` for `id` (ids are inserted at most once); `size` >= the box's largest side
  void insert(int id, const Box& box, double size) {
    const int k = level_of(size);
    Item it;
    long lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      it.lo[d] = float_round_down(box[d]);
      it.hi[d] = float_round_up(box[d + 3]);
      lo[d] = coord(box[d], d, k);
      hi[d] = coord(box[d + 3], d, k);
    }
    it.id = id;
    for (long x = lo[0]; x <= hi[0]; ++x)
      for (long y = lo[1]; y <= hi[1]; ++y)
        for (long z = lo[2]; z <= hi[2]; ++z) {
          const std::uint32_t slot =
              cells_[k].find_or_insert(cell_key(x, y, z), static_cast<std::uint32_t>(storage_.size()));
          if (slot == storage_.size())
            storage_.emplace_back();
          storage_[slot].push_back(it);
          coarse_[k].find_or_insert(cell_key(coarse(x), coarse(y), coarse(z)), 0);
        }
    if (static_cast<std::size_t>(id) >= seen_.size())
      seen_.resize(static_cast<std::size_t>(id) + 1, 0);
    ++level_count_[k];
  }

  // calls f(id) once for every item whose box may overlap the closed box `q` (every one that
  // does, and a few that miss it by a float ulp). Only items inserted with a size in
  // [min_size, max_size] are needed: the levels that cannot hold such an item are skipped.
  // f must not insert items nor query this grid.
  template <class F>
  void query(const Box& q, F&& f, double min_size = 0,
             double max_size = std::numeric_limits<double>::infinity()) const {
    float qlo[3], qhi[3];
    for (int d = 0; d < 3; ++d) {
      qlo[d] = float_round_down(q[d]);
      qhi[d] = float_round_up(q[d + 3]);
    }
    if (++stamp_ == 0) { // (wrapped around: forget the old stamps)
      std::fill(seen_.begin(), seen_.end(), 0);
      stamp_ = 1;
    }
    const std::uint32_t stamp = stamp_;
    auto visit = [&](const std::vector<Item>& items) {
      for (const Item& it : items) // (non-short-circuit: one branch per item)
        if ((it.lo[0] <= qhi[0]) & (it.hi[0] >= qlo[0]) & (it.lo[1] <= qhi[1]) &
            (it.hi[1] >= qlo[1]) & (it.lo[2] <= qhi[2]) & (it.hi[2] >= qlo[2]) &&
            seen_[it.id] != stamp) {
          seen_[it.id] = stamp;
          f(it.id);
        }
    };
    for (int k = 0; k < kLevels; ++k) {
      if (level_count_[k] == 0)
        continue;
      const double level_max = level_max_[k];
      const double level_min = k == 0 ? 0.0 : 0.5 * level_max;
      if (k < kLevels - 1 && (level_max < min_size || level_min > max_size))
        continue;
      long lo[3], hi[3];
      for (int d = 0; d < 3; ++d) {
        lo[d] = coord(q[d], d, k);
        hi[d] = coord(q[d + 3], d, k);
      }
      grid_cells::visit_cells(
          cells_[k], coarse_[k], lo, hi, storage_, [](std::uint32_t) { return true; },
          [&](std::uint32_t slot) { visit(storage_[slot]); });
    }
  }

private:
  static constexpr int kLevels = grid_cells::kLevels;
  struct Item {
    float lo[3], hi[3];
    int id;
  };
  int level_of(double size) const { return grid_cells::level_of(size, unit_); }
  static long coarse(long c) { return grid_cells::coarse(c); }
  static std::uint64_t cell_key(long x, long y, long z) { return grid_cells::cell_key(x, y, z); }
  long coord(double x, int d, int k) const {
    return grid_floor((x - origin_[d]) * inv_cell_[k]);
  }

  double unit_ = 1.0;
  std::array<double, 3> origin_{{0, 0, 0}};
  std::array<Grid_cell_map, kLevels> cells_, coarse_;
  std::vector<std::vector<Item>> storage_;
  mutable std::vector<std::uint32_t> seen_; // per id, the stamp of the last query reporting it
  mutable std::uint32_t stamp_ = 0;
  std::array<long, kLevels> level_count_{};
  std::array<double, kLevels> level_max_{}, inv_cell_{};
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
