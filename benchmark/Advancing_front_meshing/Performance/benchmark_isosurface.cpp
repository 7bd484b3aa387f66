// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// benchmark_isosurface DATA_DIR [--rho R] [--eta E] [--grid N] [--functions a,b,...]
//                               [--no-mesh3] [--no-error-target] [--certify]
//
// Isosurface meshing by CGAL::Advancing_front_meshing::mesh_isosurface() against two peers, in
// one run on the same machine:
//  (1) this package at rho (default 0.5), eta (default 1.25);
//  (1') unless --no-error-target: this package with the absolute error target max_error = the
//      bound of (1) and rho = 2pi/3, so that the sizes follow the error as Mesh_3's
//      facet_distance makes them (mesh_isosurface() then meshes again where a triangle's
//      a-priori bound exceeds the target, see error_target_passes; the notes give the bound,
//      the triangles still above the target, the clamped ones and the passes); Mesh_3 is then
//      also searched down to (1')'s measured distance;
//  (2) Marching Cubes at the resolution of the grid (the volume's own grid; N^3 samples of the
//      domain of a function, --grid, default 64), table-free version in marching_cubes.h;
//  (3) CGAL Mesh_3 surface meshing of the same data (Labeled_mesh_domain_3: gray-level image
//      with trilinear interpolation, or the implicit function), facet criteria only:
//      facet_angle 25, facet_distance = the error bound this package reports for (1)
//      (its a-priori bound, see mesh_isosurface()), manifold output; then facet_distance
//      decreased (up to 5 trials) until its measured distance is at most (1)'s. For the volume
//      also on the Catmull-Rom reconstruction that (1) meshes, given as an implicit function
//      (the trilinear image is another surface, up to about 0.4% of the diagonal away, so its
//      distance to the reference cannot reach (1)'s).
// Times: wall-clock seconds and CPU seconds of the process (all threads: (1)'s octree runs in
// parallel with TBB, Mesh_3 sequentially; on a shared machine compare the CPU seconds).
// Models: DATA_DIR/images/skull_2.9.inr at isovalue 2.9 (DATA_DIR is the directory holding
// meshes/ and images/, e.g. <build>/data), and the built-in functions of implicit_functions.h.
//
// Distance error: the largest first-order distance |f - a| / |grad f| over the vertices, the
// edge midpoints and the triangle centroids of each output, relative to the diagonal of the
// domain, against one reference per model: the function itself, or for the volume its
// Catmull-Rom reconstruction (interpolating, like the trilinear interpolation MC and Mesh_3
// use; (1) meshes that reconstruction too).
//
// Prints a Markdown table on standard output, progress on standard error. Release build only.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Advancing_front_meshing/Mesh_quality.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Regular_grid_volume.h>
#include <CGAL/Advancing_front_meshing/implicit_functions.h>
#include <CGAL/Advancing_front_meshing/mesh_isosurface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>

#include <CGAL/Image_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include "marching_cubes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace AFM = CGAL::Advancing_front_meshing;
namespace AFMP = CGAL::Advancing_front_meshing::parameters;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU seconds of the whole process (all threads: this package's sampling may run in parallel
// with TBB, Mesh_3 runs sequentially), the fair measure on a shared machine
double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Row {
  std::string model, method, params;
  double seconds = 0, cpu = 0;
  std::string phases;
  AFM::Quality_report q;
  double distance = 0; // relative to the domain diagonal
  bool failed = false;
  std::string note;
};

// Reference field for the distance: value and gradient
typedef std::function<void(const std::array<double, 3>&, double&, std::array<double, 3>&)>
    Reference;

double max_distance(const Mesh& m, const Reference& ref, double iso, double diag) {
  double worst = 0;
  auto probe = [&](const Point& p) {
    double f;
    std::array<double, 3> g;
    ref({{p.x(), p.y(), p.z()}}, f, g);
    const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (gl > 0)
      worst = (std::max)(worst, std::abs(f - iso) / gl);
  };
  for (auto v : m.vertices())
    probe(m.point(v));
  for (auto e : m.edges())
    probe(CGAL::midpoint(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    probe(CGAL::centroid(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h)))));
  }
  return worst / diag;
}

Mesh soup_to_mesh(const afm_benchmark::Marching_cubes_soup& soup) {
  std::vector<Point> pts;
  pts.reserve(soup.points.size());
  for (const auto& p : soup.points)
    pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polys(soup.triangles.size());
  for (std::size_t i = 0; i < soup.triangles.size(); ++i)
    polys[i].assign(soup.triangles[i].begin(), soup.triangles[i].end());
  Mesh m;
  if (!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polys))
    CGAL::Polygon_mesh_processing::orient_polygon_soup(pts, polys);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polys, m);
  return m;
}

