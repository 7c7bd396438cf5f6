#include "results/sequence_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/eval/clear.hpp"
#include "core/io/input_error.hpp"
#include "core/io/json_document.hpp"
#include "core/io/text_file.hpp"
#include "results/sequence_view_script.hpp"
#include "results/svg_chart.hpp"

namespace motbench {

namespace {

// CLEAR's similarity threshold, which is HOTA's alpha = 0.5.
constexpr double kMatchThreshold = 0.5;

// The verdicts of one class: its kept objects are Missed / FalsePositive unless matched.
void add_class_verdicts(const SequenceView& seq, Category cls, const EvalSettings& settings,
                        std::vector<FrameVerdicts>& out) {
  KeptObjects kept;
  const ClassSequenceData data = preprocess(seq, cls, settings, &kept);
  ClearMatcher matcher(data, kMatchThreshold);
  for (std::size_t t = 0; t < data.num_frames(); ++t) {
    FrameVerdicts& v = out[t];
    for (int g : kept.gt[t]) v.gt[static_cast<std::size_t>(g)] = Verdict::Missed;
    for (int k : kept.tracker[t]) v.tracks[static_cast<std::size_t>(k)] = Verdict::FalsePositive;
    for (const ClearMatch& m : matcher.match(t)) {
      const auto g = static_cast<std::size_t>(kept.gt[t][static_cast<std::size_t>(m.gt)]);
      const auto k = static_cast<std::size_t>(kept.tracker[t][static_cast<std::size_t>(m.tracker)]);
      const Verdict verdict = m.id_switch ? Verdict::IdSwitch : Verdict::TruePositive;
      v.gt[g] = v.tracks[k] = verdict;
      v.gt_matched_track[g] = seq.tracks[t][k].track_id;
    }
  }
}

// Appends integers separated by commas (the page's flat arrays).
class IntList {
 public:
  explicit IntList(std::string& out) : out_(out) {}
  void add(long v) {
    if (!first_) out_ += ',';
    first_ = false;
    fmt::format_to(std::back_inserter(out_), "{}", v);
  }
  void add_metres(double v) { add(std::lround(v * 100)); }
  void add_box(const Box& b) {
    add_metres(b.x), add_metres(b.y), add_metres(b.l), add_metres(b.w);
    add(std::lround(b.yaw * 1000));
  }

