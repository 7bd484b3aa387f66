// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_H
#define CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_H

/// \file surface_mesh_cross_parameterization.h
/// Entry header of the Surface_mesh_cross_parameterization package.
///
/// The package builds a continuous, bijective, piecewise-linear map between two triangle
/// meshes of the same topology, optimized directly between the two surfaces (Chapter 3 of
/// the reference, Schreiner's dissertation): `compute_intersurface_map()` partitions the two
/// meshes consistently (`compute_consistent_partition()`), simplifies both into progressive
/// meshes whose base meshes have identical connectivity (`simplify_to_base_mesh()`), and refines
/// the trivial base map by vertex splits with local and global optimization of a symmetric
/// stretch metric (`Intersurface_map`). The result, a `Cross_parameterization`, maps points of
/// one input mesh to the other and exports the meta-mesh; `Morph` and
/// `transfer_vertex_attribute()` are built on it, and so is `Octahedral_parameterization`.
/// Closed meshes of any genus are mapped end to end; the partitioning and the simplification
/// also handle boundaries and user path constraints.
///
/// Named parameters are in `CGAL::Surface_mesh_cross_parameterization::parameters`; errors
/// are reported by `Cross_parameterization_error`.

#include <CGAL/Surface_mesh_cross_parameterization/Certificate_report.h>
#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/Intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/Octahedral_parameterization.h>
#include <CGAL/Surface_mesh_cross_parameterization/Progressive_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/compute_intersurface_map.h>
#include <CGAL/Surface_mesh_cross_parameterization/morph.h>
#include <CGAL/Surface_mesh_cross_parameterization/parameters.h>

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_H
