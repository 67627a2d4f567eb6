// manitour render: one off-screen frame of the robot (or of a saved scene.xml) to PNG.
#include <iostream>
#include <nlohmann/json.hpp>

#include "sim/render_robot.h"
#include "tools/command.h"

namespace manitour::tools {
namespace {

int RunRender(int argc, char** argv) {
  CLI::App app(
      "Renders one frame off-screen (OSMesa) to a PNG. By default: the TIAGo in its home "
      "pose to renders/tiago_home.png.",
      argv[0]);
  sim::StillRequest request;
  request.out_png = "renders/tiago_home.png";
  bool json = false;
  app.add_option("--scene", request.scene_xml_path,
                 "a scene.xml (MJCF) to render instead of a URDF");
  app.add_option("--urdf", request.urdf_path, "robot URDF (default models/tiago/tiago.urdf)");
  app.add_option(
         "--package-path", request.package_path,
         "folders holding the packages of package:// URIs (searched before ROS_PACKAGE_PATH "
         "and AMENT_PREFIX_PATH)")
      ->expected(1, 64);
  app.add_option("--pairs", request.pairs_path,
                 "disabled collision pairs (default <urdf>.collision.yaml)");
  app.add_option("--q", request.q,
                 "configuration: URDF mode in the planner's joint order; scene "
                 "mode for --joints")
      ->expected(1, 64);
  app.add_option("--joints", request.joints, "scene mode: joint names that --q sets")
      ->expected(1, 64);
  app.add_option("--out", request.out_png, "output PNG")->capture_default_str();
  app.add_option("--width", request.render.width, "pixels")->capture_default_str();
  app.add_option("--height", request.render.height, "pixels")->capture_default_str();
  app.add_flag("--fast", request.render.fast, "no MSAA, shadows or reflections");
  app.add_flag("--json", json, "print one JSON object");
  ParseArgs(app, argc, argv);
  if (request.scene_xml_path.empty() && request.urdf_path.empty()) {
    request.urdf_path = sim::FindProjectFile("models/tiago/tiago.urdf");
    if (request.urdf_path.empty()) {
      std::cerr << "manitour: error: --urdf: models/tiago/tiago.urdf not found in the current "
                   "folder or beside the executable\n";
      return 2;
    }
  }
  const sim::StillResult result = sim::RenderStill(request);
  if (json) {
    nlohmann::json out = {
        {"out", request.out_png},
        {"width", request.render.width},
        {"height", request.render.height},
        {"joints", result.joint_names},
        {"q", std::vector<double>(result.q.data(), result.q.data() + result.q.size())},
        {"render_ms", result.render_ms}};
    std::cout << out.dump() << "\n";
  } else {
    std::cout << "wrote " << request.out_png << " (" << request.render.width << "x"
              << request.render.height << ", frame " << result.render_ms << " ms)\n";
  }
  return 0;
}

}  // namespace

MANITOUR_COMMAND("render", "render one frame (robot or scene.xml) off-screen to a PNG", RunRender);

}  // namespace manitour::tools
