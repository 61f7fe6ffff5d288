// The index of a PolyData split in pieces (.pvtp, VTK's parallel XML PolyData): the arrays
// every piece has (names, types, components) and the piece files, relative to the index's
// folder. ParaView's reader opens it as one dataset. Written atomically (io/atomic_file).
#pragma once

#include <string>
#include <vector>

#include "io/vtk/vtk_polydata.hpp"

namespace rdem {

/// `layout`: any piece (only its arrays' names, types and components are read).
std::string formatPvtpIndex(const VtkPolyData& layout, const std::vector<std::string>& pieces);
void writePvtpIndex(const std::string& path, const VtkPolyData& layout, const std::vector<std::string>& pieces);

}  // namespace rdem
