#include "planner/common/atomic_file.h"

#include <fstream>
#include <sstream>
#include <system_error>
#include <unistd.h>

#include "planner/common/error.h"

namespace manitour {

namespace fs = std::filesystem;

void WriteFileAtomic(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError(path.string() + ": cannot create folder: " + ec.message());
  if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, expected a file name");
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string() + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw InputError(path.string() + ": write failed");
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw InputError(path.string() + ": cannot rename temporary file: " + why);
  }
}

void WriteFileAtomic(const fs::path& path, const std::string& contents) {
  WriteFileAtomic(path, [&](std::ostream& out) { out.write(contents.data(), contents.size()); });
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace manitour
