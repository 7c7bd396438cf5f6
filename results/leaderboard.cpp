#include "results/leaderboard.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "core/eval/results_json.hpp"
#include "core/io/text_file.hpp"
#include "results/board_layout.hpp"
#include "results/leaderboard_gain.hpp"
#include "results/leaderboard_report.hpp"
#include "results/svg_chart.hpp"

namespace motbench {

namespace {

const char* const kPaperColumns[] = {"HOTA", "DetA", "AssA", "MOTA", "MOTP"};

std::vector<Column> paper_columns() {
  std::vector<Column> cols;
  for (const char* c : kPaperColumns) cols.push_back({c});
  return cols;
}

// The paper tables' five values out of the eight leaderboard values.
std::vector<std::optional<double>> paper_values(const ClassMetrics& m) {
  const auto v = leaderboard_values(m);
  return {v[0], v[1], v[2], v[4], v[5]};
}

// Whether a cell was evaluated with AB3DMOT's metrics (its board gains their tables).
bool has_ab3dmot_values(const LeaderboardCell& c) {
  return !c.result.combined.empty() && ab3dmot_layout().shows(c.result.combined.front());
}

// What the line under each board with tuned rows says (preset_gain_lines).
std::string gain_legend() {
  return fmt::format(
      " Under the tables of a board with tuned rows, a line per tuned row gives, per class, its "
      "HOTA gain over the best preset row of that class (named in parentheses), in HOTA points, "
      "with the paired bootstrap {:g} % interval over the board's sequences in brackets.",
      100 * BootstrapSettings{}.level);
}

// The sentences under a page's title: how to read values, bold, and any tuned or offline rows.
std::string legend(const Leaderboard& lb) {
  const auto any = [&](auto pred) { return std::any_of(lb.cells.begin(), lb.cells.end(), pred); };
  std::string s = any(has_ab3dmot_values)
                      ? "Values in %, except IDSW, IDS and FRAG (counts). Best of each column in "
                        "bold. AB3DMOT tables: its evaluate.py (sAMOTA, AMOTA, AMOTP over its "
                        "recall points; MOTA, IDS, FRAG at its best-MOTA threshold)."
                      : "Values in %, except IDSW (a count). Best of each column in bold.";
  if (any([](const LeaderboardCell& c) { return c.tuned_on.has_value(); }))
    s += " Rows named tuned:FOLDER are studies of motbench tune, tracked with their "
         "tracker.json, on the boards of the dataset and detections they were tuned on (never on "
         "a sequence they were tuned on)." +
         gain_legend();
  if (any([](const LeaderboardCell& c) { return c.offline; }))
    s += " Offline trackers (their track filter uses later frames) are listed last and never "
         "marked best.";
  return s;
}

std::string title_of(const BoardKey& k) {
  return fmt::format("{} / {} / {}", k.dataset, k.source, k.evaluation);
}

std::string html_table(const Table& t) {
  std::string s = "<table>\n<caption>" + xml_escape(t.title) + "</caption>\n<tr><th>" +
                  xml_escape(t.row_header) + "</th>";
  for (const auto& c : t.columns)
    s += "<th>" + xml_escape(c.name + (c.percent ? " %" : "")) + "</th>";
  s += "</tr>\n";
  std::vector<std::optional<std::size_t>> best(t.columns.size());
  for (std::size_t c = 0; c < t.columns.size(); ++c) best[c] = t.best_row(c);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    s += "<tr><td>" + xml_escape(t.rows[r]) + "</td>";
    for (std::size_t c = 0; c < t.columns.size(); ++c) {
      const std::string cell = xml_escape(format_cell(t.columns[c], t.values[r][c]));
      s += best[c] == r ? "<td><b>" + cell + "</b></td>" : "<td>" + cell + "</td>";
    }
    s += "</tr>\n";
  }
  return s + "</table>\n";
}

std::string class_label(const Evaluation& e, std::size_t i) {
  return std::string(category_name(e.settings.classes[i]));
}

// A table of HOTA values as a bar chart: columns are the groups, rows the series (an empty
// cell is drawn as 0).
BarChart hota_bar_chart(const Table& t, std::string title) {
  BarChart bars{std::move(title), "HOTA", {}, {}, 1.0};
  for (const Column& c : t.columns) bars.categories.push_back(c.name);
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    Series bar{t.rows[r], {}};
    for (const auto& v : t.values[r]) bar.values.push_back(v.value_or(0.0));
    bars.series.push_back(std::move(bar));
  }
  return bars;
}

