#pragma once
// The one JSON codec of a TrustRule (internal): the rule object of a trust table, and the full
// rule an editor keeps (sessions). Both read strictly through ObjectReader: every value finite
// and inside the parameter registry's valid range, integers checked before they are narrowed,
// the kind by name, unknown keys rejected (user "x-" keys are kept in `user_keys` when given).
// Errors are InputError(source, "key rule.samples", "expected ...").
#include <gaittrust/trust/trust.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "text/json_reader.hpp"

namespace gaittrust::io::detail {

// A trust table's rule (formats.md): the kind's own values (threshold_deg; window; or full_deg
// with zero_deg), max_speed_deg_s (null: none) and samples. The kind is implied by which of the
// kinds' values are there, so exactly one kind's must be.
nlohmann::ordered_json write_trust_rule(const TrustRule& rule);
TrustRule read_trust_rule(ObjectReader& r, std::map<std::string, std::string>* user_keys);

// Every value of the rule, each kind's too, after "kind" by name ("threshold", "window",
// "smooth"): switching an editor's kind brings back that kind's values. All keys are required.
nlohmann::ordered_json write_trust_rule_settings(const TrustRule& rule);
TrustRule read_trust_rule_settings(ObjectReader& r, std::map<std::string, std::string>* user_keys);

// The rule object's keys in a trust table (threshold_deg, ..., samples): the CSV comment line
// sorts its key=value pairs by them.
const std::set<std::string>& trust_rule_keys();

}  // namespace gaittrust::io::detail
