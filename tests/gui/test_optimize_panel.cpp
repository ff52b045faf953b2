// The Optimise panel, headless: a search run from the panel finishes off the UI thread with the
// front `gaittrust optimize` writes for the same gait, rule, ranges and seed (to the last digit);
// the front is published per generation while it runs; clicking a point loads its gait as one
// undo step and moves the current gait's mark onto it; Cancel stops the thread within frames, and
// a workbench closed mid-search does not wait for the search. Label `threads` (TSan).
#include <gtest/gtest.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/physics/locomotion.hpp>
#include <gaittrust/text/number_format.hpp>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "../support/shared_helpers.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

namespace {

using OptimizeClock = std::chrono::steady_clock;

// tests/optimize's search (sidewind, two keys, trust against blur), small enough for a second.
gui::OptimizeSettings optimize_test_settings() {
  gui::OptimizeSettings s;
  s.vary = {{"lateral.amplitude_rad", 0.2, 1.2}, {"temporal_freq_rad_s", 1.0, 7.0}};
  s.objectives = {optimize::Objective::trusted_share, optimize::Objective::blur};
  s.population = 16;
  s.generations = 10;
  s.seed = 7;
  return s;
}

// Frames (10 ms apart) until the search has ended, at most `limit_s`; returns the longest frame.
double optimize_frames_until_done(HeadlessImGui& imgui, gui::Workbench& wb, double& t,
                                  double limit_s) {
  double longest_ms = 0.0;
  const auto begin = OptimizeClock::now();
  while ((wb.optimizer.running() || !wb.actions.empty()) &&
         std::chrono::duration<double>(OptimizeClock::now() - begin).count() < limit_s) {
    const auto f0 = OptimizeClock::now();
    imgui.frame(wb, t += 0.01);
    longest_ms = std::max(
        longest_ms, std::chrono::duration<double, std::milli>(OptimizeClock::now() - f0).count());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  imgui.frame(wb, t += 0.01);
  return longest_ms;
}

bool optimize_dominates(const optimize::SearchSpec& s, const optimize::Evaluation& a,
                        const optimize::Evaluation& b) {
  bool better = false;
  for (optimize::Objective id : s.objectives) {
    const double x = optimize::minimised(id, a.score.value(id));
    const double y = optimize::minimised(id, b.score.value(id));
    if (x > y) {
      return false;
    }
    better = better || x < y;
  }
  return better;
}

ImVec2 optimize_centre(const std::array<float, 4>& r) {
  return ImVec2(0.5f * (r[0] + r[2]), 0.5f * (r[1] + r[3]));
}

// A workbench with the Optimise tab in front and the test search run from the panel to its end.
struct OptimizeBench {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  double longest_ms = 0.0;  // the longest frame while it ran
  // The panel's fields set, then its Run button clicked.
  explicit OptimizeBench(const gui::OptimizeSettings& settings = optimize_test_settings()) {
    wb.view.show_optimize_tab = true;
    wb.fields.optimize = settings;
    imgui.frame(wb, t);
    imgui.frame(wb, t += 0.1);
    click(optimize_centre(wb.drawn.items.at("optimize Run")));
    longest_ms = optimize_frames_until_done(imgui, wb, t, 60.0);
  }
  // A left click at `p` (hover, press, release), then a frame that applies what it queued.
  void click(ImVec2 p) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = p;
    imgui.frame(wb, t += 0.1);
    io.MouseDown[0] = true;
    imgui.frame(wb, t += 0.1);
    io.MouseDown[0] = false;
    imgui.frame(wb, t += 0.1);
    imgui.frame(wb, t += 0.1);
  }
};

}  // namespace