// The page's opening summary: per board, the best ranked row per class and its HOTA.
std::string summary_html(const Leaderboard& lb) {
  std::string s = "<h2 id=\"summary\">Summary: the best row per board and class (HOTA %)</h2>\n";
  s += "<table>\n<tr><th>dataset / detections / evaluation</th><th>best per class</th></tr>\n";
  for (const BoardKey& key : report_board_order(lb)) {
    const auto cells = board_cells(lb, key);
    const auto best = best_rows(lb, key);
    std::string row;
    for (std::size_t c = 0; c < best.size(); ++c)
      if (best[c])
        row += fmt::format("{}{}: {} {:.2f}", row.empty() ? "" : "; ",
                           class_label(cells.front()->result, c), best[c]->tracker,
                           100 * best[c]->hota);
    s += "<tr><td>" + xml_escape(title_of(key)) + "</td><td class=\"name\">" + xml_escape(row) +
         "</td></tr>\n";
  }
  return s + "</table>\n";
}

// The seed paper's Tables 4 and 5 for every (dataset, evaluation) that has them.
std::string paper_tables_html(const Leaderboard& lb) {
  std::vector<std::pair<std::string, std::string>> paper;
  for (const auto& key : board_keys(lb)) {
    const std::pair<std::string, std::string> de{key.dataset, key.evaluation};
    if (std::find(paper.begin(), paper.end(), de) == paper.end()) paper.push_back(de);
  }
  std::string s;
  for (const auto& [dataset, evaluation] : paper)
    for (const Table& t : {table4(lb, dataset, evaluation), table5(lb, dataset, evaluation)})
      if (!t.rows.empty()) s += "<h2>" + xml_escape(t.title) + "</h2>\n" + html_table(t);
  return s;
}

std::string contents_html(const Leaderboard& lb) {
  std::string s = "<h2 id=\"contents\">Contents</h2>\n<ol>\n";
  const std::vector<BoardKey> keys = report_board_order(lb);
  for (std::size_t b = 0; b < keys.size(); ++b)
    s += fmt::format("<li><a href=\"#board-{}\">{}</a></li>\n", b, xml_escape(title_of(keys[b])));
  return s + "<li><a href=\"#run\">Run</a></li>\n</ol>\n";
}

// One board: its tables, charts, HOTA per sequence and the command showing its weakest one.
std::string board_html(const Leaderboard& lb, const BoardKey& key, std::size_t index) {
  std::string s = fmt::format("<h2 id=\"board-{}\">{}</h2>\n", index, xml_escape(title_of(key)));
  const auto cells = board_cells(lb, key);
  for (const auto& t : per_class_tables(lb, key.dataset, key.source, key.evaluation))
    s += html_table(t);
  for (const auto& t : ab3dmot_tables(lb, key)) s += html_table(t);
  // HOTA per tracker and class, and HOTA over alpha (class average).
  s += to_svg(
      hota_bar_chart(class_hota_table(lb, key), "HOTA per tracker and class — " + title_of(key)));
  LineChart lines{
      "HOTA over alpha (class average) — " + title_of(key), "alpha", "HOTA", {}, {}, 0.0, 1.0};
  for (int a = 0; a < kNumAlphas; ++a) lines.x.push_back(hota_alpha(a));
  for (const auto* c : cells) {
    const auto& curve = c->result.class_averaged.hota.hota;
    lines.series.push_back(Series{row_label(*c), std::vector<double>(curve.begin(), curve.end())});
  }
  s += to_svg(lines) + html_table(sequence_hota_table(lb, key));
  if (const std::string show = weakest_sequence_command(lb, key); !show.empty())
    s += "<p>The best preset's weakest sequence, seen from above:</p>\n<pre class=\"show\">" +
         xml_escape(show) + "</pre>\n";
  return s;
}

