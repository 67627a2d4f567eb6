// The manitour command: dispatches to the subcommand named by the first one or two words.
#include <algorithm>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "planner/common/error.h"
#include "planner/common/stop_condition.h"
#include "tools/command.h"

namespace {

void PrintHelp(std::ostream& out) {
  out << "manitour " << MANITOUR_VERSION
      << ": task sequencing for mobile manipulators, with MuJoCo replay\n\n"
         "Usage: manitour <command> [options]   (manitour <command> --help for its options)\n\n"
         "Commands:\n";
  std::vector<manitour::tools::Command> commands = manitour::tools::Commands();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : commands) {
    out << "  " << c.name << std::string(c.name.size() < 24 ? 24 - c.name.size() : 1, ' ')
        << c.summary << "\n";
  }
}

// A command stopped by SIGINT/SIGTERM: one line, exit 128 + the signal. `what` is the
// Interrupted exception's "interrupted during …", or the failure the signal caused.
int ReportInterrupt(const std::string& what, bool interrupted) {
  std::cerr << "manitour: " << manitour::InterruptName() << ": "
            << (interrupted ? what : "interrupted (" + what + ")")
            << "; nothing half-written (finished outputs are complete, the rest not written)\n";
  return manitour::InterruptExitCode();
}

}  // namespace

int main(int argc, char** argv) {
  using manitour::tools::Commands;
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    PrintHelp(std::cout);
    return argc < 2 ? 2 : 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::cout << "manitour " << MANITOUR_VERSION << "\n";
    return 0;
  }
  // Longest match first: "gtsp solve" before "gtsp".
  const manitour::tools::Command* found = nullptr;
  int words = 0;
  for (const auto& c : Commands()) {
    if (argc >= 3 && c.name == std::string(argv[1]) + " " + argv[2]) {
      found = &c;
      words = 2;
      break;
    }
  }
  if (!found) {
    for (const auto& c : Commands()) {
      if (c.name == argv[1]) {
        found = &c;
        words = 1;
        break;
      }
    }
  }
  if (!found) {
    std::string prefix = std::string(argv[1]) + " ";
    bool group = std::any_of(Commands().begin(), Commands().end(),
                             [&](const auto& c) { return c.name.rfind(prefix, 0) == 0; });
    std::cerr << "manitour: error: unknown command '" << argv[1]
              << (group && argc >= 3 ? std::string(" ") + argv[2] : std::string()) << "'\n\n";
    PrintHelp(std::cerr);
    return 2;
  }
  std::string full = "manitour " + found->name;
  std::vector<char*> sub_argv;
  sub_argv.push_back(full.data());
  for (int i = 1 + words; i < argc; ++i) sub_argv.push_back(argv[i]);
  try {
    const int status = found->run(static_cast<int>(sub_argv.size()), sub_argv.data());
    if (manitour::InterruptFlag() && status < 128) {
      // The signal came after the last check: everything was written.
      std::cerr << "manitour: " << manitour::InterruptName()
                << ": interrupted as it finished; every output is complete\n";
      return manitour::InterruptExitCode();
    }
    return status;
  } catch (const manitour::tools::ExitRequest& e) {
    return e.code;
  } catch (const manitour::Interrupted& e) {
    return ReportInterrupt(e.what(), true);
  } catch (const manitour::InputError& e) {
    if (manitour::InterruptFlag()) return ReportInterrupt(e.what(), false);
    std::cerr << "manitour: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    if (manitour::InterruptFlag()) return ReportInterrupt(e.what(), false);
    // A path the user gave that the system refuses (a symlink loop, no permission): name it
    // plainly.
    std::cerr << "manitour: error: " << e.path1().string() << ": " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // After a signal, a failure is its consequence (Ctrl-C also stops ffmpeg, whose pipe breaks).
    if (manitour::InterruptFlag()) return ReportInterrupt(e.what(), false);
    std::cerr << "manitour: error: " << e.what() << "\n";
    return 1;
  }
}
