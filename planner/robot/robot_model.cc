#include "planner/robot/robot_model.h"

#include <urdf_model/model.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <string>

#include "planner/common/atomic_file.h"
#include "planner/common/demand.h"
#include "planner/common/error.h"
#include "planner/common/xml_depth.h"
#include "planner/robot/urdf_parse.h"

namespace manitour::robot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxJointRange = 1000.0;  // rad or m between a bounded joint's limits

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  double x, y, z, w;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return X;
}

bool IsMovable(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS ||
         type == urdf::Joint::PRISMATIC;
}

const char* TypeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

Joint VirtualJoint(const std::string& name, JointType type, const Eigen::Vector3d& axis,
                   double velocity) {
  Joint j;
  j.name = name;
  j.type = type;
  j.is_virtual_base = true;
  j.continuous = (type == JointType::kRevolute);
  j.lower = -kInf;
  j.upper = kInf;
  j.velocity = velocity;
  j.R_prev.setIdentity();
  j.p_prev.setZero();
  j.axis = axis;
  return j;
}

}  // namespace

RobotModel RobotModel::FromUrdfFile(const std::filesystem::path& path,
                                    const RobotModelOptions& options) {
  return FromUrdfString(ReadFile(path), options, path.string());
}

RobotModel RobotModel::FromUrdfString(const std::string& urdf_xml, const RobotModelOptions& options,
                                      const std::string& source_name) {
  const auto fail = [&](const std::string& message) {
    throw InputError(source_name + ": " + message);
  };
  if (!(options.base_limits.v_lin_mps > 0.0) || !(options.base_limits.w_radps > 0.0)) {
    fail("base velocity limits must be > 0");
  }
  CheckXmlNesting(urdf_xml, source_name);  // urdfdom's TinyXML recurses per nested element
  const urdf::ModelInterfaceSharedPtr urdf = ParseUrdf(urdf_xml, source_name);
  if (!urdf->getRoot()) fail("not a valid URDF: no root link");

  RobotModel model;
  model.name_ = urdf->getName();
  model.source_ = source_name;
  model.options_ = options;

  // Every link, parents first (breadth-first from the root).
  std::deque<urdf::LinkConstSharedPtr> queue{urdf->getRoot()};
  while (!queue.empty()) {
    const urdf::LinkConstSharedPtr link = queue.front();
    queue.pop_front();
    Link out;
    out.name = link->name;
    if (link->parent_joint) {
      const urdf::Joint& j = *link->parent_joint;
      out.parent = model.LinkIndex(j.parent_link_name);
      MANITOUR_DEMAND(out.parent >= 0);
      out.joint = j.name;
      out.X_PJ = ToIsometry(j.parent_to_joint_origin_transform);
      out.type = j.type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
      if (IsMovable(j.type)) {
        Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
        if (!(axis.norm() > 1e-9)) fail("joint '" + j.name + "' has a zero axis");
        out.axis = axis.normalized();
      }
    }
    model.links_.push_back(out);
    for (const urdf::LinkSharedPtr& child : link->child_links) queue.push_back(child);
  }

  model.tool_link_ = model.LinkIndex(options.tool_frame);
  if (model.tool_link_ < 0) {
    fail("unknown tool frame '" + options.tool_frame + "': no link of that name in robot '" +
         model.name_ + "'");
  }

  // Virtual planar base in front of the chain.
  if (!options.fixed_base) {
    model.joints_.push_back(VirtualJoint("base_x", JointType::kPrismatic, Eigen::Vector3d::UnitX(),
                                         options.base_limits.v_lin_mps));
    model.joints_.push_back(VirtualJoint("base_y", JointType::kPrismatic, Eigen::Vector3d::UnitY(),
                                         options.base_limits.v_lin_mps));
    model.joints_.push_back(VirtualJoint("base_yaw", JointType::kRevolute, Eigen::Vector3d::UnitZ(),
                                         options.base_limits.w_radps));
    model.num_base_ = 3;
  }

  // The path root → tool, then the chain joints along it with fixed transforms folded in.
  std::vector<int> path;
  for (int i = model.tool_link_; i > 0; i = model.links_[i].parent) path.push_back(i);
  std::reverse(path.begin(), path.end());
  Eigen::Isometry3d X_acc = Eigen::Isometry3d::Identity();  // since the last moving frame
  for (const int link_index : path) {
    Link& link = model.links_[link_index];
    const urdf::JointConstSharedPtr uj = urdf->getJoint(link.joint);
    MANITOUR_DEMAND(uj != nullptr);
    X_acc = X_acc * link.X_PJ;
    if (uj->type == urdf::Joint::FIXED) continue;
    if (!IsMovable(uj->type)) {
      fail(std::string("joint '") + uj->name + "' on the chain to '" + options.tool_frame +
           "' is " + TypeName(uj->type) + "; expected revolute, continuous, prismatic or fixed");
    }
    Joint j;
    j.name = uj->name;
    j.type = link.type;
    j.continuous = uj->type == urdf::Joint::CONTINUOUS;
    if (j.continuous) {
      j.lower = -kInf;
      j.upper = kInf;
    } else {
      if (!uj->limits) {
        fail(std::string(TypeName(uj->type)) + " joint '" + uj->name +
             "' has no <limit>; expected lower and upper position limits");
      }
      j.lower = uj->limits->lower;
      j.upper = uj->limits->upper;
      if (!(j.lower < j.upper)) {
        fail(std::string(TypeName(uj->type)) + " joint '" + uj->name +
             "' has no position range: expected lower < upper, found lower = " +
             std::to_string(j.lower) + ", upper = " + std::to_string(j.upper));
      }
      // Planners sample the range: it must be finite (a continuous joint is the unlimited kind).
      if (!(j.upper - j.lower <= kMaxJointRange)) {
        char found[96];
        std::snprintf(found, sizeof found, "lower = %g, upper = %g", j.lower, j.upper);
        fail(std::string(TypeName(uj->type)) + " joint '" + uj->name +
             "': expected limits at most " + std::to_string(static_cast<int>(kMaxJointRange)) +
             " apart, found " + found +
             " (a revolute joint without limits is type=\"continuous\")");
      }
    }
    if (uj->limits) {
      j.velocity = uj->limits->velocity;
      j.effort = uj->limits->effort;
    }
    if (!(j.velocity > 0.0) || !std::isfinite(j.velocity)) {
      fail("joint '" + uj->name +
           "' has no velocity limit: expected a finite <limit velocity> > 0");
    }
    j.R_prev = X_acc.linear();
    j.p_prev = X_acc.translation();
    j.axis = link.axis;
    link.q_index = static_cast<int>(model.joints_.size());
    model.joints_.push_back(j);
    X_acc.setIdentity();
  }
  if (model.num_q() == model.num_base_ && options.fixed_base) {
    fail("no revolute or prismatic joint between the root and '" + options.tool_frame + "'");
  }
  if (model.num_q() > kMaxDof) {
    fail("the chain has " + std::to_string(model.num_q()) + " joints; at most " +
         std::to_string(kMaxDof) + " are supported (kMaxDof, planner/robot/robot_model.h)");
  }
  model.R_tool_ = X_acc.linear();
  model.p_tool_ = X_acc.translation();
  for (const Joint& j : model.joints_) model.joint_names_.push_back(j.name);
  return model;
}

