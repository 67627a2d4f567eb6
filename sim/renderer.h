#pragma once
/// @file
/// Off-screen rendering with OSMesa (software GL, no display): an OSMesa context is created before
/// mjr_makeContext, MuJoCo renders into its off-screen buffer and mjr_readPixels returns RGB rows
/// bottom-up. libEGL must never be loaded in the same process (MuJoCo would pick it and fail with
/// `gladLoadGL error`). A renderer belongs to the thread that created it.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/mj_model.h"
#include "sim/scene.h"

namespace manitour::sim {

struct RenderOptions {
  int width = 640;    ///< pixels, in [16, 4096]
  int height = 480;   ///< pixels, in [16, 4096]
  /// Fast mode: no MSAA, no shadows, no reflections (about 4× faster on llvmpipe).
  bool fast = false;
};

/// A free camera looking at `lookat` (world, m) from `distance_m`, at an azimuth (about +z, from
/// +x) and an elevation (negative = from above), in degrees as MuJoCo's mjvCamera.
struct CameraView {
  Eigen::Vector3d lookat = Eigen::Vector3d(0, 0, 0.7);
  double distance_m = 3.0;
  double azimuth_deg = -130.0;
  double elevation_deg = -22.0;
};

/// A view that keeps the whole scene (robot and part, Scene::view_center/view_radius) in frame.
CameraView OverviewCamera(const Scene& scene, double fovy_deg = 45.0);

class OffscreenRenderer {
 public:
  /// @throws InputError for a size out of range; std::runtime_error when OSMesa fails.
  OffscreenRenderer(const mjModel& model, const RenderOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders the state in `data` (its positions must be current, e.g. after mj_kinematics or a
  /// step) and returns width × height × 3 RGB bytes, bottom row first.
  const std::vector<uint8_t>& Render(mjData* data, const CameraView& view);

  /// Renders and writes a PNG (top row first).
  void RenderPng(mjData* data, const CameraView& view, const std::string& path);

  int width() const { return options_.width; }
  int height() const { return options_.height; }

 private:
  struct Gl;
  RenderOptions options_;
  ModelPtr model_;  // own copy: off-screen size and multisampling are set on it
  std::unique_ptr<Gl> gl_;
  std::vector<uint8_t> rgb_;
};

}  // namespace manitour::sim
