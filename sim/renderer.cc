#include "sim/renderer.h"

#include <GL/osmesa.h>

#include <cmath>
#include <stdexcept>

#include "planner/common/error.h"
#include "sim/png.h"

namespace manitour::sim {

struct OffscreenRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's default framebuffer (unused by MuJoCo's FBO)
  mjrContext con;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
};

CameraView OverviewCamera(const Scene& scene, double fovy_deg) {
  CameraView view;
  view.lookat = scene.view_center();
  view.lookat.z() = std::max(view.lookat.z(), 0.5);
  view.distance_m = scene.view_radius() / std::tan(0.5 * fovy_deg * M_PI / 180.0) * 1.1;
  return view;
}

OffscreenRenderer::OffscreenRenderer(const mjModel& model, const RenderOptions& options)
    : options_(options), model_(CopyModel(model)), gl_(new Gl) {
  for (const auto& [value, name] : {std::pair{options.width, "width"}, {options.height, "height"}}) {
    if (value < 16 || value > 4096) {
      throw InputError(std::string("render ") + name + " must be in [16, 4096] pixels, found " +
                       std::to_string(value));
    }
  }
  // The off-screen buffer is exactly the frame: a larger one costs fill and MSAA resolve time.
  model_->vis.global.offwidth = options.width;
  model_->vis.global.offheight = options.height;
  model_->vis.quality.offsamples = options.fast ? 0 : 4;

  gl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->context) throw std::runtime_error("OSMesa: cannot create a GL context");
  gl_->buffer.resize(static_cast<size_t>(options.width) * options.height * 4);
  if (!OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, options.width,
                         options.height)) {
    OSMesaDestroyContext(gl_->context);
    throw std::runtime_error("OSMesa: cannot make the GL context current");
  }
  mjv_defaultOption(&gl_->option);
  mjv_defaultCamera(&gl_->camera);
  mjv_defaultScene(&gl_->scene);
  mjr_defaultContext(&gl_->con);
  mjv_makeScene(model_.get(), &gl_->scene, 4000);
  mjr_makeContext(model_.get(), &gl_->con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->con);
  if (options.fast) {
    gl_->scene.flags[mjRND_SHADOW] = 0;
    gl_->scene.flags[mjRND_REFLECTION] = 0;
  }
  rgb_.resize(static_cast<size_t>(options.width) * options.height * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&gl_->con);
  mjv_freeScene(&gl_->scene);
  OSMesaDestroyContext(gl_->context);
}

const std::vector<uint8_t>& OffscreenRenderer::Render(mjData* data, const CameraView& view) {
  mjvCamera& cam = gl_->camera;
  cam.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) cam.lookat[k] = view.lookat[k];
  cam.distance = view.distance_m;
  cam.azimuth = view.azimuth_deg;
  cam.elevation = view.elevation_deg;
  mjv_updateScene(model_.get(), data, &gl_->option, nullptr, &cam, mjCAT_ALL, &gl_->scene);
  const mjrRect viewport = {0, 0, options_.width, options_.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->con);
  mjr_render(viewport, &gl_->scene, &gl_->con);
  mjr_readPixels(rgb_.data(), nullptr, viewport, &gl_->con);
  return rgb_;
}

void OffscreenRenderer::RenderPng(mjData* data, const CameraView& view, const std::string& path) {
  WritePng(path, options_.width, options_.height, Render(data, view), /*bottom_up=*/true);
}

}  // namespace manitour::sim
