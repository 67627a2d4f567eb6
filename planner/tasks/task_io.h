#pragma once
/// @file
/// Task files. Coordinates are in the part's frame (like a CAD hole list); quaternions are
/// (w, x, y, z) and are normalised on reading.
///
/// CSV: a header line `name,x,y,z,qw,qx,qy,qz` (columns in any order, names exact, extra columns
/// are an error), then one task per line. Blank lines and lines starting with `#` are skipped.
///
/// YAML: a list of maps `{name: h1, xyz: [x, y, z], quat: [w, x, y, z]}` (unknown keys are
/// errors), or a map with one key `tasks:` holding that list.
///
/// Errors (InputError, "FILE:LINE: …"): empty file, missing or unknown columns, wrong column count,
/// values that are not finite numbers, zero quaternions, duplicate or empty names.

#include <filesystem>
#include <string>
#include <vector>

#include "planner/tasks/task.h"

namespace manitour::tasks {

/// The most tasks a task file may hold unless the caller (a scene's `tasks.max_count`) allows
/// more: ten times the largest plan measured (1,000 tasks: ~150 s, ~0.4 GB on 2 cores); a
/// million-line file would otherwise take gigabytes before the planner says anything.
inline constexpr size_t kDefaultMaxTasks = 10000;

/// Parses CSV text; `source` names it in error messages (usually the file path). More than
/// `max_tasks` tasks is an InputError at the first line over, before the rest is read.
std::vector<Task> ParseTasksCsv(const std::string& text, const std::string& source,
                                size_t max_tasks = kDefaultMaxTasks);
/// Parses YAML text; `source` names it in error messages. More than `max_tasks` is an InputError.
std::vector<Task> ParseTasksYaml(const std::string& text, const std::string& source,
                                 size_t max_tasks = kDefaultMaxTasks);

/// Reads a task file, choosing the format from the extension (.csv; .yaml or .yml).
/// @throws InputError for an unreadable file, an unknown extension, bad contents or more than
/// `max_tasks` tasks.
std::vector<Task> ReadTasks(const std::filesystem::path& path, size_t max_tasks = kDefaultMaxTasks);

/// CSV text with the header line and 17 significant digits (round-trips exactly).
/// @throws InputError for an empty name or one with a comma or a line break.
std::string FormatTasksCsv(const std::vector<Task>& tasks);
/// Writes FormatTasksCsv atomically. @throws InputError when the file cannot be written.
void WriteTasksCsv(const std::filesystem::path& path, const std::vector<Task>& tasks);

}  // namespace manitour::tasks
