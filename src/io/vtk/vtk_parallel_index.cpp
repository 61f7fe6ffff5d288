#include "io/vtk/vtk_parallel_index.hpp"

#include <sstream>

#include "io/atomic_file.hpp"

namespace rdem {
namespace {

std::string arrayDeclarations(const std::vector<VtkArray>& arrays) {
  std::ostringstream out;
  for (const VtkArray& a : arrays)
    out << "      <PDataArray type=\"" << (a.values.index() == 0 ? "Float32" : "Int32") << "\" Name=\"" << a.name
        << "\" NumberOfComponents=\"" << a.components << "\"/>\n";
  return out.str();
}

}  // namespace

std::string formatPvtpIndex(const VtkPolyData& layout, const std::vector<std::string>& pieces) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"1.0\" byte_order=\""
      << VtkAppendedData::machineByteOrder() << "\">\n  <PPolyData GhostLevel=\"0\">\n";
  out << "    <PPointData>\n" << arrayDeclarations(layout.pointData) << "    </PPointData>\n";
  out << "    <PCellData>\n" << arrayDeclarations(layout.cellData) << "    </PCellData>\n";
  out << "    <PPoints>\n      <PDataArray type=\"Float32\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (const std::string& piece : pieces) out << "    <Piece Source=\"" << piece << "\"/>\n";
  out << "  </PPolyData>\n</VTKFile>\n";
  return out.str();
}

void writePvtpIndex(const std::string& path, const VtkPolyData& layout, const std::vector<std::string>& pieces) {
  AtomicFile file(path);
  file.stream() << formatPvtpIndex(layout, pieces);
  file.commit();
}

}  // namespace rdem
