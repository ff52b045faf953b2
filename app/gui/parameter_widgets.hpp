#pragma once
// A slider for one parameter of the registry (gaittrust/model/parameter_registry.hpp): its label,
// span, display format and tooltip come from the table, its edits go into the action queue.
#include <gaittrust/model/parameter_registry.hpp>

#include "gui/panels/panels.hpp"

namespace gaittrust::gui {

// Ctrl+click types a value; a value outside the valid range is rejected with a message in the
// status bar when the action applies.
void parameter_slider(PanelContext& c, const ParameterDef& def);
// The room the sliders leave right of them for their labels: the widest label of the gait's and
// the rule's parameters at the current font, so that none is cut and the sliders line up.
float slider_label_room();

// The rule parameter that belongs to `kind` alone (the threshold of the threshold rule); null if
// that kind has none or several.
const ParameterDef* sole_parameter_of(TrustRuleKind kind);

}  // namespace gaittrust::gui