std::string fmt(double x, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

// --certify: also the certified distance bound of mesh_isosurface() (certify_error_bound); the
// times of the rows then include the certification
bool g_certify = false;

// (1) this package
template <class Field>
Row run_afm(const std::string& model, const Field& field, double iso, bool inside, double rho,
            double eta, const Reference& ref, double diag, double& error_bound, double min_edge = 0,
            double max_error = 0) {
  Row r;
  r.model = model;
  r.method = max_error > 0 ? "advancing front, error target" : "advancing front";
  r.params = "rho " + fmt(rho, 2) + ", eta " + fmt(eta, 2);
  if (min_edge > 0)
    r.params += ", min edge " + fmt(min_edge, 2);
  if (max_error > 0)
    r.params += ", max_error " + fmt(100 * max_error / diag, 3) + "%";
  Mesh out;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const AFM::Isosurface_statistics st = AFM::mesh_isosurface(
        field, iso, out,
        AFMP::combine(AFMP::rho(rho), AFMP::eta(eta), AFMP::positive_inside(inside),
                      AFMP::minimum_edge_length(min_edge), AFMP::max_error(max_error),
                      AFMP::certify_error_bound(g_certify)));
    r.seconds = seconds_since(t0);
    r.cpu = cpu_seconds() - c0;
    std::ostringstream ph;
    ph << "sampling " << fmt(st.time_sampling) << ", boundaries " << fmt(st.time_boundaries)
       << ", seeds " << fmt(st.time_seeds) << ", field " << fmt(st.time_guidance_field) << ", trim "
       << fmt(st.time_trimming) << ", fronts " << fmt(st.time_triangulation) << ", flips "
       << fmt(st.time_flips) << "; cells " << st.cells << ", leaves " << st.octree_leaves << " ("
       << st.uncertified_nodes << " uncertified), samples " << st.samples_trimmed;
    if (st.error_target_passes > 0)
      ph << "; " << st.error_target_passes << " error-target passes before the last ("
         << fmt(st.time_error_target) << " s)";
    r.phases = ph.str();
    error_bound = st.error_bound;
    r.note = "bound " + fmt(100 * st.error_bound / diag, 3) +
             "% (eq. 4.14: " + fmt(100 * st.text_error_bound / diag, 3) + "%)";
    if (max_error > 0)
      r.note += " (" + std::to_string(st.faces_above_max_error) + " triangles above the target, " +
                std::to_string(st.clamped_faces) + " clamped; " +
                std::to_string(st.error_target_passes + 1) + " passes)";
    if (g_certify)
      r.note += std::string(r.note.empty() ? "" : ", ") + "certified " +
                fmt(100 * st.certified_error_bound / diag, 3) + "% (" + fmt(st.time_certification) +
                " s), one-sheet proof on " + std::to_string(st.proved_faces) + " of " +
                std::to_string(st.faces) + " triangles (proved bound " +
                fmt(100 * st.proved_error_bound / diag, 3) + "%, the others' " +
                fmt(100 * st.unproved_error_bound / diag, 3) + "%)";
  } catch (const std::exception& e) {
    r.failed = true;
    r.note = e.what();
    error_bound = 0;
    return r;
  }
  r.q = AFM::compute_quality(out);
  r.distance = max_distance(out, ref, iso, diag);
  return r;
}

// (2) Marching Cubes
Row run_mc(const std::string& model, const std::array<std::size_t, 3>& n,
           const std::function<double(std::size_t, std::size_t, std::size_t)>& value,
           const std::function<std::array<double, 3>(std::size_t, std::size_t, std::size_t)>& pos,
           double iso, bool inside, const Reference& ref, double diag) {
  Row r;
  r.model = model;
  r.method = "Marching Cubes";
  r.params = std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  const afm_benchmark::Marching_cubes_soup soup = afm_benchmark::marching_cubes(
      n, [&](std::size_t i, std::size_t j, std::size_t k) { return value(i, j, k) - iso; }, pos,
      inside);
  r.seconds = seconds_since(t0);
  r.cpu = cpu_seconds() - c0;
  Mesh m = soup_to_mesh(soup);
  r.q = AFM::compute_quality(m);
  r.distance = max_distance(m, ref, iso, diag);
  return r;
}

