#include "sim/urdf_to_mjcf.h"

#include <urdf_model/model.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <random>
#include <set>
#include <utility>

#include "planner/common/atomic_file.h"
#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/common/random.h"
#include "planner/common/xml_depth.h"
#include "planner/robot/package_path.h"
#include "planner/robot/urdf_parse.h"
#include "planner/surface/stl_io.h"
#include "sim/mesh_simplify.h"
#include "sim/mesh_stl.h"

namespace manitour::sim {

namespace {

namespace fs = std::filesystem;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

std::string Vec(double x, double y, double z) { return Num(x) + " " + Num(y) + " " + Num(z); }

std::string PoseAttributes(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  std::string s = "pos=\"" + Vec(pose.position.x, pose.position.y, pose.position.z) + "\"";
  if (!(x == 0.0 && y == 0.0 && z == 0.0)) {
    s += " quat=\"" + Num(w) + " " + Vec(x, y, z) + "\"";
  }
  return s;
}

Eigen::Matrix3d InertiaTensor(const urdf::Inertial& in) {
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return I;
}

// A link without <inertial>, or with mass and tensor all zero (a URDF idiom for a pure frame):
// it gets the smallest mass and moments, without a warning.
bool IsMassless(const urdf::Link& link) {
  if (!link.inertial) return true;
  const urdf::Inertial& in = *link.inertial;
  return in.mass == 0.0 && InertiaTensor(in).isZero(0.0);
}

// Every link whose inertia no rigid body has, in URDF order (parents first).
std::vector<robot::InvalidInertia> InvalidInertias(const urdf::ModelInterface& model) {
  std::vector<robot::InvalidInertia> out;
  std::vector<urdf::LinkConstSharedPtr> stack{model.getRoot()};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (!IsMassless(*link)) {
      const std::string problem =
          robot::InertiaProblem(link->inertial->mass, InertiaTensor(*link->inertial));
      if (!problem.empty()) out.push_back({link->name, problem});
    }
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it)
      stack.push_back(*it);
  }
  return out;
}

// A scene is converted several times in one run (planning, baselines, replay): say it once.
void PrintWarningOnce(const std::string& warning) {
  static std::mutex mutex;
  static std::set<std::string> printed;
  std::lock_guard<std::mutex> lock(mutex);
  if (printed.insert(warning).second)
    std::fprintf(stderr, "manitour: warning: %s\n", warning.c_str());
}

// Joint servo: kp and damping per joint (zero in the first pass).
struct Servo {
  double kp = 0.0;
  double damping = 0.0;
};

class Emitter {
 public:
  Emitter(const urdf::ModelInterface& model, std::string source,
          const UrdfConversionOptions& options)
      : model_(model), source_(std::move(source)), options_(options) {}

  void set_servos(std::map<std::string, Servo> servos) { servos_ = std::move(servos); }
  void set_floor_resting(std::set<std::string> bodies) { floor_resting_ = std::move(bodies); }

  RobotMjcf Run() {
    RobotMjcf out;
    out_ = &out;
    const urdf::LinkConstSharedPtr root = model_.getRoot();
    if (!root) throw InputError(source_ + ": URDF has no root link");
    out.root_body = root->name;
    for (const auto& name : options_.sites) {
      if (!model_.getLink(name)) {
        throw InputError(source_ + ": site '" + name + "' names no link of the URDF");
      }
    }
    if (options_.planar_base) {
      for (const char* name : {kBaseX, kBaseY, kBaseYaw}) {
        if (model_.getJoint(name)) {
          throw InputError(source_ + ": joint '" + name +
                           "' is reserved for the planar base; rename it in the URDF");
        }
      }
    }
    EmitLink(*root, nullptr, 2, &out.body_xml);
    EmitExcludes();
    return out;
  }

