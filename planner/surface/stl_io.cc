#include "planner/surface/stl_io.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "planner/common/atomic_file.h"

namespace manitour::surface {
namespace {

void PutU32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

void PutF32(std::string& out, double v) {
  const float f = static_cast<float>(v);
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  PutU32(out, bits);
}

}  // namespace

std::string FormatStlBinary(const TriangleMesh& mesh, const std::string& header) {
  std::string h = header.substr(0, 80);
  if (h.rfind("solid", 0) == 0) h = "binary " + h;  // "solid…" would read as ASCII
  h.resize(80, ' ');
  std::string out = h.substr(0, 80);
  out.reserve(84 + 50 * mesh.size());
  PutU32(out, static_cast<uint32_t>(mesh.size()));
  for (size_t t = 0; t < mesh.size(); ++t) {
    const Eigen::Vector3d n = mesh.FaceNormal(t);
    for (int k = 0; k < 3; ++k) PutF32(out, n[k]);
    for (int v = 0; v < 3; ++v) {
      const Eigen::Vector3d& p = mesh.vertices[mesh.triangles[t][v]];
      for (int k = 0; k < 3; ++k) PutF32(out, p[k]);
    }
    out.push_back('\0');
    out.push_back('\0');
  }
  return out;
}

std::string FormatStlAscii(const TriangleMesh& mesh, const std::string& name) {
  std::string out = "solid " + name + "\n";
  char buf[256];
  for (size_t t = 0; t < mesh.size(); ++t) {
    const Eigen::Vector3d n = mesh.FaceNormal(t);
    std::snprintf(buf, sizeof buf, "  facet normal %.9g %.9g %.9g\n    outer loop\n", n.x(), n.y(),
                  n.z());
    out += buf;
    for (int v = 0; v < 3; ++v) {
      const Eigen::Vector3d& p = mesh.vertices[mesh.triangles[t][v]];
      std::snprintf(buf, sizeof buf, "      vertex %.9g %.9g %.9g\n", p.x(), p.y(), p.z());
      out += buf;
    }
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid " + name + "\n";
  return out;
}

void WriteStlBinary(const std::filesystem::path& path, const TriangleMesh& mesh) {
  WriteFileAtomic(path, FormatStlBinary(mesh));
}

void WriteStlAscii(const std::filesystem::path& path, const TriangleMesh& mesh) {
  WriteFileAtomic(path, FormatStlAscii(mesh));
}

}  // namespace manitour::surface
