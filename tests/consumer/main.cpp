// Reads a gait file, computes its deviation curve and trust table, and checks the sidewind golden
// value: exit 0 only if the installed library works.
#include <cmath>
#include <cstdio>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/trust/trust.hpp>
#include <gaittrust/trust/trust_lookup.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const gaittrust::Gait gait = gaittrust::io::read_gait_file(argv[1]);
  const gaittrust::DeviationCurve curve = gaittrust::compute_curve(gait, 1000);
  gaittrust::TrustRule rule;
  rule.threshold_deg = 14.36;
  const gaittrust::TrustTable table = gaittrust::make_trust_table(curve, rule, gait.name);
  std::printf("max %.2f deg, %zu intervals, G(0.345) = %g\n", curve.max_deviation_deg(),
              table.intervals.size(), table.evaluate(0.345));
  const double wrapped = gaittrust::lookup::wrap_phase(-0.25);
  return std::fabs(curve.max_deviation_deg() - 102.24) < 0.01 && table.intervals.size() == 2 &&
                 wrapped == 0.75
             ? 0
             : 1;
}
