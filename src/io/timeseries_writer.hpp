// The time series of a run, as CSV: one header line, then one row every `every` steps.
// Columns (README, "timeseries.csv"): step, time, kinetic_energy (translation + rotation),
// elastic_energy (springs of all contacts), potential_energy (gravity), contacts (between
// grains), vertex_vertex, vertex_edge, vertex_face, edge_edge, wall_contacts,
// neighbor_pairs; with a pressure sphere also sphere_radius, sphere_velocity,
// packing_fraction (sum V_p / sphere volume) and pressure_balance (F_out / (p 4 pi R^2),
// 1 at equilibrium). Rows are written to DIR/timeseries.csv.partial as the run goes (so it
// can be followed) and the file is renamed to timeseries.csv when the run ends.
#pragma once

#include <fstream>
#include <string>

#include "simulation/simulation.hpp"

namespace rdem {

class TimeSeriesWriter {
 public:
  /// The columns are chosen from `sim` (the membrane's appear when it has one).
  TimeSeriesWriter(const std::string& path, const Simulation& sim);
  void write(const Simulation& sim);
  /// Close and move into place (also after a failed run: its rows are still useful).
  void finish();

 private:
  std::string path_, partial_;
  std::ofstream out_;
  bool finished_ = false;
  bool sphereColumns_ = false;
  double grainVolume_ = 0.0;
};

}  // namespace rdem
