#include "planner/surface/stl_io.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>

#include "planner/common/atomic_file.h"
#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::surface {
namespace {

// STL is little-endian; so is every platform manitour builds on (x86-64, aarch64).
void PutBytes(std::string* out, const void* value) {
  out->append(static_cast<const char*>(value), 4);
}

}  // namespace

std::string StlBinaryHeader(const std::string& header, uint32_t count) {
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<size_t>(header.size(), 80));
  if (out.compare(0, 5, "solid") == 0) out[0] = 'S';  // "solid…" would read as ASCII
  PutBytes(&out, &count);
  return out;
}

void AppendStlTriangle(std::string* out, const Eigen::Vector3f& normal, const Eigen::Vector3f& a,
                       const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  for (const Eigen::Vector3f* v : {&normal, &a, &b, &c}) {
    for (int k = 0; k < 3; ++k) PutBytes(out, &(*v)[k]);
  }
  out->append(2, '\0');
}

std::string FormatStlBinary(const TriangleMesh& mesh, const std::string& header) {
  std::string out = StlBinaryHeader(header, static_cast<uint32_t>(mesh.size()));
  out.reserve(84 + 50 * mesh.size());
  for (size_t t = 0; t < mesh.size(); ++t) {
    const Eigen::Vector3i& f = mesh.triangles[t];
    AppendStlTriangle(&out, mesh.FaceNormal(t).cast<float>(), mesh.vertices[f[0]].cast<float>(),
                      mesh.vertices[f[1]].cast<float>(), mesh.vertices[f[2]].cast<float>());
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

void WriteStlBinary(const std::filesystem::path& path, const TriangleMesh& mesh,
                    const std::string& header) {
  WriteFileAtomic(path, FormatStlBinary(mesh, header));
}

uint32_t StlBinaryTriangleCount(const std::string& bytes) {
  MANITOUR_DEMAND(bytes.size() >= 84);
  uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  MANITOUR_DEMAND(bytes.size() >= 84 + 50ull * count);
  return count;
}

std::vector<StlTriangle> StlBinaryTriangles(const std::string& bytes) {
  std::vector<StlTriangle> out(StlBinaryTriangleCount(bytes));
  for (size_t t = 0; t < out.size(); ++t) {
    const char* corners = bytes.data() + 84 + 50 * t + 12;
    for (int k = 0; k < 3; ++k) {
      float p[3];
      std::memcpy(p, corners + 12 * k, 12);
      out[t][k] = Eigen::Vector3f(p[0], p[1], p[2]);
    }
  }
  return out;
}

TriangleMesh ReadStlBinary(const std::filesystem::path& path) {
  const std::string bytes = ReadFile(path);
  if (bytes.size() < 84) {
    throw InputError(path.string() + ": not a binary STL: " + std::to_string(bytes.size()) +
                     " bytes, expected at least 84");
  }
  uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);
  const size_t expected = 84 + 50 * static_cast<size_t>(count);
  if (bytes.size() != expected) {
    throw InputError(path.string() + ": not a binary STL: " + std::to_string(bytes.size()) +
                     " bytes, expected 84 + 50 * " + std::to_string(count) + " = " +
                     std::to_string(expected));
  }
  TriangleMesh mesh;
  std::map<std::array<float, 3>, int> index;
  for (const StlTriangle& triangle : StlBinaryTriangles(bytes)) {
    int ids[3];
    for (int k = 0; k < 3; ++k) {
      const std::array<float, 3> key = {triangle[k].x(), triangle[k].y(), triangle[k].z()};
      auto [it, inserted] = index.emplace(key, static_cast<int>(mesh.vertices.size()));
      if (inserted) mesh.vertices.emplace_back(key[0], key[1], key[2]);
      ids[k] = it->second;
    }
    mesh.Add(ids[0], ids[1], ids[2]);
  }
  return mesh;
}

void WriteStlAscii(const std::filesystem::path& path, const TriangleMesh& mesh) {
  WriteFileAtomic(path, FormatStlAscii(mesh));
}

}  // namespace manitour::surface
