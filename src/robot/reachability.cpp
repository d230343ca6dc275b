#include "cutpour/robot/reachability.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "cutpour/errors.hpp"
#include "cutpour/text_file.hpp"

namespace cutpour {
namespace {

constexpr const char* kMagic = "cutpour-reachability 1";
constexpr int kMaxCells = 200;  // per axis: a file asking for more is malformed

Mat3 rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

/// Mid-limit seed (0 for a continuous joint): the IK's search starts in the middle.
ArmJoints middle_of(const ArmIk& ik) {
  ArmJoints q;
  for (int i = 0; i < 7; ++i) {
    const double lo = ik.lower()[i], hi = ik.upper()[i];
    q[i] = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
  }
  return q;
}

}  // namespace

const std::vector<Mat3>& ReachabilityMap::orientations() {
  static const std::vector<Mat3> all = [] {
    constexpr double q = std::numbers::pi / 4;
    const std::pair<double, double> pointing[] = {
        // (yaw, pitch): pitch > 0 points down
        {0, 0}, {q, 0}, {-q, 0}, {2 * q, 0}, {-2 * q, 0}, {0, q}, {0, 2 * q}};
    std::vector<Mat3> out;
    for (const auto& [yaw, pitch] : pointing)
      for (double roll : {0.0, 2 * q}) out.push_back(rpy(roll, pitch, yaw));
    return out;
  }();
  return all;
}

std::uint16_t ReachabilityMap::solve_cell(const ArmIk& ik, const Vec3& centre) {
  const ArmJoints seed = middle_of(ik);
  std::uint16_t mask = 0;
  const std::vector<Mat3>& rs = orientations();
  for (size_t n = 0; n < rs.size(); ++n) {
    Pose target = Pose::Identity();
    target.linear() = rs[n];
    target.translation() = centre;
    if (ik.solve(target, seed)) mask |= static_cast<std::uint16_t>(1u << n);
  }
  return mask;
}

ReachabilityMap ReachabilityMap::compute(const ArmIk& ik, double cell, double reach, int threads) {
  if (!(cell >= 0.005 && cell <= 0.5) || !(reach > 0 && reach <= 3))
    throw InputError(fmt::format("reachability: cell {} m, reach {} m", cell, reach));
  ReachabilityMap map;
  map.arm = ik.arm();
  map.cell = cell;
  const int half = static_cast<int>(std::ceil(reach / cell));
  const Vec3 shoulder = ik.shoulder();
  map.origin = shoulder - cell * Vec3::Constant(half);
  map.dims = Eigen::Vector3i::Constant(2 * half + 1);
  map.masks.assign(map.dims.prod(), 0);
  // Each thread takes every threads-th slab of constant i: the result does not depend on the
  // number of threads.
  const auto work = [&](int first) {
    for (int i = first; i < map.dims.x(); i += threads)
      for (int j = 0; j < map.dims.y(); ++j)
        for (int k = 0; k < map.dims.z(); ++k) {
          const Vec3 c = map.centre(i, j, k);
          if ((c - shoulder).norm() > reach) continue;
          map.masks[(i * map.dims.y() + j) * map.dims.z() + k] = solve_cell(ik, c);
        }
  };
  threads = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (std::thread& t : pool) t.join();
  return map;
}

std::uint16_t ReachabilityMap::mask_at(const Vec3& p) const {
  if (!p.allFinite()) return 0;
  const Vec3 f = (p - origin) / cell;
  const Eigen::Vector3i c(static_cast<int>(std::lround(f.x())),
                          static_cast<int>(std::lround(f.y())),
                          static_cast<int>(std::lround(f.z())));
  if ((c.array() < 0).any() || (c.array() >= dims.array()).any()) return 0;
  return masks[(c.x() * dims.y() + c.y()) * dims.z() + c.z()];
}

double ReachabilityMap::fraction_at(const Vec3& p) const {
  return static_cast<double>(std::popcount(mask_at(p))) / orientations().size();
}

std::string ReachabilityMaps::to_text() const {
  std::string out = fmt::format(
      "# The PR2's reachability map (docs/formats.md, \"Reachability map\"), written by\n"
      "# `cutpour reachability`: per cell of a grid in torso_lift_link, which of the {} tool\n"
      "# orientations the arm's IK reaches there.\n{}\norientations {}\n",
      ReachabilityMap::orientations().size(), kMagic, ReachabilityMap::orientations().size());
  for (const ReachabilityMap* m : {&left, &right}) {
    out += fmt::format("arm {}\ncell {}\norigin {} {} {}\ndims {} {} {}\n", arm_name(m->arm),
                       m->cell, m->origin.x(), m->origin.y(), m->origin.z(), m->dims.x(),
                       m->dims.y(), m->dims.z());
    for (int i = 0; i < m->dims.x(); ++i)
      for (int j = 0; j < m->dims.y(); ++j) {
        const auto row = m->masks.begin() + (i * m->dims.y() + j) * m->dims.z();
        const auto first = std::find_if(row, row + m->dims.z(), [](auto v) { return v != 0; });
        if (first == row + m->dims.z()) continue;
        auto last = row + m->dims.z();
        while (*(last - 1) == 0) --last;
        out += fmt::format("row {} {} {} ", i, j, first - row);
        for (auto it = first; it != last; ++it) out += fmt::format("{:04x}", *it);
        out += '\n';
      }
    out += "end\n";
  }
  return out;
}

namespace {

/// Reads a map file line by line, each failure naming the file and the line.
class MapReader {
 public:
  MapReader(const std::string& text, const std::string& source) : in_(text), source_(source) {}