 private:
  std::string& out_;
  bool first_ = true;
};

int class_index(const EvalSettings& s, Category c) {
  const auto it = std::find(s.classes.begin(), s.classes.end(), c);
  return it == s.classes.end() ? -1 : static_cast<int>(it - s.classes.begin());
}

bool drawn(const EvalSettings& s, Category c) {
  return class_index(s, c) >= 0;
}

// The scores of the drawn detections span [lo, hi]; opacity follows the place in that span,
// since detectors' score units differ (PointRCNN logits, SMURF probabilities).
struct ScoreSpan {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  long percent(double s) const { return hi > lo ? std::lround(100 * (s - lo) / (hi - lo)) : 100; }
};

const PerFrame<Detection>* detections_of(const SequenceViewPage& p) {
  const auto it = p.sequence->detections.find(p.source);
  return it == p.sequence->detections.end() ? nullptr : &it->second;
}

ScoreSpan score_span(const SequenceViewPage& p) {
  ScoreSpan span;
  if (const PerFrame<Detection>* dets = detections_of(p))
    for (const auto& frame : *dets)
      for (const Detection& d : frame)
        if (drawn(p.settings, d.category))
          span.lo = std::min(span.lo, d.score), span.hi = std::max(span.hi, d.score);
  return span;
}

// The area first shown, in metres (x forward, y left): the ego and every ground-truth box,
// padded, at most 120 m from the ego each way. Not the detections or tracks: clutter and tracks
// coasting away would zoom the view out from where the objects are (the wheel zooms out).
std::array<long, 4> view_range(const SequenceViewPage& p) {
  double xmin = -5, xmax = 10, ymin = -10, ymax = 10;
  for (const auto& frame : p.sequence->ground_truth)
    for (const GroundTruthObject& g : frame) {
      if (g.category == Category::DontCare) continue;
      xmin = std::min(xmin, g.box.x), xmax = std::max(xmax, g.box.x);
      ymin = std::min(ymin, g.box.y), ymax = std::max(ymax, g.box.y);
    }
  auto bound = [](double v) {
    return std::clamp(static_cast<long>(std::ceil((std::abs(v) + 3) / 5) * 5), 10L, 120L);
  };
  return {-bound(xmin), bound(xmax), -bound(ymin), bound(ymax)};
}

template <class T>
const std::vector<T>& frame_or_empty(const PerFrame<T>& frames, std::size_t t) {
  static const std::vector<T> none;
  return t < frames.size() ? frames[t] : none;
}

// Tracker k's part of a frame: {"t": its boxes, "v": the gt verdicts, "m": the gt's matches}.
void append_tracker(std::string& s, const SequenceViewPage& p, std::size_t k, std::size_t t,
                    const FrameVerdicts& v) {
  s += k ? ",{\"t\":[" : "{\"t\":[";
  IntList boxes(s);
  const auto& tracks = frame_or_empty(p.trackers[k].tracks, t);
  for (std::size_t j = 0; j < tracks.size(); ++j) {
    const TrackedObject& o = tracks[j];
    if (!drawn(p.settings, o.category)) continue;
    boxes.add_box(o.box), boxes.add(o.track_id), boxes.add(class_index(p.settings, o.category));
    boxes.add(static_cast<long>(v.tracks[j]));
  }
  const auto& gt = frame_or_empty(p.sequence->ground_truth, t);
  s += "],\"v\":[";
  IntList verdicts(s);
  for (std::size_t i = 0; i < gt.size(); ++i)
    if (gt[i].category != Category::DontCare) verdicts.add(static_cast<long>(v.gt[i]));
  s += "],\"m\":[";
  IntList matches(s);
  for (std::size_t i = 0; i < gt.size(); ++i)
    if (gt[i].category != Category::DontCare) matches.add(v.gt_matched_track[i]);
  s += "]}";
}

// One frame's JSON object: "g" ground truth (x y l w yaw id class), "d" detections (x y l w yaw
// class opacity%), "k" per tracker (append_tracker), "r" radar points (x y, radial velocity in
// cm/s).
void append_frame(std::string& s, const SequenceViewPage& p, std::size_t t, const ScoreSpan& span,
                  const std::vector<std::vector<FrameVerdicts>>& verdicts) {
  s += "{\"g\":[";
  IntList g(s);
  for (const GroundTruthObject& o : frame_or_empty(p.sequence->ground_truth, t))
    if (o.category != Category::DontCare)
      g.add_box(o.box), g.add(o.track_id), g.add(class_index(p.settings, o.category));
  s += "],\"d\":[";
  IntList d(s);
  if (const PerFrame<Detection>* dets = detections_of(p))
    for (const Detection& o : frame_or_empty(*dets, t))
      if (drawn(p.settings, o.category))
        d.add_box(o.box), d.add(class_index(p.settings, o.category)), d.add(span.percent(o.score));
  s += "],\"k\":[";
  for (std::size_t k = 0; k < p.trackers.size(); ++k) append_tracker(s, p, k, t, verdicts[k][t]);
  s += "]";
  if (!p.radar.empty()) {
    s += ",\"r\":[";
    IntList r(s);
    for (const RadarPoint& q : frame_or_empty(p.radar, t))
      r.add_metres(q.x), r.add_metres(q.y), r.add_metres(q.radial_velocity);
    s += "]";
  }
  s += "}";
}

// A JSON string safe inside a <script> element.
std::string script_string(const std::string& text) {
  std::string out = nlohmann::json(text).dump();
  for (std::size_t at = out.find("</"); at != std::string::npos; at = out.find("</", at))
    out.replace(at, 2, "<\\/");
  return out;
}

std::string page_data(const SequenceViewPage& p) {
  std::vector<std::vector<FrameVerdicts>> verdicts;
  for (const ViewedTracker& tr : p.trackers)
    verdicts.push_back(clear_verdicts(
        SequenceView{p.sequence->name, p.sequence->ground_truth, tr.tracks}, p.settings));
  const std::size_t frames = p.sequence->num_frames();
  const std::array<long, 4> range = view_range(p);
  std::string s = fmt::format("{{\"title\":{},\"range\":[{},{},{},{}],\"classes\":[",
                              script_string(p.title), range[0], range[1], range[2], range[3]);
  for (std::size_t c = 0; c < p.settings.classes.size(); ++c)
    s += (c ? "," : "") + script_string(std::string(category_name(p.settings.classes[c])));
  s += "],\"trackers\":[";
  for (std::size_t k = 0; k < p.trackers.size(); ++k)
    s += (k ? "," : "") + script_string(p.trackers[k].name);
  s += "],\"frames\":[\n";
  const ScoreSpan span = score_span(p);
  for (std::size_t t = 0; t < frames; ++t) {
    if (t) s += ",\n";
    append_frame(s, p, t, span, verdicts);
  }
  return s + "]}";
}

const nlohmann::json& member(const nlohmann::json& j, const std::string& key,
                             const std::string& file, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(file, where, key, "missing");
  return *it;
}

std::vector<RadarPoint> radar_frame(const nlohmann::json& frame, const std::string& file,
                                    const std::string& where) {
  const nlohmann::json& pos = member(frame, "position", file, where);
  const nlohmann::json& vel = member(frame, "velocity_r_compensated", file, where);
  if (!pos.is_array() || !vel.is_array() || pos.size() != vel.size())
    throw InputError(file, where, "position",
                     "must be an array of [x, y, z] as long as velocity_r_compensated");
  std::vector<RadarPoint> out;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const nlohmann::json& p = pos[i];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number() || !vel[i].is_number())
      throw InputError(file, fmt::format("{}/position/{}", where, i), "position",
                       "must be 3 numbers, with a numeric velocity_r_compensated");
    out.push_back(
        {p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), vel[i].get<double>()});
  }
  return out;
}

}  // namespace

