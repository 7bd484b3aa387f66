// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_SMA_STREAM_OUTPUT_H
#define CGAL_ADVANCING_FRONT_MESHING_SMA_STREAM_OUTPUT_H

#include <CGAL/Advancing_front_meshing/Meshing_error.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <unordered_set>
#include <vector>

// The ASCII streaming mesh format (.sma) of
//   M. Isenburg and P. Lindstrom, "Streaming Meshes", IEEE Visualization 2005, pp. 231-238,
// as implemented by its reference reader and writer (M. Isenburg's `SMreader_sma::read_element()`
// in smreader_sma.cpp and `SMwriter_sma::write_triangle(const int*, const bool*)` /
// `write_finalized()` in smwriter_sma.cpp, (C) 2003, distributed with the MeshStreaming tools
// and LAStools). What those two files establish:
//  - one element per line; a line starting with `#` is a comment (before the first element the
//    reader also picks up optional `# nverts N`, `# nfaces N`, `# bb_min x y z`, `# bb_max x y z`);
//  - `v x y z`   : a vertex; vertices are numbered implicitly in the order of their `v` lines;
//  - `f i j k`   : a triangle. A positive index is 1-based and absolute. A NEGATIVE index is
//                  RELATIVE to the number of vertices read so far (`idx = v_count + i`, so -1 is
//                  the vertex of the latest `v` line) and marks this triangle as the last use of
//                  that vertex, i.e. finalizes it (the writer prints `t_idx - v_count` for a
//                  finalized corner, `t_idx + 1` otherwise);
//  - `x i`       : explicit finalization of a vertex, same index convention (negative relative,
//                  positive 1-based absolute), used for vertices whose last triangle was written
//                  before they were known to be finalized, or that have no triangle;
//  - the file is "pre-order" (each vertex precedes the triangles using it) when its first element
//    is a `v` line, which is always the case here.
// Note that a negative index is not minus the 1-based index: it is relative.

namespace CGAL {
namespace Advancing_front_meshing {

namespace internal {

inline void sma_append(std::string& s, long long value) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof(buf), value);
  s.append(buf, r.ptr);
}

inline void sma_append(std::string& s, double value) {
  char buf[32];
  // shortest representation that reads back to the same double: full double precision
  auto r = std::to_chars(buf, buf + sizeof(buf), value);
  if (r.ec != std::errc()) {
    r = std::to_chars(buf, buf + sizeof(buf), value, std::chars_format::general,
                      std::numeric_limits<double>::max_digits10);
  }
  s.append(buf, r.ptr);
}

} // namespace internal

/*!
\ingroup PkgAdvancingFrontMeshingRef

\brief An output controller, model of `AdvancingFrontOutput`, that writes the mesh as it is
generated to a stream in the ASCII streaming mesh format `.sma` of Isenburg and Lindstrom
("Streaming Meshes", IEEE Visualization 2005).

Vertices are written as `v x y z` lines when they arrive; triangles as `f i j k` lines
(1-based indices). A vertex is finalized in the file as soon as `finalize_vertex()` reports it:
with a negative (relative) index in the triangle just written if that triangle uses it, with an
explicit `x` line otherwise. Coordinates are written with full double precision (the shortest
decimal form that reads back to the same `double`).

Nothing but the vertices that are not yet finalized is kept in memory (one hash-set entry each,
used to check the stream), plus one pending triangle, so meshes larger than the main memory can
be written. The file can be read back with `read_sma()`.

\tparam GeomTraits a model of `Kernel`; its `Point_3` and `Vector_3` are the types given to
        `add_vertex()`.

\cgalModels `AdvancingFrontOutput`

\sa `read_sma()`
\sa `Polygon_mesh_output`
\sa `Edge_flip_band`
*/
template <class GeomTraits>
class Sma_stream_output {
public:
  /// \name Types
  /// @{
  /// point type
  typedef typename GeomTraits::Point_3 Point_3;
  /// vector type
  typedef typename GeomTraits::Vector_3 Vector_3;
  /// @}

  /// \name Creation
  /// @{
  /// writes to `os`, which must stay alive until `finish()`. A comment header line is written
  /// immediately.
  explicit Sma_stream_output(std::ostream& os) : os_(os) {
    os_ << "# streaming mesh, ascii (Isenburg and Lindstrom 2005), written by "
           "CGAL::Advancing_front_meshing::Sma_stream_output\n";
    active_.reserve(1024);
    line_.reserve(128);
  }
  /// @}

  /// \name Output controller
  /// @{
  /// writes the vertex `i` at `p`. The normal is not stored by the format.
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if `i` is not the number of vertices
  /// received so far.
  void add_vertex(std::size_t i, const Point_3& p, const Vector_3& /* n */) {
    if (i != vertex_count_)
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Sma_stream_output: vertex indices must be consecutive from 0");
    flush_pending();
    line_.assign("v ");
    internal::sma_append(line_, CGAL::to_double(p.x()));
    line_.push_back(' ');
    internal::sma_append(line_, CGAL::to_double(p.y()));
    line_.push_back(' ');
    internal::sma_append(line_, CGAL::to_double(p.z()));
    line_.push_back('\n');
    os_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
    active_.insert(i);
    ++vertex_count_;
  }

