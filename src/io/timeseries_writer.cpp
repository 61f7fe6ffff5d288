#include "io/timeseries_writer.hpp"

#include <filesystem>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include "analysis/contact_counts.hpp"

namespace rdem {

TimeSeriesWriter::TimeSeriesWriter(const std::string& path) : path_(path), partial_(path + ".partial") {
  out_.open(partial_, std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create " + partial_);
  out_ << "step,time,kinetic_energy,elastic_energy,potential_energy,contacts,vertex_vertex,vertex_edge,vertex_face,"
          "edge_edge,wall_contacts,neighbor_pairs\n";
  out_ << std::setprecision(std::numeric_limits<double>::max_digits10);
}

void TimeSeriesWriter::write(const Simulation& sim) {
  const ContactCounts n = countContacts(sim);
  out_ << sim.stepCount() << ',' << sim.time() << ',' << sim.kineticEnergy() << ',' << sim.elasticEnergy() << ','
       << sim.potentialEnergy() << ',' << n.grainGrain << ',' << n.of(ContactKind::VertexVertex) << ','
       << n.of(ContactKind::VertexEdge) << ',' << n.of(ContactKind::VertexFace) << ',' << n.of(ContactKind::EdgeEdge)
       << ',' << n.grainWall << ',' << sim.neighborPairs() << '\n';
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
