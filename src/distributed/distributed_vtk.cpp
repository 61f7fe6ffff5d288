#include "distributed/distributed_vtk.hpp"

#include <filesystem>

#include "io/atomic_file.hpp"
#include "io/vtk/vtk_frame_content.hpp"
#include "io/vtk/vtk_frame_writer.hpp"
#include "io/vtk/vtk_parallel_index.hpp"

namespace rdem {
namespace {

/// "grains_00000100_2.vtp": rank 2's piece of the frame of step 100.
std::string pieceFileName(long step, int rank) {
  std::string name = VtkFrameWriter::frameFileName("grains", step);
  return name.substr(0, name.size() - 4) + "_" + std::to_string(rank) + ".vtp";
}

}  // namespace

DistributedVtkSeries::DistributedVtkSeries(std::string directory, const DistributedSimulation& run, int resolution)
    : directory_(std::move(directory)) {
  for (const Shape& s : run.local().shapes()) meshes_.push_back(meshRShape(s, resolution));
  if (run.rank() == 0) std::filesystem::create_directories(directory_);
}

void DistributedVtkSeries::write(const DistributedSimulation& run) {
  const Simulation& sim = run.local();
  std::vector<int> own;
  for (int g = 0; g < sim.grains().size(); ++g)
    if (run.owns(g)) own.push_back(g);
  VtkPolyData piece = grainSurfaces(sim, meshes_, own);
  for (VtkArray& a : piece.pointData)  // local indices to the whole system's ids
    if (a.name == "grain_id")
      for (std::int32_t& g : std::get<std::vector<std::int32_t>>(a.values))
        g = static_cast<std::int32_t>(run.ids()[static_cast<size_t>(g)]);
  VtkPolyData layout;  // the arrays' names and types, for the index
  const auto declare = [](const std::vector<VtkArray>& arrays, std::vector<VtkArray>& into) {
    for (const VtkArray& a : arrays) {
      VtkArray declared{a.name, a.components, std::vector<float>{}};
      if (a.values.index() == 1) declared.values = std::vector<std::int32_t>{};
      into.push_back(declared);
    }
  };
  declare(piece.pointData, layout.pointData);
  declare(piece.cellData, layout.cellData);
  const long step = sim.stepCount();
  MPI_Barrier(run.communicator());  // the directory exists
  writeVtkPolyData((std::filesystem::path(directory_) / pieceFileName(step, run.rank())).string(), std::move(piece),
                   VtkCompression::ZLib);
  MPI_Barrier(run.communicator());  // every piece is written
  if (run.rank() != 0) return;
  std::vector<std::string> pieces;
  for (int r = 0; r < run.rankCount(); ++r) pieces.push_back(pieceFileName(step, r));
  std::string index = VtkFrameWriter::frameFileName("grains", step);
  index.replace(index.size() - 4, 4, ".pvtp");
  writePvtpIndex((std::filesystem::path(directory_) / index).string(), layout, pieces);
  frames_.push_back({sim.time(), index});
  AtomicFile series((std::filesystem::path(directory_) / "grains.pvd").string());
  series.stream() << formatPvdCollection(frames_);
  series.commit();
}

}  // namespace rdem
