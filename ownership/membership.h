#pragma once
// Membership: the other nodes of the world as one node knows them from their NodeTimings and
// from DDS liveliness, and the judgement of their deaths.
//
// A peer is identified by its node id and, since its first NodeTiming, by the participant that
// publishes it (a GUID prefix, as text). A timing from another participant in the name of a
// live peer heard within a lease is a duplicate node id and refused; one after the peer's
// lease has run out (or after it was declared dead) is the node restarted. A peer is dead when
// DDS reported its liveliness lost (1 s lease) and it has indeed not been heard for a lease,
// or when it has been silent for two leases (it publishes its NodeTiming at least every
// 100 ms while alive). The cross-check keeps a misattributed or spurious event from killing a
// live peer. Times are the caller's steady clock; no DDS here.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace dsim::ownership {

using Time = std::chrono::steady_clock::time_point;

// Seconds from a to b.
inline double SecondsBetween(Time a, Time b) {
  return std::chrono::duration<double>(b - a).count();
}
// t plus s seconds.
inline Time After(Time t, double s) {
  return t + std::chrono::duration_cast<Time::duration>(std::chrono::duration<double>(s));
}

// Whether the node-id list `ids` (ascending, as a NodeTiming's hears and members) holds n.
inline bool Lists(const std::vector<uint32_t>& ids, uint32_t n) {
  return std::binary_search(ids.begin(), ids.end(), n);
}

struct Peer {
  std::string participant;  // GUID prefix of the node's participant (from NodeTiming)
  Time last_heard;          // last NodeTiming sample
  Time first_heard;         // first NodeTiming since it (re)appeared: joined, restarted, revived
  bool suspect = false;     // DDS reported its liveliness lost
  uint64_t step = 0;
  double smoothed_iter_s = 0;
  uint32_t objects = 0;
  double cost_s = 0;  // measured cost of its objects per step
  bool alive = true;
  bool leaving = false;
  bool seen = false;
  bool live_states = false;  // a state of its has come through the live (best-effort) reader
  // After a freeze of this node: the step of the peer's latest NodeTiming written late enough
  // to tell whether it declared this node dead (-1: none yet; see FreezeGuard::EndSilence).
  int64_t step_after_wake = -1;
  bool heard_after_wake = true;  // a NodeTiming written after this node's last freeze came
  // What its latest NodeTiming says of the world (QuorumGuard): whether it yielded, the nodes
  // it hears and the nodes it counts in the world (node-id order).
  bool yielded = false;
  std::vector<uint32_t> hears;
  std::vector<uint32_t> members;
  Time yield_heard_from;    // its first yielded timing since it last ran (this node's clock)
  Time yield_watched_from;  // since when this node, running, has watched it yielded
  int64_t yielded_ns = 0;   // the source time of that first yielded timing (CLOCK_REALTIME)
};

// What a peer's NodeTiming says, with the participant that wrote it.
struct TimingSample {
  uint32_t node = 0;
  std::string participant;
  uint64_t step = 0;
  double smoothed_iter_s = 0;
  uint32_t objects = 0;
  double cost_s = 0;
  bool leaving = false;
  bool yielded = false;
  std::vector<uint32_t> hears;
  std::vector<uint32_t> members;
  int64_t written_ns = 0;  // its source time (CLOCK_REALTIME)
};

// What a NodeTiming did to the peer.
struct TimingOutcome {
  bool duplicate_node_id = false;  // refused: a second participant publishes as a live node
  bool restarted = false;          // a new participant after the old one's lease ran out
  bool revived = false;            // publishing again after it was declared dead
};

class Membership {
 public:
  // The NodeTiming liveliness lease of the profiles.
  static constexpr double kLeaseS = 1.0;
  // A peer heard within this long is heard now (it publishes its NodeTiming at least every
  // 100 ms): what a node lists in its NodeTiming's `hears`.
  static constexpr double kHearS = 0.5;
  // A peer heard yielded this long, while this node ran, is dead to the world: its objects
  // are adopted (it publishes none of them while yielded).
  static constexpr double kYieldAdoptS = kLeaseS;

  // `me`: this node's id (0 in tests of what does not depend on it: no peer is then
  // connected, and a silent peer is never spared, see JudgeDeaths).
  explicit Membership(uint32_t me = 0) : me_(me) {}

  // A peer's NodeTiming heard at `now`. `running`: this node is past its start-up; a peer
  // heard while it was still starting counts as in the world from the beginning (first_heard
  // = Time::min()), as far as any node can tell.
  TimingOutcome OnTiming(const TimingSample& t, Time now, bool running);
  // DDS reported the liveliness of node n's writer lost.
  void MarkSuspect(uint32_t n);

  // Judges the live peers at `now`, in node-id order: each one found dead is marked so and
  // passed to on_death (with how long it was silent) before the next is judged, so that what
  // on_death does (adopting the dead node's objects) sees the peers not judged yet as live.
  // No peer is judged while `in_wake_grace`; a peer not heard since this node's freeze is not
  // judged while `spare_unheard_after_wake` (it may not be rediscovered yet). A silent peer
  // that some connected peer (Connected) still hears and counts in the world is spared: the
  // link between the two is cut, not the peer (QuorumGuard makes one of the two yield). A
  // yielded peer is dead once watched yielded for kYieldAdoptS. Returns the dead.
  std::vector<uint32_t> JudgeDeaths(
      Time now, bool in_wake_grace, bool spare_unheard_after_wake,
      const std::function<void(uint32_t node, double silent_s)>& on_death = {});

  // The live nodes (seen, alive, not leaving), `me` first if include_me, in node-id order.
  std::vector<uint32_t> LiveNodes(uint32_t me, bool include_me) const;
  // Whether peer n's NodeTiming came within kHearS.
  bool Hears(uint32_t n, Time now) const;
  // The peers heard now, in node-id order (seen, any state).
  std::vector<uint32_t> HeardNow(Time now) const;
  // Whether this node and peer n hear each other: n is heard now and its latest NodeTiming
  // lists this node among those it hears.
  bool Connected(uint32_t n, Time now) const;
  // Whether a connected peer other than n hears n and counts it in the world.
  bool HeardByConnected(uint32_t n, Time now) const;
  // Restarts the watch of every peer at `now`: this node judged no one meanwhile (it was
  // yielded), so the silence and the yields it saw until now count for nothing. A peer still
  // cut is declared dead a lease later (2 leases: liveliness was lost long ago).
  void RestartWatch(Time now);
  // Holds the watch of the yielded peers at `now`: this node is not part of the world
  // (starting, joining, leaving) and may not count a peer's yield against it.
  void HoldYieldWatch(Time now);
  uint32_t me() const { return me_; }

  // Whether node n's timing has been heard (its participant is known).
  bool Known(uint32_t n) const;
  // Known, alive and not leaving.
  bool Live(uint32_t n) const;
  // Whether `participant` is the one that publishes node n's NodeTiming.
  bool IsParticipantOf(uint32_t n, const std::string& participant) const;

  const Peer* Find(uint32_t n) const;
  Peer* Find(uint32_t n);
  const std::map<uint32_t, Peer>& peers() const { return peers_; }
  std::map<uint32_t, Peer>& peers() { return peers_; }

 private:
  uint32_t me_ = 0;
  Time watch_from_;  // silence is counted from here at the earliest (RestartWatch)
  std::map<uint32_t, Peer> peers_;
};

}  // namespace dsim::ownership