// A row's "classes" in leaderboard.json: the eight values of each class and of the average,
// and, when `gains` is given (a board with a tuned row), each class's "gain_over_best_preset"
// (null for the average: the interval pairs sequences of one class).
nlohmann::ordered_json classes_json(
    const LeaderboardCell& c, const std::optional<std::vector<std::optional<PresetGain>>>& gains) {
  const auto columns = leaderboard_columns();
  const Evaluation& e = c.result;
  nlohmann::ordered_json classes = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k <= e.settings.classes.size(); ++k) {
    const bool avg = k == e.settings.classes.size();
    const auto values = leaderboard_values(avg ? e.class_averaged : e.combined[k]);
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < columns.size(); ++i)
      row[columns[i].name] = values[i] ? nlohmann::ordered_json(*values[i]) : nullptr;
    if (gains) row["gain_over_best_preset"] = avg ? nullptr : to_json((*gains)[k]);
    const ClassMetrics& m = avg ? e.class_averaged : e.combined[k];
    if (ab3dmot_layout().shows(m)) {
      const auto ab3dmot = ab3dmot_layout().values(m);
      const auto ab3dmot_columns = ab3dmot_layout().columns();
      nlohmann::ordered_json cell = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < ab3dmot.size(); ++i) cell[ab3dmot_columns[i].name] = *ab3dmot[i];
      row[ab3dmot_layout().name] = std::move(cell);
    }
    classes[avg ? std::string("average") : class_label(e, k)] = std::move(row);
  }
  return classes;
}

}  // namespace

std::vector<Column> leaderboard_columns() {
  return trackeval_layout().columns();
}

std::vector<std::optional<double>> leaderboard_values(const ClassMetrics& m) {
  return trackeval_layout().values(m);
}

nlohmann::ordered_json to_json(const TunedOn& on) {
  nlohmann::ordered_json j{
      {"dataset", on.dataset}, {"detections", on.detections}, {"sequences", on.sequences}};
  if (on.simulation_of)
    j["simulation_of"] = {{"dataset", on.simulation_of->dataset},
                          {"detections", on.simulation_of->detections}};
  if (!on.given.empty()) {
    j["given"] = nlohmann::ordered_json::array();
    for (const auto& [cls, candidate] : on.given)
      j["given"].push_back({{"class", cls}, {"candidate", candidate}});
  }
  return j;
}

std::string row_label(const LeaderboardCell& cell) {
  std::vector<std::string> notes;
  if (cell.tuned_on) {
    const std::size_t n = cell.tuned_on->sequences.size();
    const auto& real = cell.tuned_on->simulation_of;
    // A study of a simulation shown beside the real source it simulates says so.
    const bool simulated = real && real->dataset == cell.dataset && real->detections == cell.source;
    notes.push_back(fmt::format("tuned on {}{} {} sequence{}", simulated ? "a simulation of " : "",
                                simulated ? real->dataset : cell.tuned_on->dataset, n,
                                n == 1 ? "" : "s"));
    // A given configuration's numbers were not tuned there: name it (study.json's "given"
    // says where they were).
    for (const auto& [cls, candidate] : cell.tuned_on->given)
      notes.push_back(fmt::format("{}: {}", cls, candidate));
  }
  if (cell.offline) notes.push_back("offline");
  if (notes.empty()) return cell.tracker;
  return fmt::format("{} ({})", cell.tracker, fmt::join(notes, "; "));
}

std::string detection_kind(const LeaderboardCell& cell) {
  if (cell.sensor == SensorKind::Other) return cell.source;
  std::string kind(sensor_kind_name(cell.sensor));  // "label" -> "Label"
  kind[0] = static_cast<char>(kind[0] - 'a' + 'A');
  return kind;
}

std::vector<BoardKey> board_keys(const Leaderboard& lb) {
  std::vector<BoardKey> keys;
  for (const auto& c : lb.cells) {
    const BoardKey k{c.dataset, c.source, c.evaluation};
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  }
  return keys;
}

