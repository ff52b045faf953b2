// Writes the synthetic inputs of the replay measurements (docs/performance.md) into a folder:
//   gt_21k.tum, est_3k.tum   ate on a 21k-pose ground truth with a 3k-pose estimate
//   cubicle_like.g2o         5750 vertices, 16869 edges (the size of the cubicle graph)
//   cubicle_like.stamps      its vertex times
//   traj_20k.tum, phase_20k.csv, gt_20k.tum   the replay panel with 20k poses
#include <cstdio>
#include <filesystem>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/text/atomic_file.hpp>

#include "synthetic_data.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_bench_data OUT_DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  const fs::path dir = argv[1];
  fs::create_directories(dir);
  using gaittrust::io::format_tum;
  using gaittrust::io::write_file_atomically;
  const double t0 = 1000.0;
  // Ground truth at 100 Hz for 210 s; the estimate at 1/7 of its rate, 5 ms late, 2 cm noise.
  write_file_atomically((dir / "gt_21k.tum").string(),
                        format_tum(bench_data::lissajous(21000, 100.0, t0)));
  write_file_atomically((dir / "est_3k.tum").string(),
                        format_tum(bench_data::lissajous(3000, 100.0 / 7.0, t0 + 0.005, 0.02)));
  write_file_atomically((dir / "cubicle_like.g2o").string(),
                        gaittrust::io::format_g2o(bench_data::cubicle_like_graph()));
  {
    std::string stamps = "id,timestamp_s\n";  // 0.37 s apart: phases spread over the cycle
    for (int i = 0; i < 5750; ++i)
      stamps += std::to_string(i) + "," + std::to_string(0.37 * i) + "\n";
    write_file_atomically((dir / "cubicle_like.stamps").string(), stamps);
  }
  write_file_atomically((dir / "traj_20k.tum").string(),
                        format_tum(bench_data::lissajous(20000, 30.0, t0, 0.01, 3)));
  write_file_atomically((dir / "gt_20k.tum").string(),
                        format_tum(bench_data::lissajous(20000, 30.0, t0)));
  write_file_atomically((dir / "phase_20k.csv").string(),
                        bench_data::phase_log_csv(t0, 20000 / 30.0 + 1.0, 0.5));
  for (const auto& e : fs::directory_iterator(dir))
    std::printf("%s: %ju bytes\n", e.path().c_str(), static_cast<std::uintmax_t>(e.file_size()));
  return 0;
}
