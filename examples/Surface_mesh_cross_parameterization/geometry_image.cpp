// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team
//
// geometry_image MESH --out PREFIX [options]: the octahedral parameterization of Section 3.5.3
// of the reference (a closed genus-0 mesh mapped directly onto the regular octahedron with
// CGAL::Surface_mesh_cross_parameterization::Octahedral_parameterization) and the geometry
// image it defines. Writes PREFIX_gim.off (the closed remesh whose vertices are the image's
// samples) and PREFIX_gim.pfm (the n x n geometry image, 32-bit float RGB = xyz, Portable
// Float Map), and ends with one line of key=value statistics including the one-way stretch
// efficiency, the two-sided Hausdorff error and the PSNR of the remesh (20 log10(diagonal /
// rms error), as in Praun and Hoppe).

#include "smcp_tool_support.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Surface_mesh_cross_parameterization/Octahedral_parameterization.h>

#include <cstdint>
#include <cstring>

using namespace smcp_tool;

namespace {

void usage(std::ostream& os) {
  os << "usage: geometry_image MESH --out PREFIX [options]\n\n"
        "Maps a closed genus-0 triangle mesh directly onto the regular octahedron (the\n"
        "inter-surface map of Section 3.5.3, no intermediate sphere), unfolds the octahedron\n"
        "onto a square and samples the map on an N x N grid. Writes PREFIX_gim.off (the closed\n"
        "remesh: (N-1)^2 + 2 vertices, 2 (N-1)^2 triangles) and PREFIX_gim.pfm (the geometry\n"
        "image, float RGB = xyz). Ends with one line of statistics:\n"
        "  size= vertices= faces= time_s= stretch_efficiency= one_way_stretch_efficiency=\n"
        "  dirichlet= hausdorff_pct= rms_pct= psnr= certificate= landmarks=\n\n"
        "options:\n"
        "  --out PREFIX      output prefix (required)\n"
        "  --size N          odd grid size, 3 <= N <= 4097 (default 129)\n"
        "  --landmarks FILE  six vertex indices of MESH (0-based, one per line, '#' comments)\n"
        "                    mapped to the octahedron vertices +x, -x, +y, -y, +z, -z;\n"
        "                    default: the extreme vertices along those directions\n"
        "  --keep-landmarks  keep them fixed during the optimization\n"
        "  --iterations N    final optimization sweeps (default 3)\n"
        "  -h, --help        this text\n";
}

// two-sided distance between two meshes: the bounded-error Hausdorff distance and the RMS
// distance over uniform random samples of both (CGAL's sample_triangle_mesh, same count each)
std::pair<double, double> distances(const Mesh& a, const Mesh& b, double diag) {
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  const double h =
      PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(a, b, 1e-4 * diag);
  double sum = 0;
  std::size_t count = 0;
  for (int side = 0; side < 2; ++side) {
    const Mesh& from = side == 0 ? a : b;
    const Mesh& to = side == 0 ? b : a;
    Tree tree(faces(to).first, faces(to).second, to);
    tree.accelerate_distance_queries();
    std::vector<K::Point_3> samples;
    PMP::sample_triangle_mesh(from, std::back_inserter(samples),
                              CGAL::parameters::number_of_points_on_faces(50000)
                                  .do_sample_edges(false)
                                  .do_sample_vertices(false)
                                  .random_seed(1));
    for (const auto& p : samples)
      sum += tree.squared_distance(p);
    count += samples.size();
  }
  return {h, count > 0 ? std::sqrt(sum / double(count)) : 0.};
}

void write_pfm(const std::vector<K::Point_3>& img, std::size_t n, const std::string& path,
               Outputs& out) {
  const std::string tmp = path + ".tmp";
  out.files.emplace_back(tmp, path);
  std::ofstream os(tmp, std::ios::binary);
  // little-endian float RGB; PFM stores the bottom row first (our row 0 is v = -1)
  os << "PF\n" << n << " " << n << "\n-1.0\n";
  for (const auto& p : img)
    for (int a = 0; a < 3; ++a) {
      const float f = float(p[a]);
      os.write(reinterpret_cast<const char*>(&f), sizeof f);
    }
  if (!os.good())
    throw Tool_error{"cannot write '" + path + "'", 1};
}

int run(int argc, char** argv) {
  std::vector<std::string> pos;
  std::string landmark_file, prefix;
  int size = 129, iterations = 3;
  bool keep = false;
  Arguments args{argc, argv, 0};
  for (args.i = 1; args.i < argc; ++args.i) {
    const std::string a = argv[args.i];
    if (a == "-h" || a == "--help") {
      usage(std::cout);
      return 0;
    } else if (a == "--out") {
      prefix = args.value(a);
      if (prefix.empty())
        throw Tool_error{"--out needs a non-empty prefix", 2};
    } else if (a == "--size") {
      size = args.integer(a, 3, 4097);
      if (size % 2 == 0)
        throw Tool_error{"--size must be odd (the octahedron's edges run along the grid)", 2};
    } else if (a == "--landmarks")
      landmark_file = args.value(a);
    else if (a == "--keep-landmarks")
      keep = true;
    else if (a == "--iterations")
      iterations = args.integer(a, 0, 1000);
    else if (!a.empty() && a[0] == '-')
      throw Tool_error{"unknown option '" + a + "' (see --help)", 2};
    else
      pos.push_back(a);
  }
  if (pos.size() != 1)
    throw Tool_error{"expected one mesh (see --help)", 2};
  if (prefix.empty())
    throw Tool_error{"--out PREFIX is required (see --help)", 2};

  Mesh m = read_mesh(pos[0]);
  const Topology t = topology(m, pos[0]);
  if (t.genus != 0 || t.boundary_loops != 0)
    throw Tool_error{"'" + pos[0] + "' has genus " + std::to_string(t.genus) + " and " +
                         std::to_string(t.boundary_loops) +
                         " boundary loops, but the octahedral parameterization needs a closed "
                         "genus-0 mesh",
                     1};
  if (m.number_of_vertices() < 6)
    throw Tool_error{"'" + pos[0] + "' has fewer than six vertices", 1};
  std::array<Vertex, 6> landmarks;
  if (!landmark_file.empty()) {
    int k = 0;
    std::set<Vertex> used;
    read_index_file(landmark_file, [&](const std::string& where, std::istringstream& ls) {
      long i;
      std::string rest;
      if (!(ls >> i) || (ls >> rest))
        throw Tool_error{where + "expected one vertex index", 1};
      if (i < 0 || std::size_t(i) >= m.number_of_vertices())
        throw Tool_error{where + "vertex index out of range", 1};
      if (k == 6)
        throw Tool_error{where + "more than six landmarks", 1};
      const Vertex v{Mesh::size_type(i)};
      if (!used.insert(v).second)
        throw Tool_error{where + "vertex " + std::to_string(i) + " is already a landmark", 1};
      landmarks[std::size_t(k++)] = v;
    });
    if (k != 6)
      throw Tool_error{landmark_file + ": expected six landmarks, got " + std::to_string(k), 1};
  } else
    landmarks = SMCP::octahedral_landmarks(m);

  Progress progress("geometry_image");
  const auto t0 = std::chrono::steady_clock::now();
  const SMCP::Octahedral_parameterization<Mesh> op(
      m, landmarks,
      SMCP::parameters::keep_landmarks(
          keep, SMCP::parameters::visitor(std::ref(progress),
                                          CGAL::parameters::number_of_iterations(iterations))));
  const bool certified = op.map().certify().is_valid();
  if (!certified)
    throw Tool_error{"the bijectivity certificate of the map failed", 1};
  std::cerr << "geometry_image: sampling the " << size << " x " << size << " image..."
            << std::endl;
  const std::vector<K::Point_3> img = op.geometry_image(std::size_t(size));
  Mesh remesh;
  op.geometry_image_mesh(std::size_t(size), remesh);
  const double time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::cerr << "geometry_image: measuring the remesh error..." << std::endl;
  const CGAL::Bbox_3 bb = PMP::bbox(m);
  const double diag = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) +
                                CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  const std::pair<double, double> err = distances(remesh, m, diag);

