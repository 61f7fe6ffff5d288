// The appended binary encoding decoded independently (byte counts, zlib block headers and
// zlib's own decompression): every array comes back bit for bit, at the offset its
// DataArray element names, for sizes below, at and above the 32 KiB block.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "io/vtk/vtk_xml_appended.hpp"

using namespace rdem;

namespace {

std::uint64_t readUInt64(const std::string& bytes, size_t at) {
  std::uint64_t v;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

size_t offsetOf(const std::string& element) {
  const size_t at = element.find("offset=\"");
  return std::stoul(element.substr(at + 8));
}

/// The appended bytes after the '_' marker.
std::string appendedBytes(const VtkAppendedData& data) {
  std::ostringstream out;
  data.writeAppendedSection(out);
  const std::string text = out.str();
  const size_t start = text.find('_') + 1, end = text.rfind("\n  </AppendedData>");
  return text.substr(start, end - start);
}

std::string decode(const std::string& bytes, size_t offset, bool compressed) {
  if (!compressed) return bytes.substr(offset + 8, readUInt64(bytes, offset));
  const std::uint64_t blocks = readUInt64(bytes, offset), blockSize = readUInt64(bytes, offset + 8),
                      partial = readUInt64(bytes, offset + 16);
  EXPECT_EQ(blockSize, VtkAppendedData::kBlockSize);
  size_t at = offset + 24 + 8 * blocks;
  std::string out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t size = readUInt64(bytes, offset + 24 + 8 * b);
    uLongf length = static_cast<uLongf>(b + 1 == blocks && partial ? partial : blockSize);
    std::string block(length, '\0');
    EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(block.data()), &length,
                         reinterpret_cast<const Bytef*>(bytes.data() + at), static_cast<uLong>(size)),
              Z_OK);
    out += block.substr(0, length);
    at += size;
  }
  return out;
}

}  // namespace

TEST(VtkXmlAppended, ArraysDecodeToTheirBytesAtTheirOffsetsRawAndCompressed) {
  for (const VtkCompression compression : {VtkCompression::None, VtkCompression::ZLib}) {
    const bool compressed = compression == VtkCompression::ZLib;
    SCOPED_TRACE(compressed ? "zlib" : "raw");
    VtkAppendedData data(compression);
    // 0 bytes, one byte short of a block, exactly two blocks, and two blocks and a bit.
    std::vector<std::vector<std::int32_t>> ints = {
        {}, std::vector<std::int32_t>(8191), std::vector<std::int32_t>(16384), std::vector<std::int32_t>(17000)};
    std::vector<float> floats(3 * 5000);
    for (auto& v : ints) std::iota(v.begin(), v.end(), -7);
    for (size_t k = 0; k < floats.size(); ++k) floats[k] = 0.1f * static_cast<float>(k);
    std::vector<std::string> elements;
    for (const auto& v : ints) elements.push_back(data.dataArray("ints", v, 1));
    elements.push_back(data.dataArray("points", floats, 3));
    EXPECT_NE(elements.back().find("type=\"Float32\" Name=\"points\" NumberOfComponents=\"3\" format=\"appended\""),
              std::string::npos);
    const std::string bytes = appendedBytes(data);
    ASSERT_EQ(bytes.size(), data.size());
    for (size_t k = 0; k < ints.size(); ++k) {
      const std::string decoded = decode(bytes, offsetOf(elements[k]), compressed);
      ASSERT_EQ(decoded.size(), ints[k].size() * sizeof(std::int32_t)) << "array " << k;
      // (an empty array has no data pointer, which memcmp may not be given)
      if (!decoded.empty()) {
        EXPECT_EQ(std::memcmp(decoded.data(), ints[k].data(), decoded.size()), 0) << "array " << k;
      }
    }
    const std::string decoded = decode(bytes, offsetOf(elements.back()), compressed);
    ASSERT_EQ(decoded.size(), floats.size() * sizeof(float));
    if (!decoded.empty()) {
      EXPECT_EQ(std::memcmp(decoded.data(), floats.data(), decoded.size()), 0);
    }
    EXPECT_EQ(data.fileAttributes().find("compressor") != std::string::npos, compressed);
  }
}

TEST(VtkXmlAppended, ZLibHeaderCountsBlocksAndThePartialLastOne) {
  VtkAppendedData data(VtkCompression::ZLib);
  const std::vector<float> full(2 * VtkAppendedData::kBlockSize / sizeof(float), 1.0f);
  const std::vector<float> partial(VtkAppendedData::kBlockSize / sizeof(float) + 3, 2.0f);
  const size_t a = offsetOf(data.dataArray("full", full, 1)), b = offsetOf(data.dataArray("partial", partial, 1));
  const std::string bytes = appendedBytes(data);
  EXPECT_EQ(readUInt64(bytes, a), 2u);
  EXPECT_EQ(readUInt64(bytes, a + 16), 0u);  // no partial block
  EXPECT_EQ(readUInt64(bytes, b), 2u);
  EXPECT_EQ(readUInt64(bytes, b + 16), 3 * sizeof(float));
}