 private:
  void EmitLink(const urdf::Link& link, const urdf::Joint* joint, int indent, std::string* xml) {
    const std::string pad(indent, ' ');
    out_->link_names.push_back(link.name);
    *xml += pad + "<body name=\"" + link.name + "\"";
    if (joint) *xml += " " + PoseAttributes(joint->parent_to_joint_origin_transform);
    *xml += ">\n";
    if (!joint && options_.planar_base) {
      EmitJoint(pad + "  ", kBaseX, "slide", "1 0 0", "", xml);
      EmitJoint(pad + "  ", kBaseY, "slide", "0 1 0", "", xml);
      EmitJoint(pad + "  ", kBaseYaw, "hinge", "0 0 1", "", xml);
    }
    if (joint) EmitUrdfJoint(*joint, pad + "  ", xml);
    EmitInertial(link, pad + "  ", xml);
    const bool has_visual = !link.visual_array.empty();
    int i = 0;
    for (const auto& c : link.collision_array) {
      if (c && c->geometry) {
        EmitGeom(link.name, "collision_" + std::to_string(i++), *c->geometry, c->origin, true,
                 has_visual, "0.6 0.6 0.65 1", pad + "  ", xml);
      }
    }
    i = 0;
    for (const auto& v : link.visual_array) {
      if (!v || !v->geometry) continue;
      std::string rgba = "0.75 0.75 0.78 1";
      if (v->material && v->material->color.a > 0) {
        const auto& c = v->material->color;
        rgba = Vec(c.r, c.g, c.b) + " " + Num(c.a);
      }
      EmitGeom(link.name, "visual_" + std::to_string(i++), *v->geometry, v->origin, false, true,
               rgba, pad + "  ", xml);
    }
    const bool frame_only = link.collision_array.empty() && link.visual_array.empty();
    if (frame_only || std::count(options_.sites.begin(), options_.sites.end(), link.name)) {
      *xml += pad + "  <site name=\"" + link.name +
              "\" size=\"0.01\" group=\"4\" rgba=\"1 0.2 0.2 1\"/>\n";
    }
    for (const auto& child_joint : link.child_joints) {
      const auto child = model_.getLink(child_joint->child_link_name);
      MANITOUR_DEMAND(child != nullptr);
      EmitLink(*child, child_joint.get(), indent + 2, xml);
    }
    *xml += pad + "</body>\n";
  }

  void EmitUrdfJoint(const urdf::Joint& joint, const std::string& pad, std::string* xml) {
    const std::string axis = Vec(joint.axis.x, joint.axis.y, joint.axis.z);
    std::string range;
    switch (joint.type) {
      case urdf::Joint::FIXED:
        return;
      case urdf::Joint::CONTINUOUS:
        EmitJoint(pad, joint.name, "hinge", axis, "", xml);
        return;
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::PRISMATIC:
        if (!joint.limits) {
          throw InputError(source_ + ": joint '" + joint.name + "' has no <limit> (expected one)");
        }
        if (!(joint.limits->lower < joint.limits->upper)) {
          throw InputError(source_ + ": joint '" + joint.name + "' has limits " +
                           Num(joint.limits->lower) + ".." + Num(joint.limits->upper) +
                           " (expected lower < upper)");
        }
        range = Num(joint.limits->lower) + " " + Num(joint.limits->upper);
        if (options_.limit_force && joint.limits->effort > 0) {
          effort_[joint.name] = joint.limits->effort;
        }
        EmitJoint(pad, joint.name, joint.type == urdf::Joint::PRISMATIC ? "slide" : "hinge", axis,
                  range, xml);
        return;
      default:
        throw InputError(source_ + ": joint '" + joint.name +
                         "' is floating or planar (expected fixed, revolute, continuous or "
                         "prismatic)");
    }
  }