// (3) Mesh_3, first with facet_distance = the bound of (1), then (up to 5 more trials, facet
// distance scaled by the ratio of the errors) until its measured distance error is at most (1)'s
template <class Domain>
Row run_mesh3_once(const std::string& model, const Domain& domain, double facet_distance,
                   const Reference& ref, double iso, double diag,
                   const std::string& method = "Mesh_3") {
  typedef typename CGAL::Mesh_triangulation_3<Domain, CGAL::Default, CGAL::Sequential_tag>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Criteria;
  Row r;
  r.model = model;
  r.method = method;
  r.params = "facet_angle 25, facet_distance " + fmt(100 * facet_distance / diag, 3) + "%";
  if (!(facet_distance > 0)) {
    r.failed = true;
    r.note = "no error bound from (1)";
    return r;
  }
  namespace P = CGAL::parameters;
  Criteria criteria(P::facet_angle = 25, P::facet_distance = facet_distance);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  C3t3 c3t3 =
      CGAL::make_mesh_3<C3t3>(domain, criteria, P::no_perturb(), P::no_exude(), P::manifold());
  r.seconds = seconds_since(t0);
  r.cpu = cpu_seconds() - c0;
  Mesh m;
  CGAL::facets_in_complex_3_to_triangle_mesh(c3t3, m);
  r.q = AFM::compute_quality(m);
  r.distance = max_distance(m, ref, iso, diag);
  return r;
}

// the search for a measured distance at most target_distance, from facet_distance down; the row
// found is appended, its note naming the row of (1) it is compared with (`what`)
template <class Domain>
void run_mesh3_search(std::vector<Row>& rows, const std::string& model, const Domain& domain,
                      double facet_distance, const Reference& ref, double iso, double diag,
                      double target_distance, const std::string& method, const std::string& what) {
  Row r = run_mesh3_once(model, domain, facet_distance, ref, iso, diag, method);
  if (r.failed)
    return;
  double fd = facet_distance;
  for (int trial = 0; trial < 5 && r.distance > target_distance; ++trial) {
    fd *= std::max(0.1, 0.9 * target_distance / r.distance);
    r = run_mesh3_once(model, domain, fd, ref, iso, diag, method);
    if (r.failed)
      return;
  }
  r.note = r.distance <= target_distance ? "error <= advancing front's (" + what + ")"
                                         : "error still above the advancing front's (" + what + ")";
  rows.push_back(r);
}

template <class Domain>
void run_mesh3(std::vector<Row>& rows, const std::string& model, const Domain& domain,
               double facet_distance, const Reference& ref, double iso, double diag,
               double target_distance, const std::string& method = "Mesh_3") {
  Row r = run_mesh3_once(model, domain, facet_distance, ref, iso, diag, method);
  rows.push_back(r);
  if (r.failed || !(target_distance > 0))
    return;
  if (r.distance <= target_distance) { // the first trial is the row at equal or better error
    rows.back().note = "error <= advancing front's";
    return;
  }
  double fd = facet_distance;
  for (int trial = 0; trial < 5 && r.distance > target_distance; ++trial) {
    fd *= std::max(0.1, 0.9 * target_distance / r.distance);
    r = run_mesh3_once(model, domain, fd, ref, iso, diag, method);
    if (r.failed)
      return;
  }
  r.note = r.distance <= target_distance ? "error <= advancing front's"
                                         : "error still above the advancing front's";
  rows.push_back(r);
}

