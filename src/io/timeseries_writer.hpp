// The time series of a run, as CSV: one header line, then one row every `every` steps.
// Columns (README, "timeseries.csv"): step, time, kinetic_energy (translation + rotation),
// elastic_energy (springs of all contacts), potential_energy (gravity), contacts (between
// grains), vertex_vertex, vertex_edge, vertex_face, edge_edge, wall_contacts,
// neighbor_pairs; with a pressure sphere also sphere_radius, sphere_velocity,
// packing_fraction (sum V_p / sphere volume) and pressure_balance (F_out / (p 4 pi R^2),
// 1 at equilibrium); with a membrane or a box of walls (analysis/stress_fabric.hpp's
// averaging volume) grain_pressure and grain_deviatoric_stress (p and q of the grains' average
// stress); always fabric_anisotropy; with a box of walls (boundary/wall_box.hpp) box_x, box_y,
// box_z, box_packing_fraction, wall_stress_x/y/z, grain_stress_xx/yy/zz and wall<b>_force for
// every plane wall b (its index among the boundaries); with an inlet or an outlet grains (their
// number now), inserted, removed and removed_mass (totals over the inlets and outlets). Rows are written to
// DIR/timeseries.csv.partial as the run goes (so it can be followed) and the file is renamed to timeseries.csv when the
// run ends.
#pragma once

#include <fstream>
#include <string>

#include "analysis/stress_fabric.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

class TimeSeriesWriter {
 public:
  /// The columns are chosen from `sim` (the membrane's appear when it has one).
  /// resumeAfterStep >= 0 (a run resumed from a checkpoint): the rows already written up to
  /// that step (from the .partial file of a run that was killed, else from the finished
  /// file) are kept, the later ones dropped, and writing goes on after them.
  TimeSeriesWriter(const std::string& path, const Simulation& sim, long resumeAfterStep = -1);
  void write(const Simulation& sim);
  /// Push the rows written so far to the file (before a checkpoint, so that a resumed run
  /// finds every row up to its step).
  void flush() { out_.flush(); }
  /// Close and move into place (also after a failed run: its rows are still useful).
  void finish();

 private:
  void writeBoxColumns(const Simulation& sim, const StressAndFabric& sf);
  static bool isPlaneWall(const Boundary& b);
  std::string path_, partial_;
  std::ofstream out_;
  bool finished_ = false;
  bool sphereColumns_ = false;
  bool stressColumns_ = false;
  bool boxColumns_ = false;
  bool shearColumns_ = false;  ///< a sheared periodic cell: its shear stress sigma_xy (tau = -sigma_xy)
  bool exchangeColumns_ = false;
  double grainVolume_ = 0.0;
};

}  // namespace rdem
