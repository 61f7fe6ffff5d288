#include "io/vtk/vtk_xml_appended.hpp"

#include <zlib.h>

#include <bit>
#include <cstring>
#include <stdexcept>

#include "support/parallel.hpp"

namespace rdem {
namespace {

void appendBytes(std::string& out, const void* data, std::size_t bytes) {
  out.append(static_cast<const char*>(data), bytes);
}

}  // namespace

const char* VtkAppendedData::machineByteOrder() {
  return std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
}

std::string VtkAppendedData::fileAttributes() const {
  std::string a = std::string("version=\"1.0\" byte_order=\"") + machineByteOrder() + "\" header_type=\"UInt64\"";
  if (compression_ == VtkCompression::ZLib) a += " compressor=\"vtkZLibDataCompressor\"";
  return a;
}

std::string VtkAppendedData::dataArray(const std::string& name, const std::vector<float>& values, int components) {
  return add(name, "Float32", components, values.data(), values.size() * sizeof(float));
}
std::string VtkAppendedData::dataArray(const std::string& name, const std::vector<std::int32_t>& values,
                                       int components) {
  return add(name, "Int32", components, values.data(), values.size() * sizeof(std::int32_t));
}
std::string VtkAppendedData::dataArray(const std::string& name, const std::vector<std::int64_t>& values,
                                       int components) {
  return add(name, "Int64", components, values.data(), values.size() * sizeof(std::int64_t));
}

std::string VtkAppendedData::add(const std::string& name, const char* type, int components, const void* data,
                                 std::size_t bytes) {
  const std::size_t offset = bytes_.size();
  if (compression_ == VtkCompression::ZLib)
    encodeZLib(data, bytes);
  else
    encodeRaw(data, bytes);
  return "<DataArray type=\"" + std::string(type) + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
         std::to_string(components) + "\" format=\"appended\" offset=\"" + std::to_string(offset) + "\"/>\n";
}

void VtkAppendedData::encodeRaw(const void* data, std::size_t bytes) {
  const std::uint64_t count = bytes;
  appendBytes(bytes_, &count, sizeof count);
  appendBytes(bytes_, data, bytes);
}

void VtkAppendedData::encodeZLib(const void* data, std::size_t bytes) {
  const std::uint64_t blocks = (bytes + kBlockSize - 1) / kBlockSize;
  std::vector<std::uint64_t> header = {blocks, kBlockSize, bytes % kBlockSize};
  // Blocks are independent: compress them on threads, each into its own buffer (the output
  // is the same for any thread count).
  std::vector<std::string> compressed(blocks);
  const auto* source = static_cast<const Bytef*>(data);
  std::vector<char> failed(blocks, 0);  // no exception may leave an OpenMP region
  parallelFor(static_cast<long>(blocks), [&](long b) {
    const uLong length = static_cast<uLong>(std::min<std::uint64_t>(kBlockSize, bytes - b * kBlockSize));
    uLongf capacity = compressBound(length);
    std::string& out = compressed[b];
    out.resize(capacity);
    failed[b] = compress2(reinterpret_cast<Bytef*>(out.data()), &capacity, source + b * kBlockSize, length,
                          Z_BEST_SPEED) != Z_OK;
    out.resize(capacity);
    out.shrink_to_fit();  // else every block keeps compressBound(32 KiB) bytes until the end
  });
  for (char f : failed)
    if (f) throw std::runtime_error("zlib could not compress a VTK data block");
  for (const std::string& block : compressed) header.push_back(block.size());
  appendBytes(bytes_, header.data(), header.size() * sizeof(std::uint64_t));
  for (const std::string& block : compressed) bytes_ += block;
}

void VtkAppendedData::writeAppendedSection(std::ostream& out) const {
  out << "  <AppendedData encoding=\"raw\">\n   _";
  out.write(bytes_.data(), static_cast<std::streamsize>(bytes_.size()));
  out << "\n  </AppendedData>\n";
}

}  // namespace rdem