  InputError fail(const std::string& what) const {
    return InputError(fmt::format("{}:{}: {}", source_, number_, what));
  }
  /// The next line that is neither empty nor a comment; fails at the end of the text.
  const std::string& next(const std::string& expected) {
    while (std::getline(in_, line_)) {
      ++number_;
      if (!line_.empty() && line_[0] != '#') return line_;
    }
    throw fail(fmt::format("the file ends where {} was expected", expected));
  }
  /// The line read last.
  const std::string& line() const { return line_; }
  /// A line `KEY v1 v2 ...` with `count` numbers.
  std::vector<double> numbers(const std::string& key, int count) {
    next(key);
    std::istringstream fields(line_);
    std::string k;
    fields >> k;
    if (k != key) throw fail(fmt::format("expected '{}', found '{}'", key, line_));
    std::vector<double> v(count);
    for (double& x : v)
      if (!(fields >> x) || !std::isfinite(x)) throw fail(fmt::format("bad number in '{}'", line_));
    std::string rest;
    if (fields >> rest) throw fail(fmt::format("too many values in '{}'", line_));
    return v;
  }
  /// One arm's map: its header (arm, cell, origin, dims) and rows up to `end`.
  void arm(Arm arm, ReachabilityMap& m) {
    m.arm = arm;
    if (next("an arm") != fmt::format("arm {}", arm_name(arm)))
      throw fail(fmt::format("expected 'arm {}', found '{}'", arm_name(arm), line_));
    m.cell = numbers("cell", 1)[0];
    if (!(m.cell >= 0.005 && m.cell <= 0.5)) throw fail(fmt::format("cell {} m", m.cell));
    const std::vector<double> o = numbers("origin", 3), d = numbers("dims", 3);
    if (std::any_of(o.begin(), o.end(), [](double x) { return std::abs(x) > 10; }))
      throw fail(fmt::format("origin '{}' is more than 10 m away", line_));
    m.origin = Vec3(o[0], o[1], o[2]);
    for (int a = 0; a < 3; ++a) {
      if (d[a] != std::floor(d[a]) || d[a] < 1 || d[a] > kMaxCells)
        throw fail(
            fmt::format("dims '{}': each must be a whole number in [1, {}]", line_, kMaxCells));
      m.dims[a] = static_cast<int>(d[a]);
    }
    m.masks.assign(m.dims.prod(), 0);
    while (next("a row or 'end'") != "end") row(m);
  }
  /// Nothing but comments after both arms.
  void end() {
    std::string rest;
    while (std::getline(in_, rest)) {
      ++number_;
      if (!rest.empty() && rest[0] != '#')
        throw fail(fmt::format("unexpected '{}' after both arms", rest));
    }
  }

 private:
  /// A line `row I J K MASKS`: the masks of cells (I, J, K), (I, J, K + 1), ...
  void row(ReachabilityMap& m) {
    const std::uint16_t all =
        static_cast<std::uint16_t>((1u << ReachabilityMap::orientations().size()) - 1);
    std::istringstream fields(line_);
    std::string key, hex, rest;
    long i = -1, j = -1, k = -1;
    if (!(fields >> key >> i >> j >> k >> hex) || key != "row" || (fields >> rest))
      throw fail(fmt::format("expected 'row I J K MASKS', found '{}'", line_));
    if (i < 0 || i >= m.dims.x() || j < 0 || j >= m.dims.y() || k < 0 || hex.size() % 4 != 0 ||
        k + static_cast<long>(hex.size() / 4) > m.dims.z())
      throw fail(fmt::format("row '{}' lies outside the grid {} x {} x {}", line_.substr(0, 40),
                             m.dims.x(), m.dims.y(), m.dims.z()));
    for (size_t c = 0; c < hex.size(); c += 4) {
      const std::string digits = hex.substr(c, 4);
      if (digits.find_first_not_of("0123456789abcdef") != std::string::npos)
        throw fail(fmt::format("mask '{}' is not 4 hexadecimal digits", digits));
      const auto v = static_cast<std::uint16_t>(std::stoul(digits, nullptr, 16));
      if (v & ~all)
        throw fail(fmt::format("mask '{}' names orientations beyond {}", digits,
                               ReachabilityMap::orientations().size()));
      m.masks[(i * m.dims.y() + j) * m.dims.z() + k + c / 4] = v;
    }
  }

  std::istringstream in_;
  const std::string& source_;
  std::string line_;
  int number_ = 0;
};

}  // namespace

ReachabilityMaps ReachabilityMaps::from_text(const std::string& text, const std::string& source) {
  MapReader in(text, source);
  if (const std::string& header = in.next("the header"); header != kMagic)
    throw in.fail(fmt::format("not a reachability map: '{}'", header));
  if (in.numbers("orientations", 1)[0] !=
      static_cast<double>(ReachabilityMap::orientations().size()))
    throw in.fail(fmt::format("'{}': this build samples {} orientations", in.line(),
                              ReachabilityMap::orientations().size()));
  ReachabilityMaps maps;
  in.arm(Arm::Left, maps.left);
  in.arm(Arm::Right, maps.right);
  in.end();
  return maps;
}

std::shared_ptr<const ReachabilityMaps> ReachabilityMaps::shared_from_file(
    const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const ReachabilityMaps>> read;
  const std::lock_guard lock(mutex);
  auto& maps = read[path];
  if (!maps)
    maps = std::make_shared<const ReachabilityMaps>(
        from_text(read_text_file(path, "the reachability map"), path));
  return maps;
}

}  // namespace cutpour