  void EmitJoint(const std::string& pad, const std::string& name, const char* type,
                 const std::string& axis, const std::string& range, std::string* xml) {
    const Servo servo = servos_.count(name) ? servos_.at(name) : Servo{};
    *xml += pad + "<joint name=\"" + name + "\" type=\"" + type + "\" axis=\"" + axis + "\"";
    if (!range.empty()) *xml += " range=\"" + range + "\"";
    *xml += " damping=\"" + Num(servo.damping) + "\"/>\n";
    out_->joint_names.push_back(name);
    std::string& a = out_->actuator_xml;
    a += "    <position name=\"" + name + "\" joint=\"" + name + "\" kp=\"" + Num(servo.kp) + "\"";
    if (!range.empty()) a += " ctrlrange=\"" + range + "\"";
    if (effort_.count(name)) {
      a += " forcerange=\"" + Num(-effort_.at(name)) + " " + Num(effort_.at(name)) + "\"";
    }
    a += "/>\n";
  }

  void EmitInertial(const urdf::Link& link, const std::string& pad, std::string* xml) {
    if (IsMassless(link)) {
      *xml += pad + "<inertial pos=\"0 0 0\" mass=\"" + Num(robot::kMinMass) + "\" diaginertia=\"" +
              Vec(robot::kMinMoment, robot::kMinMoment, robot::kMinMoment) + "\"/>\n";
      return;
    }
    const urdf::Inertial& in = *link.inertial;
    double qx, qy, qz, qw;
    in.origin.rotation.getQuaternion(qx, qy, qz, qw);
    const Eigen::Matrix3d R = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    // Principal axes in the body frame; MuJoCo wants a proper rotation and valid moments (invalid
    // tensors were checked in ConvertUrdf: here they are repaired).
    const robot::PrincipalInertia p =
        robot::PrincipalInertiaOf(in.mass, R * InertiaTensor(in) * R.transpose());
    const Eigen::Quaterniond q(p.axes);
    const Eigen::Vector3d& d = p.moments;
    *xml += pad + "<inertial pos=\"" +
            Vec(in.origin.position.x, in.origin.position.y, in.origin.position.z) + "\" quat=\"" +
            Num(q.w()) + " " + Vec(q.x(), q.y(), q.z()) + "\" mass=\"" + Num(p.mass_kg) +
            "\" diaginertia=\"" + Vec(d[0], d[1], d[2]) + "\"/>\n";
  }

  void EmitGeom(const std::string& link, const std::string& suffix, const urdf::Geometry& g,
                const urdf::Pose& origin, bool collision, bool has_visual, const std::string& rgba,
                const std::string& pad, std::string* xml) {
    std::string shape;
    switch (g.type) {
      case urdf::Geometry::SPHERE: {
        const auto& s = static_cast<const urdf::Sphere&>(g);
        shape = "type=\"sphere\" size=\"" + Num(s.radius) + "\"";
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(g);
        shape = "type=\"box\" size=\"" + Vec(b.dim.x / 2, b.dim.y / 2, b.dim.z / 2) + "\"";
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(g);
        shape = "type=\"cylinder\" size=\"" + Num(c.radius) + " " + Num(c.length / 2) + "\"";
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(g);
        const std::string mesh = MeshAsset(m);
        shape = "type=\"mesh\" mesh=\"" + mesh + "\"";
        const int heavy = options_.fast_visual_min_triangles;
        if (!collision && heavy > 0 &&
            surface::StlBinaryTriangleCount(out_->assets.at(mesh + ".stl")) >
                static_cast<uint32_t>(heavy)) {
          // A heavy visual: full detail for quality frames (group 4), a clustered copy for fast
          // frames (group 5); see renderer.h.
          EmitGeomXml(link + "_" + suffix, shape, origin, 0, 0, kQualityVisualGroup, rgba, pad,
                      xml);
          EmitGeomXml(link + "_" + suffix + "_fast",
                      "type=\"mesh\" mesh=\"" + FastMeshAsset(mesh) + "\"", origin, 0, 0,
                      kFastVisualGroup, rgba, pad, xml);
          return;
        }
        break;
      }
    }
    int contype = 0, conaffinity = 0, group = 1;
    if (collision) {
      contype = kContactBit;
      conaffinity = floor_resting_.count(link) ? kContactBit : (kContactBit | kFloorBit);
      group = has_visual ? 3 : 2;
    }
    EmitGeomXml(link + "_" + suffix, shape, origin, contype, conaffinity, group, rgba, pad, xml);
  }

