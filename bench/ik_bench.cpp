#include "ik_bench.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

#include "cutpour/errors.hpp"
#include "cutpour/progress.hpp"
#include "cutpour/robot/arm_ik.hpp"
#include "stats.hpp"

namespace cutpour::bench {
namespace {

/// The KDL chain of our model, built the way kdl_parser builds it from URDF.
KDL::Chain kdl_chain(const RobotModel& model, const std::vector<int>& joints) {
  KDL::Chain chain;
  for (int ji : joints) {
    const Joint& j = model.joints()[ji];
    const Pose& o = j.origin;
    const Quat q(o.linear());
    const KDL::Frame f(KDL::Rotation::Quaternion(q.x(), q.y(), q.z(), q.w()),
                       KDL::Vector(o.translation().x(), o.translation().y(), o.translation().z()));
    const KDL::Vector axis = f.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    KDL::Joint kj = j.moves() ? KDL::Joint(j.name, f.p, axis, KDL::Joint::RotAxis)
                              : KDL::Joint(j.name, KDL::Joint::None);
    chain.addSegment(KDL::Segment(model.links()[j.child_link].name, kj, f));
  }
  return chain;
}

Pose to_pose(const KDL::Frame& f) {
  double x, y, z, w;
  f.M.GetQuaternion(x, y, z, w);
  return make_pose(Vec3(f.p.x(), f.p.y(), f.p.z()), Quat(w, x, y, z));
}

nlohmann::json summary(const std::vector<double>& times_us, int successes) {
  const Summary s = summarize(times_us);
  return {{"success_rate", double(successes) / times_us.size()},
          {"mean_us", s.mean},
          {"median_us", s.median},
          {"max_us", s.max}};
}

}  // namespace

nlohmann::json run_ik_bench(const RobotModel& model, const IkBenchOptions& options) {
  if (options.samples < 1 || options.samples > 10'000'000)
    throw InputError(
        fmt::format("bench ik: --samples {} is not in [1, 10000000]", options.samples));
  const ArmIk ik(model, Arm::Right, "r_wrist_roll_link");
  const std::vector<int> joints = model.chain(ik.base_link(), ik.tip_link());

  // Random configurations within limits (continuous joints in [-pi, pi]) and the nominal seed.
  std::mt19937_64 rng(options.seed);
  ArmJoints lo = ik.lower(), hi = ik.upper(), nominal;
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(lo[i])) lo[i] = -M_PI, hi[i] = M_PI;
    nominal[i] = (lo[i] + hi[i]) / 2;
  }
  std::vector<Pose> targets(options.samples);
  for (Pose& t : targets) {
    ArmJoints q;
    for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(lo[i], hi[i])(rng);
    t = ik.forward(q);
  }

  IkOptions ik_options;
  ik_options.tolerance = options.tolerance;
  ik_options.timeout_s = options.timeout_s;
  // Progress on a terminal: our solves, then KDL's (outside the timed calls).
  const long solves = static_cast<long>(targets.size()) * (options.run_kdl ? 2 : 1);
  Progress progress("bench ik", solves);
  std::vector<double> ours_us(targets.size());
  int ours_ok = 0;
  for (size_t s = 0; s < targets.size(); ++s) {
    if (s % 256 == 0) progress.update(static_cast<long>(s), "ours");
    const Stopwatch clock;
    const std::optional<ArmJoints> q = ik.solve(targets[s], nominal, ik_options);
    ours_us[s] = clock.us();
    // solve() verifies by FK; checked again here so that the benchmark trusts nothing.
    if (q && ik.within_limits(*q) &&
        translation_distance(ik.forward(*q), targets[s]) <= options.tolerance &&
        rotation_distance(ik.forward(*q), targets[s]) <= options.tolerance) {
      ++ours_ok;
    }
  }
  nlohmann::json result = {{"samples", options.samples},
                           {"tolerance", options.tolerance},
                           {"timeout_ms", options.timeout_s * 1e3},
                           {"chain", ik.base_link() + " -> " + ik.tip_link()},
                           {"ours", summary(ours_us, ours_ok)}};
  if (!options.run_kdl) return result;

  // KDL the TRAC-IK way: NR_JL with one iteration per call, repeated from the last result
  // until it converges or the time budget runs out.
  const KDL::Chain chain = kdl_chain(model, joints);
  const unsigned n = chain.getNrOfJoints();
  KDL::JntArray q_min(n), q_max(n), seed(n), q(n), result_q(n);
  for (unsigned i = 0; i < n; ++i) {
    const bool continuous = !std::isfinite(ik.lower()[i]);
    q_min(i) = continuous ? std::numeric_limits<float>::lowest() : ik.lower()[i];
    q_max(i) = continuous ? std::numeric_limits<float>::max() : ik.upper()[i];
    seed(i) = nominal[i];
  }
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIkSolverVel_pinv vel(chain);
  KDL::ChainIkSolverPos_NR_JL solver(chain, q_min, q_max, fk, vel, 1, options.tolerance);
  std::vector<double> kdl_us(targets.size());
  int kdl_ok = 0;
  for (size_t s = 0; s < targets.size(); ++s) {
    if (s % 256 == 0) progress.update(static_cast<long>(targets.size() + s), "KDL");
    const Quat tq(targets[s].linear());
    const Vec3& tp = targets[s].translation();
    const KDL::Frame goal(KDL::Rotation::Quaternion(tq.x(), tq.y(), tq.z(), tq.w()),
                          KDL::Vector(tp.x(), tp.y(), tp.z()));
    result_q = seed;
    int rc;
    const Stopwatch clock;
    do {
      q = result_q;
      rc = solver.CartToJnt(q, goal, result_q);
    } while (rc < 0 && clock.seconds() < options.timeout_s);
    kdl_us[s] = clock.us();
    if (rc >= 0) ++kdl_ok;
  }
  result["kdl"] = summary(kdl_us, kdl_ok);
  result["kdl"]["solver"] = "KDL 1.5 ChainIkSolverPos_NR_JL, 1 iteration per call, repeated";
  const double ratio =
      result["kdl"]["mean_us"].get<double>() / result["ours"]["mean_us"].get<double>();
  result["speedup_mean"] = ratio;
  // Sanity: our FK agrees with KDL's on the same chain (a model error would show here).
  KDL::Frame f;
  KDL::JntArray mid(n);
  for (unsigned i = 0; i < n; ++i) mid(i) = nominal[i] + 0.1 * i;
  fk.JntToCart(mid, f);
  ArmJoints mq;
  for (unsigned i = 0; i < n; ++i) mq[i] = mid(i);
  result["fk_agreement_m"] = translation_distance(to_pose(f), ik.forward(mq));
  return result;
}

}  // namespace cutpour::bench
