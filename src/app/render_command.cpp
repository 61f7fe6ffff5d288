// rdem render DIR: a picture of the final state of a compaction (DIR/state.toml, or the
// DIR/final_state.toml of rdem run), like the paper's Figure 3: an outside view and a cut
// through the centre, grains coloured by a field.
// The state is set up as `rdem run` would (so contacts are those of that state), one VTK
// frame of all grains and one of the grains whose centre lies within a bounding radius of
// the plane y = centre (the membrane's centre, else the grains' centroid) go to a temporary
// folder in DIR, and tools/render.py draws both through pvpython into DIR/render.png
// (or --out), written to a temporary name first and renamed.
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/pvpython.hpp"
#include "app/tool_path.hpp"
#include "io/case_reader.hpp"
#include "io/input_error.hpp"
#include "io/vtk/vtk_frame_content.hpp"
#include "simulation/setup.hpp"

namespace rdem {
namespace {

namespace fs = std::filesystem;

struct RenderOptions {
  std::string directory, field = "speed", out;
  int resolution = kDefaultMeshResolution;
  int width = 1600;
};

/// The grain fields render.py can colour by: the point arrays of grainSurfaces().
const std::vector<std::string>& colourFields() {
  static const std::vector<std::string> names = {"speed",    "contacts", "shape_id",
                                                 "grain_id", "velocity", "angular_velocity"};
  return names;
}

/// Removes a folder when it goes out of scope.
struct TemporaryFolder {
  fs::path path;
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

std::vector<int> grainsNearCentralPlane(const Simulation& sim, Vec3& centre) {
  const GrainSet& g = sim.grains();
  centre = Vec3::Zero();
  if (sim.hasPressureSphere())
    centre = sim.pressureSphere().center;
  else if (g.size() > 0) {
    for (int k = 0; k < g.size(); ++k) centre += g.position[k];
    centre /= g.size();
  }
  double halfThickness = 0.0;
  for (const Shape& s : sim.shapes()) halfThickness = std::max(halfThickness, s.boundingRadius);
  std::vector<int> slab;
  for (int k = 0; k < g.size(); ++k)
    if (std::abs(g.position[k].y() - centre.y()) <= halfThickness) slab.push_back(k);
  return slab;
}

/// Why `path` cannot take the picture, or "": its name must fit the file system, its folder
/// exist, and what is there already must be a regular file holding a PNG (rdem render
/// replaces its own pictures, nothing else).
std::string unwritablePicture(const std::string& path) {
  const fs::path p(path);
  if (p.filename().empty()) return "names no file";
  if (p.filename().string().size() > 255) return "the file name is longer than 255 characters";
  if (path.size() > 4000) return "the path is longer than 4000 characters";
  std::error_code ec;
  const fs::path folder = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::is_directory(folder, ec)) return "its folder " + folder.string() + " does not exist";
  const fs::file_status status = fs::symlink_status(p, ec);
  if (ec || status.type() == fs::file_type::not_found) return "";
  if (status.type() != fs::file_type::regular)
    return "exists and is not a regular file; rdem render writes only pictures";
  char signature[8] = {};
  std::ifstream(path, std::ios::binary).read(signature, 8);
  if (std::memcmp(signature, "\x89PNG\r\n\x1a\n", 8) != 0)
    return "exists and is not a PNG picture; rdem render does not overwrite it (remove it, or choose another --out)";
  return "";
}

int render(const RenderOptions& o) {
  const auto bad = [](const std::string& message) {
    std::cerr << "rdem: error: " << message << std::endl;
    return kExitBadInput;
  };
  bool known = false;
  for (const std::string& f : colourFields()) known = known || f == o.field;
  if (!known) {
    std::string list;
    for (const std::string& f : colourFields()) list += (list.empty() ? "" : ", ") + f;
    return bad("<command line>: option '--field': '" + o.field + "' is not a grain field (" + list + ")");
  }
  if (o.resolution < kMinimumMeshResolution || o.resolution > kMaximumMeshResolution)
    return bad("<command line>: option '--resolution': must be in [" + std::to_string(kMinimumMeshResolution) + ", " +
               std::to_string(kMaximumMeshResolution) + "]");
  if (o.width < 200 || o.width > 8000) return bad("<command line>: option '--width': must be in [200, 8000]");
  // rdem compact writes state.toml, rdem run final_state.toml.
  std::error_code ec;
  std::string statePath = (fs::path(o.directory) / "state.toml").string();
  if (!fs::exists(statePath, ec) && fs::exists(fs::path(o.directory) / "final_state.toml", ec))
    statePath = (fs::path(o.directory) / "final_state.toml").string();
  if (!fs::exists(statePath, ec))
    return bad(statePath + ": no such file (rdem compact writes DIR/state.toml, rdem run DIR/final_state.toml)");
  const std::string png = o.out.empty() ? (fs::path(o.directory) / "render.png").string() : o.out;
  if (const std::string why = unwritablePicture(png); !why.empty())
    return bad("<command line>: option '--out': " + png + ": " + why);
  std::optional<std::string> pvpython;
  std::string renderScript;
  try {
    pvpython = pvpythonCommand();
    renderScript = toolPath("render.py");
  } catch (const std::exception& e) {
    return bad(e.what());
  }
  if (!pvpython) return bad("rdem render needs pvpython (Debian package paraview), which is not installed");

  Simulation sim;
  try {
    const CaseDescription c = readCaseFile(statePath);
    setUpSimulation(c, sim);
    sim.initialize();
  } catch (const std::exception& e) {
    return bad(e.what());
  }

  TemporaryFolder scratch{fs::path(o.directory) / (".render." + std::to_string(::getpid()))};
  Vec3 centre;
  try {
    fs::create_directories(scratch.path);
    std::vector<RShapeMesh> meshes;
    for (const Shape& s : sim.shapes()) meshes.push_back(meshRShape(s, o.resolution));
    writeVtkPolyData((scratch.path / "grains.vtp").string(), grainSurfaces(sim, meshes, allGrains(sim)),
                     VtkCompression::ZLib);
    writeVtkPolyData((scratch.path / "cut.vtp").string(),
                     grainSurfaces(sim, meshes, grainsNearCentralPlane(sim, centre)), VtkCompression::ZLib);
  } catch (const std::exception& e) {
    return bad("cannot write the frames to render in " + scratch.path.string() + ": " + e.what());
  }
  // Beside the picture (so that the rename is atomic), under a short name of its own.
  const std::string temporaryPng =
      (fs::path(png).parent_path() / (".rdem_render." + std::to_string(::getpid()) + ".png")).string();
  const std::string log = (scratch.path / "pvpython.log").string();
  const std::string command =
      *pvpython + " " + shellQuoted(renderScript) + " --grains " + shellQuoted((scratch.path / "grains.vtp").string()) +
      " --cut " + shellQuoted((scratch.path / "cut.vtp").string()) + " --field " + o.field + " --centre " +
      std::to_string(centre.x()) + " " + std::to_string(centre.y()) + " " + std::to_string(centre.z()) + " --width " +
      std::to_string(o.width) + " --out " + shellQuoted(temporaryPng) + " > " + shellQuoted(log) + " 2>&1";
  std::error_code exists;
  if (std::system(command.c_str()) != 0 || !fs::exists(temporaryPng, exists)) {
    std::cerr << "rdem render: pvpython failed (" << command << "):\n";
    std::system(("tail -n 20 " + shellQuoted(log) + " >&2").c_str());
    fs::remove(temporaryPng);
    return kExitSimulationFailed;
  }
  fs::rename(temporaryPng, png, ec);
  if (ec) return bad("cannot rename " + temporaryPng + " to " + png + ": " + ec.message());
  std::cout << "rdem render: wrote " << png << " (" << sim.grains().size() << " grains coloured by " << o.field
            << ")\n";
  return kExitSuccess;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto* c =
      app.add_subcommand("render", "picture of a final state (DIR/state.toml or final_state.toml) through pvpython");
  auto options = std::make_shared<RenderOptions>();
  c->add_option("directory", options->directory, "output directory of rdem compact (holding state.toml)")->required();
  c->add_option("--field", options->field,
                "grain field to colour by: speed, contacts, shape_id, grain_id, velocity, "
                "angular_velocity (vectors by magnitude)")
      ->capture_default_str();
  c->add_option("--out", options->out, "the PNG to write (default: DIR/render.png)");
  c->add_option("--resolution", options->resolution, "segments around a grain's spheres and cylinders")
      ->capture_default_str();
  c->add_option("--width", options->width, "image width in pixels (height: 0.4 times that)")->capture_default_str();
  return {c, [options]() { return render(*options); }};
}

}  // namespace rdem
