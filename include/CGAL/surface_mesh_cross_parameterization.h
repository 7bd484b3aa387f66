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
/// the reference, Schreiner's dissertation). Its first layer, available now, is the
/// *consistent partitioning* (Section 3.3): `compute_consistent_partition()` cuts two closed
/// genus-0 meshes into corresponding triangular patches whose corners are corresponding
/// landmarks, by tracing corresponding non-crossing shortest paths and embedding them as edge
/// chains of refined copies of the meshes (`Consistent_partition`). The patch networks are
/// what the next layers consume: the constrained simplification into base meshes of
/// identical connectivity (each patch becomes one base triangle, each path one base edge),
/// then the coarse-to-fine optimization of the map.
///
/// Named parameters are in `CGAL::Surface_mesh_cross_parameterization::parameters`; errors
/// are reported by `Cross_parameterization_error`.

#include <CGAL/Surface_mesh_cross_parameterization/Consistent_partition.h>
#include <CGAL/Surface_mesh_cross_parameterization/Cross_parameterization_error.h>
#include <CGAL/Surface_mesh_cross_parameterization/Progressive_mesh.h>
#include <CGAL/Surface_mesh_cross_parameterization/parameters.h>

#endif // CGAL_SURFACE_MESH_CROSS_PARAMETERIZATION_H
