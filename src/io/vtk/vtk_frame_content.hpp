// What one VTK frame shows, built from the current state of a Simulation (world frame, the
// simulation's units; README "VTK output" lists every field):
//  - grain surfaces: each grain's R-shape mesh (geometry/rshape_mesh, cached per shape)
//    placed by its pose, with point data constant over a grain: grain_id, shape_id,
//    velocity, speed, angular_velocity, contacts (its grain-grain elementary contacts);
//  - the contact network: one polyline per elementary contact, centre_i -> contact point ->
//    centre_j (grain-boundary contacts: centre_i -> contact point), with cell data
//    normal_force (f_n >= 0), tangential_force (|f_t|), overlap (delta_n, < 0 when the
//    surfaces interpenetrate), type (ContactType's value), grain_i, grain_j (-1 for a
//    boundary), boundary (the boundary id Contact::j, -1 between grains);
//  - the boundaries: the pressure sphere as a UV sphere, each plane wall as a square patch
//    centred on the grains' centroid and as wide as their extent; cell data boundary.
#pragma once

#include <vector>

#include "geometry/rshape_mesh.hpp"
#include "io/vtk/vtk_polydata.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

/// The surfaces of the listed grains; meshes[s] is the mesh of sim.shapes()[s].
VtkPolyData grainSurfaces(const Simulation& sim, const std::vector<RShapeMesh>& meshes, const std::vector<int>& grains);
std::vector<int> allGrains(const Simulation& sim);

VtkPolyData contactNetwork(const Simulation& sim);

/// `resolution`: segments around the pressure sphere.
VtkPolyData boundarySurfaces(const Simulation& sim, int resolution);

/// Number of grain-grain elementary contacts each grain takes part in.
std::vector<int> contactsPerGrain(const Simulation& sim);

}  // namespace rdem
