#include <gaittrust/sim/simulation_folder.hpp>
#include <string>

namespace gaittrust {

const char* simulation_run_name(SimulationRun run) {
  return run == SimulationRun::unfiltered ? "unfiltered" : "filtered";
}

std::filesystem::path SimulationFolder::trajectory(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + ".tum");
}

std::filesystem::path SimulationFolder::graph(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + ".g2o");
}

std::filesystem::path SimulationFolder::map(SimulationRun run) const {
  return dir / (std::string(simulation_run_name(run)) + ".ply");
}

}  // namespace gaittrust
