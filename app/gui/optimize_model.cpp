#include "gui/optimize_model.hpp"

#include <algorithm>
#include <chrono>
#include <gaittrust/error.hpp>
#include <gaittrust/text/number_format.hpp>
#include <utility>

namespace gaittrust::gui {

namespace {

double optimize_clock_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The panel's fields by the names of the options they stand for, so a message reads as the
// command line's would.
std::string vary_text(const OptimizeVaryRow& row) {
  return row.key + "=" + io::format_number(row.lo) + ":" + io::format_number(row.hi);
}

}  // namespace

OptimizeModel::~OptimizeModel() {
  if (worker_.joinable()) {
    shared_->cancel = true;
    worker_.join();
  }
}

optimize::SearchSpec OptimizeModel::spec_of(const OptimizeSettings& settings, const Gait& base,
                                            const TrustRule& rule,
                                            std::shared_ptr<const RobotChain> robot) {
  optimize::SearchSpec spec;
  spec.base = base;
  spec.rule = rule;
  spec.robot = std::move(robot);
  for (const auto& row : settings.vary) {
    const std::string text = vary_text(row);
    spec.vary.push_back(optimize::parse_vary_range(text, "--vary " + text));
  }
  spec.objectives = settings.objectives;
  for (const auto& c : settings.constraints) {
    spec.constraints.push_back(optimize::parse_constraint(c, "--constraint " + c));
  }
  optimize::check_constraints_satisfiable(spec.constraints, "--constraint");
  if (!(settings.camera.exposure_s >= 1e-6 && settings.camera.exposure_s <= 10.0) ||
      !(settings.camera.focal_px >= 1e-3 && settings.camera.focal_px <= 1e6)) {
    throw InputError("--exposure-s", "",
                     "expected an exposure in [1e-6, 10] s and a focal "
                     "length in [1e-3, 1e6] px");
  }
  spec.camera = settings.camera;
  if (settings.seed < 0 || settings.seed > 4294967295LL) {
    throw InputError("--seed", "",
                     "expected 0 to 4294967295, got " + std::to_string(settings.seed));
  }
  spec.population = settings.population;
  spec.generations = settings.generations;
  spec.seed = static_cast<unsigned>(settings.seed);
  // With a physics objective a generation is one batch on every core (optimize --threads); the
  // front does not depend on it.
  spec.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  optimize::check_search_spec(spec);
  return spec;
}

void OptimizeModel::start(optimize::SearchSpec spec) {
  if (running()) {
    throw InputError("Optimise", "", "expected the running search to end first (Cancel)");
  }
  optimize::check_search_spec(spec);
  if (worker_.joinable()) {
    worker_.join();  // ended already (poll() joins it; a caller that did not poll)
  }
  spec_ = std::make_shared<const optimize::SearchSpec>(std::move(spec));
  shared_ = std::make_shared<Shared>();
  snapshot_ = OptimizeSnapshot{};
  published_ = 0;
  result_.reset();
  message_.clear();
  scored_revision_ = -1;
  state_ = State::running;
  started_s_ = optimize_clock_s();
  worker_ = std::thread(&OptimizeModel::run, spec_, shared_);
}

// The search's thread. It runs the search as `optimize` does: Cancel is the search's stop flag
// and the live front comes from its progress callback, called after each batch (NSGA-II: a
// generation at once, on the local batch evaluator's threads when physics runs; one objective: a
// gait at a time), published when a whole generation (`population` evaluations) is in. The live
// front is kept incrementally: the front of (the last front and the new evaluations) is the front
// of every evaluation so far, with the same first-evaluated rule for ties, since the last front
// comes first and holds the earliest of its vectors.
void OptimizeModel::run(std::shared_ptr<const optimize::SearchSpec> spec,
                        std::shared_ptr<Shared> s) {
  std::vector<optimize::Evaluation> front;
  std::size_t seen = 0;
  optimize::SearchSpec search = *spec;
  search.stop = &s->cancel;
  const auto population = static_cast<std::size_t>(spec->population);
  search.progress = [&](const std::vector<optimize::Evaluation>& all, std::size_t) {
    if (all.size() % population != 0) {
      return;
    }
    std::vector<optimize::Evaluation> pool = std::move(front);
    pool.insert(pool.end(), all.begin() + static_cast<long>(seen), all.end());
    seen = all.size();
    front.clear();
    for (std::size_t i : optimize::pareto_indices(*spec, pool)) {
      front.push_back(pool[i]);
    }
    const std::lock_guard<std::mutex> hold(s->lock);
    s->snapshot.generation = static_cast<int>(all.size() / population) - 1;
    s->snapshot.evaluations = all.size();
    s->snapshot.front = front;
    s->snapshot.start = all.front();
    ++s->version;
  };
  try {
    optimize::SearchResult r = optimize::run_search(search);
    const std::lock_guard<std::mutex> hold(s->lock);
    if (r.interrupted) {
      s->cancelled = true;  // the stop flag: Cancel (the batch in hand dropped)
    } else {
      // The finished front is the search's own (exactly `optimize`'s pareto.csv).
      s->snapshot.front.clear();
      for (std::size_t i : r.pareto) {
        s->snapshot.front.push_back(r.all[i]);
      }
      s->snapshot.evaluations = r.all.size();
      if (!r.all.empty()) {
        s->snapshot.start = r.all.front();
      }
      ++s->version;
      s->result = std::move(r);
    }
  } catch (const std::exception& e) {
    const std::lock_guard<std::mutex> hold(s->lock);
    s->error = e.what();
  }
  const std::lock_guard<std::mutex> hold(s->lock);
  s->done = true;
}

void OptimizeModel::cancel() {
  if (running()) {
    shared_->cancel = true;
  }
}

bool OptimizeModel::poll() {
  if (!running()) {
    return false;
  }
  bool done = false;
  {
    const std::lock_guard<std::mutex> hold(shared_->lock);
    if (shared_->version != published_) {
      snapshot_ = shared_->snapshot;
      published_ = shared_->version;
    }
    done = shared_->done;
    if (done) {
      result_ = std::move(shared_->result);
      message_ = shared_->error;
      state_ = shared_->cancelled ? State::cancelled
               : message_.empty() ? State::finished
                                  : State::failed;
    }
  }
  if (done && worker_.joinable()) {
    worker_.join();  // the thread has set `done` as its last step
  }
  if (done) {
    ended_s_ = optimize_clock_s();
  }
  return done;
}

void OptimizeModel::wait() {
  if (running() && worker_.joinable()) {
    worker_.join();
  }
}

double OptimizeModel::elapsed_s() const {
  if (state_ == State::idle) {
    return 0.0;
  }
  return (running() ? optimize_clock_s() : ended_s_) - started_s_;
}

Gait OptimizeModel::gait_of(const optimize::Evaluation& e) const {
  return optimize::gait_of(*spec_, e.values);
}

void OptimizeModel::score_current(const Gait& gait, long long revision) {
  if (!has_run() || (revision == scored_revision_ && scored_spec_ == spec_.get())) {
    return;
  }
  scored_revision_ = revision;
  scored_spec_ = spec_.get();
  score_.reset();
  try {
    validate(gait, "optimize");
    if (spec_->robot) {
      check_joint_count(gait, *spec_->robot, "optimize");
    }
    bool blur = false;
    for (optimize::Objective id : optimize::measured_objectives(*spec_)) {
      blur = blur || id == optimize::Objective::blur;
    }
    optimize::TrustEvaluator evaluator(spec_->rule, spec_->robot, blur, spec_->camera);
    score_ = evaluator.evaluate(gait);
  } catch (const InputError&) {
    score_.reset();  // not a gait of the run: no mark
  }
}

}  // namespace gaittrust::gui
