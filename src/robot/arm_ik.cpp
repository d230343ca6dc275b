#include "cutpour/robot/arm_ik.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cutpour/errors.hpp"

namespace cutpour {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEps = 1e-9;

Mat3 rot_x(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
}
Mat3 rot_y(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix();
}
Mat3 rot_z(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}

/// How far q lies outside [lower, upper] (0 inside).
double excess(double q, double lower, double upper) {
  return q < lower ? lower - q : (q > upper ? q - upper : 0.0);
}

/// The representative of angle q (mod 2 pi) inside [lower, upper] nearest `prefer`, or the one
/// with the smallest excess when none is inside.
double fit_angle(double q, double lower, double upper, double prefer) {
  double best = q, best_excess = INFINITY, best_dist = INFINITY;
  for (int k = -1; k <= 1; ++k) {
    const double c = q + 2 * kPi * k;
    const double e = excess(c, lower, upper), d = std::abs(c - prefer);
    if (e < best_excess - kEps || (e < best_excess + kEps && d < best_dist)) {
      best = c, best_excess = e, best_dist = d;
    }
  }
  return best;
}

/// The representative of angle q nearest `near` (continuous joints).
double nearest_turn(double q, double near) {
  return near + wrap_angle(q - near);
}

void require(bool ok, Arm arm, const std::string& what) {
  if (!ok)
    throw InputError(
        fmt::format("{} arm: not a PR2-like arm for the analytic IK: {}", arm_name(arm), what));
}

}  // namespace

std::string_view arm_name(Arm arm) {
  return arm == Arm::Left ? "left" : "right";
}
std::string_view arm_prefix(Arm arm) {
  return arm == Arm::Left ? "l" : "r";
}
Arm other_arm(Arm arm) {
  return arm == Arm::Left ? Arm::Right : Arm::Left;
}

struct ArmIk::Candidate {
  ArmJoints q;
  double violation = INFINITY;  // summed limit excess; 0 for a valid solution
};

ArmIk::ArmIk(const RobotModel& model, Arm arm, const std::string& tip) : arm_(arm), tip_link_(tip) {
  const std::string p(arm_prefix(arm));
  const std::vector<int> to_wrist = model.chain(base_link_, p + "_wrist_roll_link");
  const std::vector<int> to_tip = model.chain(p + "_wrist_roll_link", tip);
  // Fold fixed joints into the origin of the next moving joint.
  std::vector<const Joint*> moving;
  std::vector<Pose> origins;
  Pose pending = Pose::Identity();
  for (int ji : to_wrist) {
    const Joint& j = model.joints()[ji];
    if (!j.moves()) {
      pending = pending * j.origin;
      continue;
    }
    require(j.mimic_of < 0 && j.type != JointType::Prismatic, arm,
            fmt::format("joint '{}' is not revolute", j.name));
    moving.push_back(&j);
    origins.push_back(pending * j.origin);
    pending = Pose::Identity();
  }
  require(moving.size() == 7, arm,
          fmt::format("{} moving joints to the wrist, 7 expected", moving.size()));
  require(pending.isApprox(Pose::Identity()), arm, "fixed offset after the wrist roll joint");
  const Vec3 axes[7] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX(), Vec3::UnitY(),
                        Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitX()};
  for (int i = 0; i < 7; ++i) {
    require(moving[i]->axis.isApprox(axes[i], 1e-9), arm,
            fmt::format("joint '{}' has an unexpected axis", moving[i]->name));
    require(origins[i].linear().isApprox(Mat3::Identity(), 1e-9), arm,
            fmt::format("joint '{}' origin is rotated", moving[i]->name));
    const Vec3 t = origins[i].translation();
    if (i > 0) {
      const bool along_x = std::abs(t.y()) < kEps && std::abs(t.z()) < kEps && t.x() >= 0;
      const bool zero = t.norm() < kEps;
      require((i == 1 || i == 3 || i == 5) ? along_x : zero, arm,
              fmt::format("joint '{}' origin is not where the analytic IK expects it",
                          moving[i]->name));
    }
    position_index_[i] = moving[i]->index;
    continuous_[i] = moving[i]->type == JointType::Continuous;
    lower_[i] = moving[i]->lower;
    upper_[i] = moving[i]->upper;
  }
  require(
      !continuous_[0] && !continuous_[1] && !continuous_[2] && !continuous_[3] && !continuous_[5],
      arm, "only forearm roll and wrist roll may be continuous");
  shoulder_ = origins[0].translation();
  lift_offset_ = origins[1].translation().x();
  upper_arm_ = origins[3].translation().x();
  forearm_ = origins[5].translation().x();
  require(upper_arm_ > kEps && forearm_ > kEps, arm, "zero link length");
  wrist_T_tip_ = model.chain_pose(to_tip, model.neutral_positions());
  for (int ji : to_tip)
    require(!model.joints()[ji].moves(), arm,
            fmt::format("tip '{}' is not fixed to the wrist", tip));
}

