#pragma once
// Executing a planned trajectory in the physics world (thesis 3.1): the robot follows
// the (T + 1) x n trajectory, linearly interpolated over fixed physics steps, while every
// contact of a link with an object is recorded, and objects that moved or were knocked over
// on the way are reported: the symbolic level alone would not see them.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {

/// The lwr_sdh hand opened just enough to let go of a 3 cm cylinder: wider, its fingers sweep
/// into what stands beside the support.
std::map<std::string, double> sdhOpenHand();

struct ExecutionSettings {
  double duration = 4.0;  // s for the whole trajectory, spread evenly over its segments
  int settle_steps = 50;  // steps at the final configuration, for objects to come to rest
  // The settling ends early once every dynamic object has been at rest for rest_steps steps in
  // a row (its centre slower than rest_speed and its turn slower than rest_turn): nothing is
  // falling, sliding or tipping, so the steps left change nothing the trial observes. Not
  // before a grasp test (settlingInFull). 0: all settle_steps run. Ranges: rest_steps >= 0,
  // rest_speed (m/s) and rest_turn (rad/s) > 0.
  int rest_steps = 5;
  double rest_speed = 0.001;
  double rest_turn = 0.01;
  double move_tolerance = 0.01;   // m: an object displaced farther than this has moved
  double tilt_threshold = 0.5;    // rad: an object tilted farther than this is knocked over
  double contact_distance = 0.0;  // m: closer than this counts as contact (0: touching)
  // m/s: an object faster than this was thrown by the solver, not pushed by the hand (a hand
  // moves at well under 1 m/s; a fall from the table reaches about 3 m/s): the run is unstable
  double unstable_speed = 5.0;
  // Letting go of held objects at the end (a place action): the hand moves to the release
  // posture (joint name -> angle; the lwr_sdh's fingers opened; joints the robot lacks are
  // left alone, and a posture naming none of its joints opens its own fingers by 1 cm or 0.5 rad,
  // sim::openedFingers) in release_steps, with the objects still attached, then lets go of them
  // before the settling steps.
  std::map<std::string, double> release_posture = sdhOpenHand();
  int release_steps = 50;
  // false: held objects stay in the hand (an action that carries an object but does not put
  // it down, such as homing with a cylinder in the hand)
  bool release_held = true;
  // Frames for a viewer (ExecutionResult::frames): 0 records none; k > 0 records the start, the
  // step at which the robot reaches each trajectory row, every k-th step of the release and the
  // settling, and the last step.
  int record_every = 0;
};

/// Everything that happened between one link and one object.
struct ContactRecord {
  std::string link;
  std::string object;
  double max_depth = 0.0;    // m, the deepest penetration
  double max_impulse = 0.0;  // N s, the largest normal impulse of one step
  int first_step = 0;        // the first step (1-based) in contact
  int steps = 0;             // the number of steps in contact
};

struct ObjectOutcome {
  std::string name;
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d final = Eigen::Isometry3d::Identity();
  // Over the run; for a held object, from where the hand let go of it.
  double max_displacement = 0.0;  // m, of the centre
  double max_tilt = 0.0;          // rad, of the local z axis from its start direction
  bool held = false;              // it was held at the start: carried by design, never "moved"
  bool moved = false;             // max_displacement > move_tolerance
  bool knocked_over = false;      // max_tilt > tilt_threshold
  double max_speed = 0.0;         // m/s, of the centre between two steps
  bool unstable = false;          // max_speed > unstable_speed: a blow-up of the simulation
};

/// A link touching an object at some step between two recorded frames: the deepest point.
struct FrameContact {
  int link = -1;    // index into the robot's links
  int object = -1;  // index into ExecutionResult::objects
  double depth = 0.0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // world, on the object
};

/// The world at one recorded physics step (ExecutionSettings::record_every).
struct ExecutionFrame {
  int step = 0;                   // physics steps taken (0: the start)
  int row = -1;                   // the trajectory row the robot has reached; -1 after the motion
  Eigen::VectorXd configuration;  // the robot's
  std::vector<Eigen::Isometry3d> objects;  // ExecutionResult::objects' poses, in that order
  std::vector<FrameContact> contacts;      // since the frame before, one per link and object
};

struct ExecutionResult {
  int steps = 0;                        // physics steps taken, settling included
  int settle_steps = 0;                 // of them, settling (fewer than asked: at rest early)
  std::vector<ContactRecord> contacts;  // sorted by link, then object
  std::vector<ObjectOutcome> objects;   // the dynamic objects, in world order
  Eigen::VectorXd final_configuration;
  std::vector<ExecutionFrame> frames;  // empty unless ExecutionSettings::record_every > 0

  bool anyMoved() const;
  bool anyKnockedOver() const;
  /// Whether an object moved faster than any push could make it: the physics blew up, and
  /// the run's outcome says more about the simulator than about the motion.
  bool unstable() const;
  /// util::InputError if no such dynamic object.
  const ObjectOutcome& object(const std::string& name) const;
  /// One line per contact and per disturbed object, for reports; first a warning for each
  /// object the simulation threw.
  std::vector<std::string> reportLines() const;
};

/// Jumps the robot to the first row (no velocity), then drives it along the trajectory for
/// `duration` (at least one step per segment), releases held objects (see above), then
/// settles. util::InputError for a trajectory
/// that is empty, of the wrong width, not finite, or for bad settings (bounded: at most 10^6
/// steps).
ExecutionResult executeTrajectory(PhysicsWorld& world, const Eigen::MatrixXd& trajectory,
                                  const ExecutionSettings& settings = {});

/// The settings for an execution that a grasp test follows, or whose world goes on (the
/// integrated loop): the settling runs all its steps. A grasp test starts from the object's
/// pose to the last bit, and its g turns on it: a resting cylinder still moves by about 2e-6 m
/// a step, and a grasp at the margin held 538 steps after the full settling and 1000 after an
/// early stop (docs/physics.md).
ExecutionSettings settlingInFull(ExecutionSettings settings);

/// Moves the joints named in `posture` (others stay; joints the robot lacks are skipped; the
/// angles are clamped to the limits) linearly to their angles over `steps` physics steps,
/// calling `after_step` after each: how the hand opens at release, or after a failed grasp.
void movePosture(PhysicsWorld& world, const std::map<std::string, double>& posture, int steps,
                 const std::function<void()>& after_step = {});

/// The configuration at parameter u in [0, T] of a (T + 1) x n trajectory, linear between rows.
Eigen::VectorXd interpolateTrajectory(const Eigen::MatrixXd& trajectory, double u);

}  // namespace nidplan::sim
