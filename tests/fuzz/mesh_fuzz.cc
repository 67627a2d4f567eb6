// Part and obstacle meshes: the header check (planner/surface/mesh_header.h), binary STL
// (planner/surface/stl_io.h) and assimp's importers through surface::LoadMesh. The first byte
// picks the file extension (bit 3: .dae, COLLADA; else its value mod 4).
#include "planner/common/error.h"
#include "planner/surface/mesh.h"
#include "planner/surface/mesh_header.h"
#include "planner/surface/stl_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".stl", ".ply", ".obj", ".off"};
  const std::string bytes = manitour::fuzz::Text(data + 1, size - 1);
  const std::string ext = data[0] & 8 ? ".dae" : kExtensions[data[0] % 4];  // bit 3: COLLADA
  try {
    manitour::surface::CheckMeshHeader(bytes, bytes.size(), "fuzz" + ext);
    const auto path = manitour::fuzz::ScratchFile("mesh" + ext, bytes);
    if (data[0] & 4) {
      manitour::surface::ReadStlBinary(path);
    } else {
      manitour::surface::LoadMesh(path);
    }
  } catch (const manitour::InputError&) {
  }
  return 0;
}
