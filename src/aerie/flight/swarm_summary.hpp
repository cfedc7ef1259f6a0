#pragma once
// The run summary a swarm developer acts on: minimum separation (and between whom), near
// misses, swarm radius over time, number of groups, distance of the swarm centroid to each
// navigator, and UAVs lost. Fed once per frame with plain arrays (an adapter fills them from
// the published snapshot), so it can be tested without a simulation.
//
// Definitions:
//  - separation: 3-D distance between two UAVs (swarming or navigating); the minimum is over
//    every frame observed, exact (a grid search that widens until it finds a pair); among
//    equal distances, the pair of lowest frame indices (i, j) as a scan over i < j would
//    find it; a UAV whose position is not finite takes no part;
//  - near miss: a pair coming closer than near_miss_m (default 10 m); one encounter counts
//    once until the pair separates again;
//  - swarm: the UAVs that carry an onboard control agent; navigators: the other UAVs;
//  - swarm radius: RMS distance of the swarm's members from their centroid;
//  - groups: connected components of the graph linking swarm members closer than
//    group_link_m (2 * DS by default);
//  - lost: a UAV whose flight model failed, that touched the ground, or that went farther
//    than lost_range_m (default 20 km) horizontally from the simulation origin. Once lost,
//    always lost.
// Radius, groups and centroid distances are sampled every sample_period_s (1 s default);
// separation, near misses and losses every frame.

#include <cstdint>
#include <string>
#include <unordered_set>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerie/base/vec3.hpp"

namespace aerie::flight {

struct SummarySettings {
  double near_miss_m = 10.0;
  double group_link_m = 2000.0;
  double lost_range_m = 20000.0;
  double sample_period_s = 1.0;
};

// One frame of the world as the summary needs it; all arrays of one length (UAVs only).
struct SummaryFrame {
  double time_s = 0.0;
  std::vector<std::int64_t> ids;
  std::vector<Vec3> positions_ned_m;
  std::vector<Vec3> velocities_ned_mps;
  std::vector<double> altitude_agl_m;  // height above the terrain (<= 0: ground contact)
  std::vector<std::uint8_t> swarming;  // 1: carries an agent
  std::vector<std::uint8_t> failed;    // 1: the flight model failed

  void clear();
  void resize(std::size_t n);
};

struct SummarySample {
  double time_s = 0.0;
  double swarm_radius_m = 0.0;
  int groups = 0;
  Vec3 centroid_ned_m;
  double altitude_spread_m = 0.0;            // standard deviation of the swarm's altitudes
  std::vector<double> navigator_distance_m;  // in the order of navigator_ids()
};

class SwarmSummary final {
 public:
  explicit SwarmSummary(SummarySettings settings = {});

  // Feeds one frame. Allocation-free once the buffers have grown (except when a new near
  // miss or loss is recorded).
  void observe(const SummaryFrame& frame);

  std::size_t frames() const { return frames_; }
  double min_separation_m() const { return min_sep_m_; }
  std::int64_t min_pair_a() const { return min_a_; }
  std::int64_t min_pair_b() const { return min_b_; }
  double min_separation_time_s() const { return min_sep_time_s_; }
  std::size_t near_misses() const { return near_miss_count_; }
  const std::vector<SummarySample>& samples() const { return samples_; }
  const std::vector<std::int64_t>& navigator_ids() const { return navigator_ids_; }
  std::size_t lost() const { return lost_.size(); }

  nlohmann::json to_json() const;
  // The run's behaviour in named numbers, for experiments (docs/experiments.md lists them);
  // NaN where there is no value (no sample, never converged).
  std::vector<std::pair<std::string, double>> metrics() const;
  // A few lines for the terminal.
  std::string to_text() const;

 private:
  struct Event {
    double time_s;
    std::int64_t a;
    std::int64_t b;
    double distance_m;
  };
  struct Loss {
    double time_s;
    std::int64_t id;
    std::string reason;
  };
  // The closest pair among the frame's finite points (input indices a < b), of all pairs
  // within range_m; d2 < 0 when there is none.
  struct ClosePair {
    double d2 = -1.0;
    std::uint32_t a = 0;
    std::uint32_t b = 0;
  };
  ClosePair scan_pairs(const SummaryFrame& f, double range_m);
  void separation(const SummaryFrame& f);
  void sample(const SummaryFrame& f);
  int count_groups(const SummaryFrame& f);

  SummarySettings settings_;
  std::size_t frames_ = 0;
  double next_sample_s_ = 0.0;
  double min_sep_m_ = -1.0;  // < 0: fewer than two UAVs seen
  std::int64_t min_a_ = -1;
  std::int64_t min_b_ = -1;
  double min_sep_time_s_ = 0.0;
  std::size_t near_miss_count_ = 0;
  std::vector<Event> near_miss_events_;  // the first few, for the report
  std::unordered_set<std::uint64_t> in_conflict_;
  std::vector<std::uint64_t> conflict_now_;
  std::vector<Loss> lost_;
  std::unordered_set<std::int64_t> lost_ids_;
  std::vector<std::int64_t> navigator_ids_;
  std::vector<SummarySample> samples_;
  std::size_t swarm_size_ = 0;
  // The separation search's first range: the last frame's minimum and a margin (it widens
  // when that finds no pair), so a frame's pair scan looks at few pairs per UAV.
  double search_hint_m_ = 0.0;
  // Scratch, reused every frame.
  std::vector<std::uint32_t> finite_;        // input indices of the points with finite positions
  std::vector<std::uint32_t> scan_stripe_;   // by position in finite_: its stripe
  std::vector<std::uint32_t> stripe_start_;  // counting sort of finite_ by stripe
  std::vector<std::uint32_t> scan_order_;    // input indices by stripe
  std::vector<Vec3> scan_pos_;               // their positions, in the same order
  std::vector<std::pair<std::uint32_t, std::uint32_t>> close_now_;  // near misses (a < b)
  std::vector<Vec3> swarm_pos_, swarm_vel_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed_;
  std::vector<std::uint32_t> cell_begin_;
};

}  // namespace aerie::flight