void print(const std::vector<Row>& rows) {
  std::cout << "\n| model | method | parameters | faces | seconds | CPU s | min angle | q(0.5%) | "
               "q median | q<0.5 | distance (% diag) | notes |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    std::cout << "| " << r.model << " | " << r.method << " | " << r.params << " | ";
    if (r.failed) {
      std::cout << "failed | | | | | | | | " << r.note << " |\n";
      continue;
    }
    std::cout << r.q.faces << " | " << fmt(r.seconds) << " | " << fmt(r.cpu) << " | "
              << fmt(r.q.min_angle_deg, 1) << " | " << fmt(r.q.q_p05) << " | " << fmt(r.q.q_median)
              << " | " << fmt(100 * r.q.fraction_q_below_half, 2) << "% | "
              << fmt(100 * r.distance, 4) << " | " << r.note << " |\n";
  }
  std::cout << "\nPhases of the advancing front (seconds):\n\n";
  for (const Row& r : rows)
    if (!r.phases.empty())
      std::cout << "- " << r.model << ": " << r.phases << " (total " << fmt(r.seconds) << " s, CPU "
                << fmt(r.cpu) << " s)\n";
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: benchmark_isosurface DATA_DIR [--rho R] [--eta E] [--grid N] "
                 "[--functions a,b,...] [--no-mesh3] [--no-error-target] [--certify]\n";
    return 2;
  }
  const std::string data = argv[1];
  double rho = 0.5, eta = 1.25;
  std::size_t grid = 64;
  bool mesh3 = true, error_target = true;
  std::vector<std::string> functions;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rho" && i + 1 < argc)
      rho = std::atof(argv[++i]);
    else if (a == "--eta" && i + 1 < argc)
      eta = std::atof(argv[++i]);
    else if (a == "--grid" && i + 1 < argc)
      grid = static_cast<std::size_t>(std::atol(argv[++i]));
    else if (a == "--no-mesh3")
      mesh3 = false;
    else if (a == "--certify")
      g_certify = true;
    else if (a == "--no-error-target")
      error_target = false;
    else if (a == "--functions" && i + 1 < argc) {
      std::stringstream ss(argv[++i]);
      std::string f;
      while (std::getline(ss, f, ','))
        functions.push_back(f);
    } else {
      std::cerr << "benchmark_isosurface: unknown option " << a << "\n";
      return 2;
    }
  }
  if (functions.empty())
    AFM::implicit_functions::for_each_function(
        [&](const auto& f) { functions.push_back(f.name()); });

  // the error-target rows use the largest rho: the error target decides the sizes
  const double max_rho = 2.0 * std::acos(-1.0) / 3.0 * (1 - 1e-12);
  std::vector<Row> rows;
  // ------------------------------------------------------------------ the volume
  {
    const std::string path = data + "/images/skull_2.9.inr";
    CGAL::Image_3 image;
    if (!image.read(path.c_str())) {
      std::cerr << "benchmark_isosurface: cannot read " << path << " (skipped)\n";
    } else {
      const std::array<std::size_t, 3> n{{image.xdim(), image.ydim(), image.zdim()}};
      const std::array<double, 3> s{{image.vx(), image.vy(), image.vz()}};
      const std::array<double, 3> o{{image.tx(), image.ty(), image.tz()}};
      std::vector<float> samples(n[0] * n[1] * n[2]);
      for (std::size_t k = 0; k < n[2]; ++k)
        for (std::size_t j = 0; j < n[1]; ++j)
          for (std::size_t i = 0; i < n[0]; ++i)
            samples[i + n[0] * (j + n[1] * k)] = image.value(i, j, k);
      const AFM::Regular_grid_volume<float> volume(n, samples, s, o, AFM::Spline_kind::CATMULL_ROM);
      const double iso = 2.9;
      const CGAL::Bbox_3 b = volume.domain();
      const double diag =
          std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                    CGAL::square(b.zmax() - b.zmin()));
      const Reference ref = [&](const std::array<double, 3>& p, double& f,
                                std::array<double, 3>& g) {
        std::array<double, 6> h;
        volume.evaluate(p, f, g, h);
      };
      const std::string model = "skull_2.9.inr (" + std::to_string(n[0]) + "^3)";
      std::cerr << "benchmark_isosurface: " << model << "\n";
      double bound = 0;
      // the volume: rho 1 and a minimum edge of one grid spacing (the spline isosurface of the
      // coarse CT data has many tiny high-curvature spots; see the user manual)
      rows.push_back(run_afm(model, volume, iso, true, std::max(rho, 1.0), eta, ref, diag, bound,
                             std::min(s[0], std::min(s[1], s[2]))));
      const double afm_distance = rows.back().distance;
      // the same with the absolute error target max_error = that bound (the facet_distance
      // Mesh_3 gets first) and the largest rho, so that sizes follow the error, as Mesh_3's do
      double target_distance = 0;
      if (error_target && bound > 0) {
        double unused = 0;
        rows.push_back(run_afm(model, volume, iso, true, max_rho, eta, ref, diag, unused,
                               std::min(s[0], std::min(s[1], s[2])), bound));
        target_distance = rows.back().failed ? 0. : rows.back().distance;
      }
      rows.push_back(run_mc(
          model, n,
          [&](std::size_t i, std::size_t j, std::size_t k) {
            return double(samples[i + n[0] * (j + n[1] * k)]);
          },
          [&](std::size_t i, std::size_t j, std::size_t k) {
            return std::array<double, 3>{{o[0] + s[0] * i, o[1] + s[1] * j, o[2] + s[2] * k}};
          },
          iso, true, ref, diag));
      if (mesh3) {
        typedef CGAL::Labeled_mesh_domain_3<K> Domain;
        namespace P = CGAL::parameters;
        Domain domain = Domain::create_gray_image_mesh_domain(image, P::iso_value = float(iso),
                                                              P::value_outside = 0.f);
        run_mesh3(rows, model, domain, bound, ref, iso, diag, afm_distance,
                  "Mesh_3 (gray image, trilinear)");
        // The gray-image domain meshes the trilinear interpolation, another surface than the
        // Catmull-Rom reconstruction that (1) meshes and the distance is measured to (they
        // differ by up to about 0.4% of the diagonal here), so the same function is also given
        // to Mesh_3 as an implicit domain: {f > iso} inside the volume's box.
        auto F = [&volume, iso, b](const Point& p) {
          if (!(p.x() >= b.xmin() && p.x() <= b.xmax() && p.y() >= b.ymin() && p.y() <= b.ymax() &&
                p.z() >= b.zmin() && p.z() <= b.zmax()))
            return 1.0;
          return iso - volume.value({{p.x(), p.y(), p.z()}});
        };
        const Point c(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()),
                      0.5 * (b.zmin() + b.zmax()));
        Domain cr_domain = Domain::create_implicit_mesh_domain(
            F, K::Sphere_3(c, 0.25 * diag * diag), P::relative_error_bound = 1e-6);
        run_mesh3(rows, model, cr_domain, bound, ref, iso, diag, afm_distance,
                  "Mesh_3 (Catmull-Rom function)");
        if (target_distance > 0)
          run_mesh3_search(rows, model, cr_domain, bound, ref, iso, diag, target_distance,
                           "Mesh_3 (Catmull-Rom function)", "error-target");
      }
    }
  }
  // ------------------------------------------------------------------ the functions
  for (const std::string& name : functions) {
    AFM::implicit_functions::Builtin_field<K> field(name);
    const CGAL::Bbox_3 b = field.domain();
    const double iso = field.isovalue();
    const bool inside = field.positive_inside();
    const double diag =
        std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                  CGAL::square(b.zmax() - b.zmin()));
    const Reference ref = [&](const std::array<double, 3>& p, double& f, std::array<double, 3>& g) {
      std::array<double, 6> h;
      field.evaluate(p, f, g, h);
    };
    std::cerr << "benchmark_isosurface: " << name << "\n";
    double bound = 0;
    rows.push_back(run_afm(name, field, iso, inside, rho, eta, ref, diag, bound));
    const double afm_distance = rows.back().distance;
    double target_distance = 0;
    if (error_target && bound > 0) {
      double unused = 0;
      rows.push_back(run_afm(name, field, iso, inside, max_rho, eta, ref, diag, unused, 0, bound));
      target_distance = rows.back().failed ? 0. : rows.back().distance;
    }
    const std::array<std::size_t, 3> n{{grid, grid, grid}};
    auto pos = [&](std::size_t i, std::size_t j, std::size_t k) {
      return std::array<double, 3>{
          {b.xmin() + (b.xmax() - b.xmin()) * double(i) / double(grid - 1),
           b.ymin() + (b.ymax() - b.ymin()) * double(j) / double(grid - 1),
           b.zmin() + (b.zmax() - b.zmin()) * double(k) / double(grid - 1)}};
    };
    rows.push_back(run_mc(
        name, n,
        [&](std::size_t i, std::size_t j, std::size_t k) { return field.value(pos(i, j, k)); }, pos,
        iso, inside, ref, diag));
    if (mesh3) {
      if (field.topology().boundary_loops > 0) {
        Row r;
        r.model = name;
        r.method = "Mesh_3";
        r.failed = true;
        r.note = "not comparable: Mesh_3 meshes closed volumes, this surface has a boundary";
        rows.push_back(r);
        continue;
      }
      typedef CGAL::Labeled_mesh_domain_3<K> Domain;
      // Mesh_3's implicit domains are {F < 0}
      auto F = [field, iso, inside](const Point& p) {
        const double v = field.value({{p.x(), p.y(), p.z()}}) - iso;
        return inside ? -v : v;
      };
      const Point c(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()),
                    0.5 * (b.zmin() + b.zmax()));
      namespace P = CGAL::parameters;
      Domain domain = Domain::create_implicit_mesh_domain(F, K::Sphere_3(c, 0.25 * diag * diag),
                                                          P::relative_error_bound = 1e-6);
      run_mesh3(rows, name, domain, bound, ref, iso, diag, afm_distance);
      if (target_distance > 0)
        run_mesh3_search(rows, name, domain, bound, ref, iso, diag, target_distance, "Mesh_3",
                         "error-target");
    }
  }
  print(rows);
  return 0;
}
