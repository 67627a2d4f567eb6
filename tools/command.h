#pragma once
/// @file
/// The `manitour` command is one binary with subcommands. Each subcommand lives in its own file in
/// tools/ and registers itself with MANITOUR_COMMAND; main() dispatches on the first one or two
/// words
/// ("gtsp solve", "bench ik", "plan"). A subcommand parses its flags with CLI11 and calls one
/// library function.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace manitour::tools {

/// Runs a subcommand. argv[0] is the full command name ("manitour gtsp solve"), argv[1..] its
/// arguments. Returns the exit status: 0 success, 1 failed run, 2 bad input or usage.
using CommandFn = int (*)(int argc, char** argv);

struct Command {
  std::string name;     ///< one or two words, e.g. "plan" or "gtsp solve"
  std::string summary;  ///< one line for `manitour --help`
  CommandFn run;
};

bool RegisterCommand(Command command);
const std::vector<Command>& Commands();

/// Thrown by ParseArgs to end the command with `code` (0 after --help, 2 after a usage error,
/// whose message has been printed).
struct ExitRequest {
  int code;
};

/// Parses argv with `app`; on --help prints help and throws ExitRequest{0}; on a usage error prints
/// `manitour: error: <what>` and a hint, and throws ExitRequest{2}.
void ParseArgs(CLI::App& app, int argc, char** argv);

}  // namespace manitour::tools

#define MANITOUR_CONCAT_INNER(a, b) a##b
#define MANITOUR_CONCAT(a, b) MANITOUR_CONCAT_INNER(a, b)
/// Registers `fn` as subcommand `name` with one-line `summary`.
#define MANITOUR_COMMAND(name, summary, fn)                                   \
  static const bool MANITOUR_CONCAT(manitour_command_registered_, __LINE__) = \
      ::manitour::tools::RegisterCommand({name, summary, fn})
