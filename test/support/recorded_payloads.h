#pragma once
// The serialized payloads a recording (SQLite or MCAP) holds for one topic, as a multiset: two
// recordings of one run hold the same samples whatever their order and format.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "record/recording.h"

namespace dsim::test {

inline std::multiset<std::vector<uint8_t>> RecordedPayloads(const std::string& path,
                                                            const std::string& topic) {
  std::multiset<std::vector<uint8_t>> out;
  OpenRecording(path)->ForEach({topic}, [&](const RecordedMessage& m) {
    out.insert(m.data);
    return true;
  });
  return out;
}

}  // namespace dsim::test
