// The pages in a real browser: headless Chromium opens each kind of page motbench writes (the
// sequence viewer on every dataset, a leaderboard's and a study's report.html), the test fails
// on any JavaScript error or failed resource, and for the viewer the page's self-check steps the
// slider, presses the arrow keys, plays, and reports what it drew on a known frame, which must
// match the data. Screenshots go to BUILD/browser/. Without Chromium the tests skip.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/child_process.hpp"
#include "core/io/text_file.hpp"
#include "results/leaderboard_run.hpp"
#include "results/sequence_view.hpp"
#include "support/paths.hpp"
#include "tests/results/sequence_view_case.hpp"

namespace motbench {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> find_chromium() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');)
    for (const char* name : {"chromium", "chromium-browser"})
      if (fs::exists(fs::path(dir) / name)) return (fs::path(dir) / name).string();
  return std::nullopt;
}

#define REQUIRE_CHROMIUM(var)                                                             \
  const std::optional<std::string> var = find_chromium();                                 \
  if (!var) {                                                                             \
    GTEST_SKIP() << "skipped: no chromium in PATH (ci/setup installs Debian's chromium)"; \
  }                                                                                       \
  static_assert(true)

fs::path out_dir() {
  const fs::path dir = fs::path(MOTBENCH_BINARY_DIR) / "browser";
  fs::create_directories(dir);
  return dir;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What Chromium made of a page: its DOM after the scripts ran, and its console log.
struct Loaded {
  std::string dom, log;
};

// Runs Chromium on `page` with the URL fragment `hash`: once for the DOM, once for a screenshot.
Loaded load(const std::string& chromium, const fs::path& page, const std::string& hash) {
  const fs::path base = out_dir() / page.stem();
  const std::vector<std::string> common{chromium,
                                        "--headless=new",
                                        "--disable-gpu",
                                        "--no-sandbox",
                                        "--no-first-run",
                                        "--disable-extensions",
                                        "--enable-logging=stderr",
                                        "--v=0",
                                        "--user-data-dir=" + (base.string() + ".profile"),
                                        "--virtual-time-budget=4000"};
  const std::string url = "file://" + fs::absolute(page).string() + hash;
  auto run = [&](std::vector<std::string> args, const std::string& out, const std::string& err) {
    std::vector<std::string> argv = common;
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back(url);
    const ProcessOutcome r = run_child_process({argv, "", out, err, 180});
    EXPECT_TRUE(r.succeeded()) << page << ": chromium " << r.describe(180) << "\n"
                               << first_lines(err, 20);
  };
  run({"--dump-dom"}, base.string() + ".dom.html", base.string() + ".log");
  run({"--screenshot=" + base.string() + ".png", "--window-size=1600,1000", "--hide-scrollbars"},
      base.string() + ".screenshot.out", base.string() + ".screenshot.log");
  EXPECT_TRUE(fs::exists(base.string() + ".png"));
  fs::remove_all(base.string() + ".profile");  // Chromium's profile: megabytes, of no use after
  return {read_file(base.string() + ".dom.html"),
          read_file(base.string() + ".log") + read_file(base.string() + ".screenshot.log")};
}

// Chromium logs uncaught exceptions and failed loads on its console; a file:// page's missing
// file is not logged, so the page, as the browser holds it, must load nothing at all: no src,
// and no href but to a place in the page.
void expect_no_errors_and_nothing_loaded(const Loaded& l) {
  for (const char* bad : {"Uncaught", "Failed to load resource", "net::ERR_"})
    EXPECT_EQ(l.log.find(bad), std::string::npos) << bad << " in the console:\n" << l.log;
  EXPECT_EQ(l.dom.find(" src="), std::string::npos);
  for (std::size_t at = l.dom.find(" href=\""); at != std::string::npos;
       at = l.dom.find(" href=\"", at + 1))
    EXPECT_EQ(l.dom[at + 7], '#') << l.dom.substr(at, 60);
}

std::string unescape(std::string s) {
  for (const auto& [from, to] :
       {std::pair{"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}})
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
      s.replace(at, std::string(from).size(), to);
  return s;
}

nlohmann::json self_check(const Loaded& l) {
  const std::string open = "<pre id=\"selftest\">";
  const std::size_t a = l.dom.find(open);
  if (a == std::string::npos) return nullptr;
  const std::size_t b = l.dom.find("</pre>", a);
  const std::string text = unescape(l.dom.substr(a + open.size(), b - a - open.size()));
  if (text.empty()) return nullptr;
  return nlohmann::json::parse(text);
}

// Tracks of frame f whose id was drawn in one of the ten frames before: those have a trail.
std::size_t expected_trails(const PerFrame<TrackedObject>& tracks, std::size_t f,
                            const std::function<bool(Category)>& drawn) {
  std::size_t n = 0;
  for (const TrackedObject& o : tracks[f]) {
    if (!drawn(o.category)) continue;
    bool seen = false;
    for (std::size_t b = 1; b <= 10 && b <= f && !seen; ++b)
      for (const TrackedObject& q : tracks[f - b])
        seen = seen || (q.track_id == o.track_id && drawn(q.category));
    n += seen;
  }
  return n;
}

// What panel k must show on frame f, counted from the data.
nlohmann::json expected_panel(const test::ViewCase& c, std::size_t k, std::size_t f) {
  const SequenceViewPage& p = c.page;
  const std::function<bool(Category)> drawn = [&](Category cat) {
    return std::find(p.settings.classes.begin(), p.settings.classes.end(), cat) !=
           p.settings.classes.end();
  };
  std::size_t gt = 0, det = 0, tracks = 0, tp = 0, fn = 0, fp = 0, idsw = 0;
  for (const auto& g : c.sequence->ground_truth[f]) gt += g.category != Category::DontCare;
  for (const auto& d : c.sequence->detections.at(p.source)[f]) det += drawn(d.category);
  for (const auto& o : p.trackers[k].tracks[f]) tracks += drawn(o.category);
  const FrameVerdicts v = clear_verdicts(test::tracker_view(c, k), p.settings)[f];
  for (Verdict x : v.gt)
    tp += x == Verdict::TruePositive, fn += x == Verdict::Missed, idsw += x == Verdict::IdSwitch;
  for (Verdict x : v.tracks) fp += x == Verdict::FalsePositive;
  const std::size_t radar = p.radar.empty() ? 0 : p.radar[f].size();
  return {{"trails", expected_trails(p.trackers[k].tracks, f, drawn)},
          {"gt", gt},
          {"det", det},
          {"tracks", tracks},
          {"tp", tp},
          {"fn", fn},
          {"fp", fp},
          {"idsw", idsw},
          {"radar", radar},
          {"doppler", radar},
          {"listed", fn + fp + idsw},
          {"ego", 2}};
}

// The frame the check looks at: past the first ten (so trails are drawn), the first with most
// kinds of error of the first tracker, an ID switch counting twice, so every marker is drawn.
std::size_t interesting_frame(const test::ViewCase& c) {
  const auto v = clear_verdicts(test::tracker_view(c, 0), c.page.settings);
  auto has = [](const std::vector<Verdict>& xs, Verdict x) {
    return std::find(xs.begin(), xs.end(), x) != xs.end() ? 1 : 0;
  };
  std::size_t best = 0;
  int best_score = -1;
  for (std::size_t f = std::min<std::size_t>(10, v.size() / 2); f < v.size(); ++f) {
    const int score = has(v[f].tracks, Verdict::FalsePositive) + has(v[f].gt, Verdict::Missed) +
                      2 * has(v[f].gt, Verdict::IdSwitch);
    if (score > best_score) best = f, best_score = score;
  }
  return best;
}

// The timeline's bars: one per (tracker, frame, kind) with a nonzero FP, FN or IDSW count.
std::size_t expected_bars(const test::ViewCase& c) {
  std::size_t bars = 0;
  for (std::size_t k = 0; k < c.page.trackers.size(); ++k)
    for (const FrameVerdicts& f : clear_verdicts(test::tracker_view(c, k), c.page.settings)) {
      bars += std::count(f.tracks.begin(), f.tracks.end(), Verdict::FalsePositive) > 0;
      bars += std::count(f.gt.begin(), f.gt.end(), Verdict::Missed) > 0;
      bars += std::count(f.gt.begin(), f.gt.end(), Verdict::IdSwitch) > 0;
    }
  return bars;
}

void check_viewer(const std::string& chromium, const test::ViewCase& c, const std::string& name) {
  const fs::path page = out_dir() / (name + ".html");
  write_file_atomically(page.string(), sequence_view_html(c.page));
  const std::size_t frame = interesting_frame(c);
  const Loaded l = load(chromium, page, "#selftest=" + std::to_string(frame));
  expect_no_errors_and_nothing_loaded(l);
  const nlohmann::json got = self_check(l);
  ASSERT_FALSE(got.is_null()) << "the page's self-check did not finish:\n" << l.log;
  EXPECT_EQ(got["errors"], nlohmann::json::array());
  EXPECT_EQ(got["slider"], frame);
  EXPECT_EQ(got["arrow_right"], frame + 1);
  EXPECT_EQ(got["arrow_left"], frame);
  EXPECT_GT(got["played"].get<int>(), 0);
  EXPECT_EQ(got["frame"], frame);
  EXPECT_EQ(got["frames"], c.sequence->num_frames());
  EXPECT_EQ(got["bars"], expected_bars(c));
  ASSERT_EQ(got["panels"].size(), c.page.trackers.size());
  for (std::size_t k = 0; k < c.page.trackers.size(); ++k) {
    const nlohmann::json want = expected_panel(c, k, frame);
    for (const auto& [key, value] : want.items())
      EXPECT_EQ(got["panels"][k][key], value)
          << name << " panel " << k << " frame " << frame << ": " << key;
    EXPECT_GT(got["panels"][k]["rings"].get<int>(), 0);
  }
}

TEST(Browser, ViewerOfTwoTrackersOnSynthetic) {
  REQUIRE_CHROMIUM(chromium);
  const test::ViewCase c = test::view_case(
      "synthetic", "", "radar", "0008", {{"ab3dmot-mh", "vod-smurf"}, {"castrack", "vod-smurf"}});
  check_viewer(*chromium, c, "view-synthetic-0008");
}

TEST(Browser, ViewerOnKitti) {
  REQUIRE_CHROMIUM(chromium);
  MOTBENCH_REQUIRE_DIR(test::data_dir() + "/kitti");
  test::ViewCase c = test::view_case("kitti", test::data_dir(), "pointrcnn", "0001",
                                     {{"ab3dmot", "kitti-pointrcnn"}});
  check_viewer(*chromium, c, "view-kitti-0001");
}

TEST(Browser, ViewerWithRadarPointsOnViewOfDelft) {
  REQUIRE_CHROMIUM(chromium);
  const std::string radar = test::data_dir() + "/vod/radar/0008.json";
  if (!fs::exists(radar)) {
    GTEST_SKIP() << "skipped: " << radar << " is absent";
  }
  test::ViewCase c =
      test::view_case("vod", test::data_dir(), "smurf", "0008", {{"ab3dmot", "vod-smurf"}});
  c.page.radar = read_radar_points(radar, c.sequence->num_frames());
  check_viewer(*chromium, c, "view-vod-0008");
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Browser, LeaderboardReport) {
  REQUIRE_CHROMIUM(chromium);
  LeaderboardPlan plan{{"synthetic"}, {"ab3dmot", "castrack"}, "val", "", {}, {}};
  nlohmann::ordered_json info;
  const auto board = run_leaderboard(plan, RunControl{2, nullptr, {}}, {}, info);
  ASSERT_TRUE(board);
  const fs::path dir = out_dir() / "leaderboard";
  fs::create_directories(dir);
  write_leaderboard(dir.string(), *board, info);
  const fs::path page = out_dir() / "leaderboard-report.html";
  fs::copy_file(dir / "report.html", page, fs::copy_options::overwrite_existing);
  const Loaded l = load(*chromium, page, "");
  expect_no_errors_and_nothing_loaded(l);
  const std::size_t boards = board_keys(*board).size();
  // The browser's DOM holds what was written: the summary, the paper's Table 4 for each of the
  // two evaluations (3d-iou, center-dist; no Table 5 without ab3dmot-mh and ab3dmot-all), five
  // tables per board.
  EXPECT_EQ(occurrences(l.dom, "<table"), 1 + 2 + 5 * boards);
  EXPECT_EQ(occurrences(l.dom, "<pre class=\"show\""), boards);
  EXPECT_EQ(occurrences(l.dom, "<li><a href=\"#board-"), boards);
  EXPECT_GE(occurrences(l.dom, "<svg"), 2 * boards);
}

// Runs the motbench executable; its failure fails the test.
void motbench(const std::string& args, const fs::path& log) {
  std::vector<std::string> argv{test::motbench_exe()};
  std::stringstream words(args);
  for (std::string w; words >> w;) argv.push_back(w);
  const ProcessOutcome r = run_child_process({argv, "", log.string(), log.string() + ".err", 600});
  ASSERT_TRUE(r.succeeded()) << args << ": " << r.describe(600) << "\n"
                             << first_lines(log.string() + ".err", 10);
}

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(read_file(p));
}

TEST(Browser, StudyReports) {
  REQUIRE_CHROMIUM(chromium);
  const fs::path dir = out_dir() / "studies";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string data = (dir / "sim").string();
  motbench("simulate --sequences 3 --val-sequences 1 --frames 60 --out " + data, dir / "sim.log");
  const std::string task = " --dataset " + data +
                           " --detections radar --class pedestrian --train 0000,0001 --holdout "
                           "0002 --protocol kitti --similarity center-dist --d0 3 --min-height -1";
  motbench("tune --preset ab3dmot --budget 8 --no-baseline" + task + " --out " +
               (dir / "numbers").string(),
           dir / "numbers.log");
  motbench("tune --search pipeline --budget 40" + task + " --out " + (dir / "pipeline").string(),
           dir / "pipeline.log");

  // A study of numbers: its convergence and one plot per parameter with a point per evaluation.
  const nlohmann::json study = read_json(dir / "numbers" / "study.json");
  fs::copy_file(dir / "numbers" / "report.html", out_dir() / "study-report.html",
                fs::copy_options::overwrite_existing);
  const Loaded numbers = load(*chromium, out_dir() / "study-report.html", "");
  expect_no_errors_and_nothing_loaded(numbers);
  const std::size_t parameters = study["space"]["parameters"].size();
  ASSERT_GT(parameters, 0u);
  EXPECT_EQ(occurrences(numbers.dom, "class=\"scatter\""), parameters);
  EXPECT_EQ(occurrences(numbers.dom, "class=\"point\""),
            parameters * study["evaluations"].get<std::size_t>());
  EXPECT_NE(numbers.dom.find("Convergence"), std::string::npos);

  // The pipeline search: a table row per combination tried.
  const nlohmann::json search = read_json(dir / "pipeline" / "study.json");
  fs::copy_file(dir / "pipeline" / "report.html", out_dir() / "pipeline-report.html",
                fs::copy_options::overwrite_existing);
  const Loaded pipeline = load(*chromium, out_dir() / "pipeline-report.html", "");
  expect_no_errors_and_nothing_loaded(pipeline);
  const std::size_t combinations = search["classes"]["pedestrian"]["combinations"].size();
  ASSERT_GT(combinations, 1u);
  const std::size_t table = pipeline.dom.find("<table class=\"combinations\"");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = pipeline.dom.substr(table, pipeline.dom.find("</table>", table) - table);
  EXPECT_EQ(occurrences(rows, "<tr>"), 1 + combinations);
}

}  // namespace
}  // namespace motbench
