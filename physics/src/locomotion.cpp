// The simulation on MuJoCo 2.2.2 (docs/physics.md): load the generated MJCF from memory, put the
// body at rest in the drive's first pose on the floor, step with the servos' setpoints, sample the
// chassis, camera and joints, and sum what the metrics need.
#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <gaittrust/error.hpp>
#include <gaittrust/model/virtual_chassis.hpp>
#include <gaittrust/physics/body_model.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/text/number_format.hpp>
#include <memory>
#include <mutex>

#include "anisotropic_friction.hpp"
#include "step_statistics.hpp"

namespace gaittrust::physics {

namespace {

// MuJoCo's warnings go to its counters (checked after each step), not to stdout.
void quiet_warning(const char*) {}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// MuJoCo's XML compiler and its warning hook are process-wide: runs on several threads (optimize
// --threads, the workbench's newer edit while an older run winds down) load their models one at
// a time; stepping needs no lock (each run its own data).
std::mutex load_mutex;

std::unique_ptr<mjModel, ModelDeleter> load_model(const std::string& mjcf) {
  const std::lock_guard<std::mutex> lock(load_mutex);
  mju_user_warning = quiet_warning;
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "gaittrust_body.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot make the model's virtual file");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) {
    throw std::runtime_error(std::string("MuJoCo refused the generated model: ") + error);
  }
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

Eigen::Isometry3d body_pose(const mjData* d, int body) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  pose.linear() =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
  return pose;
}

// How far a geom reaches below its centre (world z down).
double reach_below(const mjModel* m, const mjData* d, int g) {
  const double* size = m->geom_size + 3 * g;
  const double* r = d->geom_xmat + 9 * g;  // row-major: r[6..8] is the world z row
  const double az = std::abs(r[8]);
  switch (m->geom_type[g]) {
    case mjGEOM_CAPSULE:
      return az * size[1] + size[0];
    case mjGEOM_CYLINDER:
      return az * size[1] + size[0] * std::sqrt(std::max(0.0, 1.0 - az * az));
    case mjGEOM_BOX:
      return std::abs(r[6]) * size[0] + std::abs(r[7]) * size[1] + az * size[2];
    default:
      break;
  }
  return m->geom_rbound[g];
}

class Simulation {
 public:
  Simulation(const RobotChain& chain, const JointDrive& drive, const LocomotionSettings& s,
             const Eigen::Matrix3d& mount, const std::atomic<bool>* cancel)
      : chain_(chain),
        drive_(drive),
        s_(s),
        mount_(mount),
        n_(chain.joint_count()),
        cancel_(cancel) {
    body_ = body_model(chain, s);
    model_ = load_model(body_.mjcf);
    data_.reset(mj_makeData(model_.get()));
    command_.assign(n_, 0.0);
    setpoint_.assign(n_, 0.0);
    std::vector<Eigen::Vector3d> axes(1, Eigen::Vector3d::UnitZ());
    for (const LinkSegment& seg : link_segments(chain)) {
      const Eigen::Vector3d d = seg.to - seg.from;
      axes.push_back(d.norm() > 1e-12 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d::UnitZ());
    }
    friction_ = std::make_unique<AnisotropicFriction>(model_.get(), s, std::move(axes));
  }
  LocomotionRun run();

 private:
  void place_at_rest();
  void sample(LocomotionRun& run, double t);
  void check_stable(double t) const;
  void drive_servos(double t, bool in_window);
  void sum_step(bool in_window);
  double q_of(int j, double alpha) const {
    return chain_.joints[j].sign * alpha + chain_.joints[j].offset_rad;
  }
  double alpha_of(int j, double q) const {
    return (q - chain_.joints[j].offset_rad) / chain_.joints[j].sign;
  }
  void check_cancel() const {
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) {
      throw LocomotionCancelled{};
    }
  }

  const RobotChain& chain_;
  const JointDrive& drive_;
  const LocomotionSettings& s_;
  Eigen::Matrix3d mount_;
  int n_;
  const std::atomic<bool>* cancel_;
  BodyModel body_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::unique_ptr<AnisotropicFriction> friction_;
  std::vector<double> command_, setpoint_;
  Eigen::Matrix3d previous_axes_ = Eigen::Matrix3d::Identity();
  bool have_axes_ = false;
  StepStatistics stats_;
};

// The link points of the chain in the world, for the chassis.
std::vector<Eigen::Vector3d> world_points(const RobotChain& chain, const mjData* d) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(chain.points.size());
  for (const ChainPoint& p : chain.points) {
    points.push_back(body_pose(d, p.frame + 1) * p.offset_m);
  }
  return points;
}

