#pragma once
/// A position-based fluid (Macklin and Mueller, "Position Based Fluids", SIGGRAPH 2013) with
/// kinematic colliders (solid boxes and open-top containers), filling, counting, the ideal
/// pouring onset and a pouring flow controller (docs/fluid.md). Metres, seconds, radians;
/// volumes in reports are ml. No global state, no threads: the same inputs give bit-identical
/// outputs. The coupling is one-way: colliders move the liquid, the liquid never moves them.
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "cutpour/geometry/container.hpp"
#include "cutpour/geometry/pose.hpp"

namespace cutpour::fluid {

/// An open-top box: a bottom and four walls of thickness `wall` inside the outer `size`, its
/// frame at the outer box's centre, z up (the world's Container shape). The rim is z = size/2,
/// but at a spout.
struct Container {
  Vec3 size = Vec3(0.080, 0.081, 0.088);  ///< outer size, metres
  double wall = 0.005;                    ///< metres
  Spout spout = {};                       ///< none by default

  /// The cavity's size: size - (2 wall, 2 wall, wall).
  Vec3 inner_size() const { return size - Vec3(2 * wall, 2 * wall, wall); }
  /// The cavity's volume in ml.
  double inner_volume_ml() const { return inner_size().prod() * 1e6; }
  /// @throws InputError unless size and wall are finite and positive and leave a cavity, and a
  /// spout fits its wall.
  void validate() const;
};

/// A kinematic collider during one step: its shape and map_T_collider at the start and at the
/// end of the step (interpolated linearly and by slerp in between). Frame at the box centre.
struct Collider {
  enum class Kind { Box, Container };
  Kind kind = Kind::Box;
  Vec3 size = Vec3::Zero();  ///< outer size, metres
  double wall = 0;           ///< containers only, metres
  Pose start = Pose::Identity();
  Pose end = Pose::Identity();
  Spout spout = {};  ///< containers only

  Container shape() const { return {size, wall, spout}; }

  /// A solid box (a counter top, the floor, a knife).
  static Collider box(const Vec3& size, const Pose& start, const Pose& end);
  static Collider box(const Vec3& size, const Pose& pose) { return box(size, pose, pose); }
  /// An open container.
  static Collider container(const Container& c, const Pose& start, const Pose& end);
  static Collider container(const Container& c, const Pose& pose) {
    return container(c, pose, pose);
  }
};

/// Solver parameters; the defaults are the tuned ones of docs/fluid.md.
struct FluidParams {
  double kernel_ratio = 1.8;       ///< kernel radius h / particle spacing
  double radius_ratio = 0.5;       ///< collision radius / particle spacing
  int iterations = 4;              ///< density-constraint iterations per substep
  double max_substep = 1.0 / 120;  ///< seconds
  int max_substeps = 8;            ///< per step()
  double cfl = 2.0;                ///< a substep moves the fastest particle at most cfl spacings
  /// at most this much gravity sag per substep over the deepest liquid column: layers * g dt^2 /
  /// spacing (the Jacobi iterations cannot hold a deeper column up: it erupts, docs/fluid.md)
  double max_column_sag = 1.0;
  double relaxation = 0.05;  ///< lambda's epsilon, relative to a rest particle's gradient sum
  /// share of a density deficit corrected (0 unilateral, 1 bilateral), counting only the deficit
  /// below surface_density(): a flat free surface is not pulled in, stream edges and drops are
  double cohesion = 0.03;
  double wall_density = 1.0;  ///< weight of the colliders' density (solids as liquid at rest)
  double omega = 1.0;         ///< scale of each Jacobi position correction (under-relaxation)
  double scorr_k = 0.05;      ///< tensile correction strength (in units of C)
  int scorr_n = 4;            ///< tensile correction exponent
  double scorr_dq = 0.2;      ///< tensile correction reference distance / h
  double xsph = 0.05;         ///< XSPH viscosity c
  double vorticity = 0;       ///< vorticity confinement strength, m/s (0: off)
  double friction = 0.05;     ///< fraction of the tangential slide removed at a contact
  double max_speed = 10;      ///< m/s, a safety clamp
  Vec3 gravity = Vec3(0, 0, -9.81);  ///< m/s^2

