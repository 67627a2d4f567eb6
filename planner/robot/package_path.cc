#include "planner/robot/package_path.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "planner/common/error.h"

namespace manitour::robot {
namespace {

namespace fs = std::filesystem;

// The <name> of FOLDER/package.xml, or "" when there is none.
std::string PackageXmlName(const fs::path& folder) {
  std::error_code ec;
  const fs::path xml = folder / "package.xml";
  if (!fs::is_regular_file(xml, ec)) return "";
  std::ifstream in(xml);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const size_t open = s.find("<name>");
  if (open == std::string::npos) return "";
  const size_t close = s.find("</name>", open);
  if (close == std::string::npos) return "";
  std::string name = s.substr(open + 6, close - open - 6);
  const auto first = name.find_first_not_of(" \t\r\n");
  const auto last = name.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? "" : name.substr(first, last - first + 1);
}

bool IsPackage(const fs::path& folder, const std::string& package) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return false;
  if (folder.filename() == package) return true;
  return PackageXmlName(folder) == package;
}

// Packages named `package` below `folder` (not inside packages, not in hidden folders).
void Crawl(const fs::path& folder, const std::string& package, int depth,
           std::vector<fs::path>* out) {
  if (depth <= 0) return;
  std::error_code ec;
  std::vector<fs::path> children;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code ec2;
    if (!it->is_directory(ec2)) continue;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    children.push_back(it->path());
  }
  std::sort(children.begin(), children.end());  // deterministic order
  for (const fs::path& child : children) {
    if (IsPackage(child, package)) {
      out->push_back(child);
    } else if (!fs::exists(child / "package.xml")) {
      Crawl(child, package, depth - 1, out);
    }
  }
}

struct Searcher {
  std::string package;
  fs::path rel;
  std::vector<std::string> looked;
  fs::path found;

  // Tries PACKAGE_DIR/REL; true when it exists.
  bool Try(const fs::path& package_dir, const std::string& where) {
    const fs::path candidate = (package_dir / rel).lexically_normal();
    for (const std::string& l : looked) {
      if (l.rfind(candidate.string() + " (", 0) == 0) return false;  // already tried
    }
    looked.push_back(candidate.string() + " (" + where + ")");
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) {
      found = candidate;
      return true;
    }
    return false;
  }

  // One folder of a package path: the folder itself, FOLDER/PKG, then packages below it.
  bool Entry(const fs::path& folder, const std::string& where) {
    if (IsPackage(folder, package) &&
        Try(folder, folder.filename() == package ? where : where + ", package.xml of " + package)) {
      return true;
    }
    if (Try(folder / package, where)) return true;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return false;
    std::vector<fs::path> packages;
    Crawl(folder, package, kPackageSearchDepth, &packages);
    for (const fs::path& p : packages) {
      const std::string named =
          p.filename() == package ? where : where + ", package.xml of " + package;
      if (Try(p, named)) return true;
    }
    return false;
  }
};

}  // namespace

bool IsPackageUri(const std::string& uri) { return uri.rfind("package://", 0) == 0; }

std::vector<fs::path> SplitPathList(const std::string& list) {
  std::vector<fs::path> out;
  std::stringstream in(list);
  std::string item;
  while (std::getline(in, item, ':')) {
    if (!item.empty()) out.emplace_back(item);
  }
  return out;
}

fs::path ResolvePackageUri(const std::string& uri, const PackageSearchOptions& options,
                           const std::string& source) {
  if (!IsPackageUri(uri)) throw InputError(source + ": '" + uri + "' is not a package:// URI");
  const std::string rest = uri.substr(10);
  const size_t slash = rest.find('/');
  Searcher s;
  s.package = rest.substr(0, slash);
  s.rel = slash == std::string::npos ? fs::path() : fs::path(rest.substr(slash + 1));
  if (s.package.empty() || s.rel.empty()) {
    throw InputError(source + ": '" + uri + "': expected package://PACKAGE/PATH");
  }
  for (const fs::path& folder : options.package_path) {
    if (s.Entry(fs::absolute(folder), "package path")) return s.found;
  }
  if (options.use_environment) {
    if (const char* ros = std::getenv("ROS_PACKAGE_PATH")) {
      for (const fs::path& folder : SplitPathList(ros)) {
        if (s.Entry(fs::absolute(folder), "ROS_PACKAGE_PATH")) return s.found;
      }
    }
    if (const char* ament = std::getenv("AMENT_PREFIX_PATH")) {
      for (const fs::path& prefix : SplitPathList(ament)) {
        if (s.Try(fs::absolute(prefix) / "share" / s.package, "AMENT_PREFIX_PATH")) return s.found;
      }
    }
  }
  if (!options.urdf_dir.empty()) {
    for (fs::path dir = fs::absolute(options.urdf_dir).lexically_normal(); !dir.empty();
         dir = dir.parent_path()) {
      if (dir.filename() == s.package || PackageXmlName(dir) == s.package) {
        if (s.Try(dir, "above the URDF")) return s.found;
      }
      if (s.Try(dir / s.package, "above the URDF")) return s.found;
      if (dir == dir.parent_path()) break;
    }
  }
  std::string message = source + ": " + uri + " not found: package '" + s.package + "'";
  if (!options.use_environment) message += " (environment not searched)";
  message += "; looked for ";
  for (size_t i = 0; i < s.looked.size(); ++i) message += (i ? ", " : "") + s.looked[i];
  if (s.looked.empty()) message += "nothing (no package path, no URDF folder)";
  message +=
      "; add the folder that holds '" + s.package + "' to robot.package_path or ROS_PACKAGE_PATH";
  throw InputError(message);
}

}  // namespace manitour::robot
