// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// benchmark_remesh DATA_DIR [--rho R] [--eta E] [--big] [--models a,b,...] [--timeout S]
//                  [--delta-rho R] [--delta-eta E] [--delta-passes N] [--no-equal-error] [--scaling MODEL]
//                  [--save DIR]
//
// Speed, memory and quality of CGAL::Advancing_front_meshing::remesh() against two CGAL peers,
// in the same run, on the same machine:
//  (1) this package at rho (default 0.5), eta (default 1.25);
//  (2) CGAL::Polygon_mesh_processing::isotropic_remeshing, 5 iterations, with a target edge
//      length chosen (one to three trial runs, faces ~ 1/L^2) so that its output face count
//      matches (1) within 10%;
//  (3) CGAL Mesh_3 surface meshing of the polyhedral domain (Polyhedral_mesh_domain_3,
//      make_mesh_3 with facet criteria only: facet_angle 25, no facet_size, facet_distance
//      searched over up to 4 trials so that its two-sided Hausdorff error matches (1)'s);
//      closed inputs only;
//  (4) this package with the absolute error target max_error (rho --delta-rho, default 1.0,
//      eta --delta-eta, default 1.4),
//      max_error searched (up to 5 trials) so that its Hausdorff error is at most that of the
//      matched Mesh_3 run of (3): the equal-error comparison (faces, q(0.5%), time).
// --scaling MODEL instead remeshes one input (e.g. bunny00-1.2M) with this package at rho 1,
// 1/2, 1/4 and 1/8 (about 4 times the faces each step) and prints the time per output face of
// each phase: the "time linear in output size" check.
// Each method runs in a forked child process so that each row has its own peak resident set
// (VmHWM of /proc/self/status); the child sends its timings, peak memory and output mesh back
// through a pipe, and the parent measures quality and the two-sided Hausdorff distance
// (PMP::bounded_error_symmetric_Hausdorff_distance, error bound 1e-4 of the bbox diagonal).
// Prints three Markdown tables on standard output, progress on standard error.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Advancing_front_meshing/Mesh_quality.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>
#include <CGAL/Advancing_front_meshing/parameters.h>
#include <CGAL/Advancing_front_meshing/remesh.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_mesh_domain_3.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <malloc.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

namespace AFM = CGAL::Advancing_front_meshing;
namespace P = CGAL::Advancing_front_meshing::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

// Mesh_3 on the polyhedral domain of a Surface_mesh
typedef CGAL::Polyhedral_mesh_domain_3<Mesh, K> Mesh_domain;
typedef CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Mesh_criteria;

namespace {

// ----------------------------------------------------------------------------------------------
// Memory and time
// ----------------------------------------------------------------------------------------------

// a "VmXXX:" field of /proc/self/status, in kB (-1 if unavailable)
long status_kb(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while (std::getline(f, line))
    if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':')
      return std::atol(line.c_str() + n + 1);
  return -1;
}

// resets VmHWM to the current resident set (Linux >= 4.0); a freshly forked child starts with
// its own high-water mark anyway, this only makes it explicit
void reset_peak_rss() {
  if (FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
    std::fputs("5", f);
    std::fclose(f);
  }
}

