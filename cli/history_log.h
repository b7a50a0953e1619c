#pragma once
// The history `dsim check --history FILE` writes: one JSON line per observation, for an
// analysis after the run (tools/partition_check.py). Times are seconds of CLOCK_REALTIME:
// recv_t when the checker took the sample, src_t the sample's source timestamp (the writer's
// clock; the hosts of a test share one). Lines, by "k":
//   state:     recv_t, src_t, object, owner, epoch, step
//   ownership: recv_t, src_t, kind (offer|accept|refuse|handover|adopt|claim, or the number
//              of an unknown kind), object, from, to, epoch, step
//   timing:    recv_t, src_t, node, step, leaving, yielded, hears, members, objects, guid
//              (the writer's participant GUID prefix: a node that rejoins under a new
//              participant shows a new one); yielded, hears and members are null where the
//              NodeTiming type has no such field, invalid the validator's reason where the
//              sample is refused
// The file is flushed every flush_every_s seconds of the caller's clock and on Flush(), so a
// run that is killed leaves all but its last fraction of a second.
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace dsim {

struct HistoryState {
  double recv_t = 0, src_t = 0;
  uint32_t object = 0, owner = 0, epoch = 0;
  uint64_t step = 0;
};

struct HistoryOwnership {
  double recv_t = 0, src_t = 0;
  uint32_t kind = 0, object = 0, from = 0, to = 0, epoch = 0;
  uint64_t step = 0;
};

struct HistoryTiming {
  double recv_t = 0, src_t = 0;
  uint32_t node = 0, objects = 0;
  uint64_t step = 0;
  bool leaving = false;
  std::optional<bool> yielded;                   // absent: the type has no such field
  std::optional<std::vector<uint32_t>> hears;    // absent: the type has no such field
  std::optional<std::vector<uint32_t>> members;  // absent: the type has no such field
  std::string guid;                              // participant GUID prefix, as text
  std::string invalid;                           // the validator's reason, empty when valid
};

// The text of an Ownership kind (idl/Ownership.idl), or its number for an unknown one.
std::string OwnershipKindName(uint32_t kind);

// The JSON lines, without the newline.
std::string HistoryLine(const HistoryState& s);
std::string HistoryLine(const HistoryOwnership& o);
std::string HistoryLine(const HistoryTiming& t);

class HistoryLog {
 public:
  // Creates (truncates) `path`. Throws std::invalid_argument naming the path and the system's
  // reason when it cannot be opened for writing.
  explicit HistoryLog(const std::string& path, double flush_every_s = 0.25);
  ~HistoryLog();
  HistoryLog(const HistoryLog&) = delete;
  HistoryLog& operator=(const HistoryLog&) = delete;

  void Write(const HistoryState& s) { Append(HistoryLine(s)); }
  void Write(const HistoryOwnership& o) { Append(HistoryLine(o)); }
  void Write(const HistoryTiming& t) { Append(HistoryLine(t)); }
  // Flushes when flush_every_s has passed since the last flush (now_s: any clock).
  void MaybeFlush(double now_s);
  void Flush();

  const std::string& path() const { return path_; }
  int64_t lines() const { return lines_; }
  // The first write or flush error (empty when none): the history is incomplete.
  const std::string& error() const { return error_; }

 private:
  void Append(const std::string& line);

  std::string path_;
  std::FILE* file_ = nullptr;
  double flush_every_s_;
  double last_flush_s_ = -1;
  int64_t lines_ = 0;
  std::string error_;
};

}  // namespace dsim
