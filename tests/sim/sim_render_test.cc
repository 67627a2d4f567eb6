// Off-screen rendering (OSMesa) and the PNG writer. The PNG is decoded by ffmpeg, not by us.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "planner/common/error.h"
#include "sim/png.h"
#include "sim/render_robot.h"
#include "sim/renderer.h"
#include "tests/sim/tiago_fixture.h"

namespace manitour::sim {
namespace {

// Decodes a PNG with ffmpeg into RGB bytes; returns "" on failure.
std::string DecodeWithFfmpeg(const std::string& path) {
  const std::string cmd =
      "ffmpeg -v error -i '" + path + "' -f rawvideo -pix_fmt rgb24 - 2>/dev/null";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  std::array<char, 65536> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  return ::pclose(pipe) == 0 ? out : "";
}

// Pixel value spread: a blank (uniform) image has none.
double Spread(const std::string& rgb) {
  double sum = 0, sum2 = 0;
  for (unsigned char c : rgb) {
    sum += c;
    sum2 += double(c) * c;
  }
  const double mean = sum / rgb.size();
  return std::sqrt(std::max(0.0, sum2 / rgb.size() - mean * mean));
}

TEST(PngTest, FfmpegDecodesTheExactPixels) {
  const int w = 37, h = 23;  // odd sizes: rows are not aligned
  std::vector<uint8_t> rgb(w * h * 3);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>((i * 7919) % 251);
  const auto path = std::filesystem::temp_directory_path() / "manitour_png_test.png";
  WritePng(path.string(), w, h, rgb, /*bottom_up=*/false);
  const std::string decoded = DecodeWithFfmpeg(path.string());
  ASSERT_EQ(decoded.size(), rgb.size());
  EXPECT_EQ(decoded, std::string(rgb.begin(), rgb.end()));
  std::filesystem::remove(path);
}

TEST(RenderTest, TiagoHomePngHasTheRequestedSizeAndIsNotBlank) {
  StillRequest request;
  request.urdf_path = testing::ModelPath("tiago.urdf");
  request.render.width = 320;
  request.render.height = 240;
  request.render.fast = true;
  const auto path = std::filesystem::temp_directory_path() / "manitour_render_test.png";
  request.out_png = path.string();
  const StillResult result = RenderStill(request);
  EXPECT_NEAR(result.q[3], 0.15, 1e-12);  // the home pose of tiago.yaml
  const std::string rgb = DecodeWithFfmpeg(path.string());
  ASSERT_EQ(rgb.size(), 320u * 240u * 3u);
  EXPECT_GT(Spread(rgb), 10.0);
  std::filesystem::remove(path);
}

TEST(RenderTest, RobotChangesTheImage) {
  // The frame depends on the configuration: the arm raised differs from the home pose.
  const auto& scene = testing::TiagoScene();
  OffscreenRenderer dut(scene->model(), {160, 120, true});
  DataPtr d = MakeData(scene->model());
  const auto adr = scene->QposAddresses(testing::TiagoModel().joint_names());
  const Eigen::VectorXd home = testing::TiagoHome();
  for (int i = 0; i < home.size(); ++i) d->qpos[adr[i]] = home[i];
  mj_forward(&scene->model(), d.get());
  CameraView view;
  view.distance_m = 2.5;
  const std::vector<uint8_t> a = dut.Render(d.get(), view);
  d->qpos[adr[4]] = 1.5;
  d->qpos[adr[5]] = 0.8;
  mj_forward(&scene->model(), d.get());
  const std::vector<uint8_t> b = dut.Render(d.get(), view);
  ASSERT_EQ(a.size(), 160u * 120u * 3u);
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
  EXPECT_GT(differing, a.size() / 100);
}

TEST(RenderTest, SizeOutOfRangeIsAnError) {
  const auto& scene = testing::TiagoScene();
  EXPECT_THROW(OffscreenRenderer(scene->model(), {8, 480, true}), InputError);
}

}  // namespace
}  // namespace manitour::sim