  /// writes the triangle `(i, j, k)`; its line is completed (finalization flags) at the next
  /// call.
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if an index is not a vertex received
  /// and not yet finalized, or if two indices are equal.
  void add_triangle(std::size_t i, std::size_t j, std::size_t k) {
    check_active(i);
    check_active(j);
    check_active(k);
    if (i == j || j == k || k == i)
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Sma_stream_output: degenerate triangle (repeated vertex)");
    flush_pending();
    pending_ = {i, j, k};
    pending_final_ = {false, false, false};
    has_pending_ = true;
    ++triangle_count_;
  }

  /// finalizes the vertex `i` in the file.
  /// \throws Meshing_error (`Error_code::INVALID_INPUT`) if `i` is not a vertex received and
  /// not yet finalized.
  void finalize_vertex(std::size_t i) {
    if (active_.erase(i) == 0)
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Sma_stream_output: finalize_vertex() of an unknown or already "
                          "finalized vertex");
    if (has_pending_) {
      for (int c = 0; c < 3; ++c) {
        if (pending_[c] == i) {
          pending_final_[c] = true;
          return;
        }
      }
      pending_x_.push_back(i); // written after the pending triangle, to keep the event order
    } else {
      write_x(i);
    }
  }

  /// writes the pending triangle, finalizes the vertices that were not finalized (there are
  /// none if the stream respected `AdvancingFrontOutput`) and flushes the stream.
  /// \throws Meshing_error (`Error_code::MESHING_FAILED`) if writing to the stream failed.
  void finish() {
    flush_pending();
    if (!active_.empty()) {
      std::vector<std::size_t> left(active_.begin(), active_.end());
      std::sort(left.begin(), left.end());
      for (std::size_t v : left)
        write_x(v);
      active_.clear();
    }
    os_.flush();
    if (!os_)
      throw Meshing_error(Error_code::MESHING_FAILED,
                          "Sma_stream_output: writing the .sma stream failed");
  }
  /// @}

  /// \name Statistics
  /// @{
  /// number of vertices written
  std::size_t number_of_vertices() const { return vertex_count_; }
  /// number of triangles written
  std::size_t number_of_triangles() const { return triangle_count_; }
  /// number of vertices written and not yet finalized
  std::size_t number_of_active_vertices() const { return active_.size(); }
  /// @}

private:
  void check_active(std::size_t i) const {
    if (active_.find(i) == active_.end())
      throw Meshing_error(Error_code::INVALID_INPUT,
                          "Sma_stream_output: a triangle uses an unknown or finalized vertex");
  }

  // index as written in the file: negative and relative if finalized, else 1-based
  long long file_index(std::size_t i, bool finalized) const {
    return finalized ? static_cast<long long>(i) - static_cast<long long>(vertex_count_)
                     : static_cast<long long>(i) + 1;
  }

  void write_x(std::size_t i) {
    line_.assign("x ");
    internal::sma_append(line_, file_index(i, true));
    line_.push_back('\n');
    os_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  }

  void flush_pending() {
    if (!has_pending_)
      return;
    line_.assign("f");
    for (int c = 0; c < 3; ++c) {
      line_.push_back(' ');
      internal::sma_append(line_, file_index(pending_[c], pending_final_[c]));
    }
    line_.push_back('\n');
    os_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
    has_pending_ = false;
    for (std::size_t v : pending_x_)
      write_x(v);
    pending_x_.clear();
  }

  std::ostream& os_;
  std::unordered_set<std::size_t> active_; // written, not yet finalized
  std::size_t vertex_count_ = 0;
  std::size_t triangle_count_ = 0;
  std::array<std::size_t, 3> pending_{};
  std::array<bool, 3> pending_final_{};
  bool has_pending_ = false;
  std::vector<std::size_t> pending_x_; // finalized while a triangle was pending
  std::string line_;
};

/// \ingroup PkgAdvancingFrontMeshingRef
/// \brief What `read_sma()` found besides the mesh.
struct Sma_read_info {
  /// number of vertices finalized by the file (by a negative index or an `x` line)
  std::size_t finalized_vertices = 0;
  /// largest number of vertices read and not yet finalized at any time (the "front width" of
  /// the stream: the memory a streaming reader needs)
  std::size_t maximum_active_vertices = 0;
  /// for each vertex, the number of triangles read when it was finalized, or
  /// `std::size_t(-1)` if it never was
  std::vector<std::size_t> finalized_after_triangles;
  /// the line number (1-based) of the first error, 0 if none
  std::size_t error_line = 0;
  /// a description of the first error, empty if none
  std::string error;
};