TEST(OptimizePanel, RunFinishesWithTheFrontOfTheCliForTheSameSeed) {
  OptimizeBench bench;
  gui::Workbench& wb = bench.wb;
  ASSERT_EQ(wb.optimizer.state(), gui::OptimizeModel::State::finished)
      << wb.status << wb.optimizer.message();
  ASSERT_TRUE(wb.optimizer.result().has_value());
  const auto& snap = wb.optimizer.snapshot();
  EXPECT_EQ(snap.evaluations, 16u * 11u);
  EXPECT_EQ(snap.generation, 10);
  EXPECT_TRUE(test_support::contains(wb.status, "176 evaluations")) << wb.status;
  std::printf("search of 176 evaluations: %.3f s; longest frame %.1f ms, %zu snapshots taken\n",
              wb.optimizer.elapsed_s(), bench.longest_ms, wb.optimizer.generations_published());

  // The same search through the command line, from the same gait and rule.
  const auto dir = test_support::fresh_temp_dir("gaittrust_optimize_panel");
  const std::string gait = (dir / "start.gait.json").string();
  io::write_gait_file(gait, wb.doc.gait());
  ASSERT_EQ(wb.doc.rule().kind, TrustRuleKind::threshold);
  const std::string out = (dir / "front").string();
  const std::string cmd = std::string(GAITTRUST_CLI) + " optimize --gait " +
                          test_support::quoted(gait) +
                          " --vary lateral.amplitude_rad=0.2:1.2 --vary temporal_freq_rad_s=1:7"
                          " --objectives trusted-share,blur --threshold-deg " +
                          io::format_number(wb.doc.rule().threshold_deg) +
                          " --population 16 --generations 10 --seed 7 --out " +
                          test_support::quoted(out) + " 2> /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto rows = test_support::csv_rows(test_support::slurp(out + "/pareto.csv"));
  ASSERT_EQ(rows.size(), snap.front.size() + 1);
  ASSERT_GE(snap.front.size(), 2u);
  const optimize::SearchSpec& spec = wb.optimizer.spec();
  for (std::size_t i = 0; i < snap.front.size(); ++i) {
    const auto& e = snap.front[i];
    const std::vector<std::string> mine{
        io::format_number(e.values[0]), io::format_number(e.values[1]),
        io::format_number(e.score.trusted_share), io::format_number(e.score.blur_px)};
    EXPECT_EQ(std::vector<std::string>(rows[i + 1].begin(), rows[i + 1].begin() + 4), mine) << i;
    // And the gait it loads is the CLI's gait file of that row.
    EXPECT_EQ(io::format_gait(wb.optimizer.gait_of(e)),
              test_support::slurp(out + "/" + rows[i + 1][4]))
        << i;
  }
  // Its properties: no point dominates another; the start dominates none of them.
  for (const auto& a : snap.front) {
    EXPECT_TRUE(a.feasible());
    for (const auto& b : snap.front) {
      EXPECT_FALSE(optimize_dominates(spec, a, b));
    }
    ASSERT_TRUE(snap.start.has_value());
    EXPECT_FALSE(optimize_dominates(spec, *snap.start, a));
  }
  // The plot drew each point and the current gait's mark (the start: the gait is unchanged).
  EXPECT_TRUE(wb.drawn.items.count("optimize point " + std::to_string(snap.front.size() - 1)));
  ASSERT_TRUE(wb.drawn.items.count("optimize current"));
  ASSERT_TRUE(wb.optimizer.current_score().has_value());
  EXPECT_EQ(wb.optimizer.current_score()->trusted_share, snap.start->score.trusted_share);
  EXPECT_EQ(wb.optimizer.current_score()->blur_px, snap.start->score.blur_px);
}

