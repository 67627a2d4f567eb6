#include "sim/renderer.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "planner/common/error.h"
#include "sim/png.h"

namespace manitour::sim {

namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point t0, Clock::time_point t1) {
  return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

// Floors are drawn as a grid of quads (OpenGL lights per vertex): MJCF's 0.05 m spacing on an 8 m
// floor is 25 600 quads per pass. With directional lights the grid hardly changes the image
// (measured: mean pixel difference < 0.05/255 at 50 quads a side), so the spacing is capped at
// that many quads per side, and at 10 in fast mode. Planes only render with this size; their
// collision is infinite and uses the physics model, not this copy.
void CapPlaneGrid(mjModel* m, int max_quads_per_side) {
  for (int i = 0; i < m->ngeom; ++i) {
    mjtNum* size = m->geom_size + 3 * i;
    if (m->geom_type[i] != mjGEOM_PLANE || size[0] <= 0 || size[1] <= 0) continue;
    size[2] = std::max(size[2], 2 * std::max(size[0], size[1]) / max_quads_per_side);
  }
}

// The OSMesa and GL entry points the renderer calls. They are looked up in libOSMesa when the
// first renderer is made, not linked: a machine without OSMesa still plans and replays, and only
// what renders says what is missing. MuJoCo finds its own GL functions through the library loaded
// here (RTLD_GLOBAL: it asks the process for OSMesaGetProcAddress).
#define MANITOUR_GL_FUNCTIONS(X) \
  X(OSMesaCreateContextExt);     \
  X(OSMesaMakeCurrent);          \
  X(OSMesaDestroyContext);       \
  X(glBegin);                    \
  X(glBindTexture);              \
  X(glColor3fv);                 \
  X(glDepthFunc);                \
  X(glDepthMask);                \
  X(glDepthRange);               \
  X(glDisable);                  \
  X(glEnable);                   \
  X(glEnd);                      \
  X(glFinish);                   \
  X(glGetString);                \
  X(glLoadIdentity);             \
  X(glMatrixMode);               \
  X(glPolygonMode);              \
  X(glPopAttrib);                \
  X(glPopMatrix);                \
  X(glPushAttrib);               \
  X(glPushMatrix);               \
  X(glShadeModel);               \
  X(glTexParameteri);            \
  X(glVertex3f);

struct GlApi {
// NOLINTNEXTLINE(bugprone-macro-parentheses): the argument is a function's name, not an expression
#define MANITOUR_GL_POINTER(name) decltype(&::name) name = nullptr
  MANITOUR_GL_FUNCTIONS(MANITOUR_GL_POINTER)
#undef MANITOUR_GL_POINTER
};

GlApi LoadGlApi() {
  const char* env = std::getenv("MANITOUR_OSMESA");
  const std::string library = env != nullptr && *env != '\0' ? env : kOsmesaLibrary;
  void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    throw InputError("off-screen rendering needs OSMesa, which cannot be loaded (" +
                     std::string(why != nullptr ? why : library) +
                     "): install the Debian package libosmesa6, or set MANITOUR_OSMESA to the "
                     "library's path");
  }
  GlApi api;
  const auto load = [&](const char* name) {
    void* function = ::dlsym(handle, name);
    if (function == nullptr) {
      throw InputError("off-screen rendering needs OSMesa: " + library + " has no " + name);
    }
    return function;
  };
#define MANITOUR_GL_LOAD(name) api.name = reinterpret_cast<decltype(api.name)>(load(#name))
  MANITOUR_GL_FUNCTIONS(MANITOUR_GL_LOAD)
#undef MANITOUR_GL_LOAD
  return api;  // the library stays loaded for the process
}

const GlApi& GlFunctions() {
  static const GlApi kApi = LoadGlApi();  // a failed load throws and is tried again next time
  return kApi;
}

}  // namespace

void RequireOffscreenRendering() { GlFunctions(); }

