// KITTI tracking rows (labels and results, both conventions): rows that parse are checked as
// ground truth and as results, and written back and read again to the same values.
#include <cmath>
#include <string>

#include "core/data/ground_truth_file.hpp"
#include "core/data/kitti_tracking_file.hpp"
#include "core/data/tracking_results_file.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace motbench;

constexpr std::size_t kFrames = 64;

bool same(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

void check_round_trip(const std::vector<KittiTrackingRow>& rows) {
  std::string text;
  for (const KittiTrackingRow& r : rows)
    text += format_kitti_tracking_row(r, NumberFormat::Shortest);
  const auto again = parse_kitti_tracking("again.txt", text);
  fuzz::require(again.size() == rows.size(), "row count survives a round trip");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const KittiTrackingRow &a = rows[i], &b = again[i];
    fuzz::require(a.frame == b.frame && a.track_id == b.track_id && a.type == b.type &&
                      a.occlusion == b.occlusion && same(a.truncation, b.truncation) &&
                      same(a.alpha, b.alpha) && same(a.h, b.h) && same(a.w, b.w) &&
                      same(a.l, b.l) && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z) &&
                      same(a.rot, b.rot) && a.score.has_value() == b.score.has_value() &&
                      (!a.score || same(*a.score, *b.score)),
                  "a row survives a round trip");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  for (auto convention : {FileConvention::KittiCamera, FileConvention::VodRadar})
    fuzz::expect_only_input_errors(
        [&] { (void)parse_ground_truth("labels.txt", text, kFrames, convention); });
  fuzz::expect_only_input_errors([&] { check_round_trip(parse_kitti_tracking("rows.txt", text)); });
  for (auto convention : {FileConvention::KittiCamera, FileConvention::VodRadar})
    fuzz::expect_only_input_errors([&] {
      (void)parse_tracking_results_as_detections("results.txt", text, kFrames, convention);
    });
  return 0;
}
