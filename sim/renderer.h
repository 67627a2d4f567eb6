#pragma once
/// @file
/// Off-screen rendering with OSMesa (software GL, no display): an OSMesa context is created before
/// mjr_makeContext, MuJoCo renders into its off-screen buffer and mjr_readPixels returns RGB rows
/// bottom-up. libEGL must never be loaded in the same process (MuJoCo would pick it and fail with
/// `gladLoadGL error`). A renderer belongs to the thread that created it.
///
/// On Debian 12 OSMesa is llvmpipe (GL_RENDERER "llvmpipe (LLVM 15.0.6, 256 bits)"): every pixel
/// costs CPU, and the rasteriser runs on LP_NUM_THREADS threads (default: one per core; 0 =
/// in the calling thread). The environment variable is read when the first context is made.
///
/// Geom groups drawn (urdf_to_mjcf and scene.cc put the geoms in them): 0 world (floor, part,
/// obstacles), 1 robot visuals, 2 robot collision geoms of links without a visual; 4 heavy robot
/// visual meshes at full detail in quality frames only, 5 their vertex-clustered copies in fast
/// frames only (UrdfConversionOptions::fast_visual_min_triangles). Hidden: 3 (collision duplicates
/// of visual geoms).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/mj_model.h"
#include "sim/scene.h"

namespace manitour::sim {

/// The OSMesa library loaded when the first renderer is made (not linked: a machine without it
/// plans and replays; what renders says what is missing). MANITOUR_OSMESA names another one.
inline constexpr const char* kOsmesaLibrary = "libOSMesa.so.8";

/// Loads OSMesa (once per process).
/// @throws InputError naming the library, the loader's reason and the Debian package when it
///   cannot be loaded.
void RequireOffscreenRendering();

struct RenderOptions {
  int width = 640;   ///< pixels, in [16, 4096]
  int height = 480;  ///< pixels, in [16, 4096]
  /// Fast mode (previews, benchmarks): no MSAA, shadows, reflections or haze; the skybox becomes a
  /// vertical gradient sampled from its own side face; coarser tessellation of planes, boxes and
  /// round primitives; nearest-mipmap texture filtering. About 8× cheaper than quality on llvmpipe
  /// at 640×480 (`manitour bench replay`: 5.2 against 43 ms). Quality (the default, used for
  /// videos): 4× MSAA, shadows, reflections, skybox.
  bool fast = false;
};

/// Where a renderer's frame time went: wall milliseconds summed over `frames` frames.
struct RenderTimings {
  int frames = 0;
  double scene_ms = 0.0;  ///< mjv_updateScene (abstract scene from mjData)
  double draw_ms = 0.0;   ///< mjr_render and glFinish (GL submission and rasterisation)
  double read_ms = 0.0;   ///< mjr_readPixels (MSAA resolve and copy of RGB)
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

  /// As above, into `rgb` (resized to width × height × 3): lets a caller keep several frames in
  /// flight without copying.
  void Render(mjData* data, const CameraView& view, std::vector<uint8_t>* rgb);

  /// Renders and writes a PNG (top row first).
  void RenderPng(mjData* data, const CameraView& view, const std::string& path);

  int width() const { return options_.width; }
  int height() const { return options_.height; }
  const RenderTimings& timings() const { return timings_; }
  /// GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& gl_renderer() const { return gl_renderer_; }

 private:
  struct Gl;
  void DrawSkyGradient(const mjvCamera& camera);

  RenderOptions options_;
  ModelPtr model_;  // own copy: off-screen size, multisampling and tessellation are set on it
  std::unique_ptr<Gl> gl_;
  std::vector<uint8_t> rgb_;
  RenderTimings timings_;
  std::string gl_renderer_;
};

}  // namespace manitour::sim