/*!
\ingroup PkgAdvancingFrontMeshingRef

\brief reads an ASCII streaming mesh (`.sma`, Isenburg and Lindstrom 2005) from `is` and checks
that it is a valid pre-order stream.

The points are appended to `points` and the triangles to `triangles` with 0-based indices into
the points read (whatever `points` contained before is not counted). Reading stops with
`false` at the first line that is not a comment, a blank line, or a well-formed `v`, `f` or `x`
line, or when an index does not refer to a vertex already read and not yet finalized, when a
triangle repeats a vertex, or when a vertex is finalized twice. Vertices that the file never
finalizes are accepted (the format allows it); `info` tells how many were.

\tparam PointRange a `std::vector`-like container of a point type constructible from three
        `double`s
\tparam TriangleRange a `std::vector`-like container of `std::array<std::size_t, 3>` (or of
        any type brace-constructible from three `std::size_t`)

\param is the input stream
\param points receives the vertex positions
\param triangles receives the triangles
\param info if not null, receives the finalization data and the error message

\returns `true` if the whole stream was read and is valid.

\sa `Sma_stream_output`
*/
template <class PointRange, class TriangleRange>
bool read_sma(std::istream& is, PointRange& points, TriangleRange& triangles,
              Sma_read_info* info = nullptr) {
  typedef typename PointRange::value_type Point;
  typedef typename TriangleRange::value_type Triangle;
  const std::size_t npos = static_cast<std::size_t>(-1);

  Sma_read_info local;
  Sma_read_info& inf = info ? *info : local;
  inf = Sma_read_info();

  std::vector<char> finalized; // per vertex of the file
  std::size_t active = 0, ntriangles = 0, line_number = 0;
  std::string line;

  auto fail = [&](const std::string& what) {
    inf.error_line = line_number;
    inf.error = what;
    return false;
  };
  auto skip_blanks = [](const char*& p, const char* end) {
    while (p != end && (*p == ' ' || *p == '\t' || *p == '\r'))
      ++p;
  };
  // resolves an index of the file to a 0-based vertex index, or npos
  auto resolve = [&](long long idx) -> std::size_t {
    const long long nv = static_cast<long long>(finalized.size());
    long long v = idx < 0 ? nv + idx : idx - 1;
    if (idx == 0 || v < 0 || v >= nv)
      return npos;
    return static_cast<std::size_t>(v);
  };

  while (std::getline(is, line)) {
    ++line_number;
    const char* p = line.data();
    const char* end = p + line.size();
    skip_blanks(p, end);
    if (p == end || *p == '#')
      continue;
    const char kind = *p++;
    if (p != end && *p != ' ' && *p != '\t')
      return fail("unknown element '" + line.substr(0, 16) + "'");

    if (kind == 'v') {
      double c[3];
      for (int d = 0; d < 3; ++d) {
        skip_blanks(p, end);
        auto r = std::from_chars(p, end, c[d]);
        if (r.ec != std::errc())
          return fail("malformed vertex line");
        p = r.ptr;
      }
      skip_blanks(p, end);
      if (p != end)
        return fail("trailing characters on a vertex line");
      points.push_back(Point(c[0], c[1], c[2]));
      finalized.push_back(0);
      inf.finalized_after_triangles.push_back(npos);
      ++active;
      inf.maximum_active_vertices = (std::max)(inf.maximum_active_vertices, active);
    } else if (kind == 'f' || kind == 'x') {
      const int n = kind == 'f' ? 3 : 1;
      long long idx[3];
      std::size_t v[3];
      for (int d = 0; d < n; ++d) {
        skip_blanks(p, end);
        auto r = std::from_chars(p, end, idx[d]);
        if (r.ec != std::errc())
          return fail(kind == 'f' ? "malformed triangle line" : "malformed finalization line");
        p = r.ptr;
        v[d] = resolve(idx[d]);
        if (v[d] == npos)
          return fail("index refers to a vertex not read yet");
        if (finalized[v[d]])
          return fail("index refers to a vertex already finalized");
      }
      skip_blanks(p, end);
      if (p != end)
        return fail("trailing characters on a triangle or finalization line");
      if (kind == 'f') {
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
          return fail("triangle with a repeated vertex");
        triangles.push_back(Triangle{v[0], v[1], v[2]});
        ++ntriangles;
      }
      for (int d = 0; d < n; ++d) {
        if (kind == 'x' || idx[d] < 0) {
          finalized[v[d]] = 1;
          inf.finalized_after_triangles[v[d]] = ntriangles;
          ++inf.finalized_vertices;
          --active;
        }
      }
    } else {
      return fail("unknown element '" + line.substr(0, 16) + "'");
    }
  }
  if (is.bad())
    return fail("read error");
  return true;
}

} // namespace Advancing_front_meshing
} // namespace CGAL

#endif // CGAL_ADVANCING_FRONT_MESHING_SMA_STREAM_OUTPUT_H
