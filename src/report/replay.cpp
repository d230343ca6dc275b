#include "cutpour/report/replay.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "cutpour/errors.hpp"
#include "cutpour/log/events.hpp"
#include "cutpour/text_file.hpp"

namespace cutpour {
namespace {

using nlohmann::json;

/// Reads the records of one log, remembering where each is for messages.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(std::size_t index, const std::string& message) const {
    throw InputError(fmt::format("{}:{}: {}", source_, index + 1, message));
  }

  /// Requires an object with exactly the keys `allowed` (all of them).
  void require_keys(std::size_t i, const json& r,
                    std::initializer_list<const char*> allowed) const {
    for (const char* key : allowed)
      if (!r.contains(key)) fail(i, fmt::format("{} record is missing '{}'", kind(r), key));
    for (const auto& [key, value] : r.items()) {
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) fail(i, fmt::format("{} record has an unknown key '{}'", kind(r), key));
    }
  }

  double number(std::size_t i, const json& v, const std::string& what) const {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(i, fmt::format("{} is not a finite number: {}", what, v.dump()));
    return v.get<double>();
  }

  std::string string(std::size_t i, const json& v, const std::string& what) const {
    if (!v.is_string() || v.get<std::string>().empty())
      fail(i, fmt::format("{} is not a non-empty string: {}", what, v.dump()));
    return v.get<std::string>();
  }

  static std::string kind(const json& r) { return r["kind"].get<std::string>(); }
  static std::string shorten(const json& v) {
    const std::string s = v.dump();
    return s.size() > 60 ? s.substr(0, 57) + "..." : s;
  }

 private:
  const std::string& source_;
};

/// Record `i` as an `E`, its fields' types checked. @throws InputError naming the line.
template <class E>
E read_record(const Reader& in, std::size_t i, const json& r) {
  try {
    return *events::read<E>(r);
  } catch (const InputError& e) {
    in.fail(i, e.what());
  }
}

/// `v` checked to hold `n` finite numbers.
const std::vector<double>& finite(const Reader& in, std::size_t i, const std::vector<double>& v,
                                  std::size_t n, const std::string& what) {
  if (v.size() != n) in.fail(i, fmt::format("{} is not an array of {} numbers", what, n));
  for (double x : v)
    if (!std::isfinite(x)) in.fail(i, fmt::format("{} is not a finite number: {}", what, x));
  return v;
}

/// The objects of a bodies record (their poses come with the samples).
std::vector<ReplayObject> read_bodies(const Reader& in, std::size_t i, const json& r,
                                      std::vector<std::string>& joints) {
  in.require_keys(i, r, {"seq", "t", "kind", "joints", "objects"});
  const events::Bodies b = read_record<events::Bodies>(in, i, r);
  if (joints.empty() && !b.joints.empty()) joints = b.joints;
  if (b.joints != joints) in.fail(i, "the joints differ from the first bodies record's");
  std::vector<ReplayObject> objects;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < b.objects.size(); ++k) {
    const events::BodyObject& o = b.objects[k];
    if (r["objects"][k].size() != (o.piece ? 5u : 4u))
      in.fail(i, fmt::format("an object has unknown keys: {}", in.shorten(r["objects"][k])));
    ReplayObject obj;
    obj.name = o.name;
    if (obj.name.empty() || o.type.empty()) in.fail(i, "an object's name or type is empty");
    if (!seen.insert(obj.name).second)
      in.fail(i, fmt::format("object '{}' is listed twice", obj.name));
    obj.type = o.type;
    const auto shape = kShapeNames.value(o.shape);
    if (!shape) in.fail(i, fmt::format("unknown shape '{}' ({})", o.shape, kShapeNames.list()));
    obj.shape = *shape;
    if (o.size.size() != 3)
      in.fail(i, fmt::format("{} size is not an array of 3 numbers", obj.name));
    obj.size = Vec3(o.size[0], o.size[1], o.size[2]);
    if (!obj.size.allFinite() || !(obj.size.array() > 0).all())
      in.fail(i, fmt::format("object '{}' has a size that is not positive", obj.name));
    if (o.piece) {  // a wedge has its span in z as well
      const std::vector<double>& p =
          finite(in, i, *o.piece, o.piece->size() == 7 ? 7 : 5, obj.name + " piece");
      obj.piece = EllipsoidPiece{{p[0], p[1], p[2]}, p[3], p[4]};
      if (p.size() == 7) {
        obj.piece->zlo = p[5];
        obj.piece->zhi = p[6];
      }
      if (!(obj.piece->whole.array() > 0).all() || !(p[3] < p[4]) ||
          !(obj.piece->zlo < obj.piece->zhi))
        in.fail(i, fmt::format("object '{}' has a piece with no volume", obj.name));
    }
    if ((obj.shape == ShapeKind::Ellipsoid) != obj.piece.has_value())
      in.fail(i,
              fmt::format("object '{}': an ellipsoid and only an ellipsoid has a piece", obj.name));
    objects.push_back(obj);
  }
  return objects;
}