  /// @throws InputError for a value outside its range (named in the message).
  void validate() const;
};

/// The liquid: equal particles of volume spacing^3 at rest density.
class Fluid {
 public:
  /// An empty fluid whose particles stand `spacing` metres apart at rest density.
  /// @throws InputError for a non-positive spacing or invalid parameters.
  explicit Fluid(double spacing, const FluidParams& params = {});

  /// Adds particles at rest (or moving at `velocity`). @throws InputError for NaN.
  void add_particles(const std::vector<Vec3>& positions, const Vec3& velocity = Vec3::Zero());
  /// Adds particles each with its own velocity. @throws InputError for NaN or unequal sizes.
  void add_particles(const std::vector<Vec3>& positions, const std::vector<Vec3>& velocities);
  /// Removes every particle; the solver's buffers stay allocated for the next ones.
  void clear_particles() {
    x_.clear();
    v_.clear();
  }

  /// Advances dt seconds in equal substeps (dt / max_substep, more when particles are fast),
  /// the colliders moving from their start to their end pose. Give each collider's previous
  /// end pose as its next start pose. @throws InputError for a bad dt or collider.
  void step(double dt, const std::vector<Collider>& colliders);

  size_t size() const { return x_.size(); }
  const std::vector<Vec3>& positions() const { return x_; }
  const std::vector<Vec3>& velocities() const { return v_; }
  double spacing() const { return spacing_; }
  double kernel_radius() const { return h_; }
  double particle_radius() const { return radius_; }
  double particle_volume_ml() const { return spacing_ * spacing_ * spacing_ * 1e6; }
  double volume_ml() const { return particle_volume_ml() * static_cast<double>(size()); }
  /// Density / rest density of every particle at the current positions, from the other
  /// particles only (without the colliders' wall density).
  std::vector<double> relative_densities() const;
  /// Relative density of a particle in the top layer of the rest lattice (0.848 at the default
  /// kernel ratio): the deficit of a flat free surface, which cohesion leaves alone.
  double surface_density() const { return surface_density_; }
  /// Substeps taken by the last step().
  int last_substeps() const { return last_substeps_; }
  /// Simulated seconds so far.
  double time() const { return time_; }
  const FluidParams& params() const { return params_; }

 private:
  struct Prepared;
  /// Pairs of particles closer than `radius` (i < j), found on a uniform grid of that cell size.
  struct Grid {
    std::vector<std::pair<uint64_t, int>> order;  // (cell key, particle), sorted
    std::vector<Vec3> position;                   // the particles' positions in that order
    std::vector<uint64_t> cell_key;
    std::vector<int> cell_start;
  };
  static void find_pairs(const std::vector<Vec3>& points, double radius, Grid& grid,
                         std::vector<std::array<int, 2>>& pairs);
  void substep(double dt, const std::vector<Prepared>& colliders);
  /// Projects the predicted positions out of the colliders; after the `prediction` (once a
  /// substep of `dt`) also rolls particles off the rims and sums the colliders' wall density
  /// and its gradient.
  void collide(const std::vector<Prepared>& colliders, bool prediction, double dt);
  /// Moves `b` (collider frame), in contact with the top of container `c`'s wall, as a round
  /// rim would in a substep of `dt`.
  void roll_off_rim(const Prepared& c, int wall, double dt, Vec3& b) const;
  /// Moves the step from `a` to `b` (collider frame) out of `c`'s solids: slides along the
  /// first face entered, four times at most. Returns whether it moved; `on_wall_top` is the wall
  /// whose top the last contact was on (-1: none).
  bool slide_out(const Prepared& c, Vec3& a, Vec3& b, int& on_wall_top) const;
  /// Adds the wall density of `c`'s solids at `b` (collider frame) to particle `i`'s: the
  /// kernel mass inside them, as if they were liquid at rest density.
  void add_wall_density(const Prepared& c, size_t i, const Vec3& b);
  /// Layers of the deepest liquid column standing in a container (along gravity), 0 if none.
  double column_layers(const std::vector<Collider>& colliders) const;
  void apply_viscosity_and_vorticity(double dt);

