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

/// Parses CSV text; `source` names it in error messages (usually the file path).
std::vector<Task> ParseTasksCsv(const std::string& text, const std::string& source);
/// Parses YAML text; `source` names it in error messages.
std::vector<Task> ParseTasksYaml(const std::string& text, const std::string& source);

/// Reads a task file, choosing the format from the extension (.csv; .yaml or .yml).
/// @throws InputError for an unreadable file, an unknown extension or bad contents.
std::vector<Task> ReadTasks(const std::filesystem::path& path);

/// CSV text with the header line and 17 significant digits (round-trips exactly).
/// @throws InputError for an empty name or one with a comma or a line break.
std::string FormatTasksCsv(const std::vector<Task>& tasks);
/// Writes FormatTasksCsv atomically. @throws InputError when the file cannot be written.
void WriteTasksCsv(const std::filesystem::path& path, const std::vector<Task>& tasks);

}  // namespace manitour::tasks
