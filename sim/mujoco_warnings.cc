#include "sim/mujoco_warnings.h"

#include <cstdio>
#include <mutex>
#include <utility>
#include <vector>

namespace manitour::sim {

namespace {

struct Listeners {
  std::mutex mutex;
  int next_id = 0;
  std::vector<std::pair<int, std::function<void(const std::string&)>>> all;
};

Listeners& TheListeners() {
  static Listeners* listeners = new Listeners;  // never destroyed: MuJoCo may warn at exit
  return *listeners;
}

extern "C" void OnMujocoWarning(const char* message) {
  std::fprintf(stderr, "manitour: MuJoCo warning: %s\n", message);
  Listeners& l = TheListeners();
  std::vector<std::function<void(const std::string&)>> calls;
  {
    std::lock_guard<std::mutex> lock(l.mutex);
    for (const auto& [id, f] : l.all) calls.push_back(f);
  }
  for (const auto& f : calls) f(message);
}

}  // namespace

void InstallMujocoWarningHook() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = OnMujocoWarning; });
}

int AddMujocoWarningListener(std::function<void(const std::string&)> listener) {
  InstallMujocoWarningHook();
  Listeners& l = TheListeners();
  std::lock_guard<std::mutex> lock(l.mutex);
  l.all.emplace_back(l.next_id, std::move(listener));
  return l.next_id++;
}

void RemoveMujocoWarningListener(int id) {
  Listeners& l = TheListeners();
  std::lock_guard<std::mutex> lock(l.mutex);
  for (auto it = l.all.begin(); it != l.all.end(); ++it) {
    if (it->first == id) {
      l.all.erase(it);
      return;
    }
  }
}

std::map<std::string, int> WarningCounts(const mjData& d) {
  static const char* const kNames[mjNWARNING] = {"inertia",    "contact_full", "constraint_full",
                                                 "vgeom_full", "bad_qpos",     "bad_qvel",
                                                 "bad_qacc",   "bad_ctrl"};
  std::map<std::string, int> counts;
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d.warning[i].number > 0) counts[kNames[i]] = d.warning[i].number;
  }
  return counts;
}

}  // namespace manitour::sim