std::vector<const LeaderboardCell*> board_cells(const Leaderboard& lb, const BoardKey& key) {
  std::vector<const LeaderboardCell*> out;
  for (const auto& c : lb.cells)
    if (c.dataset == key.dataset && c.source == key.source && c.evaluation == key.evaluation)
      out.push_back(&c);
  std::stable_partition(out.begin(), out.end(), [](const auto* c) { return !c->offline; });
  return out;
}

std::vector<Table> per_class_tables(const Leaderboard& lb, const std::string& dataset,
                                    const std::string& source, const std::string& evaluation) {
  const auto cells = board_cells(lb, {dataset, source, evaluation});
  std::vector<Table> tables;
  if (cells.empty()) return tables;
  const Evaluation& first = cells.front()->result;
  const std::size_t n_classes = first.settings.classes.size();
  for (std::size_t k = 0; k <= n_classes; ++k) {
    Table t;
    const std::string cls = k < n_classes ? class_label(first, k) : std::string("class average");
    t.title = fmt::format("{} — {}", title_of({dataset, source, evaluation}), cls);
    t.columns = leaderboard_columns();
    for (const auto* c : cells) {
      t.rows.push_back(row_label(*c));
      t.unranked.push_back(c->offline);
      t.values.push_back(
          leaderboard_values(k < n_classes ? c->result.combined[k] : c->result.class_averaged));
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

std::vector<Table> ab3dmot_tables(const Leaderboard& lb, const BoardKey& key) {
  const auto cells = board_cells(lb, key);
  std::vector<Table> tables;
  if (cells.empty() || !std::all_of(cells.begin(), cells.end(), [](const LeaderboardCell* c) {
        return has_ab3dmot_values(*c);
      }))
    return tables;
  const Evaluation& first = cells.front()->result;
  const SamotaSettings& s = first.settings.samota;
  for (std::size_t k = 0; k < first.settings.classes.size(); ++k) {
    Table t;
    t.title = fmt::format("{} — {} — AB3DMOT evaluate.py, {} IoU {:g}", title_of(key),
                          class_label(first, k),
                          s.dimension == SamotaDimension::ThreeD ? "3D" : "2D", s.min_overlap);
    t.columns = ab3dmot_layout().columns();
    for (const auto* c : cells) {
      t.rows.push_back(row_label(*c));
      t.unranked.push_back(c->offline);
      t.values.push_back(ab3dmot_layout().values(c->result.combined[k]));
    }
    tables.push_back(std::move(t));
  }
  return tables;
}

Table class_hota_table(const Leaderboard& lb, const BoardKey& key) {
  Table t;
  t.title = "HOTA — " + title_of(key);
  const auto cells = board_cells(lb, key);
  if (cells.empty()) return t;
  const Evaluation& first = cells.front()->result;
  for (std::size_t k = 0; k < first.settings.classes.size(); ++k)
    t.columns.push_back({class_label(first, k)});
  t.columns.push_back({"average"});
  for (const auto* c : cells) {
    t.rows.push_back(row_label(*c));
    t.unranked.push_back(c->offline);
    std::vector<std::optional<double>> row;
    for (const ClassMetrics& m : c->result.combined) row.push_back(curve_mean(m.hota.hota));
    row.push_back(curve_mean(c->result.class_averaged.hota.hota));
    t.values.push_back(std::move(row));
  }
  return t;
}

Table table4(const Leaderboard& lb, const std::string& dataset, const std::string& evaluation) {
  Table t;
  t.title = fmt::format("Table 4 layout — {} / {} (class average)", dataset, evaluation);
  t.row_header = "approach / detections";
  t.columns = paper_columns();
  std::vector<std::string> trackers, sources;
  std::vector<bool> offline;  // parallel to trackers
  for (const auto& c : lb.cells) {
    if (c.dataset != dataset || c.evaluation != evaluation) continue;
    if (std::find(trackers.begin(), trackers.end(), c.tracker) == trackers.end()) {
      trackers.push_back(c.tracker);
      offline.push_back(c.offline);
    }
    if (std::find(sources.begin(), sources.end(), c.source) == sources.end())
      sources.push_back(c.source);
  }
  if (sources.size() < 2) return t;
  for (const bool offline_rows : {false, true})
    for (std::size_t i = 0; i < trackers.size(); ++i) {
      if (offline[i] != offline_rows) continue;
      for (const auto& source : sources)
        for (const auto& c : lb.cells)
          if (c.dataset == dataset && c.evaluation == evaluation && c.tracker == trackers[i] &&
              c.source == source) {
            t.rows.push_back(row_label(c) + " / " + detection_kind(c));
            t.unranked.push_back(c.offline);
            t.values.push_back(paper_values(c.result.class_averaged));
          }
    }
  return t;
}

Table table5(const Leaderboard& lb, const std::string& dataset, const std::string& evaluation) {
  Table t;
  t.title = fmt::format("Table 5 layout — {} / radar / {}", dataset, evaluation);
  t.row_header = "association / class";
  t.columns = paper_columns();
  const std::pair<const char*, const char*> metrics[] = {
      {"ab3dmot", "IoU"}, {"ab3dmot-mh", "Mahalanobis"}, {"ab3dmot-all", "A-LL"}};
  std::vector<const LeaderboardCell*> rows;
  for (const auto& [tracker, label] : metrics)
    for (const auto& c : lb.cells)
      if (c.dataset == dataset && c.evaluation == evaluation && c.tracker == tracker &&
          c.sensor == SensorKind::Radar)
        rows.push_back(&c);
  if (rows.size() != std::size(metrics)) return t;
  for (std::size_t m = 0; m < rows.size(); ++m) {
    const Evaluation& e = rows[m]->result;
    for (std::size_t k = 0; k < e.settings.classes.size(); ++k) {
      t.rows.push_back(std::string(metrics[m].second) + " / " + class_label(e, k));
      t.values.push_back(paper_values(e.combined[k]));
    }
  }
  return t;
}

std::string leaderboard_markdown(const Leaderboard& lb) {
  std::string s = "# motbench leaderboard\n\n" + legend(lb) + "\n\n";
  std::vector<std::pair<std::string, std::string>> paper;  // (dataset, evaluation)
  for (const auto& key : board_keys(lb)) {
    s += "## " + title_of(key) + "\n\n";
    for (const auto& t : per_class_tables(lb, key.dataset, key.source, key.evaluation))
      s += to_markdown(t) + "\n";
    for (const auto& t : ab3dmot_tables(lb, key)) s += to_markdown(t) + "\n";
    for (const std::string& line : preset_gain_lines(lb, key)) s += line + "\n\n";
    const std::pair<std::string, std::string> de{key.dataset, key.evaluation};
    if (std::find(paper.begin(), paper.end(), de) == paper.end()) paper.push_back(de);
  }
  for (const auto& [dataset, evaluation] : paper) {
    for (Table t : {table4(lb, dataset, evaluation), table5(lb, dataset, evaluation)})
      if (!t.rows.empty()) {
        s += "## " + t.title + "\n\n";
        t.title.clear();  // the section heading says it
        s += to_markdown(t) + "\n";
      }
  }
  return s;
}

std::string leaderboard_csv(const Leaderboard& lb) {
  std::string s = "dataset,source,split,evaluation,class,tracker";
  for (const auto& c : leaderboard_columns()) s += "," + c.name;
  const bool ab3dmot = std::any_of(lb.cells.begin(), lb.cells.end(), has_ab3dmot_values);
  if (ab3dmot)
    for (const auto& c : ab3dmot_layout().columns())
      s += "," + ab3dmot_layout().name + " " + c.name;
  s += "\n";
  for (const auto& key : board_keys(lb)) {
    for (const auto* c : board_cells(lb, key)) {
      const Evaluation& e = c->result;
      for (std::size_t k = 0; k <= e.settings.classes.size(); ++k) {
        const bool avg = k == e.settings.classes.size();
        s +=
            fmt::format("{},{},{},{},{},{}", c->dataset, c->source, c->split, c->evaluation,
                        avg ? std::string("average") : class_label(e, k), csv_field(row_label(*c)));
        const ClassMetrics& m = avg ? e.class_averaged : e.combined[k];
        for (const auto& v : leaderboard_values(m))
          s += v ? fmt::format(",{:.17g}", *v) : std::string(",");
        if (ab3dmot)
          for (const auto& v : ab3dmot_layout().values(m))
            s += v ? fmt::format(",{:.17g}", *v) : std::string(",");
        s += "\n";
      }
    }
  }
  return s;
}

nlohmann::ordered_json leaderboard_json(const Leaderboard& lb) {
  nlohmann::ordered_json boards = nlohmann::ordered_json::array();
  const auto columns = leaderboard_columns();
  for (const auto& key : board_keys(lb)) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    const auto cells = board_cells(lb, key);
    // Only boards with a tuned row carry gains: the others are written as they always were.
    const bool tuned_board = has_tuned_row(cells);
    for (const auto* c : cells) {
      std::optional<std::vector<std::optional<PresetGain>>> gains;
      if (tuned_board) gains = gains_over_best_preset(cells, *c);
      nlohmann::ordered_json tuned_on = nullptr;
      if (c->tuned_on) tuned_on = to_json(*c->tuned_on);
      rows.push_back({{"tracker", c->tracker},
                      {"tuned_on", std::move(tuned_on)},
                      {"offline", c->offline},
                      {"split", c->split},
                      {"sequences", c->sequences},
                      {"classes", classes_json(*c, gains)}});
    }
    boards.push_back({{"dataset", key.dataset},
                      {"source", key.source},
                      {"evaluation", key.evaluation},
                      {"rows", std::move(rows)}});
  }
  const auto names = [](const std::vector<Column>& cols) {
    std::vector<std::string> out;
    for (const auto& c : cols) out.push_back(c.name);
    return out;
  };
  nlohmann::ordered_json out = {{"columns", names(columns)}};
  if (std::any_of(lb.cells.begin(), lb.cells.end(), has_ab3dmot_values))
    out[ab3dmot_layout().name + "_columns"] = names(ab3dmot_layout().columns());
  out["boards"] = std::move(boards);
  return out;
}

std::string leaderboard_html(const Leaderboard& lb, const nlohmann::ordered_json& run_info) {
  std::string s =
      "<!DOCTYPE html>\n<html xmlns=\"http://www.w3.org/1999/xhtml\" lang=\"en\">\n<head>\n<meta "
      "charset=\"utf-8\"/>\n"
      "<title>motbench "
      "leaderboard</title>\n<style>\nbody{font-family:sans-serif;margin:2em;max-width:1100px}"
      "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px "
      "8px;text-align:right}"
      "td:first-child,th:first-child{text-align:left}caption{font-weight:bold;text-align:left;"
      "padding:4px 0}"
      "pre{background:#f4f4f4;padding:1em;overflow:auto}td.name{text-align:left}\n</style>\n</"
      "head>\n<body>\n<h1>motbench "
      "leaderboard</h1>\n"
      "<p>" +
      xml_escape(legend(lb)) + "</p>\n";
  s += summary_html(lb) + paper_tables_html(lb) + contents_html(lb);
  const std::vector<BoardKey> keys = report_board_order(lb);
  for (std::size_t b = 0; b < keys.size(); ++b) s += board_html(lb, keys[b], b);
  s += "<h2 id=\"run\">Run</h2>\n<pre>" + xml_escape(run_info.dump(2)) +
       "</pre>\n</body>\n</html>\n";
  return s;
}

void write_leaderboard(const std::string& dir, const Leaderboard& lb,
                       const nlohmann::ordered_json& run_info) {
  write_file_atomically(dir + "/leaderboard.md", leaderboard_markdown(lb));
  write_file_atomically(dir + "/leaderboard.csv", leaderboard_csv(lb));
  write_file_atomically(dir + "/leaderboard.json", leaderboard_json(lb).dump(2) + "\n");
  write_file_atomically(dir + "/report.html", leaderboard_html(lb, run_info));
  write_file_atomically(dir + "/run.json", run_info.dump(2) + "\n");
}

}  // namespace motbench
