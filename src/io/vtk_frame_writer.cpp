#include "io/vtk_frame_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/vtk_frame_content.hpp"

namespace rdem {

VtkFrameWriter::VtkFrameWriter(std::string directory, const Simulation& sim, long every, int resolution,
                               VtkCompression compression)
    : directory_(std::move(directory)), every_(every), resolution_(resolution), compression_(compression) {
  if (every_ < 1) throw std::invalid_argument("VTK frames: every must be >= 1 step");
  if (resolution_ < kMinimumMeshResolution)
    throw std::invalid_argument("VTK frames: resolution must be >= " + std::to_string(kMinimumMeshResolution));
  prepareOutputDirectory(directory_);
  for (const Shape& s : sim.shapes()) meshes_.push_back(meshRShape(s, resolution_));
  withBoundary_ = !sim.walls().empty() || sim.hasPressureSphere();
}

std::string VtkFrameWriter::frameFileName(const std::string& kind, long step) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%08ld", step);
  return kind + "_" + digits + ".vtp";
}

void VtkFrameWriter::writeIfDue(const Simulation& sim) {
  if (sim.stepCount() % every_ == 0) write(sim);
}

void VtkFrameWriter::write(const Simulation& sim) {
  if (sim.stepCount() == lastStep_) return;
  const auto path = [&](const std::string& name) { return (std::filesystem::path(directory_) / name).string(); };
  const auto frame = [&](const std::string& kind, VtkPolyData data, std::vector<PvdEntry>& series) {
    const std::string file = frameFileName(kind, sim.stepCount());
    writeVtkPolyData(path(file), std::move(data), compression_);
    series.push_back({sim.time(), file});
    writeFileAtomically(path(kind + ".pvd"), formatPvdCollection(series));
  };
  frame("grains", grainSurfaces(sim, meshes_, allGrains(sim)), grains_);
  frame("contacts", contactNetwork(sim), contacts_);
  // The membrane is drawn finer than a grain: it is one large sphere.
  if (withBoundary_) frame("boundary", boundarySurfaces(sim, 4 * resolution_), boundary_);
  lastStep_ = sim.stepCount();
}

}  // namespace rdem