ReplayFrame read_sample(const Reader& in, std::size_t i, const json& r, double t,
                        const std::vector<std::string>& joints,
                        const std::vector<ReplayObject>& bodies) {
  in.require_keys(i, r, {"seq", "t", "kind", "base", "q", "poses"});
  const events::Sample s = read_record<events::Sample>(in, i, r);
  ReplayFrame f;
  f.t = t;
  const std::vector<double>& base = finite(in, i, s.base, 3, "base");
  f.base = {base[0], base[1], base[2]};
  const std::vector<double>& q = finite(in, i, s.q, joints.size(), "q");
  f.q = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  if (s.poses.size() != bodies.size())
    in.fail(i, fmt::format("poses does not hold one pose per object of the bodies record ({})",
                           bodies.size()));
  f.objects = bodies;
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const std::vector<double>& p = finite(in, i, s.poses[k], 7, bodies[k].name + " pose");
    const Quat quat(p[6], p[3], p[4], p[5]);
    if (std::abs(quat.norm() - 1) > 1e-3)
      in.fail(i,
              fmt::format("{} pose has a quaternion of norm {:.6f}", bodies[k].name, quat.norm()));
    f.objects[k].pose = make_pose(Vec3(p[0], p[1], p[2]), quat);
  }
  return f;
}

/// The key moments, from the events (read as the plans wrote them, events.hpp).
class Moments {
 public:
  explicit Moments(const Reader& in) : in_(in) {}

  void record(std::size_t i, const json& r, double t) {
    // An action without a tool (a picking-up, in a recovery) logs its tool as null.
    if (const auto a = read<events::AlternativeChosen>(i, r); a && a->resolved.is_object() &&
                                                              a->resolved.contains("tool") &&
                                                              !a->resolved["tool"].is_null())
      tool_ = in_.string(i, a->resolved["tool"], "resolved.tool");
    if (const auto g = read<events::CloseGripper>(i, r); g && !g->object.empty()) {
      if (!picked_ && (tool_.empty() || g->object == tool_)) {
        picked_ = true;
        add("picked-up", fmt::format("picked up {}", g->object), t);
      }
    }
    if (const auto s = read<events::Slice>(i, r)) {
      const std::string caption = s->slice ? fmt::format("{} cut", *s->slice)
                                           : fmt::format("stroke {}, no slice", s->stroke);
      if (!sliced_) {
        sliced_ = true;
        add("first-slice", caption, t);
      } else {
        last_slice_ = {"last-slice", caption, t, 0};
      }
    }
    if (const auto p = read<events::Poured>(i, r); p && !tilted_) {
      tilted_ = true;
      add("full-tilt",
          p->most_tilt_deg ? fmt::format("tilted {:.0f} deg", *p->most_tilt_deg)
                           : std::string("tilted"),
          t);
    }
    if (const auto e = read<events::ActionEnd>(i, r))
      end_ = {"end", e->success ? "end: success" : fmt::format("end: failed {}", e->failure), t, 0};
  }

  /// Record `i` as an `E` (none when it is another), its fields checked.
  template <class E>
  std::optional<E> read(std::size_t i, const json& r) const {
    try {
      return events::read<E>(r);
    } catch (const InputError& e) {
      in_.fail(i, e.what());
    }
  }

