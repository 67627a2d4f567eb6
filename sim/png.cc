#include "sim/png.h"

#include <array>

#include "planner/common/atomic_file.h"
#include "planner/common/demand.h"

namespace manitour::sim {

namespace {

const std::array<uint32_t, 256>& CrcTable() {
  static const std::array<uint32_t, 256> kTable = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  return kTable;
}

uint32_t Crc(const std::string& bytes, size_t from) {
  uint32_t c = 0xffffffffu;
  for (size_t i = from; i < bytes.size(); ++i) {
    c = CrcTable()[(c ^ static_cast<uint8_t>(bytes[i])) & 0xff] ^ (c >> 8);
  }
  return c ^ 0xffffffffu;
}

void Put32(std::string* out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out->push_back(static_cast<char>((v >> s) & 0xff));
}

void Chunk(std::string* out, const char* type, const std::string& data) {
  Put32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out->size();
  out->append(type, 4);
  out->append(data);
  Put32(out, Crc(*out, start));
}

}  // namespace

std::string EncodePng(int width, int height, const std::vector<uint8_t>& rgb, bool bottom_up) {
  MANITOUR_DEMAND(width > 0 && height > 0);
  MANITOUR_DEMAND(rgb.size() == static_cast<size_t>(width) * height * 3);
  // Raw scanlines, each with filter byte 0.
  const size_t row = static_cast<size_t>(width) * 3;
  std::string raw;
  raw.reserve((row + 1) * height);
  for (int y = 0; y < height; ++y) {
    const int src = bottom_up ? height - 1 - y : y;
    raw.push_back('\0');
    raw.append(reinterpret_cast<const char*>(rgb.data()) + src * row, row);
  }
  // zlib stream of stored deflate blocks (at most 65535 bytes each) and the Adler-32 checksum.
  std::string z = "\x78\x01";
  for (size_t pos = 0; pos < raw.size() || pos == 0; pos += 65535) {
    const size_t n = std::min<size_t>(65535, raw.size() - pos);
    const bool last = pos + n >= raw.size();
    z.push_back(last ? '\x01' : '\x00');
    z.push_back(static_cast<char>(n & 0xff));
    z.push_back(static_cast<char>(n >> 8));
    z.push_back(static_cast<char>(~n & 0xff));
    z.push_back(static_cast<char>((~n >> 8) & 0xff));
    z.append(raw, pos, n);
    if (last) break;
  }
  uint32_t a = 1, b = 0;
  for (unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  Put32(&z, (b << 16) | a);

  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  Put32(&header, static_cast<uint32_t>(width));
  Put32(&header, static_cast<uint32_t>(height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, no filter, no interlace
  Chunk(&png, "IHDR", header);
  Chunk(&png, "IDAT", z);
  Chunk(&png, "IEND", "");
  return png;
}

void WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
              bool bottom_up) {
  WriteFileAtomic(path, EncodePng(width, height, rgb, bottom_up));
}

}  // namespace manitour::sim
