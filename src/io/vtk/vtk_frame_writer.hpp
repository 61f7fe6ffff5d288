// VTK frames of a running simulation, for ParaView: each frame is DIR/grains_<step>.vtp,
// DIR/contacts_<step>.vtp and, when the simulation has walls or a pressure sphere,
// DIR/boundary_<step>.vtp (contents: io/vtk/vtk_frame_content; <step> zero-padded to 8 digits),
// and after each frame the series DIR/grains.pvd, contacts.pvd, boundary.pvd list every
// frame written so far with its simulated time. Every file is written atomically, so an
// interrupted run leaves whole frames and a .pvd that names only them.
// The meshes of the shapes are built once; a frame only places them.
#pragma once

#include <string>
#include <vector>

#include "geometry/rshape_mesh.hpp"
#include "io/vtk/pvd_collection.hpp"
#include "io/vtk/vtk_xml_appended.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

class VtkFrameWriter {
 public:
  /// every > 0: steps between frames (writeIfDue); resolution >= kMinimumMeshResolution.
  /// Creates `directory`; throws std::invalid_argument on bad settings, std::runtime_error
  /// when the directory cannot be written.
  VtkFrameWriter(std::string directory, const Simulation& sim, long every, int resolution,
                 VtkCompression compression = VtkCompression::ZLib);

  /// Writes the frame of the current step if the step is a multiple of `every`.
  void writeIfDue(const Simulation& sim);
  /// Writes the frame of the current step unless it is the last one written.
  void write(const Simulation& sim);
  /// A run resumed at `step`: the series go on with the frames already listed in the
  /// directory's .pvd files up to that step (later ones, from after the checkpoint, are
  /// dropped from the series; their files are overwritten when the run gets there).
  void resumeAfter(long step);

  int framesWritten() const { return static_cast<int>(grains_.size()); }
  const std::vector<RShapeMesh>& meshes() const { return meshes_; }
  /// "grains_00000100.vtp" for kind "grains" and step 100.
  static std::string frameFileName(const std::string& kind, long step);

 private:
  std::string directory_;
  long every_;
  int resolution_;
  VtkCompression compression_;
  std::vector<RShapeMesh> meshes_;
  bool withBoundary_;
  long lastStep_ = -1;
  std::vector<PvdEntry> grains_, contacts_, boundary_;
};

}  // namespace rdem