double cpu_seconds() {
  rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ----------------------------------------------------------------------------------------------
// One method run in a forked child
// ----------------------------------------------------------------------------------------------

// Plain numbers sent from the child to the parent.
struct Run_numbers {
  int ok = 0;
  double wall = 0, cpu = 0;                                          // seconds of the method
  double t_curv = 0, t_guid = 0, t_trim = 0, t_tri = 0, t_flips = 0; // this package's phases
  double base_kb = 0, peak_kb = 0; // RSS when the method starts, VmHWM when it ends
  double error_bound = 0;          // this package's a-priori bound (absolute)
  double faces = 0, samples = 0, samples_trimmed = 0;
  double forced_fronts = 0, rescued_fronts = 0, polygon_fill_triangles = 0;
  // this package's memory by phase (kB): peak of the surface set-up, resident after it, resident
  // after the guidance field and its trimming
  double setup_peak_kb = 0, setup_rss_kb = 0, field_rss_kb = 0;
};

// Records the resident set between the phases of this package (progress report only).
struct Memory_visitor {
  Run_numbers* n;
  void start_phase(AFM::Phase p) {
    if (p == AFM::Phase::GUIDANCE_FIELD) {
      n->setup_peak_kb = double(status_kb("VmHWM"));
      n->setup_rss_kb = double(status_kb("VmRSS"));
    }
  }
  void end_phase(AFM::Phase p, double) {
    if (p == AFM::Phase::TRIMMING)
      n->field_rss_kb = double(status_kb("VmRSS"));
  }
};

struct Run {
  Run_numbers n;
  std::string message; // why it failed
  Mesh output;
};

// The method: computes the output, returns a pointer to it (`scratch` or a mesh of its own).
typedef std::function<const Mesh*(Run_numbers&, Mesh& scratch)> Method;

void append_bytes(std::string& buf, const void* p, std::size_t n) {
  buf.append(static_cast<const char*>(p), n);
}
template <class T>
void append_pod(std::string& buf, const T& v) {
  append_bytes(buf, &v, sizeof(T));
}

struct Reader {
  const std::string& buf;
  std::size_t pos = 0;
  bool ok = true;
  template <class T>
  T pod() {
    T v{};
    if (pos + sizeof(T) > buf.size()) {
      ok = false;
      return v;
    }
    std::memcpy(&v, buf.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
};

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t' || c == '|')
      c = ' ';
  std::string out;
  for (char c : s)
    if (!(c == ' ' && (out.empty() || out.back() == ' ')))
      out += c;
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  if (out.size() > 160)
    out = out.substr(0, 157) + "...";
  return out;
}

// Runs `method` in a child process; the child's peak RSS is its own. A child killed by a
// signal (assertion, out of memory, timeout) gives a failed run.
Run run_forked(const Method& method, unsigned timeout_s) {
  Run run;
  std::cout.flush();
  std::cerr.flush();
  malloc_trim(0); // give the parent's free heap back so the child starts lean
  int fd[2];
  if (pipe(fd) != 0) {
    run.message = "pipe() failed";
    return run;
  }
  const pid_t pid = fork();
  if (pid < 0) {
    close(fd[0]);
    close(fd[1]);
    run.message = "fork() failed";
    return run;
  }
  if (pid == 0) { // child
    close(fd[0]);
    if (timeout_s > 0)
      alarm(timeout_s);
    Run_numbers n;
    std::string message;
    Mesh scratch;
    const Mesh* out = nullptr;
    reset_peak_rss();
    n.base_kb = double(status_kb("VmRSS"));
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    try {
      out = method(n, scratch);
      n.ok = out != nullptr;
      if (!out)
        message = "no output";
    } catch (const AFM::Meshing_error& e) {
      message = e.what();
    } catch (const std::exception& e) {
      message = e.what();
    } catch (...) {
      message = "unknown exception";
    }
    n.wall = seconds_since(t0);
    n.cpu = cpu_seconds() - c0;
    n.peak_kb = double(status_kb("VmHWM"));
    alarm(0);
    // serialize: numbers, message, points, triangles
    std::string buf;
    append_pod(buf, n);
    message = one_line(message);
    append_pod(buf, std::uint64_t(message.size()));
    buf += message;
    if (n.ok) {
      Mesh& m = const_cast<Mesh&>(*out); // the child's own copy-on-write pages
      m.collect_garbage();
      n.faces = double(m.number_of_faces());
      std::memcpy(&buf[0], &n, sizeof(n));
      append_pod(buf, std::uint64_t(m.number_of_vertices()));
      for (Mesh::Vertex_index v : m.vertices()) {
        const Point_3& p = m.point(v);
        const double xyz[3] = {p.x(), p.y(), p.z()};
        append_bytes(buf, xyz, sizeof xyz);
      }
      append_pod(buf, std::uint64_t(m.number_of_faces()));
      for (Mesh::Face_index f : m.faces()) {
        std::uint32_t t[3];
        int i = 0;
        for (Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
          if (i < 3)
            t[i++] = std::uint32_t(v.idx());
        append_bytes(buf, t, sizeof t);
      }
    }
    std::size_t written = 0;
    while (written < buf.size()) {
      const ssize_t w = write(fd[1], buf.data() + written, buf.size() - written);
      if (w <= 0)
        break;
      written += std::size_t(w);
    }
    close(fd[1]);
    std::cout.flush();
    std::cerr.flush();
    _exit(0);
  }
  // parent
  close(fd[1]);
  std::string buf;
  char chunk[1 << 16];
  for (;;) {
    const ssize_t r = read(fd[0], chunk, sizeof chunk);
    if (r > 0)
      buf.append(chunk, std::size_t(r));
    else if (r == 0 || errno != EINTR)
      break;
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    run.message = sig == SIGALRM   ? "timeout after " + std::to_string(timeout_s) + " s"
                  : sig == SIGKILL ? "killed (out of memory?)"
                                   : std::string("killed by signal ") + strsignal(sig);
    return run;
  }
  Reader rd{buf};
  run.n = rd.pod<Run_numbers>();
  const std::uint64_t msg_size = rd.pod<std::uint64_t>();
  if (!rd.ok || rd.pos + msg_size > buf.size()) {
    run.n.ok = 0;
    run.message = "the child process sent no result";
    return run;
  }
  run.message = buf.substr(rd.pos, msg_size);
  rd.pos += msg_size;
  if (!run.n.ok)
    return run;
  std::vector<Point_3> points(rd.pod<std::uint64_t>());
  for (Point_3& p : points) {
    const double x = rd.pod<double>(), y = rd.pod<double>(), z = rd.pod<double>();
    p = Point_3(x, y, z);
  }
  std::vector<std::array<std::size_t, 3>> triangles(rd.pod<std::uint64_t>());
  for (auto& t : triangles)
    for (int i = 0; i < 3; ++i)
      t[i] = rd.pod<std::uint32_t>();
  if (!rd.ok) {
    run.n.ok = 0;
    run.message = "truncated result from the child process";
    return run;
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(triangles))
    PMP::orient_polygon_soup(points, triangles); // e.g. a non-manifold Mesh_3 surface
  PMP::polygon_soup_to_polygon_mesh(points, triangles, run.output);
  return run;
}

// ----------------------------------------------------------------------------------------------
// Input
// ----------------------------------------------------------------------------------------------

// 1-to-4 split at the edge midpoints: the new vertices lie on the input triangles, so the
// surface (and its Hausdorff distance to anything) is unchanged.
Mesh midpoint_subdivision(const Mesh& m) {
  Mesh r;
  r.reserve(m.number_of_vertices() + m.number_of_edges(),
            2 * m.number_of_edges() + 3 * m.number_of_faces(), 4 * m.number_of_faces());
  std::vector<Mesh::Vertex_index> vmap(m.num_vertices()), emap(m.num_edges());
  for (Mesh::Vertex_index v : m.vertices())
    vmap[v.idx()] = r.add_vertex(m.point(v));
  for (Mesh::Edge_index e : m.edges())
    emap[e.idx()] = r.add_vertex(CGAL::midpoint(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
  for (Mesh::Face_index f : m.faces()) {
    const Mesh::Halfedge_index h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    const Mesh::Vertex_index v0 = vmap[m.source(h0).idx()], v1 = vmap[m.target(h0).idx()],
                             v2 = vmap[m.target(h1).idx()];
    const Mesh::Vertex_index m01 = emap[m.edge(h0).idx()], m12 = emap[m.edge(h1).idx()],
                             m20 = emap[m.edge(h2).idx()];
    r.add_face(v0, m01, m20);
    r.add_face(m01, v1, m12);
    r.add_face(m20, m12, v2);
    r.add_face(m01, m12, m20);
  }
  return r;
}

struct Model {
  std::string name;
  Mesh mesh;
  bool closed = false;
  bool skip_hausdorff = false; // the scaling runs: quality only
  double diag = 0, area = 0;
};

// ----------------------------------------------------------------------------------------------
// Results
// ----------------------------------------------------------------------------------------------

struct Row {
  std::string model, method;
  bool ok = false, is_this = false;
  std::string message;
  Run_numbers n;
  AFM::Quality_report q;
  double hausdorff = -1; // absolute
};

struct Model_summary {
  std::string model;
  std::size_t input_faces = 0;
  double input_mb = 0;
  Row afm, iso, m3;
  Row m3_accurate; // fewest-faces Mesh_3 trial at most as far as this package's error
  bool has_m3_accurate = false;
  Row at_m3_error; // this package with max_error, searched to Mesh_3's error (matched row)
};

double hausdorff(const Mesh& a, const Mesh& b, double diag) {
  return PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(a, b, 1e-4 * diag);
}

std::string save_dir; // --save DIR: every measured output mesh goes to DIR/<model>_<k>.off
int saved_meshes = 0;

void measure(Row& row, const Run& run, const Model& model) {
  row.n = run.n;
  row.ok = run.n.ok != 0;
  row.message = run.message;
  if (!row.ok)
    return;
  if (!save_dir.empty()) {
    const std::string file =
        save_dir + "/" + model.name + "_" + std::to_string(++saved_meshes) + ".off";
    if (CGAL::IO::write_polygon_mesh(file, run.output, CGAL::parameters::stream_precision(17)))
      std::cerr << " (saved " << file << ")";
    else
      std::cerr << " (could not write " << file << ")";
  }
  row.q = AFM::compute_quality(run.output);
  if (!model.skip_hausdorff)
    row.hausdorff = hausdorff(model.mesh, run.output, model.diag);
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string mb(double kb) { return fixed(kb / 1024., 1); }

const char* dash = "–";

void print_row(std::ostream& out, const Row& r, const Model& m) {
  out << "| " << r.model << " | " << r.method << " | ";
  if (!r.ok) {
    out << (r.message.rfind("n/a", 0) == 0 ? r.message : "failed: " + r.message);
    for (int i = 0; i < 13; ++i)
      out << " | " << dash;
    out << " |\n";
    return;
  }
  out << r.q.faces << " | ";
  if (r.is_this)
    out << fixed(r.n.t_curv, 3) << " | " << fixed(r.n.t_guid, 3) << " | " << fixed(r.n.t_trim, 3)
        << " | " << fixed(r.n.t_tri, 3) << " | " << fixed(r.n.t_flips, 3) << " | ";
  else
    out << dash << " | " << dash << " | " << dash << " | " << dash << " | " << dash << " | ";
  out << fixed(r.n.wall, 3) << " | " << fixed(r.n.cpu, 2) << " | " << mb(r.n.peak_kb) << " | "
      << fixed(r.q.min_angle_deg, 1) << " | " << fixed(r.q.q_p05, 3) << " | "
      << fixed(r.q.q_median, 3) << " | " << fixed(100. * r.hausdorff / m.diag, 3) << " | ";
  if (r.is_this)
    out << fixed(100. * r.n.error_bound / m.diag, 3);
  else
    out << dash;
  out << " |\n";
}

// ----------------------------------------------------------------------------------------------
// The three methods
// ----------------------------------------------------------------------------------------------

struct Options {
  std::string data_dir;
  double rho = 0.5, eta = 1.25;
  double delta_rho = 1.0;   // rho of the max_error runs (2.094 = 2pi/3: see the README)
  double delta_eta = 1.4;   // eta of the max_error runs (session 8 measurements, README)
  int delta_passes = 2;     // error_target_passes of the max_error runs (session 9, README)
  bool equal_error = true;  // run this package with max_error at Mesh_3's error
  bool big = false;
  std::string scaling; // model of the scaling table (empty: the comparison tables)
  unsigned timeout = 900;
  std::vector<std::string> models{"bunny00",          "armadillo",           "bear",   "eight",
                                  "mesh_with_border", "elephant-with-holes", "fandisk"};
};

// this package at opt.rho, or, with max_error > 0, at opt.delta_rho with that absolute error
Row run_this(const Model& model, const Options& opt, double max_error = 0) {
  Row row;
  row.model = model.name;
  row.is_this = true;
  const double rho = max_error > 0 ? opt.delta_rho : opt.rho,
               eta = max_error > 0 ? opt.delta_eta : opt.eta;
  row.method = "this package (rho " + fixed(rho, 2) + ", eta " + fixed(eta, 2) +
               (max_error > 0 ? ", max_error " + fixed(100 * max_error / model.diag, 3) + "%" +
                                    (opt.delta_passes != 2
                                         ? ", passes " + std::to_string(opt.delta_passes)
                                         : "")
                              : "") +
               ")";
  std::cerr << "[" << model.name << "] this package"
            << (max_error > 0 ? " max_error=" + fixed(100 * max_error / model.diag, 4) + "%" : "")
            << " ..." << std::flush;
  const Mesh& in = model.mesh;
  Run run = run_forked(
      [&](Run_numbers& n, Mesh& out) -> const Mesh* {
        Memory_visitor vis{&n};
        const AFM::Meshing_statistics s = AFM::remesh(
            in, out, P::combine(P::rho(rho), P::eta(eta), P::max_error(max_error),
                                P::error_target_passes(opt.delta_passes),
                                P::visitor(std::ref(vis))));
        n.t_curv = s.time_curvature;
        n.t_guid = s.time_guidance_field;
        n.t_trim = s.time_trimming;
        n.t_tri = s.time_triangulation;
        n.t_flips = s.time_flips;
        n.error_bound = s.error_bound;
        n.samples = double(s.samples);
        n.samples_trimmed = double(s.samples_trimmed);
        n.forced_fronts = double(s.forced_fronts);
        n.rescued_fronts = double(s.rescued_fronts);
        n.polygon_fill_triangles = double(s.polygon_fill_triangles);
        return &out;
      },
      opt.timeout);
  measure(row, run, model);
  if (row.ok)
    std::cerr << " " << row.q.faces << " faces, " << fixed(row.n.wall, 2) << " s, Hausdorff "
              << (row.hausdorff >= 0 ? fixed(100 * row.hausdorff / model.diag, 3) : "-")
              << "% (bound "
              << fixed(100 * row.n.error_bound / model.diag, 3) << "%), samples "
              << std::size_t(row.n.samples) << " -> " << std::size_t(row.n.samples_trimmed)
              << ", polygon-fill triangles " << std::size_t(row.n.polygon_fill_triangles)
              << ", rescued fronts " << std::size_t(row.n.rescued_fronts) << ", forced fronts "
              << std::size_t(row.n.forced_fronts) << "; memory: start " << mb(row.n.base_kb)
              << " MB, surface set-up peak " << mb(row.n.setup_peak_kb) << " MB (resident after "
              << mb(row.n.setup_rss_kb) << "), after guidance field " << mb(row.n.field_rss_kb)
              << " MB, peak " << mb(row.n.peak_kb) << " MB\n";
  else
    std::cerr << " failed: " << row.message << "\n";
  return row;
}

// This package with max_error searched (up to 5 trials, proportional steps: the error is about
// linear in max_error) so that its Hausdorff error is at most `target` and as close as possible:
// the equal-error comparison with Mesh_3 that the issue asks for (rho alone sizes by the angle,
// not by the distance, see the manual's AFM_Def_ideal).
Row run_this_at_error(const Model& model, const Options& opt, double target) {
  // measured error / max_error: 1.2-1.5 on bunny00 and armadillo in one pass (session 8),
  // 0.9-1.05 with the refinement passes (session 9)
  double d = opt.delta_passes > 0 ? target / 1.02 : target / 1.5;
  Row best;
  bool have = false;
  for (int trial = 0; trial < 5; ++trial) {
    Row r = run_this(model, opt, d);
    if (!r.ok) {
      if (!have)
        best = r;
      break;
    }
    // a trial within the target beats one above it; among those within, fewer faces; among
    // those above, the smaller error
    const bool within = r.hausdorff <= target * 1.02, best_within = best.hausdorff <= target * 1.02;
    if (!have || (within != best_within ? within
                                        : within ? r.q.faces < best.q.faces
                                                 : r.hausdorff < best.hausdorff)) {
      best = r;
      have = true;
    }
    if (within && r.hausdorff >= 0.95 * target)
      break;
    d *= 0.98 * target / r.hausdorff;
  }
  return best;
}

// isotropic_remeshing with target edge length L on the child's copy-on-write copy of the input
Run run_isotropic(const Model& model, double L, unsigned timeout) {
  const Mesh& in = model.mesh;
  return run_forked(
      [&](Run_numbers&, Mesh&) -> const Mesh* {
        Mesh& m = const_cast<Mesh&>(in); // the child's private copy (fork)
        PMP::isotropic_remeshing(faces(m), L, m, PMP::parameters::number_of_iterations(5));
        return &m;
      },
      timeout);
}

Row run_iso(const Model& model, std::size_t target_faces, const Options& opt) {
  Row row;
  row.model = model.name;
  // equilateral triangles of side L: faces = area / (sqrt(3)/4 L^2)
  double L = std::sqrt(4. * model.area / (std::sqrt(3.) * double(target_faces)));
  Run best;
  double best_L = L;
  double best_err = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 3; ++trial) {
    std::cerr << "[" << model.name << "] isotropic_remeshing L=" << fixed(100 * L / model.diag, 3)
              << "% ..." << std::flush;
    Run run = run_isotropic(model, L, opt.timeout);
    if (!run.n.ok) {
      std::cerr << " failed: " << run.message << "\n";
      if (trial == 0) {
        best = std::move(run);
        best_L = L;
      }
      break;
    }
    const double faces = run.n.faces;
    const double err = std::abs(std::log(faces / double(target_faces)));
    std::cerr << " " << std::size_t(faces) << " faces (target " << target_faces << "), "
              << fixed(run.n.wall, 2) << " s\n";
    if (err < best_err) {
      best_err = err;
      best = std::move(run);
      best_L = L;
    }
    if (std::abs(faces / double(target_faces) - 1) <= 0.05)
      break;
    L *= std::sqrt(faces / double(target_faces));
  }
  row.method = "isotropic_remeshing (L " + fixed(100 * best_L / model.diag, 3) + "%, 5 it.)";
  measure(row, best, model);
  return row;
}

Run run_mesh3_once(const Model& model, double fd, unsigned timeout) {
  const Mesh& in = model.mesh;
  return run_forked(
      [&](Run_numbers&, Mesh& out) -> const Mesh* {
        using namespace CGAL::parameters;
        Mesh_domain domain(in);
        Mesh_criteria criteria(facet_angle = 25, facet_distance = fd);
        C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, no_perturb(), no_exude());
        CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, out);
        return &out;
      },
      timeout);
}

// The Mesh_3 trial whose error is closest to the target; when it is more than 10% off (the
// error of Mesh_3 jumps between plateaus on some models), `accurate` receives the trial with the
// fewest faces among those with an error at most the target.
Row run_mesh3(const Model& model, double target_hausdorff, const Options& opt, Row& accurate,
              bool& has_accurate) {
  has_accurate = false;
  Row row;
  row.model = model.name;
  row.method = "Mesh_3";
  if (!model.closed) {
    row.message = "n/a (open)";
    return row;
  }
  // facet_distance 0.1% of the diagonal gave 0.22% Hausdorff on bunny00: start from that ratio,
  // step proportionally (the error is roughly linear in facet_distance) until the target is
  // bracketed, then bisect geometrically (the error has plateaus: thin parts, sharp creases)
  double d = target_hausdorff / 2.2;
  double below = 0, above = 0; // largest facet_distance with error <= target, smallest above
  Row best;
  double best_err = std::numeric_limits<double>::infinity();
  double best_d = d;
  for (int trial = 0; trial < 6; ++trial) {
    std::cerr << "[" << model.name << "] Mesh_3 facet_distance=" << fixed(100 * d / model.diag, 4)
              << "% ..." << std::flush;
    Row r;
    Run run = run_mesh3_once(model, d, opt.timeout);
    measure(r, run, model);
    if (!r.ok) {
      std::cerr << " failed: " << r.message << "\n";
      if (trial == 0) {
        best = r;
        best_d = d;
      }
      break;
    }
    std::cerr << " " << r.q.faces << " faces, " << fixed(r.n.wall, 2) << " s, Hausdorff "
              << fixed(100 * r.hausdorff / model.diag, 3) << "% (target "
              << fixed(100 * target_hausdorff / model.diag, 3) << "%)\n";
    const double err = std::abs(std::log(r.hausdorff / target_hausdorff));
    if (err < best_err) {
      best_err = err;
      best = r;
      best_d = d;
    }
    if (r.hausdorff <= target_hausdorff && (!has_accurate || r.q.faces < accurate.q.faces)) {
      accurate = r;
      accurate.model = model.name;
      accurate.method = "Mesh_3 (facet_distance " + fixed(100 * d / model.diag, 3) +
                        "%, error <= this package's)";
      has_accurate = true;
    }
    if (err <= std::log(1.05))
      break;
    if (r.hausdorff <= target_hausdorff)
      below = (std::max)(below, d);
    else
      above = above > 0 ? (std::min)(above, d) : d;
    if (below > 0 && above > 0)
      d = std::sqrt(below * above);
    else
      d *= target_hausdorff / r.hausdorff;
  }
  row = best;
  row.model = model.name;
  if (has_accurate && (best_err <= std::log(1.10) || accurate.q.faces == best.q.faces))
    has_accurate = false;
  row.method = "Mesh_3 (facet_distance " + fixed(100 * best_d / model.diag, 3) + "%)";
  return row;
}

double input_size_kb(const Model& model, unsigned timeout) {
  // RSS growth when a compact copy of the loaded Surface_mesh is made, in a child
  const Mesh& in = model.mesh;
  Run run = run_forked(
      [&](Run_numbers& n, Mesh& scratch) -> const Mesh* {
        scratch = Mesh(in);
        n.samples = double(status_kb("VmRSS")); // (abused as a slot for the RSS after the copy)
        static Mesh empty;
        return &empty;
      },
      timeout);
  if (!run.n.ok)
    return -1;
  return run.n.samples - run.n.base_kb;
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      const std::size_t c = line.find(':');
      return one_line(c == std::string::npos ? line : line.substr(c + 1));
    }
  return "unknown CPU";
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string one;
  f >> one;
  return f ? one : std::string("?");
}

const char* usage =
    "usage: benchmark_remesh DATA_DIR [--rho R] [--eta E] [--big] [--models a,b,...] "
    "[--timeout S] [--delta-rho R] [--delta-eta E] [--delta-passes N] [--no-equal-error] [--scaling MODEL]\n"
    "       [--save DIR]\n"
    "  DATA_DIR   directory holding CGAL's meshes (bunny00.off, armadillo.off, ...)\n"
    "  --rho R    this package's rho (default 0.5)\n"
    "  --eta E    this package's eta (default 1.25)\n"
    "  --big      also run a >= 1M-face mesh: bunny00 split 1-to-4 twice at edge midpoints\n"
    "  --models   comma-separated subset of the models (default: all seven)\n"
    "  --timeout  seconds allowed for one method run (default 900)\n"
    "  --delta-rho R  rho of the runs with max_error at Mesh_3's error (default 1.0)\n"
    "  --delta-eta E  eta of those runs (default 1.4: fewer faces at equal error than 1.25 on\n"
    "                 bunny00, armadillo and bear, q(0.5%) still above 0.6)\n"
    "  --delta-passes N  error_target_passes of those runs (default 2, remesh()'s default;\n"
    "                 0: one pass, the session 8 behaviour)\n"
    "  --no-equal-error  skip those runs\n"
    "  --scaling MODEL   only this package on MODEL (a model name or bunny00-1.2M) at rho 1,\n"
    "                    1/2, 1/4, 1/8: time per output face of each phase\n"
    "  --save DIR        write every measured output mesh to DIR/<model>_<k>.off (k counts the\n"
    "                    runs; standard error names each file after its run)\n";


// reads the model `name` (bunny00-1.2M: bunny00 split 1-to-4 twice) from opt.data_dir
bool load_model(const Options& opt, const std::string& name, Model& model) {
  const bool is_big = name == "bunny00-1.2M";
  const std::string file = opt.data_dir + "/" + (is_big ? std::string("bunny00") : name) + ".off";
  Mesh loaded;
  if (!CGAL::IO::read_polygon_mesh(file, loaded) || loaded.is_empty() ||
      !CGAL::is_triangle_mesh(loaded)) {
    std::cerr << "[" << name << "] cannot read a triangle mesh from " << file << "\n";
    return false;
  }
  if (is_big) {
    Mesh once = midpoint_subdivision(loaded);
    model.mesh = midpoint_subdivision(once);
  } else {
    model.mesh = std::move(loaded);
  }
  model.closed = CGAL::is_closed(model.mesh);
  const CGAL::Bbox_3 bb = PMP::bbox(model.mesh);
  model.diag =
      std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                CGAL::square(bb.zmax() - bb.zmin()));
  model.area = CGAL::to_double(PMP::area(model.mesh));
  return true;
}

// --scaling: one input, this package at rho 1, 1/2, 1/4, 1/8; microseconds per output face
int run_scaling(Options opt) {
  Model model;
  model.name = opt.scaling;
  if (!load_model(opt, opt.scaling, model))
    return 1;
  model.skip_hausdorff = true;
  const std::string load_start = load_average();
  const std::vector<double> rhos{1., 0.5, 0.25, 0.125};
  std::vector<Row> rows;
  for (double rho : rhos) {
    opt.rho = rho;
    rows.push_back(run_this(model, opt));
  }
  std::ostream& out = std::cout;
  out << "Scaling on " << model.name << " (" << model.mesh.number_of_faces()
      << " input faces), this package at eta " << fixed(opt.eta, 2) << ", on " << cpu_model()
      << "; 1-minute load average " << load_start << " at the start, " << load_average()
      << " at the end. Microseconds per output face (wall-clock):\n\n";
  out << "| rho | faces | triangulation s | triangulation us/face | flips us/face | total s "
         "| total minus curvature, us/face | peak MB | min angle | q(0.5%) |\n";
  out << "|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    if (!r.ok) {
      out << "| " << fixed(rhos[k], 3) << " | failed: " << r.message << " |\n";
      continue;
    }
    const double f = double(r.q.faces);
    out << "| " << fixed(rhos[k], 3) << " | " << r.q.faces << " | " << fixed(r.n.t_tri, 3) << " | "
        << fixed(1e6 * r.n.t_tri / f, 2) << " | " << fixed(1e6 * r.n.t_flips / f, 2) << " | "
        << fixed(r.n.wall, 3) << " | " << fixed(1e6 * (r.n.wall - r.n.t_curv) / f, 2) << " | "
        << mb(r.n.peak_kb) << " | " << fixed(r.q.min_angle_deg, 1) << " | "
        << fixed(r.q.q_p05, 3) << " |\n";
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  Options opt;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc)
          throw std::runtime_error(a + " needs a value");
        return argv[++i];
      };
      if (a == "-h" || a == "--help") {
        std::cout << usage;
        return 0;
      } else if (a == "--rho")
        opt.rho = std::stod(value());
      else if (a == "--delta-rho")
        opt.delta_rho = std::stod(value());
      else if (a == "--delta-eta")
        opt.delta_eta = std::stod(value());
      else if (a == "--delta-passes")
        opt.delta_passes = std::stoi(value());
      else if (a == "--no-equal-error")
        opt.equal_error = false;
      else if (a == "--eta")
        opt.eta = std::stod(value());
      else if (a == "--big")
        opt.big = true;
      else if (a == "--scaling")
        opt.scaling = value();
      else if (a == "--save")
        save_dir = value();
      else if (a == "--timeout")
        opt.timeout = unsigned(std::stoul(value()));
      else if (a == "--models") {
        opt.models.clear();
        std::stringstream s(value());
        std::string m;
        while (std::getline(s, m, ','))
          if (!m.empty())
            opt.models.push_back(m);
      } else if (!a.empty() && a[0] == '-')
        throw std::runtime_error("unknown option " + a);
      else if (opt.data_dir.empty())
        opt.data_dir = a;
      else
        throw std::runtime_error("unexpected argument " + a);
    }
  } catch (const std::exception& e) {
    std::cerr << "benchmark_remesh: " << e.what() << "\n" << usage;
    return 2;
  }
  if (opt.data_dir.empty()) {
    std::cerr << usage;
    return 2;
  }

  if (!opt.scaling.empty())
    return run_scaling(opt);
  std::vector<std::string> names = opt.models;
  if (opt.big)
    names.push_back("bunny00-1.2M");

  std::vector<Model_summary> summaries;
  std::vector<std::pair<Row, const Model*>> rows;
  std::vector<Model> models; // kept for the table (diagonals); meshes freed after each model
  models.reserve(names.size());
  const auto t_start = std::chrono::steady_clock::now();
  const std::string load_start = load_average();
  bool unreadable = false;

  for (const std::string& name : names) {
    models.emplace_back();
    Model& model = models.back();
    model.name = name;
    if (!load_model(opt, name, model)) {
      Row r;
      r.model = name;
      r.method = dash;
      r.message = "cannot read " + opt.data_dir + "/" + name + ".off";
      rows.emplace_back(r, &model);
      unreadable = true;
      continue;
    }

    Model_summary sum;
    sum.model = name;
    sum.input_faces = model.mesh.number_of_faces();
    sum.input_mb = input_size_kb(model, opt.timeout) / 1024.;
    std::cerr << "[" << name << "] input: " << sum.input_faces << " faces, "
              << (model.closed ? "closed" : "open") << ", " << fixed(sum.input_mb, 1)
              << " MB as a Surface_mesh\n";

    sum.afm = run_this(model, opt);
    const std::size_t target_faces =
        sum.afm.ok ? sum.afm.q.faces : (std::max<std::size_t>)(sum.input_faces / 2, 100);
    sum.iso = run_iso(model, target_faces, opt);
    const double target_h = sum.afm.ok ? sum.afm.hausdorff : sum.iso.ok ? sum.iso.hausdorff : -1;
    if (target_h > 0 || !model.closed) {
      sum.m3 = run_mesh3(model, target_h, opt, sum.m3_accurate, sum.has_m3_accurate);
      if (opt.equal_error && sum.m3.ok)
        sum.at_m3_error = run_this_at_error(model, opt, sum.m3.hausdorff);
    } else {
      sum.m3.model = name;
      sum.m3.method = "Mesh_3";
      sum.m3.message = "no error to match (the other methods failed)";
    }
    rows.emplace_back(sum.afm, &model);
    rows.emplace_back(sum.iso, &model);
    rows.emplace_back(sum.m3, &model);
    if (sum.has_m3_accurate)
      rows.emplace_back(sum.m3_accurate, &model);
    if (!sum.at_m3_error.method.empty())
      rows.emplace_back(sum.at_m3_error, &model);
    summaries.push_back(sum);
    model.mesh = Mesh(); // keep the parent small for the next children
  }

  // ---------------------------------------------------------------------------------------------
  // Tables
  // ---------------------------------------------------------------------------------------------
  std::ostream& out = std::cout;
