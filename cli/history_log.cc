#include "cli/history_log.h"

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "common/json_util.h"

namespace dsim {

std::string OwnershipKindName(uint32_t kind) {
  switch (kind) {  // idl/Ownership.idl
    case 1:
      return "offer";
    case 2:
      return "accept";
    case 3:
      return "refuse";
    case 4:
      return "handover";
    case 5:
      return "adopt";
    case 6:
      return "claim";
    default:
      return std::to_string(kind);
  }
}

std::string HistoryLine(const HistoryState& s) {
  return DumpJsonLine({{"k", "state"},
                       {"recv_t", s.recv_t},
                       {"src_t", s.src_t},
                       {"object", s.object},
                       {"owner", s.owner},
                       {"epoch", s.epoch},
                       {"step", s.step}});
}

std::string HistoryLine(const HistoryOwnership& o) {
  return DumpJsonLine({{"k", "ownership"},
                       {"recv_t", o.recv_t},
                       {"src_t", o.src_t},
                       {"kind", OwnershipKindName(o.kind)},
                       {"object", o.object},
                       {"from", o.from},
                       {"to", o.to},
                       {"epoch", o.epoch},
                       {"step", o.step}});
}

std::string HistoryLine(const HistoryTiming& t) {
  nlohmann::json j = {{"k", "timing"},        {"recv_t", t.recv_t}, {"src_t", t.src_t},
                      {"node", t.node},       {"step", t.step},     {"leaving", t.leaving},
                      {"yielded", nullptr},   {"hears", nullptr},   {"members", nullptr},
                      {"objects", t.objects}, {"guid", t.guid}};
  if (t.yielded) j["yielded"] = *t.yielded;
  if (t.hears) j["hears"] = *t.hears;
  if (t.members) j["members"] = *t.members;
  if (!t.invalid.empty()) j["invalid"] = t.invalid;
  return DumpJsonLine(j);
}

HistoryLog::HistoryLog(const std::string& path, double flush_every_s)
    : path_(path), flush_every_s_(flush_every_s) {
  if (path.empty()) throw std::invalid_argument("--history: the file name is empty");
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) {
    throw std::invalid_argument("--history " + path + ": cannot open for writing (" +
                                std::strerror(errno) + ")");
  }
}

HistoryLog::~HistoryLog() {
  if (file_) std::fclose(file_);
}

void HistoryLog::Append(const std::string& line) {
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() ||
      std::fputc('\n', file_) == EOF) {
    if (error_.empty()) error_ = "writing " + path_ + ": " + std::strerror(errno);
    return;
  }
  ++lines_;
}

void HistoryLog::MaybeFlush(double now_s) {
  if (last_flush_s_ >= 0 && now_s - last_flush_s_ < flush_every_s_) return;
  last_flush_s_ = now_s;
  Flush();
}

void HistoryLog::Flush() {
  if (std::fflush(file_) != 0 && error_.empty()) {
    error_ = "writing " + path_ + ": " + std::strerror(errno);
  }
}

}  // namespace dsim