TEST(OptimizePanel, FrontIsPublishedEachGenerationAndEqualsTheFrontOfWhatWasEvaluated) {
  // The search's progress callback, as the panel's thread uses it: NSGA-II hands it a generation
  // at once (one batch), so after generation g it holds the first (g + 1) x population
  // evaluations, and the live front is pareto_indices over them.
  HeadlessImGui imgui;
  gui::Workbench wb;
  optimize::SearchSpec spec =
      gui::OptimizeModel::spec_of(optimize_test_settings(), wb.doc.gait(), wb.doc.rule(), nullptr);
  std::vector<std::size_t> sizes;
  spec.progress = [&](const std::vector<optimize::Evaluation>& all, std::size_t total) {
    sizes.push_back(all.size());
    EXPECT_EQ(total, 16u * 11u);
  };
  const optimize::SearchResult whole = optimize::run_search(spec);
  std::vector<std::size_t> generations;
  for (std::size_t g = 1; g <= 11; ++g) {
    generations.push_back(16u * g);
  }
  EXPECT_EQ(sizes, generations);
  // A single objective (pagmo's SGA) evaluates a gait at a time after the first population: a
  // population a generation all the same, the last call at every whole generation.
  optimize::SearchSpec one = spec;
  one.objectives = {optimize::Objective::trusted_share};
  sizes.clear();
  EXPECT_EQ(optimize::run_search(one).all.size(), 16u * 11u);
  EXPECT_EQ(std::count_if(sizes.begin(), sizes.end(), [](std::size_t n) { return n % 16 == 0; }),
            11);
  // The incremental front of the panel's thread is the front of everything (checked at the end:
  // the model's live snapshot after the last generation is replaced by the search's own).
  std::vector<optimize::Evaluation> front;
  std::size_t seen = 0;
  for (std::size_t n = 16; n <= whole.all.size(); n += 16) {
    std::vector<optimize::Evaluation> pool = front;
    pool.insert(pool.end(), whole.all.begin() + static_cast<long>(seen),
                whole.all.begin() + static_cast<long>(n));
    seen = n;
    front.clear();
    for (std::size_t i : optimize::pareto_indices(spec, pool)) {
      front.push_back(pool[i]);
    }
    const std::vector<optimize::Evaluation> prefix(whole.all.begin(),
                                                   whole.all.begin() + static_cast<long>(n));
    const auto direct = optimize::pareto_indices(spec, prefix);
    ASSERT_EQ(front.size(), direct.size()) << n;
    for (std::size_t k = 0; k < direct.size(); ++k) {
      EXPECT_EQ(front[k].values, prefix[direct[k]].values) << n << " " << k;
    }
  }
}

