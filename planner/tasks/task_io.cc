#include "planner/tasks/task_io.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <unordered_map>

#include "planner/common/atomic_file.h"
#include "planner/common/error.h"
#include "planner/common/yaml_fields.h"

namespace manitour::tasks {
namespace {

constexpr std::array<const char*, 8> kColumns = {"name", "x", "y", "z", "qw", "qx", "qy", "qz"};

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(Trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back("");
  return out;
}

double ParseNumber(const std::string& cell, const std::string& field, const std::string& source,
                   int line) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || end != cell.c_str() + cell.size() || errno == ERANGE || !std::isfinite(v)) {
    throw InputError(AtLine(
        source, line, "column '" + field + "': expected a finite number, found '" + cell + "'"));
  }
  return v;
}

// Normalises the quaternion and checks the name; shared by both formats.
void Finish(Task& t, std::unordered_map<std::string, int>& seen, const std::string& source,
            int line) {
  if (t.name.empty())
    throw InputError(AtLine(source, line, "task name: expected a name, found ''"));
  const auto [it, inserted] = seen.emplace(t.name, line);
  if (!inserted) {
    throw InputError(AtLine(
        source, line,
        "duplicate task name '" + t.name + "' (first on line " + std::to_string(it->second) + ")"));
  }
  const double n = t.q.coeffs().norm();
  if (!(n > 1e-12)) {
    throw InputError(AtLine(
        source, line, "task '" + t.name + "': expected a nonzero quaternion, found (0, 0, 0, 0)"));
  }
  t.q.coeffs() /= n;
}

InputError TooManyTasks(const std::string& source, int line, size_t max_tasks) {
  return InputError(AtLine(
      source, line,
      "more than " + std::to_string(max_tasks) +
          (max_tasks == kDefaultMaxTasks ? " tasks, the most a plan takes by default (a scene's "
                                           "tasks.max_count raises it)"
                                         : " tasks, the scene's tasks.max_count")));
}

}  // namespace

std::vector<Task> ParseTasksCsv(const std::string& text, const std::string& source,
                                size_t max_tasks) {
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  std::vector<int> column_of(kColumns.size(), -1);
  size_t header_size = 0;
  bool have_header = false;
  std::vector<Task> tasks;
  std::unordered_map<std::string, int> seen;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = Trim(raw);
    if (s.empty() || s[0] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(s);
    if (!have_header) {
      header_size = cells.size();
      for (size_t c = 0; c < cells.size(); ++c) {
        bool known = false;
        for (size_t k = 0; k < kColumns.size(); ++k) {
          if (cells[c] != kColumns[k]) continue;
          if (column_of[k] >= 0) {
            throw InputError(
                AtLine(source, line, "header: column '" + cells[c] + "' appears twice"));
          }
          column_of[k] = static_cast<int>(c);
          known = true;
        }
        if (!known) {
          throw InputError(AtLine(source, line,
                                  "header: expected the columns name,x,y,z,qw,qx,qy,qz, "
                                  "found unknown column '" +
                                      cells[c] + "'"));
        }
      }
      for (size_t k = 0; k < kColumns.size(); ++k) {
        if (column_of[k] < 0) {
          throw InputError(AtLine(source, line,
                                  std::string("header: missing column '") + kColumns[k] +
                                      "' (expected name,x,y,z,qw,qx,qy,qz)"));
        }
      }
      have_header = true;
      continue;
    }
    if (cells.size() != header_size) {
      throw InputError(AtLine(source, line,
                              "expected " + std::to_string(header_size) + " columns, found " +
                                  std::to_string(cells.size())));
    }
    if (tasks.size() == max_tasks) throw TooManyTasks(source, line, max_tasks);
    Task t;
    t.name = cells[column_of[0]];
    double v[7];
    for (size_t k = 1; k < kColumns.size(); ++k) {
      v[k - 1] = ParseNumber(cells[column_of[k]], kColumns[k], source, line);
    }
    t.p = Eigen::Vector3d(v[0], v[1], v[2]);
    t.q = Eigen::Quaterniond(v[3], v[4], v[5], v[6]);
    Finish(t, seen, source, line);
    tasks.push_back(std::move(t));
  }
  if (!have_header) {
    throw InputError(
        AtLine(source, 0, "empty task file: expected a header line name,x,y,z,qw,qx,qy,qz"));
  }
  if (tasks.empty()) throw InputError(AtLine(source, 0, "expected at least one task, found none"));
  return tasks;
}