int RobotModel::JointIndex(const std::string& name) const {
  for (int i = 0; i < num_q(); ++i) {
    if (joints_[i].name == name) return i;
  }
  return -1;
}

int RobotModel::LinkIndex(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    if (links_[i].name == name) return i;
  }
  return -1;
}

Eigen::VectorXd RobotModel::lower_limits() const {
  Eigen::VectorXd v(num_q());
  for (int i = 0; i < num_q(); ++i) v[i] = joints_[i].lower;
  return v;
}

Eigen::VectorXd RobotModel::upper_limits() const {
  Eigen::VectorXd v(num_q());
  for (int i = 0; i < num_q(); ++i) v[i] = joints_[i].upper;
  return v;
}

Eigen::VectorXd RobotModel::velocity_limits() const {
  Eigen::VectorXd v(num_q());
  for (int i = 0; i < num_q(); ++i) v[i] = joints_[i].velocity;
  return v;
}

bool RobotModel::WithinLimits(const Eigen::Ref<const Eigen::VectorXd>& q, double tol) const {
  MANITOUR_DEMAND(q.size() == num_q());
  for (int i = 0; i < num_q(); ++i) {
    if (!std::isfinite(q[i])) return false;
    if (q[i] < joints_[i].lower - tol || q[i] > joints_[i].upper + tol) return false;
  }
  return true;
}

Eigen::VectorXd RobotModel::Neutral() const {
  Eigen::VectorXd q(num_q());
  for (int i = 0; i < num_q(); ++i) q[i] = std::clamp(0.0, joints_[i].lower, joints_[i].upper);
  return q;
}

}  // namespace manitour::robot
