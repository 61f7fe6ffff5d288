#include "io/timeseries_writer.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include "analysis/contact_counts.hpp"
#include "analysis/packing_fraction.hpp"
#include "analysis/stress_fabric.hpp"
#include "boundary/wall_box.hpp"
#include "support/parallel.hpp"

namespace rdem {

namespace {

/// The normal force the grains pushed each boundary with during the last step, in boundary
/// order: Simulation::boundaryLoad(b).normalForce for every b, to the bit. That is a
/// deterministicSum over the boundary contacts of f_n, 0 for the contacts of other boundaries;
/// here one sum of kGroup components covers kGroup boundaries at once, and each component gets
/// the bits its own sum would (support/parallel.hpp): one pass over the contacts for up to
/// kGroup boundaries.
std::vector<double> boundaryNormalForces(const Simulation& sim) {
  constexpr int kGroup = 8;
  using Group = Eigen::Matrix<double, kGroup, 1>;
  const std::vector<Contact>& contacts = sim.boundaryContacts().contacts();
  const int count = static_cast<int>(sim.boundaries().size());
  std::vector<double> forces(count, 0.0);
  for (int first = 0; first < count; first += kGroup) {
    const Group sums = deterministicSum(static_cast<long>(contacts.size()), [&](long k) -> Group {
      Group term = Group::Zero();
      const int slot = contacts[k].j - first;
      if (slot >= 0 && slot < kGroup) term[slot] = contacts[k].normalForce;
      return term;
    });
    for (int slot = 0; slot < kGroup && first + slot < count; ++slot) forces[first + slot] = sums[slot];
  }
  return forces;
}

}  // namespace

TimeSeriesWriter::TimeSeriesWriter(const std::string& path, const Simulation& sim, long resumeAfterStep)
    : path_(path),
      partial_(path + ".partial"),
      sphereColumns_(sim.hasPressureSphere()),
      stressColumns_(averagingVolume(sim) > 0.0),
      boxColumns_(wallBoxOf(sim.boundaries()).volume() > 0.0),
      shearColumns_(sim.lattice().sheared() && averagingVolume(sim) > 0.0),
      exchangeColumns_(std::any_of(sim.boundaries().begin(), sim.boundaries().end(),
                                   [](const Boundary& b) { return exchangesGrains(b); })) {
  grainVolume_ = totalGrainVolume(sim);
  std::string header =
      "step,time,kinetic_energy,elastic_energy,potential_energy,contacts,vertex_vertex,vertex_edge,vertex_face,"
      "edge_edge,wall_contacts,neighbor_pairs";
  header += sphereColumns_ ? ",sphere_radius,sphere_velocity,packing_fraction,pressure_balance" : "";
  header += stressColumns_ ? ",grain_pressure,grain_deviatoric_stress" : "";
  header += ",fabric_anisotropy";
  header += boxColumns_ ? ",box_x,box_y,box_z,box_packing_fraction,wall_stress_x,wall_stress_y,wall_stress_z,"
                          "grain_stress_xx,grain_stress_yy,grain_stress_zz"
                        : "";
  if (boxColumns_)
    for (int b = 0; b < static_cast<int>(sim.boundaries().size()); ++b)
      if (isPlaneWall(sim.boundaries()[b])) header += ",wall" + std::to_string(b) + "_force";
  header += shearColumns_ ? ",grain_stress_xy" : "";
  header += exchangeColumns_ ? ",grains,inserted,removed,removed_mass" : "";
  std::string kept = header + "\n";
  if (resumeAfterStep >= 0) {
    const std::string source = std::filesystem::exists(partial_) ? partial_ : path_;
    std::ifstream old(source);
    std::string line;
    const long columns = std::count(header.begin(), header.end(), ',');
    if (old && std::getline(old, line) && line == header) {
      while (std::getline(old, line)) {
        const size_t comma = line.find(',');
        // A row cut short by a kill is the last one, and later than the checkpoint; a row
        // whose step is not a number ends the kept rows too.
        if (comma == std::string::npos || std::count(line.begin(), line.end(), ',') != columns) break;
        long step = 0;
        const auto [end, error] = std::from_chars(line.data(), line.data() + comma, step);
        if (error != std::errc() || end != line.data() + comma || step > resumeAfterStep) break;
        kept += line + "\n";
      }
    }
  }
  out_.open(partial_, std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot create " + partial_);
  out_ << kept << std::setprecision(std::numeric_limits<double>::max_digits10);
}

void TimeSeriesWriter::write(const Simulation& sim) {
  if (exchangeColumns_) grainVolume_ = totalGrainVolume(sim);  // grains come and go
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
  const StressAndFabric sf = stressAndFabric(sim, stressColumns_ ? averagingVolume(sim) : 0.0);
  if (stressColumns_) out_ << ',' << sf.pressure() << ',' << sf.deviatoricStress();
  out_ << ',' << sf.fabricAnisotropy();
  if (boxColumns_) writeBoxColumns(sim, sf);
  if (shearColumns_) out_ << ',' << sf.stress()(0, 1);
  if (exchangeColumns_) {
    double inserted = 0.0, removed = 0.0, removedMass = 0.0;
    for (const Boundary& b : sim.boundaries()) {
      if (const Inlet* in = std::get_if<Inlet>(&b)) inserted += in->inserted;
      if (const Outlet* out = std::get_if<Outlet>(&b)) {
        removed += out->removed;
        removedMass += out->removedMass;
      }
    }
    out_ << ',' << sim.grains().size() << ',' << inserted << ',' << removed << ',' << removedMass;
  }
  out_ << '\n';
}

bool TimeSeriesWriter::isPlaneWall(const Boundary& b) {
  return std::holds_alternative<Wall>(b) || std::holds_alternative<ServoWall>(b);
}

void TimeSeriesWriter::writeBoxColumns(const Simulation& sim, const StressAndFabric& sf) {
  // Each axis's wall stress: the normal forces on the walls across it over their face, the
  // mean of its two sides (each wall's own force: a static box has both sides equal).
  const std::vector<Boundary>& boundaries = sim.boundaries();
  const Vec3 extent = wallBoxOf(boundaries).extent();
  const double volume = extent.prod();
  const std::vector<double> normalForce = boundaryNormalForces(sim);  // of each boundary
  std::vector<double> wallForce;                                      // of each plane wall, in boundary order
  Vec3 pushed = Vec3::Zero();
  Eigen::Vector3i walls = Eigen::Vector3i::Zero();
  for (int b = 0; b < static_cast<int>(boundaries.size()); ++b) {
    if (!isPlaneWall(boundaries[b])) continue;
    const Vec3 normal = std::holds_alternative<Wall>(boundaries[b]) ? std::get<Wall>(boundaries[b]).normal
                                                                    : std::get<ServoWall>(boundaries[b]).normal;
    wallForce.push_back(normalForce[b]);
    for (int axis = 0; axis < 3; ++axis)
      if (std::abs(normal[axis]) == 1.0) {
        pushed[axis] += wallForce.back();
        ++walls[axis];
      }
  }
  out_ << ',' << extent.x() << ',' << extent.y() << ',' << extent.z() << ','
       << (volume > 0.0 ? grainVolume_ / volume : 0.0);
  for (int axis = 0; axis < 3; ++axis) {
    const double face = volume > 0.0 ? volume / extent[axis] : 0.0;
    out_ << ',' << (face > 0.0 && walls[axis] > 0 ? pushed[axis] / (walls[axis] * face) : 0.0);
  }
  const Mat3 sigma = sf.volume > 0.0 ? sf.stress() : Mat3::Zero();
  out_ << ',' << sigma(0, 0) << ',' << sigma(1, 1) << ',' << sigma(2, 2);
  for (double f : wallForce) out_ << ',' << f;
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