Pose ArmIk::forward(const ArmJoints& q) const {
  Pose p = Pose::Identity();
  p.translation() = shoulder_;
  p.linear() = rot_z(q[0]);
  p = p * Eigen::Translation3d(lift_offset_, 0, 0) * Eigen::AngleAxisd(q[1], Vec3::UnitY()) *
      Eigen::AngleAxisd(q[2], Vec3::UnitX()) * Eigen::Translation3d(upper_arm_, 0, 0) *
      Eigen::AngleAxisd(q[3], Vec3::UnitY()) * Eigen::AngleAxisd(q[4], Vec3::UnitX()) *
      Eigen::Translation3d(forearm_, 0, 0) * Eigen::AngleAxisd(q[5], Vec3::UnitY()) *
      Eigen::AngleAxisd(q[6], Vec3::UnitX());
  return p * wrist_T_tip_;
}

ArmJoints ArmIk::extract(const JointPositions& q) const {
  ArmJoints a;
  for (int i = 0; i < 7; ++i) a[i] = q[position_index_[i]];
  return a;
}

void ArmIk::insert(const ArmJoints& arm_q, JointPositions* q) const {
  for (int i = 0; i < 7; ++i) (*q)[position_index_[i]] = arm_q[i];
}

bool ArmIk::within_limits(const ArmJoints& q, double tolerance) const {
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(q[i])) return false;
    if (!continuous_[i] && (q[i] < lower_[i] - tolerance || q[i] > upper_[i] + tolerance))
      return false;
  }
  return true;
}