  static void EmitGeomXml(const std::string& name, const std::string& shape,
                          const urdf::Pose& origin, int contype, int conaffinity, int group,
                          const std::string& rgba, const std::string& pad, std::string* xml) {
    *xml += pad + "<geom name=\"" + name + "\" " + shape + " " + PoseAttributes(origin) +
            " contype=\"" + std::to_string(contype) + "\" conaffinity=\"" +
            std::to_string(conaffinity) + "\" group=\"" + std::to_string(group) + "\" rgba=\"" +
            rgba + "\"/>\n";
  }

  // The clustered copy of mesh asset `mesh` (made once per asset).
  std::string FastMeshAsset(const std::string& mesh) {
    std::string name = mesh + "_fast";
    if (!out_->assets.count(name + ".stl")) {
      out_->assets[name + ".stl"] =
          SimplifyBinaryStl(out_->assets.at(mesh + ".stl"),
                            static_cast<uint32_t>(options_.fast_visual_max_triangles));
      out_->asset_xml += "    <mesh name=\"" + name + "\" file=\"" + name + ".stl\"/>\n";
    }
    return name;
  }

  std::string ResolveMesh(const std::string& filename) const {
    std::string f = filename;
    if (f.rfind("file://", 0) == 0) f = f.substr(7);
    if (robot::IsPackageUri(f)) {
      robot::PackageSearchOptions search;
      search.package_path.assign(options_.package_path.begin(), options_.package_path.end());
      search.use_environment = options_.package_path_from_environment;
      search.urdf_dir = options_.urdf_dir.empty() ? fs::path(".") : fs::path(options_.urdf_dir);
      return robot::ResolvePackageUri(f, search, source_).string();
    }
    const fs::path p(f);
    return p.is_absolute() ? f : (fs::path(options_.urdf_dir) / p).string();
  }

  std::string MeshAsset(const urdf::Mesh& mesh) {
    const std::string path = ResolveMesh(mesh.filename);
    const std::string key = path + "|" + Vec(mesh.scale.x, mesh.scale.y, mesh.scale.z);
    auto it = mesh_names_.find(key);
    if (it != mesh_names_.end()) return it->second;
    std::string name = "robot_mesh_" + std::to_string(mesh_names_.size());
    if (!fs::exists(path)) {
      throw InputError(source_ + ": mesh '" + mesh.filename + "' not found (looked for " + path +
                       ")");
    }
    out_->assets[name + ".stl"] =
        MeshFileToBinaryStl(path, Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z));
    out_->asset_xml += "    <mesh name=\"" + name + "\" file=\"" + name + ".stl\"/>\n";
    mesh_names_[key] = name;
    return name;
  }

  void EmitExcludes() {
    std::set<std::pair<std::string, std::string>> seen;
    for (const robot::DisabledCollision& pair : options_.disabled_pairs) {
      const std::string& a = pair.link_a;
      const std::string& b = pair.link_b;
      for (const auto& name : {a, b}) {
        if (!model_.getLink(name)) {
          throw InputError(source_ + ": disabled pair (" + a + ", " + b + ") names '" + name +
                           "', which is no link of the URDF");
        }
      }
      if (a == b || !seen.insert(std::minmax(a, b)).second) continue;
      out_->contact_xml += "    <exclude body1=\"" + a + "\" body2=\"" + b + "\"/>\n";
    }
  }

  const urdf::ModelInterface& model_;
  std::string source_;
  const UrdfConversionOptions& options_;
  std::map<std::string, Servo> servos_;
  std::map<std::string, double> effort_;
  std::set<std::string> floor_resting_;
  std::map<std::string, std::string> mesh_names_;
  RobotMjcf* out_ = nullptr;
};

