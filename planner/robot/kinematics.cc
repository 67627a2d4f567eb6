#include "planner/robot/kinematics.h"

#include <cmath>

#include "planner/common/demand.h"

namespace manitour::robot {
namespace {

// Rotation by `angle` about unit `axis`, with a fast path for the coordinate axes (the common
// case).
Eigen::Matrix3d AxisRotation(const Eigen::Vector3d& axis, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  Eigen::Matrix3d R;
  if (axis.x() == 0.0 && axis.y() == 0.0) {
    const double sz = axis.z() > 0 ? s : -s;
    R << c, -sz, 0, sz, c, 0, 0, 0, 1;
    return R;
  }
  const double t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

// Walks the chain; fills axis_W/origin_W and X_WT.
void Chain(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
           KinematicsData* data) {
  const int n = model.num_q();
  MANITOUR_DEMAND(q.size() == n);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const std::vector<Joint>& joints = model.joints();
  for (int i = 0; i < n; ++i) {
    const Joint& j = joints[i];
    p += R * j.p_prev;
    R = R * j.R_prev;
    const Eigen::Vector3d a = R * j.axis;
    data->axis_W.col(i) = a;
    data->origin_W.col(i) = p;
    if (j.type == JointType::kRevolute) {
      R = R * AxisRotation(j.axis, q[i]);
    } else {
      p += a * q[i];
    }
  }
  data->X_WT.translation() = p + R * model.p_last_tool();
  data->X_WT.linear() = R * model.R_last_tool();
}

}  // namespace

KinematicsData::KinematicsData(const RobotModel& model)
    : X_WL(model.links().size(), Eigen::Isometry3d::Identity()),
      axis_W(3, model.num_q()),
      origin_W(3, model.num_q()) {
  axis_W.setZero();
  origin_W.setZero();
}

Eigen::Isometry3d BasePose(double x, double y, double yaw) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = AxisRotation(Eigen::Vector3d::UnitZ(), yaw);
  X.translation() = Eigen::Vector3d(x, y, 0.0);
  return X;
}

void ForwardKinematics(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData* data) {
  MANITOUR_DEMAND(q.size() == model.num_q());
  const std::vector<Link>& links = model.links();
  MANITOUR_DEMAND(data->X_WL.size() == links.size());
  data->X_WL[0] =
      model.num_base_joints() == 3 ? BasePose(q[0], q[1], q[2]) : Eigen::Isometry3d::Identity();
  for (std::size_t i = 1; i < links.size(); ++i) {
    const Link& link = links[i];
    Eigen::Isometry3d X = data->X_WL[link.parent] * link.X_PJ;
    if (link.q_index >= 0) {
      const double v = q[link.q_index];
      if (link.type == JointType::kRevolute) {
        X.linear() = X.linear() * AxisRotation(link.axis, v);
      } else {
        X.translation() += X.linear() * (link.axis * v);
      }
    }
    data->X_WL[i] = X;
  }
  data->X_WT = data->X_WL[model.tool_link()];
}

const Eigen::Isometry3d& ToolPose(const RobotModel& model,
                                  const Eigen::Ref<const Eigen::VectorXd>& q,
                                  KinematicsData* data) {
  Chain(model, q, data);
  return data->X_WT;
}

void ToolJacobian(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                  KinematicsData* data, Jacobian* J) {
  Chain(model, q, data);
  const int n = model.num_q();
  J->resize(6, n);
  const Eigen::Vector3d p_WT = data->X_WT.translation();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a = data->axis_W.col(i);
    if (model.joints()[i].type == JointType::kRevolute) {
      J->col(i).head<3>() = a.cross(p_WT - data->origin_W.col(i));
      J->col(i).tail<3>() = a;
    } else {
      J->col(i).head<3>() = a;
      J->col(i).tail<3>().setZero();
    }
  }
}

}  // namespace manitour::robot
