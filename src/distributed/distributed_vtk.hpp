// VTK frames of a run over MPI ranks, as one parallel series that ParaView opens as one
// dataset: at each frame every rank writes the surfaces of its own grains,
// DIR/grains_<step>_<rank>.vtp (their grain_id the grain's id in the whole system), and
// rank 0 the index DIR/grains_<step>.pvtp naming the pieces, then the series
// DIR/grains.pvd of every index so far (io/vtk/vtk_parallel_index, io/vtk/pvd_collection).
// Each file is written atomically; rank 0 writes the index after every piece is written.
#pragma once

#include <string>
#include <vector>

#include "distributed/distributed_simulation.hpp"
#include "geometry/rshape_mesh.hpp"
#include "io/vtk/pvd_collection.hpp"

namespace rdem {

class DistributedVtkSeries {
 public:
  /// Creates `directory` (rank 0); the meshes of the run's shapes at `resolution`.
  DistributedVtkSeries(std::string directory, const DistributedSimulation& run, int resolution);
  /// Collective: the frame of the current step.
  void write(const DistributedSimulation& run);

 private:
  std::string directory_;
  std::vector<RShapeMesh> meshes_;
  std::vector<PvdEntry> frames_;
};

}  // namespace rdem