  Outputs out;
  out.write(remesh, prefix + "_gim.off");
  write_pfm(img, std::size_t(size), prefix + "_gim.pfm", out);
  out.commit();
  std::cerr << "geometry_image: wrote " << prefix << "_gim.off and " << prefix << "_gim.pfm"
            << std::endl;

  const SMCP::Mapping_statistics& st = op.map().statistics();
  std::cout << std::setprecision(6) << "size=" << size
            << " vertices=" << remesh.number_of_vertices()
            << " faces=" << remesh.number_of_faces() << " time_s=" << time_s
            << " stretch_efficiency=" << st.stretch_efficiency
            << " one_way_stretch_efficiency=" << op.one_way_stretch_efficiency()
            << " dirichlet=" << st.dirichlet_energy << " hausdorff_pct=" << 100 * err.first / diag
            << " rms_pct=" << 100 * err.second / diag
            << " psnr=" << (err.second > 0 ? 20 * std::log10(diag / err.second) : 0.)
            << " certificate=" << (certified ? "ok" : "FAILED") << " landmarks=";
  for (int k = 0; k < 6; ++k)
    std::cout << (k ? "," : "") << std::size_t(landmarks[std::size_t(k)]);
  std::cout << std::endl;
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return main_wrapper("geometry_image", [&] { return run(argc, argv); });
}
