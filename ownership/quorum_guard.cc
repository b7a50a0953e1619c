#include "ownership/quorum_guard.h"

namespace dsim::ownership {

bool QuorumGuard::IsQuorum(const std::vector<uint32_t>& members,
                           const std::vector<uint32_t>& connected) {
  if (members.empty() || connected.empty()) return false;
  const size_t twice = 2 * connected.size();
  if (twice > members.size()) return true;
  return twice == members.size() && connected.front() == members.front();
}

bool QuorumGuard::HearsQuorum(const Membership& m, Time now) {
  const std::vector<uint32_t> members = Members(m);
  std::vector<uint32_t> heard;
  for (uint32_t n : members) {
    if (n == m.me() || m.Hears(n, now)) heard.push_back(n);
  }
  return IsQuorum(members, heard);
}

QuorumView QuorumGuard::Look(const Membership& m, Time now) {
  QuorumView v;
  v.members = Members(m);
  for (uint32_t n : v.members) {
    if (n == m.me() || m.Connected(n, now)) v.connected.push_back(n);
  }
  v.quorum = IsQuorum(v.members, v.connected);
  v.hears_quorum = HearsQuorum(m, now);
  for (uint32_t n : v.members) {
    if (n >= m.me()) break;
    if (Lists(v.connected, n)) continue;
    const Peer* p = m.Find(n);
    // A lower member that yielded holds nothing against this node.
    if (p && !p->yielded && m.HeardByConnected(n, now)) {
      v.cut_from_lower = n;
      break;
    }
  }
  return v;
}

QuorumVerdict QuorumGuard::Check(Membership* m, Time now) {
  if (!enabled_) return QuorumVerdict::kDisabled;
  view_ = Look(*m, now);
  if (view_.cut_from_lower == 0) {
    cut_since_ = Time();
  } else if (cut_since_ == Time()) {
    cut_since_ = now;
  }
  const bool cut = view_.cut_from_lower != 0 && SecondsBetween(cut_since_, now) >= kCutPersistS;
  const bool ok = view_.quorum && !cut;
  if (!yielded_) {
    // Deferred: its peers may not list it yet, but it must hear them.
    if (ok || (now < defer_until_ && view_.hears_quorum)) return QuorumVerdict::kHold;
    yielded_ = true;
    ++yields_;
    return QuorumVerdict::kYield;
  }
  if (!ok) return QuorumVerdict::kStay;
  // What this node saw of its peers while yielded does not count: it judged no one. (When
  // the links heal one after another, a node that sees a quorum again before it hears the
  // rest gives them a lease to be heard: they may have been yielded all along.)
  m->RestartWatch(now);
  for (uint32_t n : view_.connected) {
    const Peer* p = n == m->me() ? nullptr : m->Find(n);
    if (!p || p->yielded) continue;
    // Still yielded until the caller has dropped its objects and Reset() the guard.
    if (!Lists(p->members, m->me())) return QuorumVerdict::kRejoin;
  }
  yielded_ = false;
  return QuorumVerdict::kGoOn;
}

}  // namespace dsim::ownership