struct OffscreenRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's default framebuffer (unused by MuJoCo's FBO)
  mjrContext con;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  int skybox = -1;  // texture id of the skybox, -1 without one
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
  const GlApi& gl = GlFunctions();  // first: a machine without OSMesa is told before any work
  for (const auto& [value, name] :
       {std::pair{options.width, "width"}, {options.height, "height"}}) {
    if (value < 16 || value > 4096) {
      throw InputError(std::string("render ") + name + " must be in [16, 4096] pixels, found " +
                       std::to_string(value));
    }
  }
  // The off-screen buffer is exactly the frame: a larger one costs fill and MSAA resolve time.
  mjModel* m = model_.get();
  m->vis.global.offwidth = options.width;
  m->vis.global.offheight = options.height;
  m->vis.quality.offsamples = options.fast ? 0 : 4;
  CapPlaneGrid(m, options.fast ? 10 : 50);
  if (options.fast) {
    // Tessellation of the built-in shapes (display lists made by mjr_makeContext): vertex work
    // that llvmpipe does on the CPU for every frame.
    m->vis.quality.numquads = 1;
    m->vis.quality.numslices = std::min(m->vis.quality.numslices, 16);
    m->vis.quality.numstacks = std::min(m->vis.quality.numstacks, 8);
  }
  for (int i = 0; i < m->ntex; ++i) {
    if (m->tex_type[i] == mjTEXTURE_SKYBOX) gl_->skybox = i;
  }

  gl_->context = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->context) throw std::runtime_error("OSMesa: cannot create a GL context");
  gl_->buffer.resize(static_cast<size_t>(options.width) * options.height * 4);
  if (!gl.OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, options.width,
                            options.height)) {
    gl.OSMesaDestroyContext(gl_->context);
    throw std::runtime_error("OSMesa: cannot make the GL context current");
  }
  if (const GLubyte* name = gl.glGetString(GL_RENDERER)) {
    gl_renderer_ = reinterpret_cast<const char*>(name);
  }
  mjv_defaultOption(&gl_->option);
  mjv_defaultCamera(&gl_->camera);
  mjv_defaultScene(&gl_->scene);
  mjr_defaultContext(&gl_->con);
  // Group 3 holds collision duplicates of visual geoms: never drawn. Heavy visual meshes are in
  // group 4 (full detail, quality) and group 5 (clustered copy, fast); see the header.
  for (int g = 0; g < mjNGROUP; ++g) {
    gl_->option.geomgroup[g] =
        g <= 2 || g == (options.fast ? kFastVisualGroup : kQualityVisualGroup);
  }
  mjv_makeScene(m, &gl_->scene, 4000);
  mjr_makeContext(m, &gl_->con, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->con);
  if (options.fast) {
    for (const int flag : {mjRND_SHADOW, mjRND_REFLECTION, mjRND_SKYBOX, mjRND_HAZE, mjRND_FOG}) {
      gl_->scene.flags[flag] = 0;
    }
    // Trilinear filtering is the dearest part of texturing on llvmpipe: one mipmap level is
    // enough for a floor checker. Cube maps get plain bilinear (they may have no mipmaps).
    for (int i = 0; i < gl_->con.ntexture; ++i) {
      const bool flat = gl_->con.textureType[i] == mjTEXTURE_2D;
      const GLenum target = flat ? GL_TEXTURE_2D : GL_TEXTURE_CUBE_MAP;
      gl.glBindTexture(target, gl_->con.texture[i]);
      gl.glTexParameteri(target, GL_TEXTURE_MIN_FILTER,
                         flat ? GL_LINEAR_MIPMAP_NEAREST : GL_LINEAR);
    }
    gl.glBindTexture(GL_TEXTURE_2D, 0);
    gl.glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  }
  rgb_.resize(static_cast<size_t>(options.width) * options.height * 3);
}

OffscreenRenderer::~OffscreenRenderer() {
  const GlApi& gl = GlFunctions();
  mjr_freeContext(&gl_->con);
  mjv_freeScene(&gl_->scene);
  gl.OSMesaDestroyContext(gl_->context);
}

