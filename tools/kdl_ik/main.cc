// manitour-kdl-ik: KDL's ChainIkSolverPos_LMA on a chain and targets given by `manitour bench ik`,
// in its own process. Debian 12's libompl.so.16 exports an instantiation of
// Eigen::JacobiSVD<MatrixXd>::allocate built with another Eigen layout; in a process that loads
// OMPL first (manitour), it interposes KDL's own and KDL's LMA aborts in JacobiSVD::matrixU(). This
// program links KDL and not OMPL.
//
// Reads one JSON object on stdin:
//   {"joints": [{"R": [9, row-major], "p": [3], "axis": [3], "prismatic": bool, "lower": x,
//                "upper": x}...],          the origin of each joint in its parent, then the joint
//    "tool": {"R": [9], "p": [3]},          the tool frame in the last joint's
//    "attempts": n, "seed": s, "init": [dof],  first start, then uniform restarts within limits
//    "goals": [{"R": [9], "p": [3]}...], "fk_q": [dof]}
// Writes {"times_us": [...], "ok": [0/1...], "fk_p": [3]} (FK of fk_q) on stdout. Success: LMA
// converged within the joint limits. Exit 2 with a message on stderr for bad input.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

namespace {

using nlohmann::json;

KDL::Frame Frame(const json& j) {
  const std::vector<double> R = j.at("R").get<std::vector<double>>();
  const std::vector<double> p = j.at("p").get<std::vector<double>>();
  if (R.size() != 9 || p.size() != 3) throw std::runtime_error("a frame needs R[9] and p[3]");
  return KDL::Frame(KDL::Rotation(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]),
                    KDL::Vector(p[0], p[1], p[2]));
}

struct Limits {
  double lower, upper;
};

int Run() {
  const json in = json::parse(std::cin);
  KDL::Chain chain;
  std::vector<Limits> limits;
  for (const json& j : in.at("joints")) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), Frame(j)));
    const std::vector<double> a = j.at("axis").get<std::vector<double>>();
    if (a.size() != 3) throw std::runtime_error("a joint axis needs 3 numbers");
    const auto type = j.at("prismatic").get<bool>() ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
    chain.addSegment(
        KDL::Segment(KDL::Joint("j", KDL::Vector::Zero(), KDL::Vector(a[0], a[1], a[2]), type),
                     KDL::Frame::Identity()));
    // JSON has no infinity: an unbounded joint is given as null.
    const auto bound = [&](const char* key, double none) {
      return j.at(key).is_null() ? none : j.at(key).get<double>();
    };
    limits.push_back({bound("lower", -INFINITY), bound("upper", INFINITY)});
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), Frame(in.at("tool"))));
  const int dof = static_cast<int>(chain.getNrOfJoints());
  const std::vector<double> init = in.at("init").get<std::vector<double>>();
  const std::vector<double> fk_q = in.at("fk_q").get<std::vector<double>>();
  if (static_cast<int>(init.size()) != dof || static_cast<int>(fk_q.size()) != dof)
    throw std::runtime_error("init and fk_q need one value per joint");
  const int attempts = in.at("attempts").get<int>();
  std::mt19937_64 rng(in.at("seed").get<uint64_t>());

  Eigen::Matrix<double, 6, 1> L = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA lma(chain, L);
  KDL::ChainFkSolverPos_recursive fk(chain);
  json times = json::array(), ok = json::array();
  KDL::JntArray q_init(dof), q_out(dof);
  for (const json& g : in.at("goals")) {
    const KDL::Frame goal = Frame(g);
    const auto t0 = std::chrono::steady_clock::now();
    bool good = false;
    for (int a = 0; a < attempts && !good; ++a) {
      for (int i = 0; i < dof; ++i) {
        const Limits& l = limits[static_cast<size_t>(i)];
        q_init(i) = a == 0 ? init[static_cast<size_t>(i)]
                           : std::uniform_real_distribution<double>(
                                 std::isfinite(l.lower) ? l.lower : -2.0,
                                 std::isfinite(l.upper) ? l.upper : 2.0)(rng);
      }
      if (lma.CartToJnt(q_init, goal, q_out) < 0) continue;
      good = true;
      for (int i = 0; i < dof; ++i) {
        const Limits& l = limits[static_cast<size_t>(i)];
        if (q_out(i) < l.lower || q_out(i) > l.upper) good = false;
      }
    }
    times.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    ok.push_back(good ? 1 : 0);
  }
  KDL::JntArray qk(dof);
  for (int i = 0; i < dof; ++i) qk(i) = fk_q[static_cast<size_t>(i)];
  KDL::Frame f;
  fk.JntToCart(qk, f);
  std::cout << json({{"times_us", times}, {"ok", ok}, {"fk_p", {f.p.x(), f.p.y(), f.p.z()}}}).dump()
            << "\n";
  return 0;
}

}  // namespace

int main() {
  try {
    return Run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manitour-kdl-ik: bad input on stdin: %s\n", e.what());
    return 2;
  }
}
