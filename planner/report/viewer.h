#pragma once
/// @file
/// The report's interactive 3D view (issue 14): WebGL through three.js, inlined into the page so
/// that it works offline from the one file. It draws the part, the obstacles, every task as a small
/// arrow along its approach axis coloured by its base stop (unreached tasks red), the base stops
/// numbered in visiting order, the base's path and the tool's path, and the robot animated from
/// the link poses sampled in the simulation, with play / pause, speed, a scrubber and the current
/// leg and task named. A click on a task shows its leg. Without WebGL (or without three.js) the
/// view is a message and the rest of the page is unchanged.
///
/// The page exposes `window.manitourViewer` for tests: `ready`, `webgl`, `taskMarkers` (count),
/// `duration`, `setTime(t)`, `taskScreenPosition(i)`, `frameTimes` (requestAnimationFrame
/// stamps, ms), and for benchmarks `firstFrameMs` (performance.now() at the first frame drawn:
/// ms since navigation started; it draws the surfaces, the lines and labels follow a frame later),
/// `completeFrameMs` (the first frame with everything), `frames` (drawn so far), `drawCalls` and
/// `triangles` (last frame).
///
/// three.js comes from Debian's `libjs-three` (r111, /usr/share/javascript/three/three.min.js):
/// a system package like every other dependency, no lockfile or network at build time.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "planner/report/report_inputs.h"

namespace manitour::report {

/// Robot bodies that never move relative to another body over the sampled poses (a fixed joint,
/// a gripper that stays shut): the 3D view draws them on that body instead of storing their poses.
struct RigidAttachments {
  std::vector<int> moving;  ///< bodies whose poses are stored, increasing
  struct Fixed {
    int body = -1, to = -1;  ///< `body` is fixed on `to`, a moving body
    Eigen::Isometry3d X_ToBody = Eigen::Isometry3d::Identity();
  };
  std::vector<Fixed> fixed;
};

/// Finds the bodies of `samples` fixed on an earlier moving body: within `tolerance_m` and
/// `tolerance_rad` of their relative pose at the first sample at every sample. Without samples
/// every body is moving.
RigidAttachments FindRigidAttachments(const PoseSamples& samples, double tolerance_m = 5e-4,
                                      double tolerance_rad = 2e-3);

/// The three.js text to inline: the file named by $MANITOUR_THREE_JS, else Debian's
/// /usr/share/javascript/three/three.min.js; "" when neither can be read.
std::string ThreeJsText();

/// The data the viewer draws, as JSON text (tasks, stops, paths, geometry, legs, sampled poses).
std::string ViewerDataJson(const ReportInputs& inputs, const std::vector<LegFacts>& legs);

/// The view's section: a canvas holder, the controls, the data and the scripts.
std::string ViewerHtml(const ReportInputs& inputs, const std::vector<LegFacts>& legs);

/// The view's CSS rules.
const char* ViewerCss();

}  // namespace manitour::report