  FluidParams params_;
  double spacing_, h_, radius_;
  double poly6_, spiky_;      // kernel constants
  double rest_density_;       // kernel sum of a particle inside a cubic lattice of the spacing
  double rest_gradient_sum_;  // its sum of squared constraint gradients
  double surface_density_;    // relative density of a particle in the top layer of that lattice
  double epsilon_, scorr_scale_, scorr_w_;
  std::vector<Vec3> x_, v_, p_, dp_, grad_, wall_grad_;
  std::vector<double> lambda_, rho_, sum2_, wall_rho_;
  Grid grid_;
  std::vector<std::array<int, 2>> pairs_;
  std::vector<Vec3> pair_grad_;
  std::vector<double> pair_w_;
  int last_substeps_ = 0;
  double time_ = 0;
};

/// The particles split into islands: two particles closer than `gap` are in the same island
/// (a little farther apart, up to 3.5 gaps, they may be), so particles of different islands are
/// at least `gap` apart and, with gap > kernel radius, do not interact. Each island lists its
/// particle indices in increasing order; the islands are ordered by their first index. @throws
/// InputError for a gap that is not positive.
std::vector<std::vector<int>> islands(const std::vector<Vec3>& positions, double gap);

// ---- Filling and counting -------------------------------------------------------------------

/// Particle spacing at which `count` particles at rest density fill `fraction` of the cavity.
/// @throws InputError for count < 1 or a fraction outside (0, 1].
double fill_spacing(const Container& c, int count, double fraction = 0.6);

/// A fluid of `count` particles filling `fraction` of the cavity of `c` at `pose` (nominal
/// volume fraction * inner volume), laid on a lattice and settled for `settle_time` seconds
/// (steps of 1/60 s) with the container and `others` as resting colliders.
Fluid fill(const Container& c, const Pose& pose, int count, double fraction = 0.6,
           const FluidParams& params = {}, double settle_time = 1.0,
           const std::vector<Collider>& others = {});

/// Default tolerance of the cavity test, metres.
constexpr double kCavityTolerance = 0.001;

/// True when `point` (map) lies in the cavity of `c` at `pose`: inside the inner walls, above
/// the inner bottom and below the rim, each widened by `tolerance`.
bool in_cavity(const Container& c, const Pose& pose, const Vec3& point,
               double tolerance = kCavityTolerance);

struct PlacedContainer {
  Container shape;
  Pose pose = Pose::Identity();
};

/// Where the particles are: each is in the first container whose cavity holds it, or elsewhere
/// (spilled or in flight). sum(in) + elsewhere == total, to the particle.
struct FluidCount {
  std::vector<int> in;  ///< particles per container, in the order given
  int elsewhere = 0;
  int total = 0;
  double ml_per_particle = 0;
  double ml_in(size_t k) const { return in.at(k) * ml_per_particle; }
  double ml_elsewhere() const { return elsewhere * ml_per_particle; }
};

FluidCount count(const std::vector<Vec3>& positions, double ml_per_particle,
                 const std::vector<PlacedContainer>& containers,
                 double tolerance = kCavityTolerance);
inline FluidCount count(const Fluid& fluid, const std::vector<PlacedContainer>& containers,
                        double tolerance = kCavityTolerance) {
  return count(fluid.positions(), fluid.particle_volume_ml(), containers, tolerance);
}

// ---- Pouring --------------------------------------------------------------------------------

/// The tilt (radians) at which an ideal liquid (incompressible, flat horizontal surface) filling
/// `fraction` of a box cavity starts to leave it over its lower rim edge, the box tilted about
/// a horizontal axis along that edge. `length`: the cavity's inner extent in the tilt
/// direction, `height`: its inner depth (metres). tan = 2 (1 - f) H / L while the surface still
/// covers the bottom (f >= 1/2), H / (2 f L) otherwise. @throws InputError for bad values.
double ideal_onset_angle(double length, double height, double fraction);

/// The tilt (radians) at which an ideal liquid of `ml` starts to leave `c` over its lip: the
/// bottom of its spout's notch if it has one (poured toward it), else its rim. `length`: the
/// cavity's inner extent in the tilt direction (metres). @throws InputError for bad values.
double ideal_onset_of(const Container& c, double ml, double length);

/// The tilt (radians) at which a particle liquid first crosses the rim of the same cavity when
/// its surface is the ideal liquid's: the centre of the top particle at the lower wall sits a
/// collision `radius` inside that wall and half a `spacing` below the surface, so the surface
/// must rise `radius tan(a) + spacing / (2 cos a)` above the rim (in the cavity's frame) before
/// that centre reaches the rim plane. The ideal angle for radius = spacing = 0; -1 if the centre
/// never reaches the rim before 90 degrees. @throws InputError for bad values.
double particle_onset_angle(double length, double height, double fraction, double spacing,
                            double radius);

/// The pour's onset from the tilts (radians) at which particles left the source for good: the
/// first of them followed by at least `count - 1` more within `window` radians of tilt, so that
/// an isolated stray (a splash, a particle squeezed up a corner) is not the start of the pour;
/// -1 if there is none. @throws InputError for count < 1 or a negative window.
double pour_onset(std::vector<double> departures, int count, double window);

/// What a pour should achieve.
struct PourGoal {
  enum class Kind { Amount, UntilEmpty, UntilFull };
  Kind kind = Kind::Amount;
  double ml = 0;  ///< the amount to pour (Amount, UntilFull)
  static PourGoal amount(double ml);
  static PourGoal until_empty() { return {Kind::UntilEmpty, 0}; }
  /// Until the target holds `capacity_ml`; it holds `content_ml` now.
  static PourGoal until_full(double capacity_ml, double content_ml);
};

struct FlowControllerParams {
  double fast_rate = 0.35;  ///< rad/s before the flow starts, below slow_from
  /// rad from which the approach slows to slow_rate (e.g. a few degrees before the ideal onset,
  /// where the liquid can first reach the lip); the default never slows.
  double slow_from = 2.356194490192345;
  /// rad/s (5 degrees/s) from slow_from until the flow starts
  double slow_rate = 0.0872664625997165;
  double target_flow = 60;  ///< ml/s
  /// (rad/s) per (ml/s) of flow error. The loop gain is this times the source's outflow per
  /// radian (about 1000 ml/s per rad for the neckless bottle), and the outflow follows the tilt
  /// about 0.15 s late: 0.01 surged (docs/fluid.md, "Flow controller").
  double gain = 0.004;
  double max_rate = 0.6;                ///< rad/s while regulating (both directions)
  double back_rate = 1.5;               ///< rad/s when tilting back
  double flow_start_ml = 2;             ///< poured ml at which the flow counts as started
  double tilt_back_lag = 0.15;          ///< s of the current flow expected while tilting back
  double max_tilt = 2.356194490192345;  ///< rad (135 degrees)
  double min_tilt = 0;  ///< rad: the tilt the pour comes in at and goes back to (below max_tilt)
  double empty_ml = 1;  ///< UntilEmpty: source content at which it is empty
  double dry_flow = 2;  ///< flow (ml/s) at max tilt that counts as dry: tilt back
};

/// What the controller measures each control step.
struct PourState {
  double tilt = 0;       ///< rad, 0 upright
  double flow = 0;       ///< measured outflow, ml/s
  double poured = 0;     ///< ml that have left the source so far
  double source_ml = 0;  ///< ml still in the source (for UntilEmpty)
};

/// The pouring flow control of Yamaguchi and Atkeson: tilt fast until the flow starts, then
/// set the tilt rate from the flow error, and tilt back once poured + flow * tilt_back_lag
/// reaches the goal; the tilt never passes max_tilt nor goes below min_tilt.
class FlowController {
 public:
  enum class Phase { Approach, Regulate, TiltBack, Done };
  /// @throws InputError for a negative goal or bad parameters.
  explicit FlowController(const PourGoal& goal, const FlowControllerParams& params = {});
  /// The tilt rate (rad/s, positive tilts further) for the next `dt` seconds.
  double tilt_rate(const PourState& state, double dt);
  /// The robot cannot tilt past `max_tilt` (radians; its reach, or a collision): the tilt stops
  /// there, and a dry flow there ends the pour as it does at the most tilt.
  void limit_tilt(double max_tilt) {
    params_.max_tilt = std::clamp(max_tilt, params_.min_tilt, params_.max_tilt);
  }
  double max_tilt() const { return params_.max_tilt; }
  Phase phase() const { return phase_; }
  bool done() const { return phase_ == Phase::Done; }

 private:
  PourGoal goal_;
  FlowControllerParams params_;
  Phase phase_ = Phase::Approach;
};

/// Outflow rate from the poured volume: the slope over the last `window` seconds.
class FlowMeter {
 public:
  explicit FlowMeter(double window = 0.15) : window_(window) {}
  /// Records the poured ml at time t (s, increasing) and returns the flow in ml/s.
  double update(double t, double poured_ml);

 private:
  double window_;
  std::vector<std::pair<double, double>> samples_;
};

}  // namespace cutpour::fluid
