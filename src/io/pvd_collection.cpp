#include "io/pvd_collection.hpp"

#include <sstream>

#include "io/vtk_xml_appended.hpp"

namespace rdem {

std::string formatPvdCollection(const std::vector<PvdEntry>& entries) {
  std::ostringstream out;
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\""
      << VtkAppendedData::machineByteOrder() << "\">\n  <Collection>\n";
  for (const PvdEntry& e : entries)
    out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  return out.str();
}

}  // namespace rdem
