#pragma once
// DIR/pareto.png (docs/optimise.md): the front over its first two objectives (one objective:
// against the first varied key), joined in the first axis' order, with the starting gait marked.
#include <gaittrust/render/software_rasterizer.hpp>

#include "optimize/pareto_search.hpp"

namespace gaittrust::optimize {

render::RgbaImage render_pareto_figure(const SearchSpec& spec, const SearchResult& result);

}  // namespace gaittrust::optimize
