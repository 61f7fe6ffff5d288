// rdem shape-info: the geometry and mass properties of one shape, as JSON on stdout.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/shape_cli.hpp"
#include "io/input_error.hpp"

namespace rdem {

Command addShapeInfoCommand(CLI::App& app) {
  auto* c = app.add_subcommand("shape-info",
                               "print the volume, centre of mass, principal inertia per mass and "
                               "sizes of a shape as JSON");
  auto options = std::make_shared<ShapeOptions>();
  addShapeOptions(*c, *options);
  return {c, [options]() {
            try {
              Vec3 center = Vec3::Zero();
              Mat3 axes = Mat3::Identity();
              const Shape s = options->build(&center, &axes);
              nlohmann::ordered_json j;
              j["name"] = s.name;
              j["radius"] = s.radius;
              j["volume"] = s.volume;
              j["center_of_mass"] = {center.x(), center.y(), center.z()};
              j["inertia_per_mass"] = {s.inertiaPerMass.x(), s.inertiaPerMass.y(), s.inertiaPerMass.z()};
              j["principal_axes"] = nlohmann::json::array();
              for (int k = 0; k < 3; ++k) j["principal_axes"].push_back({axes(0, k), axes(1, k), axes(2, k)});
              j["nv"] = s.vertexCount();
              j["ne"] = s.edgeCount();
              j["nf"] = s.faceCount();
              j["solid"] = s.solid;
              j["bounding_radius"] = s.boundingRadius;
              std::cout << j.dump(2) << std::endl;
              return kExitSuccess;
            } catch (const InputError& e) {
              std::cerr << "rdem: error: " << e.what() << std::endl;
              return kExitBadInput;
            }
          }};
}

}  // namespace rdem
