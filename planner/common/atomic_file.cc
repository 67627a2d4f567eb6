#include "planner/common/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "planner/common/error.h"

namespace manitour {

namespace fs = std::filesystem;

void WriteFileAtomic(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  if (ec) throw InputError(path.string() + ": cannot create folder: " + ec.message());
  if (fs::is_directory(path, ec))
    throw InputError(path.string() + ": is a folder, expected a file name");
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path.string() + ": cannot open for writing");
    errno = 0;
    write(out);
    out.flush();
    if (!out) {
      const int err = errno;  // ENOSPC on a full disk, EFBIG past a file-size limit
      throw InputError(path.string() + ": write failed" +
                       (err != 0 ? ": " + std::string(std::strerror(err)) : ""));
    }
    out.close();
    if (out.fail()) throw InputError(path.string() + ": write failed: " + std::strerror(errno));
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

size_t PositiveFromEnvironment(const char* name) {
  const char* env = std::getenv(name);
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const unsigned long long n = std::strtoull(env, &end, 10);
  return *end == '\0' && n > 0 && n < (1ull << 40) ? static_cast<size_t>(n) : 0;
}

size_t MaxInputBytes() {
  const size_t mb = PositiveFromEnvironment("MANITOUR_MAX_INPUT_MB");
  return mb > 0 ? mb << 20 : kDefaultMaxInputBytes;
}

std::string ReadFile(const fs::path& path) {
  // Open without blocking (a FIFO without a writer would wait forever), then accept only a
  // regular file: not a folder, a device (/dev/zero never ends) or a pipe.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw InputError(path.string() + ": cannot open file: " + std::strerror(err));
  }
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0)
    throw InputError(path.string() + ": cannot open file: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path.string() + ": is a folder, expected a file");
  if (!S_ISREG(st.st_mode)) {
    throw InputError(path.string() +
                     ": is not a regular file (a device, pipe or socket); expected a file");
  }
  const size_t limit = MaxInputBytes();
  if (static_cast<unsigned long long>(st.st_size) > limit) {
    throw InputError(path.string() + ": is " + std::to_string(st.st_size >> 20) +
                     " MiB, larger than the " + std::to_string(limit >> 20) +
                     " MiB an input file may have (set MANITOUR_MAX_INPUT_MB to raise it)");
  }
  std::string out(static_cast<size_t>(st.st_size), '\0');
  size_t done = 0;
  while (done < out.size()) {
    const ssize_t got = ::read(fd, out.data() + done, out.size() - done);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw InputError(path.string() + ": cannot read file: " + std::strerror(errno));
    if (got == 0) break;  // shrank while reading
    done += static_cast<size_t>(got);
  }
  out.resize(done);
  return out;
}

}  // namespace manitour
