#pragma once
/// @file
/// MuJoCo at arm's length: owning pointers for mjModel / mjData, and compilation of an MJCF model
/// held in memory (XML text plus mesh assets) through MuJoCo 2.2.2's virtual file system.

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <string>

namespace manitour::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// An MJCF model in memory: the XML text and the files it names (mesh file name without folder →
/// file contents, e.g. binary STL bytes).
struct MjcfFiles {
  std::string xml;
  std::map<std::string, std::string> assets;
};

/// Compiles `files` with mj_loadXML from a heap-allocated VFS. `what` names the model in errors.
/// @throws InputError "<what>: MuJoCo could not compile the model: <MuJoCo's message>".
ModelPtr CompileMjcf(const MjcfFiles& files, const std::string& what);

/// A deep copy of `m` (mj_copyModel).
ModelPtr CopyModel(const mjModel& m);

/// Allocates an mjData for `m`.
DataPtr MakeData(const mjModel& m);

/// Name of object `id` of type `type` ("" when unnamed).
std::string NameOf(const mjModel& m, mjtObj type, int id);

/// Id of the named object, -1 when missing.
int IdOf(const mjModel& m, mjtObj type, const std::string& name);

/// Writes `files` into `dir` (scene.xml-style: `xml_name` for the XML, assets beside it), each file
/// atomically. The result opens in MuJoCo's own viewer (`simulate dir/xml_name`).
void WriteMjcfFiles(const MjcfFiles& files, const std::string& dir, const std::string& xml_name);

}  // namespace manitour::sim
