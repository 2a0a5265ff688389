// A minimal MCAP writer (https://mcap.dev/spec): the data section (Header, Schema, Channel,
// Message records, unchunked), DataEnd, then a summary section (Schema and Channel records
// repeated, Statistics) with its SummaryOffset records, and the Footer. Readable by
// @mcap/core's stream reader and by Foxglove. CRCs are written as 0 ("not computed", allowed).
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace rpc::tools {

class McapWriter {
 public:
  /// Throws std::runtime_error naming `path` when it cannot be written.
  McapWriter(const std::string& path, const std::string& profile, const std::string& library);
  ~McapWriter();
  /// Returns the schema id (>= 1).
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// schema_id 0: no schema. Returns the channel id.
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding);
  void add_message(uint16_t channel, uint64_t log_time_ns, uint64_t publish_time_ns, const uint8_t* data,
                   std::size_t size);
  /// Writes DataEnd, the summary and the footer, and closes the file.
  void finish();

 private:
  struct Schema {
    uint16_t id;
    std::string name, encoding, data;
  };
  struct Channel {
    uint16_t id, schema_id;
    std::string topic, encoding;
  };
  void record(uint8_t op, const std::string& body);
  std::string schema_body(const Schema& s) const;
  std::string channel_body(const Channel& c) const;

  std::FILE* f_ = nullptr;
  uint64_t pos_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::map<uint16_t, uint64_t> counts_;
  std::map<uint16_t, uint32_t> sequence_;
  uint64_t messages_ = 0, t_start_ = UINT64_MAX, t_end_ = 0;
  bool finished_ = false;
};

}  // namespace rpc::tools