// Upper bound of each dof's diagonal inertia: the largest over qpos0 and 64 configurations drawn
// uniformly within the joint limits (fixed seed), since the inertia seen by a shoulder joint
// changes by orders of magnitude between a folded and a stretched arm.
std::vector<double> JointInertiaBound(const mjModel& m, mjData* d) {
  std::vector<double> bound(m.dof_M0, m.dof_M0 + m.nv);
  std::mt19937_64 rng(DeriveSeed(0, "servo-inertia"));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int sample = 0; sample < 64; ++sample) {
    for (int j = 0; j < m.njnt; ++j) {
      const int a = m.jnt_qposadr[j];
      if (m.jnt_limited[j]) {
        d->qpos[a] = m.jnt_range[2 * j] + unit(rng) * (m.jnt_range[2 * j + 1] - m.jnt_range[2 * j]);
      } else {
        d->qpos[a] = m.jnt_type[j] == mjJNT_HINGE ? M_PI * (2 * unit(rng) - 1) : 0.0;
      }
    }
    mj_kinematics(&m, d);
    mj_comPos(&m, d);
    mj_crb(&m, d);
    for (int i = 0; i < m.nv; ++i) bound[i] = std::max(bound[i], d->qM[m.dof_Madr[i]]);
  }
  return bound;
}

// MuJoCo 2.2.2's XML reader (tinyxml2) refuses elements nested 100 deep; a body holds its geoms and
// sites one level further in, inside <mujoco> and <worldbody>: 96 nested bodies is the most it
// compiles (found by converting chains of growing length).
constexpr int kMaxBodyDepth = 96;

// A URDF whose link tree is deeper than MuJoCo reads is refused here, naming the chain, rather than
// by MuJoCo's parser quoting a line of the generated MJCF.
void CheckLinkDepth(const urdf::ModelInterface& model, const std::string& source) {
  const urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) return;
  std::vector<std::pair<const urdf::Link*, int>> stack = {{root.get(), 1}};
  const urdf::Link* deepest = root.get();
  int depth = 1;
  while (!stack.empty()) {
    const auto [link, d] = stack.back();
    stack.pop_back();
    if (d > depth) {
      depth = d;
      deepest = link;
    }
    for (const auto& child : link->child_links) stack.emplace_back(child.get(), d + 1);
  }
  if (depth > kMaxBodyDepth) {
    throw InputError(
        source + ": links nested " + std::to_string(depth) + " deep (from '" + root->name +
        "' to '" + deepest->name + "'); MuJoCo reads at most " + std::to_string(kMaxBodyDepth) +
        " nested bodies: merge the links that hang on fixed joints into their parents");
  }
}

void ValidateOptions(const UrdfConversionOptions& o) {
  if (!(o.servo_frequency_hz > 0)) throw InputError("servo_frequency_hz must be > 0");
  if (!(o.base_servo_frequency_hz > 0)) throw InputError("base_servo_frequency_hz must be > 0");
  if (!(o.damping_ratio > 0)) throw InputError("damping_ratio must be > 0");
  if (!(o.floor_rest_tolerance_m >= 0)) throw InputError("floor_rest_tolerance_m must be >= 0");
  if (o.fast_visual_min_triangles < 0) throw InputError("fast_visual_min_triangles must be >= 0");
  if (o.fast_visual_max_triangles < 4) throw InputError("fast_visual_max_triangles must be >= 4");
}

}  // namespace

MjcfFiles StandaloneRobotMjcf(const RobotMjcf& robot) {
  MjcfFiles files;
  files.assets = robot.assets;
  files.xml = "<mujoco model=\"" + robot.root_body +
              "\">\n"
              "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n"
              "  <option timestep=\"0.002\" integrator=\"Euler\"/>\n"
              "  <asset>\n" +
              robot.asset_xml +
              "  </asset>\n"
              "  <worldbody>\n"
              "    <light pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n"
              "    <body name=\"floor\">\n"
              "      <geom name=\"floor\" type=\"plane\" size=\"0 0 0.05\" contype=\"" +
              std::to_string(kFloorBit) + "\" conaffinity=\"0\"/>\n    </body>\n" + robot.body_xml +
              "  </worldbody>\n"
              "  <contact>\n" +
              robot.contact_xml + "  </contact>\n  <actuator>\n" + robot.actuator_xml +
              "  </actuator>\n</mujoco>\n";
  return files;
}

