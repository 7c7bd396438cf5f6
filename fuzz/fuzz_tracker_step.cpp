// One tracker step fed arbitrary boxes: the bytes choose a preset and a run of frames of
// detections (any class, centres up to +-1e6 m, sizes 0.01 to 65 m, any yaw and score); every
// preset must keep its output finite and never crash.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "fuzz_target_helpers.hpp"
#include "trackers/config/preset_catalog.hpp"
#include "trackers/tracker_factory.hpp"

namespace {

using namespace motbench;

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t u8() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::int16_t i16() { return static_cast<std::int16_t>(u8() | (u8() << 8)); }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

// A centre coordinate: 16 bits of mantissa, scaled by 1 cm to 30 m per unit (so up to ~1e6 m).
double coordinate(Bytes& in) {
  static constexpr double kScales[] = {0.01, 0.1, 1.0, 30.0};
  const double scale = kScales[in.u8() % 4];
  return in.i16() * scale;
}

double size(Bytes& in) {
  return 0.01 + in.u8() * 0.25;
}

Detection detection(Bytes& in) {
  Detection d;
  d.category = static_cast<Category>(in.u8() % 4);  // the three tracked classes and Van
  d.box.x = coordinate(in);
  d.box.y = coordinate(in);
  d.box.z = in.i16() * 0.01;
  d.box.l = size(in);
  d.box.w = size(in);
  d.box.h = size(in);
  d.box.yaw = wrap_angle(in.i16() * (std::numbers::pi / 4096));
  d.score = in.u8() / 255.0;
  const std::uint8_t extra = in.u8();
  if (extra & 1) d.velocity = std::array<double, 2>{in.i16() * 0.01, in.i16() * 0.01};
  if (extra & 2)
    d.radar = RadarSummary{1 + in.u8() % 20, in.i16() * 0.01, in.i16() * 0.01, std::nullopt};
  return d;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Built once per preset; reset() before each input gives the same state as a fresh build.
  static std::vector<MultiClassTracker> trackers = [] {
    std::vector<MultiClassTracker> all;
    for (const std::string& name : preset_names()) all.push_back(build_tracker(name));
    return all;
  }();
  Bytes in(data, size);
  MultiClassTracker& tracker = trackers[in.u8() % trackers.size()];
  tracker.reset();
  PerFrame<Detection> frames;
  while (!in.empty() && frames.size() < 40) {
    std::vector<Detection> frame(in.u8() % 24);
    for (Detection& d : frame) d = detection(in);
    frames.push_back(std::move(frame));
  }
  fuzz::expect_only_input_errors([&] { fuzz::run_frames(tracker, frames); });
  return 0;
}
