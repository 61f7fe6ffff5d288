#include "io/vtk/pvd_collection.hpp"

#include <sstream>

#include "io/vtk/vtk_xml_appended.hpp"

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

std::vector<PvdEntry> parsePvdCollection(const std::string& text) {
  std::vector<PvdEntry> entries;
  std::istringstream in(text);
  std::string line;
  auto attribute = [](const std::string& l, const std::string& name, std::string& value) {
    const size_t at = l.find(name + "=\"");
    if (at == std::string::npos) return false;
    const size_t from = at + name.size() + 2, to = l.find('"', from);
    if (to == std::string::npos) return false;
    value = l.substr(from, to - from);
    return true;
  };
  while (std::getline(in, line)) {
    std::string time, file;
    if (line.find("<DataSet") == std::string::npos || !attribute(line, "timestep", time) ||
        !attribute(line, "file", file))
      continue;
    try {
      entries.push_back({std::stod(time), file});
    } catch (const std::exception&) {
    }
  }
  return entries;
}

}  // namespace rdem
