#include "record/record_store.h"

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <set>

namespace dsim {
namespace {

constexpr const char* kFormat = "dsim-record";
constexpr const char* kVersion = "1";

void Exec(sqlite3* db, const char* sql, const std::string& what) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db);
    sqlite3_free(err);
    throw RecordError(what + ": " + msg);
  }
}

sqlite3_stmt* Prepare(sqlite3* db, const char* sql, const std::string& what) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &s, nullptr) != SQLITE_OK)
    throw RecordError(what + ": " + sqlite3_errmsg(db));
  return s;
}

struct Stmt {
  sqlite3_stmt* s;
  ~Stmt() { sqlite3_finalize(s); }
};

std::string Text(sqlite3_stmt* s, int col) {
  const unsigned char* t = sqlite3_column_text(s, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

// How long a connection waits for another's lock before it reports the file busy.
constexpr int kBusyTimeoutMs = 5000;

}  // namespace

RecordWriter::RecordWriter(const std::string& path,
                           const std::map<std::string, std::string>& metadata) {
  // A new recording: an old file of that name goes, with the write-ahead log and journal an
  // interrupted run may have left beside it (SQLite would replay them into the new file).
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) std::remove((path + suffix).c_str());
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordError("cannot create " + path + ": " + msg);
  }
  // A reader that opens the file while it is being set up (a tool or test polling for the
  // recording) holds a lock for a moment: wait for it rather than fail with "database is locked".
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  try {
    Exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", path);
    Exec(
        db_,
        "CREATE TABLE metadata(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
        "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, type TEXT NOT NULL,"
        " qos_profile TEXT NOT NULL);"
        "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL REFERENCES "
        "topics(id),"
        " timestamp INTEGER NOT NULL, source_timestamp INTEGER NOT NULL, writer TEXT NOT NULL, "
        "data BLOB NOT NULL);"
        "CREATE INDEX messages_timestamp ON messages(timestamp);",
        path);
    std::map<std::string, std::string> meta = metadata;
    meta["format"] = kFormat;
    meta["version"] = kVersion;
    Stmt put{Prepare(db_, "INSERT INTO metadata(key, value) VALUES(?, ?)", path)};
    for (const auto& [k, v] : meta) {
      sqlite3_bind_text(put.s, 1, k.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(put.s, 2, v.c_str(), -1, SQLITE_TRANSIENT);
      if (sqlite3_step(put.s) != SQLITE_DONE) throw RecordError(path + ": " + sqlite3_errmsg(db_));
      sqlite3_reset(put.s);
    }
    insert_ = Prepare(db_,
                      "INSERT INTO messages(topic_id, timestamp, source_timestamp, writer, data) "
                      "VALUES(?, ?, ?, ?, ?)",
                      path);
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

RecordWriter::~RecordWriter() {
  try {
    Flush();
  } catch (const RecordError&) {
    // Nothing more to do at destruction; Flush() before to see the error.
  }
  sqlite3_finalize(insert_);
  sqlite3_close(db_);
}

void RecordWriter::AddTopic(const RecordedTopic& t) {
  Stmt s{Prepare(db_, "INSERT INTO topics(name, type, qos_profile) VALUES(?, ?, ?)",
                 "adding topic " + t.name)};
  sqlite3_bind_text(s.s, 1, t.name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.s, 2, t.type.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s.s, 3, t.qos_profile.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(s.s) != SQLITE_DONE)
    throw RecordError("adding topic " + t.name + ": " + sqlite3_errmsg(db_));
  topic_ids_[t.name] = sqlite3_last_insert_rowid(db_);
}

void RecordWriter::Append(const RecordedMessage& m) {
  auto it = topic_ids_.find(m.topic);
  if (it == topic_ids_.end()) throw RecordError("message of unknown topic " + m.topic);
  if (!in_transaction_) {
    Exec(db_, "BEGIN", "recording");
    in_transaction_ = true;
  }
  sqlite3_bind_int64(insert_, 1, it->second);
  sqlite3_bind_int64(insert_, 2, m.timestamp_ns);
  sqlite3_bind_int64(insert_, 3, m.source_timestamp_ns);
  sqlite3_bind_text(insert_, 4, m.writer.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_blob(insert_, 5, m.data.data(), static_cast<int>(m.data.size()), SQLITE_TRANSIENT);
  const int rc = sqlite3_step(insert_);
  sqlite3_reset(insert_);
  if (rc != SQLITE_DONE) throw RecordError(std::string("recording: ") + sqlite3_errmsg(db_));
  ++written_;
}

void RecordWriter::Flush() {
  if (!in_transaction_) return;
  in_transaction_ = false;
  Exec(db_, "COMMIT", "recording");
}

RecordReader::RecordReader(const std::string& path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordError("cannot open " + path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);  // a recorder setting the file up holds it briefly
  // Not an SQLite file, or one without our tables: sqlite3_open succeeds on anything and
  // the first query tells.
  std::map<std::string, std::string> meta;
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT key, value FROM metadata", -1, &s, nullptr) != SQLITE_OK) {
    const std::string msg = sqlite3_errmsg(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordError(path + " is not a dsim recording (" + msg + ")");
  }
  while (sqlite3_step(s) == SQLITE_ROW) meta[Text(s, 0)] = Text(s, 1);
  sqlite3_finalize(s);
  if (meta["format"] != kFormat || meta["version"] != kVersion) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw RecordError(path + " is not a dsim recording of format version " + kVersion);
  }
}

RecordReader::~RecordReader() { sqlite3_close(db_); }

std::map<std::string, std::string> RecordReader::Topics() const {
  std::map<std::string, std::string> out;
  Stmt s{Prepare(db_, "SELECT name, type FROM topics", "reading topics")};
  while (sqlite3_step(s.s) == SQLITE_ROW) out[Text(s.s, 0)] = Text(s.s, 1);
  return out;
}

RecordingSummary RecordReader::Summarize() const {
  RecordingSummary r;
  {
    Stmt s{Prepare(db_, "SELECT key, value FROM metadata", "reading metadata")};
    while (sqlite3_step(s.s) == SQLITE_ROW) r.metadata[Text(s.s, 0)] = Text(s.s, 1);
  }
  Stmt s{Prepare(
      db_,
      "SELECT t.name, t.type, COUNT(m.id), COALESCE(SUM(LENGTH(m.data)), 0), COUNT(DISTINCT "
      "m.writer),"
      " COALESCE(MIN(m.timestamp), 0), COALESCE(MAX(m.timestamp), 0)"
      " FROM topics t LEFT JOIN messages m ON m.topic_id = t.id GROUP BY t.id ORDER BY t.name",
      "summarizing")};
  bool first = true;
  while (sqlite3_step(s.s) == SQLITE_ROW) {
    TopicSummary t;
    t.name = Text(s.s, 0);
    t.type = Text(s.s, 1);
    t.messages = sqlite3_column_int64(s.s, 2);
    t.bytes = sqlite3_column_int64(s.s, 3);
    t.writers = sqlite3_column_int64(s.s, 4);
    t.first_ns = sqlite3_column_int64(s.s, 5);
    t.last_ns = sqlite3_column_int64(s.s, 6);
    r.messages += t.messages;
    r.bytes += t.bytes;
    if (t.messages > 0) {
      r.first_ns = first ? t.first_ns : std::min(r.first_ns, t.first_ns);
      r.last_ns = first ? t.last_ns : std::max(r.last_ns, t.last_ns);
      first = false;
    }
    r.topics.push_back(t);
  }
  return r;
}

void RecordReader::ForEach(const std::vector<std::string>& topics,
                           const std::function<bool(const RecordedMessage&)>& fn) const {
  const std::set<std::string> wanted(topics.begin(), topics.end());
  Stmt s{Prepare(db_,
                 "SELECT t.name, m.timestamp, m.source_timestamp, m.writer, m.data FROM messages m"
                 " JOIN topics t ON t.id = m.topic_id ORDER BY m.timestamp, m.id",
                 "reading messages")};
  RecordedMessage m;
  int rc;
  while ((rc = sqlite3_step(s.s)) == SQLITE_ROW) {
    m.topic = Text(s.s, 0);
    if (!wanted.empty() && !wanted.count(m.topic)) continue;
    m.timestamp_ns = sqlite3_column_int64(s.s, 1);
    m.source_timestamp_ns = sqlite3_column_int64(s.s, 2);
    m.writer = Text(s.s, 3);
    const auto* p = static_cast<const uint8_t*>(sqlite3_column_blob(s.s, 4));
    m.data.assign(p, p + sqlite3_column_bytes(s.s, 4));
    if (!fn(m)) return;
  }
  if (rc != SQLITE_DONE) throw RecordError(std::string("reading messages: ") + sqlite3_errmsg(db_));
}

}  // namespace dsim
