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
// The others are written field by field: a field added to them must be added below (and these
// sizes updated), else ranks would drop it silently.
static_assert(sizeof(SamotaSequence) ==
                  sizeof(std::size_t) + 10 * sizeof(std::vector<int>) + 2 * sizeof(int),
              "SamotaSequence changed: update sequence_fields");
static_assert(sizeof(ClassMetrics) == sizeof(Hota) + sizeof(Clear) + sizeof(Identity) +
                                          sizeof(Count) + sizeof(std::optional<Samota>),
              "ClassMetrics changed: update family_fields and put_metrics / get_metrics");
static_assert(sizeof(SamotaSummary) ==
                  3 * sizeof(double) + sizeof(SamotaValues) + sizeof(std::vector<SamotaValues>),
              "SamotaSummary changed: update summary_fields");

// Each field list serves writing and reading alike, so the two cannot disagree on the order.
template <class S, class Field>
void sequence_fields(S& s, Field&& field) {
  field(s.num_frames);
  field(s.gt_begin);
  field(s.gt_ignored);
  field(s.trajectory_begin);
  field(s.trajectory_rows);
  field(s.tracker_begin);
  field(s.tracker_track);
  field(s.tracker_score);
  field(s.tracker_forgivable);
  field(s.pair_begin);
  field(s.pairs);
  field(s.num_trajectories);
  field(s.num_tracks);
}

template <class S, class Field>
void summary_fields(S& s, Field&& field) {
  field(s.samota);
  field(s.amota);
  field(s.amotp);
  field(s.best);
  field(s.per_recall);
}

template <class M, class Field>
void family_fields(M& m, Field&& field) {
  field(m.hota);
  field(m.clear);
  field(m.identity);
  field(m.count);
}

template <class T>
constexpr bool is_vector = false;
template <class T>
constexpr bool is_vector<std::vector<T>> = true;

// Writes one field: a plain value as its bytes, a vector as its length and elements.
struct Put {
  ByteWriter& out;
  template <class T>
  void operator()(const T& value) const {
    if constexpr (is_vector<T>)
      out.put_vector(value);
    else
      out.put(value);
  }
};

struct Get {
  ByteReader& in;
  template <class T>
  void operator()(T& value) const {
    if constexpr (is_vector<T>)
      value = in.get_vector<typename T::value_type>();
    else
      value = in.get<T>();
  }
};

void put_samota(ByteWriter& out, const Samota& s) {
  out.put<std::uint64_t>(s.sequences.size());
  for (const SamotaSequence& q : s.sequences) sequence_fields(q, Put{out});
  summary_fields(s.summary, Put{out});
}

Samota get_samota(ByteReader& in) {
  Samota s;
  s.sequences.resize(in.get<std::uint64_t>());
  for (SamotaSequence& q : s.sequences) sequence_fields(q, Get{in});
  summary_fields(s.summary, Get{in});
  return s;
}

}  // namespace

void put_metrics(ByteWriter& out, std::span<const ClassMetrics> metrics) {
  out.put<std::uint64_t>(metrics.size());
  for (const ClassMetrics& m : metrics) {
    family_fields(m, Put{out});
    out.put<char>(m.samota ? 1 : 0);
    if (m.samota) put_samota(out, *m.samota);
  }
}

std::vector<ClassMetrics> get_metrics(ByteReader& in) {
  std::vector<ClassMetrics> out(in.get<std::uint64_t>());
  for (ClassMetrics& m : out) {
    family_fields(m, Get{in});
    if (in.get<char>()) m.samota = get_samota(in);
  }
  return out;
}

}  // namespace motbench
