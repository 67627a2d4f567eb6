#pragma once
/// @file
/// manitour's planning API without the simulator (no MuJoCo, no GL): scene files, the planner's
/// options per stage, the termination condition and progress callback, typed plans and their
/// plan.json, the GTSP solver and its GTSP-LIB files. A plan needs a collision checker
/// (planner/common/collision_checker.h): manitour/manitour.h gives the MuJoCo one.
///
///   manitour::plan::Problem problem = manitour::plan::LoadProblem("scenes/pylon/scene.yaml");
///   manitour::plan::PlannerOptions options = problem.options;   // what the scene sets
///   options.configs.seed = 2;
///   manitour::plan::Plan plan = manitour::plan::PlanProblem(problem, my_checker, options);
///
/// Stages, each with its options struct: configurations (plan/configurations.h: ISODATA,
/// fictitious tasks, base candidates, reachability), the GTSP model (plan/gtsp_model.h,
/// plan/arc_costs.h), the tour (plan/tour_solver.h), motion feedback (plan/motion_feedback.h) and
/// motions (motion/tour_motion.h). Bad input throws manitour::InputError naming the file and field.

#include "planner/common/error.h"
#include "planner/common/stop_condition.h"
#include "planner/gtsp/exact.h"
#include "planner/gtsp/gtsplib.h"
#include "planner/gtsp/instance.h"
#include "planner/gtsp/solver.h"
#include "planner/ik/solver.h"
#include "planner/plan/cspace_metric.h"
#include "planner/plan/plan.h"
#include "planner/plan/plan_io.h"
#include "planner/plan/planner.h"
#include "planner/plan/problem.h"
#include "planner/plan/scene_options.h"
#include "planner/scene/scene.h"
#include "planner/tasks/tspace_metric.h"
