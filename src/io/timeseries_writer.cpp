#include "io/timeseries_writer.hpp"

#include <filesystem>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include "analysis/contact_counts.hpp"

namespace rdem {

TimeSeriesWriter::TimeSeriesWriter(const std::string& path, const Simulation& sim)
    : path_(path), partial_(path + ".partial"), sphereColumns_(sim.hasPressureSphere()) {
  for (int g = 0; g < sim.grains().size(); ++g) grainVolume_ += sim.shapes()[sim.grains().shape[g]].volume;
  out_.open(partial_, std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create " + partial_);
  out_ << "step,time,kinetic_energy,elastic_energy,potential_energy,contacts,vertex_vertex,vertex_edge,vertex_face,"
          "edge_edge,wall_contacts,neighbor_pairs";
  out_ << (sphereColumns_ ? ",sphere_radius,sphere_velocity,packing_fraction,pressure_balance\n" : "\n");
  out_ << std::setprecision(std::numeric_limits<double>::max_digits10);
}

void TimeSeriesWriter::write(const Simulation& sim) {
  const ContactCounts n = countContacts(sim);
  out_ << sim.stepCount() << ',' << sim.time() << ',' << sim.kineticEnergy() << ',' << sim.elasticEnergy() << ','
       << sim.potentialEnergy() << ',' << n.grainGrain << ',' << n.of(ContactKind::VertexVertex) << ','
       << n.of(ContactKind::VertexEdge) << ',' << n.of(ContactKind::VertexFace) << ',' << n.of(ContactKind::EdgeEdge)
       << ',' << n.grainWall << ',' << sim.neighborPairs();
  if (sphereColumns_) {
    const PressureSphere& p = sim.pressureSphere();
    const double pushed = p.pressure * p.area();
    out_ << ',' << p.radius << ',' << p.radialVelocity << ',' << grainVolume_ / p.volume() << ','
         << (pushed > 0.0 ? p.outwardForce / pushed : 0.0);
  }
  out_ << '\n';
}

void TimeSeriesWriter::finish() {
  if (finished_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::rename(partial_, path_, ec);
  if (ec) throw std::runtime_error("cannot rename " + partial_ + " to " + path_ + ": " + ec.message());
  finished_ = true;
}

}  // namespace rdem
