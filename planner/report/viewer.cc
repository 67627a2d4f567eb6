#include "planner/report/viewer.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/common/atomic_file.h"
#include "planner/report/html_report.h"
#include "planner/report/svg.h"

namespace manitour::report {

extern const char* const kViewerJs;  // viewer_js.cc

using nlohmann::json;

namespace {

double Round(double v, double unit) { return std::round(v / unit) * unit; }

json Vec(const Eigen::Vector3d& v, double unit = 1e-4) {
  return json::array({Round(v.x(), unit), Round(v.y(), unit), Round(v.z(), unit)});
}

const char* TypeName(Shape::Type t) {
  switch (t) {
    case Shape::Type::kBox:
      return "box";
    case Shape::Type::kSphere:
      return "sphere";
    case Shape::Type::kCylinder:
      return "cylinder";
    case Shape::Type::kCapsule:
      return "capsule";
    case Shape::Type::kMesh:
      return "mesh";
  }
  return "box";
}

json ShapeJson(const Shape& s) {
  const Eigen::Quaterniond q(s.pose.linear());
  return {
      {"type", TypeName(s.type)},
      {"size", Vec(s.size)},
      {"mesh", s.mesh},
      {"rgba",
       {Round(s.rgba[0], 1e-3), Round(s.rgba[1], 1e-3), Round(s.rgba[2], 1e-3),
        Round(s.rgba[3], 1e-3)}},
      {"body", s.body},
      {"pos", Vec(s.pose.translation())},
      {"quat", {Round(q.w(), 1e-5), Round(q.x(), 1e-5), Round(q.y(), 1e-5), Round(q.z(), 1e-5)}},
      {"name", s.name},
      {"part", s.is_part}};
}

Eigen::Isometry3d SampledPose(const PoseSamples& p, size_t sample, size_t body) {
  const float* x = &p.poses[7 * (sample * p.bodies + body)];
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
  return X;
}

// Little-endian int16 samples of the `moving` bodies as base64: positions in mm, quaternions ×
// 32767.
std::string PosesBase64(const PoseSamples& p, const std::vector<int>& moving) {
  std::string bytes;
  bytes.reserve(p.t_s.size() * moving.size() * 14);
  for (size_t k = 0; k < p.t_s.size(); ++k) {
    for (int b : moving) {
      for (size_t j = 0; j < 7; ++j) {
        const size_t i = 7 * (k * p.bodies + static_cast<size_t>(b)) + j;
        const bool position = j < 3;
        const double v = position ? 1000.0 * p.poses[i] : 32767.0 * p.poses[i];
        const auto q = static_cast<int16_t>(std::lround(std::clamp(v, -32767.0, 32767.0)));
        const auto u = static_cast<uint16_t>(q);
        bytes += static_cast<char>(u & 0xff);
        bytes += static_cast<char>(u >> 8);
      }
    }
  }
  return Base64(bytes);
}

}  // namespace

RigidAttachments FindRigidAttachments(const PoseSamples& p, double tolerance_m,
                                      double tolerance_rad) {
  RigidAttachments out;
  const size_t n = p.t_s.size();
  const bool usable = n > 0 && p.bodies > 0 && p.poses.size() == 7 * n * p.bodies;
  for (size_t b = 0; b < p.bodies; ++b) {
    bool attached = false;
    for (size_t m = 0; usable && m < out.moving.size() && !attached; ++m) {
      const auto c = static_cast<size_t>(out.moving[m]);
      const Eigen::Isometry3d X0 = SampledPose(p, 0, c).inverse() * SampledPose(p, 0, b);
      const Eigen::Quaterniond q0(X0.linear());
      bool rigid = true;
      for (size_t k = 1; k < n && rigid; ++k) {
        const Eigen::Isometry3d X = SampledPose(p, k, c).inverse() * SampledPose(p, k, b);
        rigid = (X.translation() - X0.translation()).norm() <= tolerance_m &&
                Eigen::Quaterniond(X.linear()).angularDistance(q0) <= tolerance_rad;
      }
      if (rigid) {
        out.fixed.push_back({static_cast<int>(b), static_cast<int>(c), X0});
        attached = true;
      }
    }
    if (!attached) out.moving.push_back(static_cast<int>(b));
  }
  return out;
}

std::string ThreeJsText() {
  const char* env = std::getenv("MANITOUR_THREE_JS");
  for (const std::string& path :
       {std::string(env ? env : ""), std::string("/usr/share/javascript/three/three.min.js")}) {
    if (path.empty()) continue;
    try {
      return ReadFile(path);
    } catch (const std::exception&) {
    }
  }
  return "";
}

std::string ViewerDataJson(const ReportInputs& in, const std::vector<LegFacts>& legs) {
  const plan::Plan& p = in.plan;
  const std::vector<int> stops = TaskStops(p);
  json tasks = json::array();
  for (size_t i = 0; i < p.tasks.size(); ++i) {
    const auto& t = p.tasks[i];
    json tj = {{"name", t.name},
               {"p", Vec(t.p)},
               {"axis", Vec(t.Axis())},
               {"stop", stops[i]},
               {"color", StopColor(stops[i])},
               {"leg", -1}};
    for (size_t l = 0; l < p.legs.size(); ++l) {
      if (p.legs[l].to_task != t.name) continue;
      tj["leg"] = l;
      const int v = p.legs[l].to_vertex;
      if (v >= 0 && v < static_cast<int>(p.configurations.size())) {
        json q = json::array();
        for (Eigen::Index k = 0; k < p.configurations[static_cast<size_t>(v)].q.size(); ++k) {
          q.push_back(Round(p.configurations[static_cast<size_t>(v)].q[k], 1e-4));
        }
        tj["q"] = q;
      }
    }
    for (const auto& u : p.unreached) {
      if (u.task == static_cast<int>(i)) tj["reason"] = u.reason;
    }
    tasks.push_back(tj);
  }
  json legs_json = json::array();
  double start = 0;
  for (const auto& l : legs) {
    const double d = in.replay ? l.measured_s : l.predicted_s;
    legs_json.push_back({{"kind", l.kind},
                         {"task", l.task},
                         {"start_s", Round(start, 1e-4)},
                         {"predicted_s", Round(l.predicted_s, 1e-4)},
                         {"measured_s", Round(l.measured_s, 1e-4)},
                         {"pose_error_mm", Round(1000 * l.pose_error_m, 1e-4)},
                         {"pose_error_deg", Round(l.pose_error_rad * 180 / M_PI, 1e-4)},
                         {"reached", l.reached},
                         {"settled", l.settled},
                         {"contacts", l.contacts}});
    start += d;
  }
  json stops_json = json::array();
  const auto poses = StopPoses(p);
  for (size_t s = 0; s < poses.size(); ++s)
    stops_json.push_back({{"pose", Vec(poses[s])}, {"color", StopColor(static_cast<int>(s))}});
  json start_pose = nullptr;
  if (!p.configurations.empty() && p.configurations[0].q.size() >= 3) {
    start_pose = Vec(Eigen::Vector3d(p.configurations[0].q.head<3>()));
  }
  json tool_path = json::array();
  for (const auto& s : p.tour) {
    if (s.task >= 0) tool_path.push_back(Vec(p.tasks[static_cast<size_t>(s.task)].p));
  }
  json meshes = json::array(), statics = json::array(), robot = json::array();
  for (const auto& m : in.geometry.meshes) {
    json v = json::array(), t = json::array();
    for (const auto& x : m.vertices) {
      for (int k = 0; k < 3; ++k) v.push_back(Round(x[k], 1e-4));
    }
    for (const auto& x : m.triangles) {
      for (int k = 0; k < 3; ++k) t.push_back(x[k]);
    }
    meshes.push_back({{"v", v}, {"t", t}});
  }
  for (const auto& s : in.geometry.statics) statics.push_back(ShapeJson(s));
  for (const auto& s : in.geometry.robot) robot.push_back(ShapeJson(s));
  const RigidAttachments rigid = FindRigidAttachments(in.animation);
  json fixed = json::array();
  for (const auto& f : rigid.fixed) {
    const Eigen::Quaterniond q(f.X_ToBody.linear());
    fixed.push_back(
        {{"body", f.body},
         {"to", f.to},
         {"pos", Vec(f.X_ToBody.translation())},
         {"quat",
          {Round(q.w(), 1e-5), Round(q.x(), 1e-5), Round(q.y(), 1e-5), Round(q.z(), 1e-5)}}});
  }
  json t_json = json::array(), leg_json = json::array();
  for (double t : in.animation.t_s) t_json.push_back(Round(t, 1e-3));
  for (int l : in.animation.leg) leg_json.push_back(l);
  const json data = {
      {"tasks", tasks},
      {"stops", stops_json},
      {"start", start_pose},
      {"tool_path", tool_path},
      {"legs", legs_json},
      {"measured", in.replay.has_value()},
      {"joint_names", p.joint_names},
      {"meshes", meshes},
      {"statics", statics},
      {"robot", {{"bodies", in.geometry.robot_bodies}, {"geoms", robot}, {"fixed", fixed}}},
      {"anim",
       {{"t", t_json},
        {"leg", leg_json},
        {"bodies", rigid.moving.size()},
        {"moving", rigid.moving},
        {"poses", PosesBase64(in.animation, rigid.moving)}}}};
  // Safe inside <script>: no "</" can end the element early.
  std::string text = data.dump();
  for (size_t pos = 0; (pos = text.find("</", pos)) != std::string::npos; pos += 3)
    text.replace(pos, 2, "<\\/");
  return text;
}

const char* ViewerCss() {
  return "#viewer-wrap{position:relative;border:1px solid #ccc;border-radius:6px;overflow:hidden}"
         "#viewer{width:100%;height:560px;background:#eef2f6}#viewer canvas{display:block}"
         "#viewer-message{display:none;padding:2em;background:#fff4e5;color:#7a4b00}"
         "#viewer-ui{display:flex;gap:8px;align-items:center;padding:6px;background:#f7f7f7;"
         "flex-wrap:wrap}#viewer-ui input[type=range]{flex:1;min-width:200px}"
         "#viewer-now{font-size:13px;min-width:360px}#viewer-info{position:absolute;top:8px;"
         "right:8px;background:#fffffff0;border:1px solid #bbb;border-radius:4px;padding:6px 10px;"
         "font-size:13px;max-width:330px;max-height:520px;overflow:auto;display:none}"
         "#viewer-info table{font-size:12px}#viewer-help{font-size:12px;color:#555;margin:4px 0}";
}

std::string ViewerHtml(const ReportInputs& in, const std::vector<LegFacts>& legs) {
  std::ostringstream h;
  h << "<h2>3D view</h2>\n<div id=\"viewer-wrap\"><div id=\"viewer-message\"></div>"
    << "<div id=\"viewer\"></div><div id=\"viewer-info\"></div>"
    << "<div id=\"viewer-ui\"><button id=\"viewer-play\">Play</button><label>speed <select "
       "id=\"viewer-speed\"><option>0.5</option><option selected>1</option><option>2</option>"
       "<option>5</option><option>10</option></select>×</label><input id=\"viewer-time\" "
       "type=\"range\" min=\"0\" max=\"1\" step=\"0.01\" value=\"0\"><span "
       "id=\"viewer-now\"></span>"
       "</div></div>\n<p id=\"viewer-help\">Drag to turn, wheel to zoom, right-drag to pan. Click "
       "a "
       "task arrow for its leg. Arrows point along the approach axis and are coloured by base stop "
       "(numbered discs on the floor); red: unreached. Dark line: the base's path; grey: the "
       "tool's "
       "path through the tasks.</p>\n";
  h << "<script type=\"application/json\" id=\"viewer-data\">" << ViewerDataJson(in, legs)
    << "</script>\n";
  if (!in.three_js.empty()) {
    std::string three = in.three_js;
    for (size_t pos = 0; (pos = three.find("</script", pos)) != std::string::npos; pos += 9) {
      three.replace(pos, 8, "<\\/script");
    }
    h << "<script>" << three << "</script>\n";
  }
  h << "<script>" << kViewerJs << "</script>\n";
  return h.str();
}

}  // namespace manitour::report
