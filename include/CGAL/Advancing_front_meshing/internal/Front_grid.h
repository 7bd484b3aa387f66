// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FRONT_GRID_H
#define CGAL_ADVANCING_FRONT_MESHING_INTERNAL_FRONT_GRID_H

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Advancing_front_meshing {
namespace internal {

// A multi-level hash grid over front edges, keyed by edge midpoints. An edge of length L is
// stored at the level k with unit * 2^k >= L in cells of size 4 * unit * 2^k, so a ball query
// of radius R visits about ((2R + L) / cell + 1)^3 cells per non-empty level. Because the
// guidance field is Lipschitz, the edges near a point have comparable lengths and only a few
// levels are populated near any query. (Level counts only grow: a level once used stays
// visited, so a hash collision can never hide a live edge.) Entries are removed lazily: an entry
// (edge, stamp) is alive while the caller's `is_alive(edge, stamp)` says so; dead entries are
// compacted when their cell is visited.
class Front_grid {
public:
  struct Item {
    int id;
    unsigned stamp;
  };

  explicit Front_grid(double unit = 1.0) : unit_(unit) { level_count_.fill(0); }

  void reset(double unit, const std::array<double, 3>& origin) {
    unit_ = unit;
    origin_ = origin;
    for (auto& m : cells_)
      m.clear();
    items_.clear();
    level_count_.fill(0);
  }

  void insert(int id, unsigned stamp, const std::array<double, 3>& mid, double length) {
    const int k = level_of(length);
    const double cs = cell_size(k);
    const long cx = coord(mid[0], 0, cs), cy = coord(mid[1], 1, cs), cz = coord(mid[2], 2, cs);
    const std::uint64_t key = cell_key(cx, cy, cz);
    std::uint32_t& slot = cells_[k].find_or_insert(key, static_cast<std::uint32_t>(items_.size()));
    if (slot == items_.size())
      items_.push_back(Cell{{{cx, cy, cz}}, false, {}});
    Cell& cell = items_[slot];
    if (cell.c[0] != cx || cell.c[1] != cy || cell.c[2] != cz)
      cell.mixed = true; // two cells with the same hash share the slot
    cell.items.push_back(Item{id, stamp});
    ++level_count_[k];
  }

  // calls f(id) for every live edge whose midpoint is within R + (max half length of its level)
  // of c, i.e. every live edge that may come within R of c (and some more).
  // Only the items inserted with a length in [min_length, max_length] are needed (the caller
  // may know it, e.g. from the Lipschitz bound of the guidance field): the levels that cannot
  // hold such an item are skipped.
  template <class Alive, class F>
  void query(const std::array<double, 3>& c, double R, const Alive& is_alive, F&& f,
             double min_length = 0,
             double max_length = std::numeric_limits<double>::infinity()) {
    for (int k = 0; k < kLevels; ++k) {
      if (level_count_[k] == 0)
        continue;
      // level k holds the lengths in (unit 2^(k-1), unit 2^k] (level 0: [0, unit])
      const double level_max = unit_ * std::ldexp(1.0, k);
      const double level_min = k == 0 ? 0.0 : 0.5 * level_max;
      if (k < kLevels - 1 && (level_max < min_length || level_min > max_length))
        continue;
      const double cs = cell_size(k);
      const double Rk = R + 0.5 * unit_ * std::ldexp(1.0, k);
      long lo[3], hi[3];
      for (int d = 0; d < 3; ++d) {
        lo[d] = coord(c[d] - Rk, d, cs);
        hi[d] = coord(c[d] + Rk, d, cs);
      }
      auto visit = [&](std::vector<Item>& items) {
        std::size_t w = 0;
        for (std::size_t r = 0; r < items.size(); ++r)
          if (is_alive(items[r].id, items[r].stamp))
            items[w++] = items[r];
        items.resize(w);
        for (std::size_t r = 0; r < w; ++r)
          f(items[r].id);
      };
      const Cell_map& level = cells_[k];
      const double ncells =
          double(hi[0] - lo[0] + 1) * double(hi[1] - lo[1] + 1) * double(hi[2] - lo[2] + 1);
      if (ncells > double(level.size())) {
        // the box covers more cells than the level holds: scan the level's cells instead
        level.for_each([&](std::uint32_t slot) {
          const Cell& cell = items_[slot];
          if (cell.mixed || (cell.c[0] >= lo[0] && cell.c[0] <= hi[0] && cell.c[1] >= lo[1] &&
                             cell.c[1] <= hi[1] && cell.c[2] >= lo[2] && cell.c[2] <= hi[2]))
            visit(items_[slot].items);
        });
        continue;
      }
      for (long x = lo[0]; x <= hi[0]; ++x)
        for (long y = lo[1]; y <= hi[1]; ++y)
          for (long z = lo[2]; z <= hi[2]; ++z) {
            const std::uint32_t slot = level.find(cell_key(x, y, z));
            if (slot != Cell_map::none)
              visit(items_[slot].items);
          }
    }
  }

private:
  static constexpr int kLevels = 48;

  // Open-addressing hash table (linear probing, Fibonacci hashing) from cell keys to slots of
  // `items_`: about three times faster than std::unordered_map here, where finds dominate and
  // most probed cells are empty.
  class Cell_map {
  public:
    static constexpr std::uint32_t none = 0xffffffffu;
    std::size_t size() const { return size_; }
    void clear() {
      keys_.clear();
      slots_.clear();
      size_ = 0;
      shift_ = 64;
    }
    std::uint32_t find(std::uint64_t key) const {
      if (size_ == 0)
        return none;
      const std::size_t mask = keys_.size() - 1;
      for (std::size_t i = index(key);; i = (i + 1) & mask) {
        if (slots_[i] == none)
          return none;
        if (keys_[i] == key)
          return slots_[i];
      }
    }
    // the slot of `key`, inserted with `slot` if absent
    std::uint32_t& find_or_insert(std::uint64_t key, std::uint32_t slot) {
      if (2 * (size_ + 1) > keys_.size())
        grow();
      const std::size_t mask = keys_.size() - 1;
      std::size_t i = index(key);
      for (; slots_[i] != none; i = (i + 1) & mask)
        if (keys_[i] == key)
          return slots_[i];
      keys_[i] = key;
      slots_[i] = slot;
      ++size_;
      return slots_[i];
    }
    template <class F>
    void for_each(F&& f) const {
      for (std::size_t i = 0; i < slots_.size(); ++i)
        if (slots_[i] != none)
          f(slots_[i]);
    }

  private:
    std::size_t index(std::uint64_t key) const {
      return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
    }
    void grow() {
      std::vector<std::uint64_t> keys;
      std::vector<std::uint32_t> slots;
      keys.swap(keys_);
      slots.swap(slots_);
      const std::size_t cap = slots.empty() ? 64 : 2 * slots.size();
      keys_.assign(cap, 0);
      slots_.assign(cap, none);
      shift_ = 64;
      for (std::size_t c = cap; c > 1; c >>= 1)
        --shift_;
      size_ = 0;
      for (std::size_t i = 0; i < slots.size(); ++i)
        if (slots[i] != none)
          find_or_insert(keys[i], slots[i]);
    }
    std::vector<std::uint64_t> keys_;
    std::vector<std::uint32_t> slots_;
    std::size_t size_ = 0;
    int shift_ = 64;
  };

  int level_of(double length) const {
    if (!(length > unit_))
      return 0;
    int e;
    const double m = std::frexp(length / unit_, &e); // length/unit = m * 2^e, m in [0.5, 1)
    int k = (m == 0.5) ? e - 1 : e;
    return k < kLevels ? k : kLevels - 1;
  }
  double cell_size(int k) const { return 4.0 * unit_ * std::ldexp(1.0, k); }
  long coord(double x, int d, double cs) const {
    return static_cast<long>(std::floor((x - origin_[d]) / cs));
  }
  static std::uint64_t cell_key(long x, long y, long z) {
    std::uint64_t h = static_cast<std::uint64_t>(x) * 0xC2B2AE3D27D4EB4Full;
    h ^= static_cast<std::uint64_t>(y) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(z) * 0x27D4EB2F165667C5ull + (h << 6) + (h >> 2);
    return h;
  }

  double unit_;
  std::array<double, 3> origin_{{0, 0, 0}};
  std::array<Cell_map, kLevels> cells_;
  struct Cell {
    std::array<long, 3> c; // cell coordinates (the table holds only their hash)
    bool mixed;            // a hash collision put items of another cell here too
    std::vector<Item> items;
  };
  std::vector<Cell> items_; // the occupied cells
  std::array<long, kLevels> level_count_;
};

} // namespace internal
} // namespace Advancing_front_meshing
} // namespace CGAL

#endif
