#include "io/vtk/vtk_frame_writer.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/vtk/vtk_frame_content.hpp"

namespace rdem {

VtkFrameWriter::VtkFrameWriter(std::string directory, const Simulation& sim, long every, int resolution,
                               VtkCompression compression)
    : directory_(std::move(directory)), every_(every), resolution_(resolution), compression_(compression) {
  if (every_ < 1) throw std::invalid_argument("VTK frames: every must be >= 1 step");
  if (resolution_ < kMinimumMeshResolution)
    throw std::invalid_argument("VTK frames: resolution must be >= " + std::to_string(kMinimumMeshResolution));
  prepareOutputDirectory(directory_);
  for (const Shape& s : sim.shapes()) meshes_.push_back(meshRShape(s, resolution_));
  withBoundary_ = !sim.boundaries().empty();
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

void VtkFrameWriter::resumeAfter(long step) {
  const auto keep = [&](const std::string& kind, std::vector<PvdEntry>& series) {
    std::ifstream in(std::filesystem::path(directory_) / (kind + ".pvd"));
    std::stringstream text;
    text << in.rdbuf();
    series.clear();
    for (const PvdEntry& e : parsePvdCollection(text.str())) {
      // The step is in the name: <kind>_<8 digits>.vtp.
      const size_t underscore = e.file.rfind('_');
      if (underscore == std::string::npos) continue;
      const long frameStep = std::atol(e.file.c_str() + underscore + 1);
      if (frameStep > step) continue;
      series.push_back(e);
      if (frameStep == step) lastStep_ = step;
    }
  };
  keep("grains", grains_);
  keep("contacts", contacts_);
  if (withBoundary_) keep("boundary", boundary_);
}

}  // namespace rdem
