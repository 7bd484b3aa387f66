/*!
\ingroup PkgAdvancingFrontMeshingConcepts
\cgalConcept

The concept `AdvancingFrontOutput` describes an output controller (Appendix A.3 of the
reference): the triangulator streams vertices and triangles to it as the fronts advance.

Vertex indices are consecutive from 0 in the order of `add_vertex()` calls. A vertex is passed
to `add_vertex()` before any triangle that uses it. `finalize_vertex(i)` is called once, when
vertex `i` is on no front any more: no later triangle uses it. `finish()` is called once at the
end, after every vertex has been finalized. Triangles are counterclockwise seen from the normal
side of the surface.

\cgalHasModel `CGAL::Advancing_front_meshing::Polygon_mesh_output`
\cgalHasModel `CGAL::Advancing_front_meshing::Sma_stream_output`
\cgalHasModel `CGAL::Advancing_front_meshing::Edge_flip_band`
*/
class AdvancingFrontOutput {
public:
  /// a new vertex with index `i`, position `p` and unit surface normal `n`.
  template <class Point_3, class Vector_3>
  void add_vertex(std::size_t i, const Point_3& p, const Vector_3& n);
  /// a new triangle `(i, j, k)`, counterclockwise seen from the normal side.
  void add_triangle(std::size_t i, std::size_t j, std::size_t k);
  /// vertex `i` will not be used by any later triangle.
  void finalize_vertex(std::size_t i);
  /// end of the stream.
  void finish();
};
