#include "record/mcap_recording.h"

#include <algorithm>

namespace dsim {
namespace {

constexpr const char* kRecordingMetadata = "dsim";
constexpr const char* kWriterMetadata = "dsim.writer";

}  // namespace

McapRecordWriter::McapRecordWriter(const std::string& path,
                                   const std::map<std::string, std::string>& metadata,
                                   const RecordingOptions& options)
    : mcap_(path, McapWriterOptions{options.compression, options.chunk_bytes, "", ""}) {
  mcap_.AddMetadata(kRecordingMetadata, metadata);
}

void McapRecordWriter::AddTopic(const RecordedTopic& t) {
  if (channel_ids_.count(t.name)) throw RecordError("topic " + t.name + " added twice");
  auto schema = schema_ids_.find(t.type);
  if (schema == schema_ids_.end()) {
    // A schema without IDL keeps the type's name; its empty encoding says "no schema".
    const uint16_t id = mcap_.AddSchema(t.type, t.schema_idl.empty() ? "" : "omgidl", t.schema_idl);
    schema = schema_ids_.emplace(t.type, id).first;
  }
  channel_ids_[t.name] =
      mcap_.AddChannel(schema->second, t.name, "cdr", {{"qos_profile", t.qos_profile}});
}

void McapRecordWriter::Append(const RecordedMessage& m) {
  const auto it = channel_ids_.find(m.topic);
  if (it == channel_ids_.end()) throw RecordError("message of unknown topic " + m.topic);
  if (m.timestamp_ns < 0)
    throw RecordError("message of " + m.topic + " received at a negative time");
  if (!m.writer.empty() && writers_.insert(m.writer).second) {
    mcap_.AddMetadata(kWriterMetadata, {{"topic", m.topic}, {"writer", m.writer}});
  }
  // No source time (a writer that sent none): the format asks for the log time then.
  const int64_t published = m.source_timestamp_ns > 0 ? m.source_timestamp_ns : m.timestamp_ns;
  mcap_.WriteMessage(it->second, ++sequence_[it->second], static_cast<uint64_t>(m.timestamp_ns),
                     static_cast<uint64_t>(published), m.data.data(), m.data.size());
}

std::string McapRecordReader::TypeOf(const McapChannel& c) const {
  const auto s = mcap_.schemas().find(c.schema_id);
  return s == mcap_.schemas().end() ? "" : s->second.name;
}

std::map<std::string, std::string> McapRecordReader::Topics() const {
  std::map<std::string, std::string> out;
  for (const auto& [id, c] : mcap_.channels()) out[c.topic] = TypeOf(c);
  return out;
}

RecordingSummary McapRecordReader::Summarize() const {
  RecordingSummary r;
  std::map<std::string, std::set<std::string>> writers;
  for (const McapMetadata& m : mcap_.metadata()) {
    if (m.name == kRecordingMetadata) {
      for (const auto& [k, v] : m.entries) r.metadata[k] = v;
    } else if (m.name == kWriterMetadata && m.entries.count("topic") && m.entries.count("writer")) {
      writers[m.entries.at("topic")].insert(m.entries.at("writer"));
    }
  }
  r.metadata["format"] = "mcap";
  r.metadata["library"] = mcap_.library();
  r.metadata["profile"] = mcap_.profile();

  std::map<std::string, TopicSummary> topics;
  for (const auto& [id, c] : mcap_.channels()) {
    TopicSummary& t = topics[c.topic];
    t.name = c.topic;
    t.type = TypeOf(c);
  }
  bool first = true;
  mcap_.ForEach({}, [&](const McapMessageView& m) {
    TopicSummary& t = topics[mcap_.channels().at(m.channel_id).topic];
    const auto at = static_cast<int64_t>(m.log_time_ns);
    t.first_ns = t.messages == 0 ? at : std::min(t.first_ns, at);
    t.last_ns = t.messages == 0 ? at : std::max(t.last_ns, at);
    ++t.messages;
    t.bytes += static_cast<int64_t>(m.size);
    r.first_ns = first ? at : std::min(r.first_ns, at);
    r.last_ns = first ? at : std::max(r.last_ns, at);
    first = false;
    ++r.messages;
    r.bytes += static_cast<int64_t>(m.size);
    return true;
  });
  for (auto& [name, t] : topics) {
    t.writers = static_cast<int64_t>(writers[name].size());
    r.topics.push_back(t);
  }
  r.problems = mcap_.problems();
  std::string why;
  if (mcap_.CheckDataCrc(&why) == McapReader::Crc::kMismatch) {
    r.problems.push_back(why);
  }
  return r;
}

void McapRecordReader::ForEach(const std::vector<std::string>& topics,
                               const std::function<bool(const RecordedMessage&)>& fn) const {
  std::vector<uint16_t> ids;
  for (const auto& [id, c] : mcap_.channels()) {
    if (topics.empty() || std::find(topics.begin(), topics.end(), c.topic) != topics.end())
      ids.push_back(id);
  }
  if (ids.empty()) return;  // none of those topics recorded
  RecordedMessage out;
  mcap_.ForEach(ids, [&](const McapMessageView& m) {
    out.topic = mcap_.channels().at(m.channel_id).topic;
    out.timestamp_ns = static_cast<int64_t>(m.log_time_ns);
    out.source_timestamp_ns = static_cast<int64_t>(m.publish_time_ns);
    out.data.assign(m.data, m.data + m.size);
    return fn(out);
  });
}

}  // namespace dsim
