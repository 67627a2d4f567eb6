#pragma once
/// @file
/// Checks and repairs of a link's mass properties before a physics engine sees them. Robot makers'
/// URDFs often carry tensors no rigid body has: principal moments that violate the triangle
/// inequality A + B >= C (MuJoCo 2.2.2 rejects them: "inertia must satisfy A + B >= C"), negative
/// or zero moments, a zero mass. manitour checks every link at once and, per the robot metadata's
/// `inertia` policy (model_info.h), repairs them with one warning or rejects them with one error
/// that names every invalid link.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace manitour::robot {

/// What to do with invalid inertias (robot metadata key `inertia`).
enum class InertiaPolicy {
  kRepair,  ///< replace each by the nearest valid one, one warning naming every repaired link
  kError,   ///< one InputError naming every invalid link
};

/// "repair" | "error".
const char* ToString(InertiaPolicy policy);

/// Smallest mass (kg) and principal moment (kg·m²) given to a physics engine: a link without an
/// inertial (a pure frame) gets these, and repaired moments are at least kMinMoment.
inline constexpr double kMinMass = 1e-4;
inline constexpr double kMinMoment = 1e-8;

/// Mass properties of one link as a physics engine takes them: the mass, the principal moments
/// about the centre of mass, and the principal axes (columns of a proper rotation, in the frame
/// the tensor was given in).
struct PrincipalInertia {
  double mass_kg = kMinMass;
  Eigen::Vector3d moments = Eigen::Vector3d::Constant(kMinMoment);  ///< ascending, kg·m²
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};

/// What is wrong with a mass and a symmetric inertia tensor (kg, kg·m², about the centre of mass):
/// "" when a rigid body can have them (finite, mass > 0, principal moments > 0 and A + B >= C up to
/// a relative 1e-9), else one short phrase, e.g. "principal moments 0.001, 0.001, 0.005 violate
/// A + B >= C" or "mass 0 kg is not > 0".
std::string InertiaProblem(double mass_kg, const Eigen::Matrix3d& I);

/// The principal decomposition of (mass, I). When InertiaProblem is not empty, the nearest valid
/// one: a mass <= 0 or not finite becomes kMinMass; non-finite tensor entries become 0; the
/// principal moments (eigenvalues) are clamped to >= kMinMoment and then projected onto
/// A + B >= C (the largest moment lowered and the two others raised by the same amount, which is
/// the nearest point in the Frobenius norm, with a relative margin of 1e-6 so that rounding keeps
/// it valid). Valid inputs only get moments below kMinMoment raised to it.
PrincipalInertia PrincipalInertiaOf(double mass_kg, const Eigen::Matrix3d& I);

/// One link whose inertia was invalid: its name and InertiaProblem().
struct InvalidInertia {
  std::string link;
  std::string problem;
};

/// "invalid inertia on 4 links (link_a: …; link_b: …)": the message of the one warning or error.
std::string DescribeInvalidInertias(const std::vector<InvalidInertia>& invalid);

}  // namespace manitour::robot
