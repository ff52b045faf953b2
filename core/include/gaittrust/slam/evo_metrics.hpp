#pragma once
// APE and RPE as evo (github.com/MichaelGrupp/evo, 1.36) computes them, so that `gaittrust ape`
// and `gaittrust rpe` in evo's forms print evo's numbers: evo's association (each pose of the
// shorter trajectory takes the nearest stamp of the other within t_max_diff, a stamp may be taken
// twice), its alignments (Umeyama SE(3)/Sim(3) on positions, scale only, origin), its pose
// relations and its statistics. Our own `ate`/`rpe` (the TUM rule, metrics.hpp) are unchanged.
#include <Eigen/Core>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gaittrust {

enum class PoseRelation {
  translation_part,           // APE: |t_est - t_ref|; RPE: |t(E_i)|            (m)
  rotation_part,              // |R(E) - I|_F                                   (unit-less)
  full_transformation,        // |E - I_4|_F                                    (unit-less)
  rotation_angle_rad,         // |angle(R(E))|                                  (rad)
  rotation_angle_deg,         //                                                (deg)
  point_distance,             // APE: as translation_part; RPE: | |dp_ref| - |dp_est| |  (m)
  point_distance_error_ratio  // RPE only: point_distance / |dp_ref| * 100  (%)
};

// evo's `-r` names: full, trans_part, rot_part, angle_deg, angle_rad, point_distance,
// point_distance_error_ratio. Returns false for another name.
bool parse_pose_relation(const std::string& name, PoseRelation* out);

enum class DeltaUnit { frames, meters, degrees, radians };

// evo's statistics of an error array: np.max, mean, median, min, sqrt(mean(e^2)), sum(e^2) and
// the population standard deviation (np.std, ddof 0).
struct ErrorStatistics {
  double max = 0, mean = 0, median = 0, min = 0, rmse = 0, sse = 0, std = 0;
};
ErrorStatistics error_statistics(const std::vector<double>& error);

// evo's sync.associate_trajectories: (reference index, estimate index) pairs in the order of the
// shorter trajectory; offset_s is added to the estimate's stamps. Ties take the first stamp.
std::vector<std::pair<std::size_t, std::size_t>> associate_nearest(const Trajectory& reference,
                                                                   const Trajectory& estimate,
                                                                   double max_diff_s,
                                                                   double offset_s);

struct EvoOptions {
  PoseRelation relation = PoseRelation::translation_part;
  bool align = false;          // -a
  bool correct_scale = false;  // -s (alone: scale only)
  bool align_origin = false;   // --align_origin
  long long n_to_align = -1;   // --n_to_align, -1: all
  double t_max_diff_s = 0.01;
  double t_offset_s = 0.0;
  // RPE
  double delta = 1.0;
  DeltaUnit delta_unit = DeltaUnit::frames;
  double delta_tol = 0.1;  // relative, for all_pairs with m/d/r
  bool all_pairs = false;
  bool pairs_from_reference = false;
  // Names for info.json and error messages (evo: the file names).
  std::string ref_name = "reference", est_name = "estimate";
};

// What evo's Result holds: info (title, ref_name, est_name, label), stats, the np_arrays, and the
// synchronised (and aligned) trajectories the numbers come from.
struct EvoResult {
  std::string title, label, unit;  // unit: "m", "deg", "rad", "unit-less", "%"
  ErrorStatistics stats;
  std::vector<double> error;                 // error_array
  std::optional<Eigen::Matrix4d> alignment;  // alignment_transformation_sim3
  bool stamped = true;                       // false: KITTI (no time arrays)
  std::vector<double> timestamps, seconds_from_start, distances_from_start, distances;
  Trajectory reference, estimate;  // synchronised; the estimate aligned (RPE: at the pair ends)
  std::size_t matched = 0, max_pairs = 0;  // association: matches of the shorter trajectory
};

// Both throw InputError (naming est_name or an option) where evo stops: no matching stamps,
// KITTI files of different lengths, fewer than 3 pairs to align, an empty pair list.
EvoResult evo_ape(const Trajectory& reference, const Trajectory& estimate, const EvoOptions& o);
EvoResult evo_rpe(const Trajectory& reference, const Trajectory& estimate, const EvoOptions& o);

}  // namespace gaittrust