TEST(OptimizePanel, LiveFrontIsRightWhenAGenerationIsOneBatchOnThreads) {
  // A physics objective: each generation is one batch on 2 threads (LocalBatchEvaluator). Every
  // snapshot the UI thread takes is the front of the first (g + 1) x population evaluations, and
  // the finished front is the one-thread search's.
  if (physics::mujoco_version() == "none") {
    GTEST_SKIP() << "built without physics";
  }
  HeadlessImGui imgui;
  gui::Workbench wb;
  gui::OptimizeSettings settings;
  settings.vary = {{"lateral.amplitude_rad", 0.3, 0.9}};
  settings.objectives = {optimize::Objective::trusted_share, optimize::Objective::speed};
  settings.population = 8;
  settings.generations = 2;
  optimize::SearchSpec spec =
      gui::OptimizeModel::spec_of(settings, wb.doc.gait(), wb.doc.rule(), nullptr);
  spec.motion.physics_cycles = 1.0;
  spec.threads = 2;
  optimize::SearchSpec one_thread = spec;
  one_thread.threads = 1;
  gui::OptimizeModel model;
  model.start(spec);
  std::vector<gui::OptimizeSnapshot> seen;
  while (model.running()) {
    const bool ended = model.poll();
    if (!ended && model.snapshot().generation >= 0 &&
        (seen.empty() || seen.back().generation != model.snapshot().generation)) {
      seen.push_back(model.snapshot());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(model.state(), gui::OptimizeModel::State::finished) << model.message();
  const optimize::SearchResult serial = optimize::run_search(one_thread);
  const optimize::SearchResult& threaded = *model.result();
  ASSERT_EQ(threaded.all.size(), 8u * 3u);
  ASSERT_EQ(threaded.pareto, serial.pareto);
  ASSERT_FALSE(seen.empty());
  for (const gui::OptimizeSnapshot& snap : seen) {
    const auto n = 8u * static_cast<std::size_t>(snap.generation + 1);
    EXPECT_EQ(snap.evaluations, n);
    const std::vector<optimize::Evaluation> prefix(serial.all.begin(),
                                                   serial.all.begin() + static_cast<long>(n));
    const auto direct = optimize::pareto_indices(spec, prefix);
    ASSERT_EQ(snap.front.size(), direct.size()) << snap.generation;
    for (std::size_t k = 0; k < direct.size(); ++k) {
      EXPECT_EQ(snap.front[k].values, prefix[direct[k]].values) << snap.generation << " " << k;
      EXPECT_EQ(snap.front[k].motion.distance_m_per_cycle,
                prefix[direct[k]].motion.distance_m_per_cycle);
    }
  }
  std::printf("%zu live snapshots seen of 3 generations\n", seen.size());
}

TEST(OptimizePanel, ClickingAPointLoadsItsGaitAsOneUndoStep) {
  OptimizeBench bench;
  gui::Workbench& wb = bench.wb;
  const Gait before = *find_preset("sidewind");  // the workbench's first gait
  ASSERT_EQ(wb.doc.gait(), before);
  ASSERT_EQ(wb.optimizer.state(), gui::OptimizeModel::State::finished) << wb.status;
  const auto& front = wb.optimizer.snapshot().front;
  ASSERT_GE(front.size(), 2u);
  const std::size_t k = front.size() - 1;  // the last: the least blur
  const Gait expected = wb.optimizer.gait_of(front[k]);
  ASSERT_NE(expected, before);
  ASSERT_FALSE(wb.doc.can_undo());

  const ImVec2 p = optimize_centre(wb.drawn.items.at("optimize point " + std::to_string(k)));
  bench.click(p);
  EXPECT_EQ(wb.doc.gait(), expected) << wb.status;
  EXPECT_TRUE(test_support::contains(wb.status, "front gait")) << wb.status;
  // The current gait's mark is on the point now.
  const ImVec2 mark = optimize_centre(wb.drawn.items.at("optimize current"));
  EXPECT_NEAR(mark.x, p.x, 1.0f);
  EXPECT_NEAR(mark.y, p.y, 1.0f);
  // One undo step back to the gait before.
  wb.actions.push(gui::action::Undo{});
  bench.imgui.frame(wb, bench.t += 0.1);
  EXPECT_EQ(wb.doc.gait(), before);
  EXPECT_FALSE(wb.doc.can_undo());

  // A click away from every point loads nothing.
  const auto plot = wb.drawn.items.at("optimize plot");
  bench.click(ImVec2(plot[0] + 2.0f, plot[1] + 2.0f));
  EXPECT_EQ(wb.doc.gait(), before);
}

TEST(OptimizePanel, OneObjectiveIsPlottedAgainstTheFirstKey) {
  gui::OptimizeSettings one = optimize_test_settings();
  one.objectives = {optimize::Objective::trusted_share};
  OptimizeBench bench(one);
  gui::Workbench& wb = bench.wb;
  ASSERT_EQ(wb.optimizer.state(), gui::OptimizeModel::State::finished) << wb.status;
  // pagmo's SGA; the front of one objective is its best value, the first gait that reached it.
  const auto& all = wb.optimizer.result()->all;
  double best = 0.0;
  for (const auto& e : all) {
    best = e.feasible() ? std::max(best, e.score.trusted_share) : best;
  }
  const auto& front = wb.optimizer.snapshot().front;
  ASSERT_EQ(front.size(), 1u);
  EXPECT_EQ(front[0].score.trusted_share, best);
  // x is the first key: the point left of the start's mark where its amplitude is smaller.
  const ImVec2 point = optimize_centre(wb.drawn.items.at("optimize point 0"));
  const ImVec2 mark = optimize_centre(wb.drawn.items.at("optimize current"));
  const double start_amplitude = wb.doc.gait().lateral.amplitude_rad;
  EXPECT_EQ(point.x < mark.x, front[0].values[0] < start_amplitude);
  EXPECT_LT(point.y, mark.y);  // a higher share: higher up
}

TEST(OptimizePanel, CancelStopsTheThreadAndClosingDoesNotWaitForTheSearch) {
  HeadlessImGui imgui;
  double t = 0.0;
  gui::OptimizeSettings big = optimize_test_settings();
  big.population = 400;
  big.generations = 2000;  // 800 400 evaluations: over a minute
  {
    gui::Workbench wb;
    wb.view.show_optimize_tab = true;
    wb.actions.push(gui::action::StartOptimize{big});
    const auto begin = OptimizeClock::now();
    while (wb.optimizer.snapshot().generation < 1 &&
           std::chrono::duration<double>(OptimizeClock::now() - begin).count() < 30.0) {
      imgui.frame(wb, t += 0.01);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(wb.optimizer.running());
    ASSERT_GE(wb.optimizer.snapshot().generation, 1);
    EXPECT_TRUE(wb.animating());  // frames keep coming to show the progress
    // The Cancel button in Run's place.
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = optimize_centre(wb.drawn.items.at("optimize Cancel"));
    imgui.frame(wb, t += 0.01);
    io.MouseDown[0] = true;
    imgui.frame(wb, t += 0.01);
    io.MouseDown[0] = false;
    const auto cancelled = OptimizeClock::now();
    const double longest_ms = optimize_frames_until_done(imgui, wb, t, 10.0);
    const double stop_s = std::chrono::duration<double>(OptimizeClock::now() - cancelled).count();
    EXPECT_EQ(wb.optimizer.state(), gui::OptimizeModel::State::cancelled);
    EXPECT_LT(wb.optimizer.snapshot().evaluations, 400u * 2001u);
    EXPECT_GE(wb.optimizer.snapshot().front.size(), 1u);  // the front so far stays
    EXPECT_TRUE(test_support::contains(wb.status, "cancelled")) << wb.status;
    EXPECT_LT(stop_s, 5.0);
    EXPECT_LT(longest_ms, 1000.0);
    std::printf("stopped %.3f s after Cancel, longest frame %.1f ms\n", stop_s, longest_ms);
    // A new run can start after it.
    wb.actions.push(gui::action::StartOptimize{optimize_test_settings()});
    optimize_frames_until_done(imgui, wb, t, 60.0);
    EXPECT_EQ(wb.optimizer.state(), gui::OptimizeModel::State::finished);
  }
  // Closed while searching: the destructor stops the search at its next evaluation.
  const auto begin = OptimizeClock::now();
  {
    gui::Workbench wb;
    wb.actions.push(gui::action::StartOptimize{big});
    imgui.frame(wb, t += 0.01);
    ASSERT_TRUE(wb.optimizer.running());
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_LT(std::chrono::duration<double>(OptimizeClock::now() - begin).count(), 5.0);
}

TEST(OptimizePanel, BadSettingsAreAMessageNamingTheFieldAndStartNothing) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  std::vector<std::pair<gui::OptimizeSettings, std::string>> cases;
  gui::OptimizeSettings s = optimize_test_settings();
  s.vary[0] = {"lateral.amplitude_rad", 0.8, 1.2};  // sidewind's 0.6 outside
  cases.emplace_back(s, "--vary lateral.amplitude_rad");
  s = optimize_test_settings();
  s.constraints = {"trusted-share>=0.5", "trusted-share<=0.2"};  // contradictory
  cases.emplace_back(s, "--constraint");
  s = optimize_test_settings();
  s.population = 10;  // not a multiple of 4
  cases.emplace_back(s, "--population");
  s = optimize_test_settings();
  s.objectives.clear();
  cases.emplace_back(s, "--objectives");
  for (const auto& [settings, want] : cases) {
    wb.message.clear();
    wb.actions.push(gui::action::StartOptimize{settings});
    imgui.frame(wb, t += 0.1);
    EXPECT_FALSE(wb.optimizer.has_run()) << want;
    EXPECT_TRUE(test_support::contains(wb.message, want)) << wb.message;
  }
}
