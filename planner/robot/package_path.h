#pragma once
/// @file
/// `package://PKG/REL` URIs of robot descriptions (meshes of a vendor's URDF expanded from xacros),
/// resolved as ROS does, through a package path: the folders the user names (scene
/// `robot.package_path`, the robot metadata's `package_path`, `--package-path`), then the ROS 1
/// convention `ROS_PACKAGE_PATH` (colon-separated folders that contain packages), then the ROS 2
/// convention `AMENT_PREFIX_PATH` (colon-separated install prefixes; a package is
/// `PREFIX/share/PKG`), then a walk up from the URDF's folder (a package folder among its ancestors
/// or beside one).
///
/// A package is a folder named PKG, or a folder whose `package.xml` says `<name>PKG</name>`. Within
/// each folder of a package path manitour looks at the folder itself, at `FOLDER/PKG`, and at the
/// packages found below it (up to kPackageSearchDepth levels, not inside packages or hidden
/// folders, like rospack's crawl). The first place that holds REL wins.

#include <filesystem>
#include <string>
#include <vector>

namespace manitour::robot {

/// Folder levels below a package-path entry searched for package.xml files.
inline constexpr int kPackageSearchDepth = 3;

struct PackageSearchOptions {
  /// Folders searched first, in order (like ROS_PACKAGE_PATH entries). Relative paths are relative
  /// to the current folder (callers resolve them against their file first).
  std::vector<std::filesystem::path> package_path;
  /// Also search ROS_PACKAGE_PATH and AMENT_PREFIX_PATH from the environment. Default true.
  bool use_environment = true;
  /// The URDF's folder: searched last, walking up to the file-system root. Empty: not searched.
  std::filesystem::path urdf_dir;
};

/// True if `uri` starts with `package://`.
bool IsPackageUri(const std::string& uri);

/// The file `uri` (`package://PKG/REL`) names. @throws InputError "SOURCE: URI not found: package
/// 'PKG' … looked for P1 (where), P2 (where) …" listing every path tried, each with the package
/// name in it, when no place holds the file, and for a URI without a package name.
std::filesystem::path ResolvePackageUri(const std::string& uri, const PackageSearchOptions& options,
                                        const std::string& source);

/// Splits a colon-separated path list (empty entries dropped).
std::vector<std::filesystem::path> SplitPathList(const std::string& list);

}  // namespace manitour::robot