std::vector<FrameVerdicts> clear_verdicts(const SequenceView& seq, const EvalSettings& settings) {
  std::vector<FrameVerdicts> out(seq.num_frames());
  for (std::size_t t = 0; t < out.size(); ++t) {
    const std::size_t ng = t < seq.ground_truth.size() ? seq.ground_truth[t].size() : 0;
    const std::size_t nt = t < seq.tracks.size() ? seq.tracks[t].size() : 0;
    out[t].gt.assign(ng, Verdict::Ignored);
    out[t].gt_matched_track.assign(ng, -1);
    out[t].tracks.assign(nt, Verdict::Ignored);
  }
  for (Category cls : settings.classes) add_class_verdicts(seq, cls, settings, out);
  return out;
}

PerFrame<RadarPoint> read_radar_points(const std::string& path, std::size_t num_frames) {
  const nlohmann::json root = parse_json_document(path, read_text_file(path));
  const nlohmann::json& order = member(root, "ordered_frame_info", path, "");
  const nlohmann::json& clouds = member(root, "radar_point_cloud_info", path, "");
  if (!order.is_array() || order.size() != num_frames)
    throw InputError(path, "/ordered_frame_info", "ordered_frame_info",
                     fmt::format("must list the sequence's {} frames", num_frames));
  PerFrame<RadarPoint> out;
  for (const nlohmann::json& number : order) {
    if (!number.is_string())
      throw InputError(path, "/ordered_frame_info", "ordered_frame_info", "must hold strings");
    const std::string where = "/radar_point_cloud_info/" + number.get<std::string>();
    const auto it = clouds.find(number.get<std::string>());
    out.push_back(it == clouds.end() ? std::vector<RadarPoint>{} : radar_frame(*it, path, where));
  }
  return out;
}

std::string sequence_view_html(const SequenceViewPage& p) {
  std::string s =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>motbench "
      "show: " +
      xml_escape(p.title) + "</title>\n<script>" + std::string(sequence_view_error_trap()) +
      "</script>\n<style>" + std::string(sequence_view_style()) + "</style>\n</head>\n<body>\n";
  s += "<header><h1>" + xml_escape(p.title) + "</h1><code>" + xml_escape(p.command) +
       "</code></header>\n" + std::string(sequence_view_body());
  s += "<script type=\"application/json\" id=\"data\">" + page_data(p) + "</script>\n<script>" +
       std::string(sequence_view_script()) + "</script>\n</body>\n</html>\n";
  return s;
}

}  // namespace motbench
