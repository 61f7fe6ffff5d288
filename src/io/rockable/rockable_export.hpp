// An rdem state written as a Rockable run folder — conf0, shapes.shp, drivingSystem.txt —
// that io/rockable_import.hpp reads back to the same grains bit for bit (numbers in the
// shortest form that reads back to the same double). The format is the one Rockable's
// saveConf writes and loadConf reads (github.com/richefeu/rockable, src/Core/Rockable.cpp).
//   - grains: group 0, cluster 0, homothety 1; pos = centre of mass, Q = w x y z from the
//     principal frame (the shapes are written in it, preCompDone y), vel and vrot in the world
//     frame, acc = F/m and arot from Euler's equations (Rockable recomputes both on loading);
//   - material: density 0, and knContact, en2Contact = en^2, ktContact, muContact for groups
//     0 0, under forceLaw Default (io/rockable_import.hpp says what differs);
//   - walls: the first nDriven particles, square plates (one face) in group 0 whose surface
//     lies on the wall's plane, ten times as wide as the grains' extent; a moving wall
//     gets velocity controls in drivingSystem.txt;
//   - what Rockable cannot represent (rdem's pressure-controlled sphere) is dropped and said
//     in a comment of conf0 and in `dropped`. Contact histories are not written (Interactions 0).
// interVerlet, interConf, DVerlet and dVerlet, which rdem does not have, are set from rdem's
// own choices (said in a comment): the neighbour lists every 10 steps with rdem's skin.
#pragma once

#include <string>
#include <vector>

#include "simulation/case_description.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

struct RockableExport {
  std::string conf;                  ///< conf0
  std::string library;               ///< shapes.shp
  std::string drivingSystem;         ///< drivingSystem.txt
  std::vector<std::string> dropped;  ///< what Rockable cannot represent
};

inline constexpr const char* kRockableConfName = "conf0";
inline constexpr const char* kRockableLibraryName = "shapes.shp";
inline constexpr const char* kRockableDrivingSystemName = "drivingSystem.txt";

/// `sim` must be initialised (time step and skin known, forces computed); `original`
/// supplies what the state does not hold (duration, source file). Bad shape names (not a
/// single token, starting with '#' or '!', or a conf keyword) raise InputError.
RockableExport makeRockableExport(const Simulation& sim, const CaseDescription& original);

/// Write the three files into `directory` (created if needed), each atomically; returns
/// their paths.
std::vector<std::string> writeRockableExport(const std::string& directory, const RockableExport& files);

}  // namespace rdem
