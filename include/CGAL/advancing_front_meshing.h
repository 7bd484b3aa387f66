// Copyright (c) 2026 The Advancing_front_meshing project.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_meshing team

#ifndef CGAL_ADVANCING_FRONT_MESHING_H
#define CGAL_ADVANCING_FRONT_MESHING_H

/// \file advancing_front_meshing.h
/// Entry header of the Advancing_front_meshing package: includes `mesh_surface()`, `remesh()`,
/// the surface and output models and the named parameters.

#include <CGAL/Advancing_front_meshing/Edge_flip_band.h>
#include <CGAL/Advancing_front_meshing/Guidance_field.h>
#include <CGAL/Advancing_front_meshing/Meshing_error.h>
#include <CGAL/Advancing_front_meshing/Meshing_statistics.h>
#include <CGAL/Advancing_front_meshing/Polygon_mesh_output.h>
#include <CGAL/Advancing_front_meshing/Sma_stream_output.h>
#include <CGAL/Advancing_front_meshing/Triangle_mesh_surface.h>
#include <CGAL/Advancing_front_meshing/mesh_surface.h>
#include <CGAL/Advancing_front_meshing/parameters.h>
#include <CGAL/Advancing_front_meshing/remesh.h>

#endif
