// The binary "appended" encoding of VTK XML files (VTK file formats, "XML File Formats"):
// every DataArray element names an offset into one <AppendedData encoding="raw"> block that
// follows the XML, where the array is stored as a UInt64 byte count and its bytes (raw), or
// as the zlib block header [blocks, block size, size of a partial last block (0: none),
// compressed size of each block] and the compressed blocks (compressor
// "vtkZLibDataCompressor", blocks of 32 KiB as VTK writes them). header_type is UInt64;
// byte_order is the machine's, and the values are written in it.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace rdem {

enum class VtkCompression { None, ZLib };

class VtkAppendedData {
 public:
  explicit VtkAppendedData(VtkCompression compression) : compression_(compression) {}

  /// Encode an array of `components`-component tuples and return its DataArray element
  /// (one line, ending in a newline) pointing at it.
  std::string dataArray(const std::string& name, const std::vector<float>& values, int components);
  std::string dataArray(const std::string& name, const std::vector<std::int32_t>& values, int components);
  std::string dataArray(const std::string& name, const std::vector<std::int64_t>& values, int components);

  /// The attributes of the VTKFile element this encoding needs: version, byte_order,
  /// header_type and, when compressed, compressor.
  std::string fileAttributes() const;
  /// <AppendedData encoding="raw">_...</AppendedData>, with a newline after it.
  void writeAppendedSection(std::ostream& out) const;
  /// Bytes of encoded data so far.
  std::size_t size() const { return bytes_.size(); }

  /// The byte_order attribute for this machine: "LittleEndian" or "BigEndian".
  static const char* machineByteOrder();
  static constexpr std::uint64_t kBlockSize = 32768;

 private:
  std::string add(const std::string& name, const char* type, int components, const void* data, std::size_t bytes);
  void encodeRaw(const void* data, std::size_t bytes);
  void encodeZLib(const void* data, std::size_t bytes);

  VtkCompression compression_;
  std::string bytes_;
};

}  // namespace rdem
