#include "optim/distributed/metrics_bytes.hpp"

#include <cstdint>
#include <type_traits>

namespace motbench {

namespace {

// The TrackEval families are plain values of numbers: their bytes are the message.
static_assert(std::is_trivially_copyable_v<Hota> && std::is_trivially_copyable_v<Clear> &&
              std::is_trivially_copyable_v<Identity> && std::is_trivially_copyable_v<Count> &&
              std::is_trivially_copyable_v<SamotaValues> &&
              std::is_trivially_copyable_v<SamotaPair>);
// sAMOTA's kept sequence is written field by field: a field added to it must be added below
// (and this size updated), else ranks would drop it silently.
static_assert(sizeof(SamotaSequence) ==
                  sizeof(std::size_t) + 10 * sizeof(std::vector<int>) + 2 * sizeof(int),
              "SamotaSequence changed: update put_sequence / get_sequence");
static_assert(sizeof(SamotaSummary) ==
                  3 * sizeof(double) + sizeof(SamotaValues) + sizeof(std::vector<SamotaValues>),
              "SamotaSummary changed: update put_samota / get_samota");

void put_sequence(ByteWriter& out, const SamotaSequence& s) {
  out.put<std::uint64_t>(s.num_frames);
  out.put_vector(s.gt_begin);
  out.put_vector(s.gt_ignored);
  out.put_vector(s.trajectory_begin);
  out.put_vector(s.trajectory_rows);
  out.put_vector(s.tracker_begin);
  out.put_vector(s.tracker_track);
  out.put_vector(s.tracker_score);
  out.put_vector(s.tracker_forgivable);
  out.put_vector(s.pair_begin);
  out.put_vector(s.pairs);
  out.put(s.num_trajectories);
  out.put(s.num_tracks);
}

SamotaSequence get_sequence(ByteReader& in) {
  SamotaSequence s;
  s.num_frames = in.get<std::uint64_t>();
  s.gt_begin = in.get_vector<int>();
  s.gt_ignored = in.get_vector<char>();
  s.trajectory_begin = in.get_vector<int>();
  s.trajectory_rows = in.get_vector<int>();
  s.tracker_begin = in.get_vector<int>();
  s.tracker_track = in.get_vector<int>();
  s.tracker_score = in.get_vector<double>();
  s.tracker_forgivable = in.get_vector<char>();
  s.pair_begin = in.get_vector<int>();
  s.pairs = in.get_vector<SamotaPair>();
  s.num_trajectories = in.get<int>();
  s.num_tracks = in.get<int>();
  return s;
}

void put_samota(ByteWriter& out, const Samota& s) {
  out.put<std::uint64_t>(s.sequences.size());
  for (const SamotaSequence& q : s.sequences) put_sequence(out, q);
  out.put(s.summary.samota);
  out.put(s.summary.amota);
  out.put(s.summary.amotp);
  out.put(s.summary.best);
  out.put_vector(s.summary.per_recall);
}

Samota get_samota(ByteReader& in) {
  Samota s;
  const auto n = in.get<std::uint64_t>();
  for (std::uint64_t i = 0; i < n; ++i) s.sequences.push_back(get_sequence(in));
  s.summary.samota = in.get<double>();
  s.summary.amota = in.get<double>();
  s.summary.amotp = in.get<double>();
  s.summary.best = in.get<SamotaValues>();
  s.summary.per_recall = in.get_vector<SamotaValues>();
  return s;
}

}  // namespace

void put_metrics(ByteWriter& out, std::span<const ClassMetrics> metrics) {
  out.put<std::uint64_t>(metrics.size());
  for (const ClassMetrics& m : metrics) {
    out.put(m.hota);
    out.put(m.clear);
    out.put(m.identity);
    out.put(m.count);
    out.put<char>(m.samota ? 1 : 0);
    if (m.samota) put_samota(out, *m.samota);
  }
}

std::vector<ClassMetrics> get_metrics(ByteReader& in) {
  std::vector<ClassMetrics> out(in.get<std::uint64_t>());
  for (ClassMetrics& m : out) {
    m.hota = in.get<Hota>();
    m.clear = in.get<Clear>();
    m.identity = in.get<Identity>();
    m.count = in.get<Count>();
    if (in.get<char>()) m.samota = get_samota(in);
  }
  return out;
}

}  // namespace motbench
