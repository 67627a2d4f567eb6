#pragma once
/// @file
/// MuJoCo's warnings, caught: MuJoCo reports an instability (bad qpos/qvel/qacc, a singular
/// inertia, a full contact or constraint buffer) through the process-wide `mju_user_warning` hook,
/// once per kind and mjData, and counts every occurrence in `mjData::warning`. manitour installs
/// its own hook (it prints one line on stderr instead of MuJoCo's stdout, keeping `--json` output
/// clean) that also calls the listeners registered here, and a replay counts the warnings of its
/// mjData.

#include <mujoco/mujoco.h>

#include <functional>
#include <map>
#include <string>

namespace manitour::sim {

/// Installs manitour's warning hook (idempotent, thread-safe). Scene::Build calls it.
void InstallMujocoWarningHook();

/// Calls `listener(message)` on every MuJoCo warning from now on (from the thread that caused it);
/// returns an id for RemoveMujocoWarningListener.
int AddMujocoWarningListener(std::function<void(const std::string&)> listener);
void RemoveMujocoWarningListener(int id);

/// The warnings counted in `d`, by kind ("inertia", "contact_full", "constraint_full",
/// "vgeom_full", "bad_qpos", "bad_qvel", "bad_qacc", "bad_ctrl"); kinds that never occurred are
/// left out.
std::map<std::string, int> WarningCounts(const mjData& d);

}  // namespace manitour::sim