#ifdef CGAL_LINKED_WITH_TBB
  const char* tbb = "with TBB";
#else
  const char* tbb = "without TBB";
#endif
  out << "Measured by `benchmark_remesh` (" << tbb << ") on " << cpu_model() << ", "
      << std::thread::hardware_concurrency() << " hardware threads; this package at rho "
      << fixed(opt.rho, 2) << ", eta " << fixed(opt.eta, 2) << "; total run "
      << fixed(seconds_since(t_start), 0) << " s; 1-minute load average " << load_start
      << " at the start, " << load_average() << " at the end.\n\n";
  out << "| model | method | faces | curvature s | guidance s | trimming s | triangulation s "
         "| flips s | total s | CPU s | peak MB | min angle | q(0.5%) | q median | Hausdorff % "
         "| bound % |\n";
  out << "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const auto& r : rows)
    print_row(out, r.first, *r.second);
  out << "\n";
  out << "| model | input faces | input MB | time this/isotropic | faces this/Mesh_3 "
         "| Hausdorff this/Mesh_3 | Hausdorff this/isotropic | triangulation triangles/s "
         "| memory/input this | memory/input isotropic | memory/input Mesh_3 |\n";
  out << "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const Model_summary& s : summaries) {
    auto ratio = [](bool ok, double a, double b, int digits) -> std::string {
      return ok && b > 0 ? fixed(a / b, digits) : std::string(dash);
    };
    auto memory = [&](const Row& r) -> std::string {
      // (memory the method added above the loaded input + the input) / input
      if (!r.ok || !(s.input_mb > 0))
        return dash;
      return fixed((r.n.peak_kb - r.n.base_kb) / 1024. / s.input_mb + 1., 2);
    };
    const Row &a = s.afm, &i = s.iso, &m = s.m3;
    out << "| " << s.model << " | " << s.input_faces << " | " << fixed(s.input_mb, 1) << " | "
        << ratio(a.ok && i.ok, a.n.wall, i.n.wall, 2) << " | "
        << ratio(a.ok && m.ok, double(a.q.faces), double(m.q.faces), 2)
        << (s.has_m3_accurate
                ? " (" + ratio(a.ok, double(a.q.faces), double(s.m3_accurate.q.faces), 2) + ")"
                : std::string())
        << " | " << ratio(a.ok && m.ok, a.hausdorff, m.hausdorff, 2)
        << (s.has_m3_accurate ? " (" + ratio(a.ok, a.hausdorff, s.m3_accurate.hausdorff, 2) + ")"
                              : std::string())
        << " | " << ratio(a.ok && i.ok, a.hausdorff, i.hausdorff, 2) << " | "
        << (a.ok && a.n.t_tri > 0 ? fixed(double(a.q.faces) / a.n.t_tri, 0) : std::string(dash))
        << " | " << memory(a) << " | " << memory(i) << " | " << memory(m) << " |\n";
  }
  if (opt.equal_error) {
    out << "\nAt Mesh_3's error (this package with max_error, rho " << fixed(opt.delta_rho, 2)
        << ", eta " << fixed(opt.delta_eta, 2) << ", error_target_passes " << opt.delta_passes
        << ", searched to at most the Hausdorff error of the matched Mesh_3 row):\n\n";
    out << "| model | Mesh_3 faces | Mesh_3 Hausdorff % | this faces | this Hausdorff % "
           "| faces this/Mesh_3 | q(0.5%) this | q(0.5%) Mesh_3 | min angle this | time this/Mesh_3 |\n";
    out << "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (std::size_t k = 0; k < summaries.size(); ++k) {
      const Model_summary& s = summaries[k];
      const Row &m = s.m3, &a = s.at_m3_error;
      if (!m.ok || !a.ok)
        continue;
      const double diag = models[k].diag;
      out << "| " << s.model << " | " << m.q.faces << " | " << fixed(100 * m.hausdorff / diag, 3)
          << " | " << a.q.faces << " | " << fixed(100 * a.hausdorff / diag, 3) << " | "
          << fixed(double(a.q.faces) / double(m.q.faces), 2) << " | " << fixed(a.q.q_p05, 3)
          << " | " << fixed(m.q.q_p05, 3) << " | " << fixed(a.q.min_angle_deg, 1) << " | "
          << fixed(a.n.wall / m.n.wall, 2) << " |\n";
    }
  }
  out << "\nTimes are wall-clock seconds of the method alone (input already in memory); CPU s "
         "counts all threads. Peak MB is the process's resident-set high-water mark (VmHWM) "
         "while the method ran in its own forked process, input mesh included. Hausdorff is "
         "two-sided (PMP::bounded_error_symmetric_Hausdorff_distance, error bound 1e-4 of the "
         "diagonal), in % of the input's bounding-box diagonal; bound % is this package's "
         "a-priori bound. q = 2 inradius/circumradius. isotropic_remeshing: 5 iterations, target "
         "length L (in % of the diagonal) matching this package's face count. Mesh_3: "
         "Polyhedral_mesh_domain_3, facet_angle 25, no facet_size, facet_distance (in % of the "
         "diagonal) searched (up to 6 trials) to match this package's Hausdorff error; when the "
         "closest "
         "trial is more than 10% off, the extra row and the ratios in parentheses use the Mesh_3 "
         "trial with the fewest faces among those at most as far as this package. When this "
         "package fails on a model, isotropic_remeshing targets half "
         "the input's face count and Mesh_3 isotropic_remeshing's error. Input MB: resident-set "
         "growth of a "
         "copy of the input Surface_mesh; memory/input = (peak - resident set at start + input) "
         "/ input.\n";
  return unreadable ? 1 : 0; // a missing model is an error; failed meshings are results
}
