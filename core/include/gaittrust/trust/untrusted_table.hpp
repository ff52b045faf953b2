#pragma once
// A trust table that trusts no phase is valid (G = 0 everywhere), but seldom what was meant: why
// it trusts none, and a setting of the same rule that would trust some.
#include <gaittrust/model/curve.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>

namespace gaittrust {

// When `table` (made from `curve` by `rule`) trusts no phase: why, and a setting of the same rule
// that trusts some (checked by building its table), e.g. "trusts no phase: the least deviation is
// 14.01 deg, above the threshold of 10 deg; a threshold of 14.01 deg trusts some"; for a speed
// limit that removes every trusted phase, the slowest speed there and a limit that keeps some.
// "" when the table trusts a phase. The command line and Python warn with it.
std::string explain_untrusted_table(const DeviationCurve& curve, const TrustRule& rule,
                                    const TrustTable& table);

}  // namespace gaittrust