// The skybox costs a cube-map lookup at every pixel (a quarter of a fast frame). In fast mode the
// background pixels (depth still at the far plane) get a vertical gradient instead, sampled from
// the skybox texture's side face at the elevation of each band of the screen.
void OffscreenRenderer::DrawSkyGradient(const mjvCamera& camera) {
  if (gl_->skybox < 0) return;
  const GlApi& gl = GlFunctions();
  const mjModel& m = *model_;
  const int w = m.tex_width[gl_->skybox];
  const unsigned char* face = m.tex_rgb + m.tex_adr[gl_->skybox];  // face 0: a side, row 0 up
  const double half_fovy = 0.5 * m.vis.global.fovy * M_PI / 180.0;
  const double pitch = camera.elevation * M_PI / 180.0;
  constexpr int kBands = 8;
  std::array<std::array<float, 3>, kBands + 1> color;
  for (int b = 0; b <= kBands; ++b) {
    const double y = -1.0 + 2.0 * b / kBands;  // normalised device coordinate, bottom to top
    const double elevation = pitch + std::atan(y * std::tan(half_fovy));
    const double v = 0.5 - 0.5 * std::tan(std::clamp(elevation, -M_PI / 4, M_PI / 4));
    const int row = std::clamp(static_cast<int>(v * w), 0, w - 1);
    const unsigned char* texel = face + 3 * (static_cast<size_t>(row) * w + w / 2);
    for (int k = 0; k < 3; ++k) color[b][k] = texel[k] / 255.0f;
  }
  gl.glPushAttrib(GL_ALL_ATTRIB_BITS);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glPushMatrix();
  gl.glLoadIdentity();
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glPushMatrix();
  gl.glLoadIdentity();
  for (const GLenum cap : {GL_LIGHTING, GL_TEXTURE_2D, GL_TEXTURE_CUBE_MAP, GL_BLEND, GL_FOG,
                           GL_CULL_FACE, GL_STENCIL_TEST, GL_ALPHA_TEST, GL_TEXTURE_GEN_S,
                           GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_COLOR_MATERIAL}) {
    gl.glDisable(cap);
  }
  gl.glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.glShadeModel(GL_SMOOTH);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LEQUAL);  // only where nothing was drawn: the depth buffer is still 1
  gl.glDepthMask(GL_FALSE);
  gl.glDepthRange(0.0, 1.0);
  gl.glBegin(GL_QUAD_STRIP);
  for (int b = 0; b <= kBands; ++b) {
    const float y = -1.0f + 2.0f * b / kBands;
    gl.glColor3fv(color[b].data());
    gl.glVertex3f(-1.0f, y, 1.0f);
    gl.glVertex3f(1.0f, y, 1.0f);
  }
  gl.glEnd();
  gl.glMatrixMode(GL_PROJECTION);
  gl.glPopMatrix();
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glPopMatrix();
  gl.glPopAttrib();
}

void OffscreenRenderer::Render(mjData* data, const CameraView& view, std::vector<uint8_t>* rgb) {
  const auto t0 = Clock::now();
  mjvCamera& cam = gl_->camera;
  cam.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) cam.lookat[k] = view.lookat[k];
  cam.distance = view.distance_m;
  cam.azimuth = view.azimuth_deg;
  cam.elevation = view.elevation_deg;
  mjv_updateScene(model_.get(), data, &gl_->option, nullptr, &cam, mjCAT_ALL, &gl_->scene);
  const auto t1 = Clock::now();
  const mjrRect viewport = {0, 0, options_.width, options_.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->con);
  mjr_render(viewport, &gl_->scene, &gl_->con);
  if (options_.fast) DrawSkyGradient(cam);
  GlFunctions()
      .glFinish();  // mjr_readPixels would wait as well; here the wait is counted as drawing
  const auto t2 = Clock::now();
  rgb->resize(static_cast<size_t>(options_.width) * options_.height * 3);
  mjr_readPixels(rgb->data(), nullptr, viewport, &gl_->con);
  const auto t3 = Clock::now();
  ++timings_.frames;
  timings_.scene_ms += Ms(t0, t1);
  timings_.draw_ms += Ms(t1, t2);
  timings_.read_ms += Ms(t2, t3);
}

const std::vector<uint8_t>& OffscreenRenderer::Render(mjData* data, const CameraView& view) {
  Render(data, view, &rgb_);
  return rgb_;
}

void OffscreenRenderer::RenderPng(mjData* data, const CameraView& view, const std::string& path) {
  WritePng(path, options_.width, options_.height, Render(data, view), /*bottom_up=*/true);
}

}  // namespace manitour::sim