// The drive's first pose, at rest: turned (the least turn) so that its virtual chassis lies level
// (z, the direction of least extent, vertical), its lowest point on the floor, its chassis over
// the origin. Without the turn a sidewinder's first pose stood on end and fell over.
void Simulation::place_at_rest() {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  drive_.command(0.0, command_);
  for (int j = 0; j < n_; ++j) {
    setpoint_[j] = q_of(j, command_[j]);
    d->qpos[7 + j] = setpoint_[j];
  }
  mj_kinematics(m, d);
  const ChassisFrame start =
      virtual_chassis(world_points(chain_, d), body_pose(d, 1).linear().col(0));
  const Eigen::Vector3d up = start.axes.col(2).z() >= 0.0
                                 ? Eigen::Vector3d::UnitZ()
                                 : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(start.axes.col(2), up);
  const Eigen::Quaterniond root(d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]);
  const Eigen::Quaterniond turned = (turn * root).normalized();
  const Eigen::Vector3d position =
      turn * (Eigen::Vector3d(d->qpos[0], d->qpos[1], d->qpos[2]) - start.origin) + start.origin;
  d->qpos[0] = position.x();
  d->qpos[1] = position.y();
  d->qpos[2] = position.z();
  d->qpos[3] = turned.w();
  d->qpos[4] = turned.x();
  d->qpos[5] = turned.y();
  d->qpos[6] = turned.z();
  mj_kinematics(m, d);
  double lowest = std::numeric_limits<double>::infinity();
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) {
      lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - reach_below(m, d, g));
    }
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : world_points(chain_, d)) {
    centre += p / static_cast<double>(chain_.points.size());
  }
  const double bump = s_.ground.kind == GroundKind::bumps ? s_.ground.bump_height_m : 0.0;
  d->qpos[0] -= centre.x();
  d->qpos[1] -= centre.y();
  d->qpos[2] += bump + 1e-4 - lowest;
  mj_forward(m, d);
}

void Simulation::sample(LocomotionRun& run, double t) {
  const mjData* d = data_.get();
  const std::vector<Eigen::Vector3d> points = world_points(chain_, d);
  const Eigen::Isometry3d head = body_pose(d, 1);
  const ChassisFrame frame =
      virtual_chassis(points, head.linear().col(0), have_axes_ ? &previous_axes_ : nullptr);
  previous_axes_ = frame.axes;
  have_axes_ = true;
  Eigen::Isometry3d chassis = Eigen::Isometry3d::Identity();
  chassis.translation() = frame.origin;
  chassis.linear() = frame.axes;
  Eigen::Isometry3d camera = body_pose(d, chain_.camera.frame + 1);
  Eigen::Matrix3d optical = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  camera.linear() = camera.linear() * chain_.camera.rotation * mount_ * optical;
  run.time_s.push_back(t);
  run.cycles.push_back(drive_.cycles(t));
  run.phase.push_back(drive_.phase ? drive_.phase(t)
                                   : run.cycles.back() - std::floor(run.cycles.back()));
  run.chassis.push_back(chassis);
  run.camera.push_back(camera);
  run.head.push_back(head);
  drive_.command(t, command_);
  for (int j = 0; j < n_; ++j) {
    run.measured_rad.push_back(alpha_of(j, d->qpos[7 + j]));
    run.commanded_rad.push_back(command_[j]);
  }
}

void Simulation::check_stable(double t) const {
  const mjData* d = data_.get();
  std::string what;
  for (int i = 0; i < model_->nv && what.empty(); ++i) {
    if (!std::isfinite(d->qvel[i]) || std::abs(d->qvel[i]) > 1e3) {
      what = "joint or body speeds ran away";
    }
  }
  for (int i = 0; i < model_->nq && what.empty(); ++i) {
    if (!std::isfinite(d->qpos[i])) {
      what = "the state became NaN";
    }
  }
  if (what.empty() && d->warning[mjWARN_BADQACC].number > 0) {
    what = "MuJoCo found NaN or huge accelerations";
  }
  if (what.empty() && Eigen::Map<const Eigen::Vector3d>(d->qvel).norm() > 20.0) {
    what = "the body flew off faster than 20 m/s";
  }
  for (int c = 0; c < d->ncon && what.empty(); ++c) {
    if (d->contact[c].dist < -std::max(0.5 * s_.module_radius_m, 0.005)) {
      what = "a link sank into the floor by " + io::format_number(-d->contact[c].dist) + " m";
    }
  }
  if (!what.empty()) {
    throw InputError(
        "locomote", "t = " + io::format_number(t) + " s",
        "expected a stable simulation, but " + what + ": the time step (--dt " +
            io::format_number(s_.dt_s) + " s) is likely too long for the servo gains (--servo-kp " +
            io::format_number(s_.servo_kp_nm_rad) + ", --servo-kd " +
            io::format_number(s_.servo_kd_nm_s_rad) + "); try a smaller --dt or lower gains");
  }
}