int ArmIk::candidates_at(double pan, const Vec3& w, const Mat3& r, const ArmJoints& seed,
                         Candidate* out) const {
  const double c1 = std::cos(pan), s1 = std::sin(pan);
  // Wrist centre in the frame of the shoulder lift joint (after the pan rotation).
  const double vx = c1 * w.x() + s1 * w.y() - lift_offset_;
  const double vy = -s1 * w.x() + c1 * w.y();
  const double vz = w.z();
  const double l1 = upper_arm_, l2 = forearm_;
  const double c4 = (vx * vx + vy * vy + vz * vz - l1 * l1 - l2 * l2) / (2 * l1 * l2);
  if (c4 > 1 + 1e-12 || c4 < -1 - 1e-12) return 0;  // the wrist is out of reach at this pan
  const double q4 = -std::acos(std::clamp(c4, -1.0, 1.0));
  const double ux = l1 + l2 * std::cos(q4), uz = -l2 * std::sin(q4);
  double roll[2];
  int rolls;
  if (uz < 1e-9) {  // straight elbow: the upper-arm roll is free, keep the seed's
    roll[0] = seed[2];
    rolls = 1;
  } else {
    const double s3 = -vy / uz;
    if (s3 > 1 + 1e-12 || s3 < -1 - 1e-12) return 0;
    const double a = std::asin(std::clamp(s3, -1.0, 1.0));
    roll[0] = a, roll[1] = kPi - a;
    rolls = 2;
  }
  int n = 0;
  for (int b = 0; b < rolls; ++b) {
    Candidate& c = out[n];
    ArmJoints& q = c.q;
    q[0] = pan;
    q[2] = fit_angle(roll[b], lower_[2], upper_[2], seed[2]);
    q[3] = q4;
    const double zp = std::cos(q[2]) * uz;
    q[1] = wrap_angle(std::atan2(zp, ux) - std::atan2(vz, vx));
    double violation = excess(q[1], lower_[1], upper_[1]) + excess(q[2], lower_[2], upper_[2]) +
                       excess(q[3], lower_[3], upper_[3]) + excess(q[0], lower_[0], upper_[0]);
    if (violation > 0) {  // no need for the wrist: this candidate is out already
      c.violation = violation;
      ++n;
      continue;
    }
    // Spherical wrist: M = Rx(q5) Ry(q6) Rx(q7).
    const Mat3 m = (rot_z(q[0]) * rot_y(q[1]) * rot_x(q[2]) * rot_y(q[3])).transpose() * r;
    const double flex = std::acos(std::clamp(m(0, 0), -1.0, 1.0));
    // Of the two wrist flex signs take the one inside the limits (the PR2's is <= 0).
    const double q6 =
        excess(-flex, lower_[5], upper_[5]) <= excess(flex, lower_[5], upper_[5]) ? -flex : flex;
    const double sb = std::sin(q6);
    if (std::abs(sb) > 1e-9) {
      q[4] = std::atan2(m(1, 0) / sb, -m(2, 0) / sb);
      q[6] = std::atan2(m(0, 1) / sb, m(0, 2) / sb);
    } else {  // straight wrist: only the sum of the two rolls matters
      q[4] = seed[4];
      q[6] = std::atan2(m(2, 1), m(1, 1)) - q[4];
    }
    q[5] = q6;
    for (int i : {4, 6}) {
      q[i] = continuous_[i] ? nearest_turn(q[i], seed[i])
                            : fit_angle(q[i], lower_[i], upper_[i], seed[i]);
      if (!continuous_[i]) violation += excess(q[i], lower_[i], upper_[i]);
    }
    violation += excess(q[5], lower_[5], upper_[5]);
    c.violation = violation;
    ++n;
  }
  return n;
}