std::vector<Task> ParseTasksYaml(const std::string& text, const std::string& source,
                                 size_t max_tasks) {
  const YAML::Node doc = yaml::Load(text, source);
  if (!doc || doc.IsNull())
    throw InputError(AtLine(source, 0, "empty task file: expected a list of tasks"));
  // A list of tasks, or a map {tasks: list}; either way the entries are named tasks[i].
  const std::string list_key = "tasks";
  const YAML::Node root =
      doc.IsMap() ? yaml::MapFields(doc, yaml::Where{source, ""}, {"tasks"}).Required("tasks")
                  : doc;
  if (!root.IsSequence()) {
    yaml::Fail(yaml::Where{source, list_key}, root,
               "expected a list of tasks {name, xyz, quat}, found " + yaml::Describe(root));
  }
  if (root.size() > max_tasks) throw TooManyTasks(source, yaml::LineOf(root[max_tasks]), max_tasks);
  std::vector<Task> tasks;
  std::unordered_map<std::string, int> seen;
  for (size_t i = 0; i < root.size(); ++i) {
    const YAML::Node item = root[i];
    const int line = yaml::LineOf(item);
    const yaml::Where where{source, list_key + "[" + std::to_string(i) + "]"};
    yaml::MapFields f(item, where, {"name", "xyz", "quat"});
    Task t;
    t.name = yaml::ReadString(f.Required("name"), f.Child("name"));
    const std::vector<double> xyz = yaml::ReadNumberList(f.Required("xyz"), f.Child("xyz"), 3);
    const std::vector<double> quat = yaml::ReadNumberList(f.Required("quat"), f.Child("quat"), 4);
    t.p = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
    t.q = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]);
    Finish(t, seen, source, line);
    tasks.push_back(std::move(t));
  }
  if (tasks.empty()) throw InputError(AtLine(source, 0, "expected at least one task, found none"));
  return tasks;
}

std::vector<Task> ReadTasks(const std::filesystem::path& path, size_t max_tasks) {
  const std::string ext = path.extension().string();
  if (ext == ".csv") return ParseTasksCsv(ReadFile(path), path.string(), max_tasks);
  if (ext == ".yaml" || ext == ".yml") {
    return ParseTasksYaml(ReadFile(path), path.string(), max_tasks);
  }
  throw InputError(path.string() + ": task file: expected extension .csv, .yaml or .yml, found '" +
                   ext + "'");
}

std::string FormatTasksCsv(const std::vector<Task>& tasks) {
  std::string out = "name,x,y,z,qw,qx,qy,qz\n";
  char buf[512];
  for (const Task& t : tasks) {
    if (t.name.empty() || t.name.find_first_of(",\r\n") != std::string::npos) {
      throw InputError("task name '" + t.name +
                       "': expected a nonempty name without commas or line breaks for CSV");
    }
    std::snprintf(buf, sizeof buf, ",%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", t.p.x(), t.p.y(),
                  t.p.z(), t.q.w(), t.q.x(), t.q.y(), t.q.z());
    out += t.name;
    out += buf;
  }
  return out;
}

void WriteTasksCsv(const std::filesystem::path& path, const std::vector<Task>& tasks) {
  WriteFileAtomic(path, FormatTasksCsv(tasks));
}

}  // namespace manitour::tasks