// The setpoints follow the command as the servo model says (docs/physics.md "Servos from
// logs"): late by servo_delay_s, with the lag servo_time_constant_s, at most
// max_joint_speed_rad_s (or each joint's own, from a model per joint); without a model, at once up
// to the speed limit.
void Simulation::drive_servos(double t, bool in_window) {
  mjData* d = data_.get();
  drive_.command(t - s_.dt_s, command_);
  std::vector<double> previous = command_;
  drive_.command(t, command_);
  std::vector<double> delayed = command_;
  // (The command line checks there is one per joint.)
  const bool per_joint = s_.joint_servo_delay_s.size() == static_cast<std::size_t>(n_);
  if (!per_joint && s_.servo_delay_s > 0.0) {
    drive_.command(std::max(0.0, t - s_.servo_delay_s), delayed);
  }
  std::vector<double> late(per_joint ? static_cast<std::size_t>(n_) : 0);
  for (int j = 0; j < n_; ++j) {
    const double delay = per_joint ? s_.joint_servo_delay_s[j] : 0.0;
    if (delay > 0.0) {
      drive_.command(std::max(0.0, t - delay), late);
      delayed[j] = late[j];
    }
    const double tau = per_joint ? s_.joint_servo_time_constant_s[j] : s_.servo_time_constant_s;
    const double step =
        (per_joint ? s_.joint_max_speed_rad_s[j] : s_.max_joint_speed_rad_s) * s_.dt_s;
    const double lag = tau > 0.0 ? std::min(1.0, s_.dt_s / tau) : 1.0;
    const double change = (q_of(j, delayed[j]) - setpoint_[j]) * lag;
    const bool limited = std::abs(change) > step;
    setpoint_[j] += limited ? std::copysign(step, change) : change;
    d->ctrl[j] = setpoint_[j];
    if (in_window) {
      stats_.commanded_peak_rad_s =
          std::max(stats_.commanded_peak_rad_s, std::abs(command_[j] - previous[j]) / s_.dt_s);
      stats_.speed_limited += limited;
      const bool torque = std::abs(d->actuator_force[j]) >= 0.999 * s_.max_joint_torque_nm;
      stats_.torque_limited += torque;
      stats_.saturated += limited || torque;
      ++stats_.joint_steps;
    }
  }
}

void Simulation::sum_step(bool in_window) {
  if (!in_window) {
    return;
  }
  const mjData* d = data_.get();
  for (int j = 0; j < n_; ++j) {
    const double speed = d->qvel[6 + j];
    stats_.peak_speed_rad_s = std::max(stats_.peak_speed_rad_s, std::abs(speed));
    stats_.work_j += std::abs(d->actuator_force[j] * speed) * s_.dt_s;
  }
  friction_->add_slip(data_.get(), stats_);
}

LocomotionRun Simulation::run() {
  LocomotionRun run;
  run.joints = n_;
  run.warnings = body_.warnings;
  place_at_rest();
  const long long steps = std::llround(s_.duration_s / s_.dt_s);
  const long long every = std::max(1LL, std::llround(s_.sample_period_s / s_.dt_s));
  const double begin_cycles = drive_.cycles(s_.duration_s) >= 2.0 ? 1.0 : 0.0;
  mjModel* m = model_.get();
  mjData* d = data_.get();
  const auto start = std::chrono::steady_clock::now();
  for (long long i = 0; i < steps; ++i) {
    check_cancel();
    const double t = i * s_.dt_s;
    mj_step1(m, d);
    if (i % every == 0) {
      sample(run, t);
    }
    const bool in_window = drive_.cycles(t) >= begin_cycles;
    drive_servos(t + s_.dt_s, in_window);
    friction_->apply(m, d);
    mj_step2(m, d);
    check_stable(t + s_.dt_s);
    friction_->collect(m, d);
    sum_step(in_window);
  }
  mj_forward(m, d);
  sample(run, steps * s_.dt_s);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double begin_s = 0.0;
  for (std::size_t i = 0; i < run.time_s.size(); ++i) {
    if (run.cycles[i] >= begin_cycles) {
      begin_s = run.time_s[i];
      break;
    }
  }
  run.metrics = compute_metrics(run, stats_, begin_s, body_.total_mass_kg,
                                Eigen::Map<const Eigen::Vector3d>(m->opt.gravity).norm());
  return run;
}

}  // namespace

std::string mujoco_version() {
  return mj_versionString();
}

LocomotionRun run_locomotion(const RobotChain& chain, const JointDrive& drive,
                             const LocomotionSettings& settings,
                             const Eigen::Matrix3d& camera_mount, const std::atomic<bool>* cancel) {
  validate(settings);
  if (cancel && cancel->load(std::memory_order_relaxed)) {
    throw LocomotionCancelled{};
  }
  Simulation simulation(chain, drive, settings, camera_mount, cancel);
  return simulation.run();
}

}  // namespace gaittrust::physics