RobotMjcf ConvertUrdf(const std::string& urdf_xml, const std::string& source,
                      const UrdfConversionOptions& options) {
  ValidateOptions(options);
  CheckXmlNesting(urdf_xml, source);  // urdfdom's TinyXML recurses per nested element
  const urdf::ModelInterfaceSharedPtr model = robot::ParseUrdf(urdf_xml, source);
  CheckLinkDepth(*model, source);

  // Inertias: all invalid links at once, before MuJoCo sees one (it would reject them one per run).
  const std::vector<robot::InvalidInertia> invalid = InvalidInertias(*model);
  std::string inertia_warning;
  if (!invalid.empty()) {
    if (options.inertia == robot::InertiaPolicy::kError) {
      throw InputError(source + ": " + robot::DescribeInvalidInertias(invalid) +
                       "; fix them in the URDF, or set 'inertia: repair' in the robot metadata");
    }
    inertia_warning = source + ": " + robot::DescribeInvalidInertias(invalid) +
                      "; repaired to the nearest valid inertia (set 'inertia: error' in the robot "
                      "metadata to refuse such a URDF)";
  }

  // First pass: no servos, every geom may touch the floor. Compile it to read the joints' inertia
  // at qpos0 and find the bodies that rest on the floor.
  Emitter first(*model, source, options);
  const RobotMjcf draft = first.Run();
  const ModelPtr m = CompileMjcf(StandaloneRobotMjcf(draft), source);
  const DataPtr d = MakeData(*m);
  const int floor = IdOf(*m, mjOBJ_GEOM, "floor");
  m->geom_margin[floor] = options.floor_rest_tolerance_m;
  mj_kinematics(m.get(), d.get());
  mj_collision(m.get(), d.get());
  std::set<std::string> resting;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != floor && c.geom2 != floor) continue;
    resting.insert(NameOf(*m, mjOBJ_BODY, m->geom_bodyid[c.geom1 == floor ? c.geom2 : c.geom1]));
  }

  const std::vector<double> inertia = JointInertiaBound(*m, d.get());
  std::map<std::string, Servo> servos;
  for (const auto& name : draft.joint_names) {
    const int j = IdOf(*m, mjOBJ_JOINT, name);
    MANITOUR_DEMAND(j >= 0);
    const double m0 = std::max(inertia[m->jnt_dofadr[j]], 1e-6);
    const bool base = name == kBaseX || name == kBaseY || name == kBaseYaw;
    const double omega =
        2.0 * M_PI * (base ? options.base_servo_frequency_hz : options.servo_frequency_hz);
    servos[name] = Servo{m0 * omega * omega, 2.0 * options.damping_ratio * omega * m0};
  }

  Emitter second(*model, source, options);
  second.set_servos(std::move(servos));
  second.set_floor_resting(resting);
  RobotMjcf out = second.Run();
  out.floor_resting_bodies.assign(resting.begin(), resting.end());
  for (const auto& i : invalid) out.repaired_inertia_links.push_back(i.link);
  if (!inertia_warning.empty()) {
    out.warnings.push_back(inertia_warning);
    if (options.print_warnings) PrintWarningOnce(inertia_warning);
  }
  return out;
}

void ApplyModelInfo(const robot::ModelInfo& info, UrdfConversionOptions* options) {
  for (const auto& p : info.package_path) options->package_path.push_back(p.string());
  options->inertia = info.inertia;
}

RobotMjcf ConvertUrdfFile(const std::string& path, UrdfConversionOptions options) {
  if (options.urdf_dir.empty()) options.urdf_dir = fs::path(path).parent_path().string();
  return ConvertUrdf(ReadFile(path), path, options);
}

}  // namespace manitour::sim
