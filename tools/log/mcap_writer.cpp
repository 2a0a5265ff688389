#include "mcap_writer.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rpc::tools {
namespace {

const uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

void put_u8(std::string& b, uint8_t v) { b.push_back(static_cast<char>(v)); }
void put_le(std::string& b, uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_str(std::string& b, const std::string& s) {
  put_le(b, s.size(), 4);
  b += s;
}

}  // namespace

McapWriter::McapWriter(const std::string& path, const std::string& profile, const std::string& library) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  std::fwrite(kMagic, 1, 8, f_);
  pos_ = 8;
  std::string h;
  put_str(h, profile);
  put_str(h, library);
  record(0x01, h);
}

McapWriter::~McapWriter() {
  if (!finished_ && f_ != nullptr) finish();
}

void McapWriter::record(uint8_t op, const std::string& body) {
  std::string r;
  put_u8(r, op);
  put_le(r, body.size(), 8);
  r += body;
  std::fwrite(r.data(), 1, r.size(), f_);
  pos_ += r.size();
}

std::string McapWriter::schema_body(const Schema& s) const {
  std::string b;
  put_le(b, s.id, 2);
  put_str(b, s.name);
  put_str(b, s.encoding);
  put_str(b, s.data);  // uint32 length-prefixed bytes
  return b;
}

std::string McapWriter::channel_body(const Channel& c) const {
  std::string b;
  put_le(b, c.id, 2);
  put_le(b, c.schema_id, 2);
  put_str(b, c.topic);
  put_str(b, c.encoding);
  put_le(b, 0, 4);  // metadata: an empty map
  return b;
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data};
  record(0x03, schema_body(s));
  schemas_.push_back(s);
  return s.id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding) {
  Channel c{static_cast<uint16_t>(channels_.size()), schema_id, topic, message_encoding};
  record(0x04, channel_body(c));
  channels_.push_back(c);
  return c.id;
}

void McapWriter::add_message(uint16_t channel, uint64_t log_time_ns, uint64_t publish_time_ns, const uint8_t* data,
                             std::size_t size) {
  std::string b;
  put_le(b, channel, 2);
  put_le(b, sequence_[channel]++, 4);
  put_le(b, log_time_ns, 8);
  put_le(b, publish_time_ns, 8);
  b.append(reinterpret_cast<const char*>(data), size);
  record(0x05, b);
  ++counts_[channel];
  ++messages_;
  t_start_ = std::min(t_start_, log_time_ns);
  t_end_ = std::max(t_end_, log_time_ns);
}

void McapWriter::finish() {
  if (finished_) return;
  finished_ = true;
  std::string de;
  put_le(de, 0, 4);  // data section CRC: not computed
  record(0x0F, de);

  const uint64_t summary_start = pos_;
  const uint64_t schema_start = pos_;
  for (const auto& s : schemas_) record(0x03, schema_body(s));
  const uint64_t schema_len = pos_ - schema_start;
  const uint64_t channel_start = pos_;
  for (const auto& c : channels_) record(0x04, channel_body(c));
  const uint64_t channel_len = pos_ - channel_start;
  const uint64_t stats_start = pos_;
  std::string st;
  put_le(st, messages_, 8);
  put_le(st, schemas_.size(), 2);
  put_le(st, channels_.size(), 4);
  put_le(st, 0, 4);  // attachments
  put_le(st, 0, 4);  // metadata
  put_le(st, 0, 4);  // chunks
  put_le(st, messages_ == 0 ? 0 : t_start_, 8);
  put_le(st, t_end_, 8);
  put_le(st, counts_.size() * (2 + 8), 4);
  for (const auto& [ch, n] : counts_) {
    put_le(st, ch, 2);
    put_le(st, n, 8);
  }
  record(0x0B, st);
  const uint64_t stats_len = pos_ - stats_start;

  const uint64_t offsets_start = pos_;
  auto offset = [&](uint8_t op, uint64_t start, uint64_t len) {
    if (len == 0) return;
    std::string o;
    put_u8(o, op);
    put_le(o, start, 8);
    put_le(o, len, 8);
    record(0x0E, o);
  };
  offset(0x03, schema_start, schema_len);
  offset(0x04, channel_start, channel_len);
  offset(0x0B, stats_start, stats_len);

  std::string ft;
  put_le(ft, summary_start, 8);
  put_le(ft, offsets_start, 8);
  put_le(ft, 0, 4);  // summary CRC: not computed
  record(0x02, ft);
  std::fwrite(kMagic, 1, 8, f_);
  std::fclose(f_);
  f_ = nullptr;
}

}  // namespace rpc::tools