std::optional<ArmJoints> ArmIk::solve(const Pose& torso_T_tip, const ArmJoints& seed_in,
                                      const IkOptions& options) const {
  require_finite(torso_T_tip, fmt::format("IK target of the {} arm", arm_name(arm_)));
  if (!seed_in.allFinite())
    throw InputError(fmt::format("IK seed of the {} arm has a non-finite value", arm_name(arm_)));
  if (!(options.pan_step > 0) || !(options.tolerance > 0) || !(options.timeout_s >= 0))
    throw InputError("IK options: step, tolerance and timeout must be positive");
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.timeout_s));

  ArmJoints seed = seed_in;
  for (int i = 0; i < 7; ++i)
    if (!continuous_[i]) seed[i] = std::clamp(seed[i], lower_[i], upper_[i]);
  const Pose torso_T_wrist = torso_T_tip * wrist_T_tip_.inverse();
  const Vec3 w = torso_T_wrist.translation() - shoulder_;
  const Mat3 r = torso_T_wrist.linear();

  auto verified = [&](const ArmJoints& q) {
    const Pose reached = forward(q);
    return within_limits(q) && translation_distance(reached, torso_T_tip) <= options.tolerance &&
           rotation_distance(reached, torso_T_tip) <= options.tolerance;
  };
  // Pans at which the elbow can reach the wrist, sampled at least 16 times per interval so
  // that the narrow intervals of a nearly straight arm are not stepped over.
  std::vector<double> pans;
  pans.reserve(512);
  for (const auto& [from, to] : reachable_pans(w)) {
    const int n = std::max(16, static_cast<int>(std::ceil((to - from) / options.pan_step)));
    for (int i = 0; i <= n; ++i) pans.push_back(from + (to - from) * i / n);
    if (from < seed[0] && seed[0] < to) pans.push_back(seed[0]);  // the seed's own pan first
  }
  std::sort(pans.begin(), pans.end());
  // Visit them outward from the seed's pan.
  size_t up = std::lower_bound(pans.begin(), pans.end(), seed[0]) - pans.begin();
  size_t down = up;  // pans[down - 1] is the next one below
  Candidate c[2];
  std::optional<ArmJoints> best;
  double best_d = INFINITY, near_miss_pan = NAN, near_miss = INFINITY,
         near_miss_step = options.pan_step;
  int after_first = 0;
  constexpr int kWindow = 8;  // samples examined past the first solution, for the nearest one
  for (int visited = 0; up < pans.size() || down > 0; ++visited) {
    if ((visited & 15) == 15 && Clock::now() > deadline) break;
    const bool take_up =
        down == 0 || (up < pans.size() && pans[up] - seed[0] <= seed[0] - pans[down - 1]);
    const size_t at = take_up ? up++ : --down;
    const int n = candidates_at(pans[at], w, r, seed, c);
    for (int i = 0; i < n; ++i) {
      if (c[i].violation > 0) {
        if (c[i].violation < near_miss) {
          near_miss = c[i].violation, near_miss_pan = pans[at];
          near_miss_step = std::max(at + 1 < pans.size() ? pans[at + 1] - pans[at] : 0.0,
                                    at > 0 ? pans[at] - pans[at - 1] : 0.0);
        }
        continue;
      }
      const double d = (c[i].q - seed).squaredNorm();
      if (d < best_d && verified(c[i].q) && (!options.accept || options.accept(c[i].q)))
        best = c[i].q, best_d = d;
    }
    if (best && ++after_first > kWindow) break;
  }
  if (best) return best;
  // Feasible pans between two samples: search around the nearest miss finely.
  if (std::isfinite(near_miss)) {
    const int fine = 64;
    for (int k = -fine; k <= fine; ++k) {
      const double pan =
          std::clamp(near_miss_pan + k * near_miss_step / fine, lower_[0], upper_[0]);
      const int n = candidates_at(pan, w, r, seed, c);
      for (int i = 0; i < n; ++i) {
        const double d = (c[i].q - seed).squaredNorm();
        if (c[i].violation == 0 && d < best_d && verified(c[i].q) &&
            (!options.accept || options.accept(c[i].q)))
          best = c[i].q, best_d = d;
      }
    }
  }
  return best;
}

std::vector<std::pair<double, double>> ArmIk::reachable_pans(const Vec3& w) const {
  // Distance from the lift axis to the wrist: d^2 = |w|^2 + a^2 - 2 a rho cos(pan - psi);
  // the elbow reaches d in [d(lower elbow limit), d(upper elbow limit)].
  const double a = lift_offset_, l1 = upper_arm_, l2 = forearm_;
  const double rho = std::hypot(w.x(), w.y()), psi = std::atan2(w.y(), w.x());
  const double big_a = w.squaredNorm() + a * a, big_b = 2 * a * rho;
  const double d2_max = l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(upper_[3]);
  const double d2_min = l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(lower_[3]);
  std::vector<std::pair<double, double>> out;
  if (big_b < 1e-12) {  // the wrist is on the pan axis: every pan or none
    if (big_a <= d2_max + 1e-12 && big_a >= d2_min - 1e-12) out.emplace_back(lower_[0], upper_[0]);
    return out;
  }
  const double k_lo = (big_a - d2_max) / big_b, k_hi = (big_a - d2_min) / big_b;
  if (k_lo > 1 + 1e-12 || k_hi < -1 - 1e-12) return out;
  const double widest = std::acos(std::clamp(k_lo, -1.0, 1.0));
  const double narrowest = std::acos(std::clamp(k_hi, -1.0, 1.0));
  for (int side : {-1, 1}) {
    const double from = side > 0 ? psi + narrowest : psi - widest;
    const double to = side > 0 ? psi + widest : psi - narrowest;
    for (int k = -1; k <= 1; ++k) {
      const double f = std::max(from + 2 * kPi * k, lower_[0]),
                   t = std::min(to + 2 * kPi * k, upper_[0]);
      if (f <= t) out.emplace_back(f, t);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace cutpour