  /// The moments in time order, each with the last frame at or before its time.
  std::vector<KeyMoment> finish(const std::vector<ReplayFrame>& frames) {
    if (!last_slice_.step.empty()) moments_.push_back(last_slice_);
    if (!end_.step.empty()) moments_.push_back(end_);
    std::vector<KeyMoment> out = {{"start", "start", frames.front().t, 0}};
    out.insert(out.end(), moments_.begin(), moments_.end());
    std::stable_sort(out.begin(), out.end(),
                     [](const KeyMoment& a, const KeyMoment& b) { return a.t < b.t; });
    for (KeyMoment& m : out) {
      std::size_t f = 0;
      while (f + 1 < frames.size() && frames[f + 1].t <= m.t + 1e-9) ++f;
      m.frame = f;
    }
    return out;
  }

 private:
  void add(const std::string& step, const std::string& caption, double t) {
    moments_.push_back({step, caption, t, 0});
  }

  const Reader& in_;
  std::vector<KeyMoment> moments_;
  std::string tool_;
  bool picked_ = false, tilted_ = false, sliced_ = false;
  KeyMoment last_slice_, end_;
};

}  // namespace

Episode episode_from_records(const std::vector<json>& records, const std::string& source) {
  const Reader in(source);
  Episode e;
  std::vector<ReplayObject> bodies;
  bool have_bodies = false, restarted = false;  // restarted: a bodies record after samples
  double last_t = 0;
  Moments moments(in);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    if (!r.is_object()) in.fail(i, "a record is not a JSON object");
    if (!r.contains("seq") || !r["seq"].is_number_unsigned() || r["seq"].get<std::size_t>() != i)
      in.fail(i, fmt::format("seq is {}, expected {}", r.value("seq", json()).dump(), i));
    if (!r.contains("kind") || !r["kind"].is_string()) in.fail(i, "kind is missing");
    const double t = in.number(i, r.value("t", json()), "t");
    if (t < last_t) in.fail(i, fmt::format("t = {} goes back in time from {}", t, last_t));
    last_t = t;
    const std::string kind = Reader::kind(r);
    if (kind == "bodies") {
      bodies = read_bodies(in, i, r, e.joints);
      have_bodies = true;
      restarted = !e.frames.empty();
    } else if (kind == "sample") {
      if (!have_bodies) in.fail(i, "a sample before any bodies record");
      // The next step of a task starts where the last one ended: its first sample, after its
      // bodies record, is the same instant, and takes the last one's place.
      const bool same_instant = restarted && t == e.frames.back().t;
      if (!e.frames.empty() && t <= e.frames.back().t && !same_instant)
        in.fail(i, fmt::format("a sample at t = {} is not after the previous one", t));
      if (same_instant) e.frames.pop_back();
      e.frames.push_back(read_sample(in, i, r, t, e.joints, bodies));
      restarted = false;
    } else {
      moments.record(i, r, t);
    }
  }
  if (e.frames.empty()) throw InputError(fmt::format("{}: the log has no sample records", source));
  e.moments = moments.finish(e.frames);
  return e;
}

Episode parse_episode(const std::string& text, const std::string& source) {
  std::vector<json> records;
  std::istringstream lines(text);
  std::size_t n = 0;
  for (std::string line; std::getline(lines, line);) {
    ++n;
    try {
      records.push_back(json::parse(line));
    } catch (const json::exception& err) {
      throw InputError(fmt::format("{}:{}: not a JSON line: {}", source, n,
                                   std::string(err.what()).substr(0, 120)));
    }
  }
  return episode_from_records(records, source);
}

Episode read_episode(const std::string& path) {
  return parse_episode(read_text_file(path, "the episode log"), path);
}

void require_same_joints(const Episode& episode, const RobotModel& model,
                         const std::string& source) {
  for (int i = 0; i < model.dof() || i < static_cast<int>(episode.joints.size()); ++i) {
    const std::string want = i < model.dof() ? model.actuated_joint(i).name : "(none)";
    const std::string got =
        i < static_cast<int>(episode.joints.size()) ? episode.joints[i] : "(none)";
    if (want != got)
      throw InputError(fmt::format(
          "{}: joint {} of the log is {}, the robot model's is {}: the log is of another robot",
          source, i, got, want));
  }
}

}  // namespace cutpour
