#include "sim/mj_model.h"

#include <cstring>
#include <filesystem>

#include "planner/common/atomic_file.h"
#include "planner/common/demand.h"
#include "planner/common/error.h"

namespace manitour::sim {

namespace {

constexpr const char* kRootName = "model.xml";

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};

void AddToVfs(mjVFS* vfs, const std::string& name, const std::string& bytes,
              const std::string& what) {
  const int status = mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(bytes.size()));
  if (status == 1) throw InputError(what + ": too many files for MuJoCo's VFS");
  if (status == 2) throw InputError(what + ": two assets are named '" + name + "'");
  const int index = mj_findFileVFS(vfs, name.c_str());
  MANITOUR_DEMAND(index >= 0);
  if (!bytes.empty()) std::memcpy(vfs->filedata[index], bytes.data(), bytes.size());
}

}  // namespace

ModelPtr CompileMjcf(const MjcfFiles& files, const std::string& what) {
  // mjVFS is about 2 MB: never on the stack.
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  AddToVfs(vfs.get(), kRootName, files.xml, what);
  for (const auto& [name, bytes] : files.assets) AddToVfs(vfs.get(), name, bytes, what);
  char error[1024] = "";
  mjModel* m = mj_loadXML(kRootName, vfs.get(), error, sizeof(error));
  if (!m) {
    std::string message = error;
    for (char& c : message) {
      if (c == '\n') c = ' ';
    }
    throw InputError(what + ": MuJoCo could not compile the model: " + message);
  }
  return ModelPtr(m);
}

ModelPtr CopyModel(const mjModel& m) {
  mjModel* copy = mj_copyModel(nullptr, &m);
  MANITOUR_DEMAND(copy != nullptr);
  return ModelPtr(copy);
}

DataPtr MakeData(const mjModel& m) {
  mjData* d = mj_makeData(&m);
  MANITOUR_DEMAND(d != nullptr);
  return DataPtr(d);
}

std::string NameOf(const mjModel& m, mjtObj type, int id) {
  const char* name = mj_id2name(&m, type, id);
  return name ? std::string(name) : std::string();
}

int IdOf(const mjModel& m, mjtObj type, const std::string& name) {
  return mj_name2id(&m, type, name.c_str());
}

void WriteMjcfFiles(const MjcfFiles& files, const std::string& dir, const std::string& xml_name) {
  const std::filesystem::path folder(dir);
  for (const auto& [name, bytes] : files.assets) WriteFileAtomic(folder / name, bytes);
  WriteFileAtomic(folder / xml_name, files.xml);
}

}  // namespace manitour::sim
