// rpc_log: LCM logs as other formats, every type decoded from the lcmtypes schema.
//   rpc_log info IN.lcm                      channels, types, counts, time span
//   rpc_log mcap IN.lcm OUT.mcap             MCAP: a JSON-schema'd JSON channel per LCM channel
//   rpc_log csv IN.lcm CHANNEL.FIELD...      series,t,value rows (t: the message's utime [s],
//                                            else the log time) for `./rpc plot`
// Messages of no known type, or that fail validation, are kept raw (MCAP: a schemaless "lcm"
// channel of the same topic) and counted: nothing in the log is dropped.
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "mcap_writer.hpp"
#include "rpc/schema/json.hpp"

namespace {

using rpc::schema::Registry;
using rpc::schema::Struct;

int usage() {
  std::fprintf(stderr,
               "usage: rpc_log info IN.lcm\n"
               "       rpc_log mcap IN.lcm OUT.mcap\n"
               "       rpc_log csv IN.lcm CHANNEL.FIELD [CHANNEL.FIELD ...]\n");
  return 2;
}

const Struct* type_of(const lcm::LogEvent& ev) {
  return Registry::builtin().by_fingerprint(
      rpc::schema::read_fingerprint(static_cast<const uint8_t*>(ev.data), static_cast<int>(ev.datalen)));
}

bool valid(const Struct* s, const lcm::LogEvent& ev) {
  return s != nullptr &&
         rpc::schema::validate(*s, static_cast<const uint8_t*>(ev.data), static_cast<int>(ev.datalen)).ok();
}

int info(const std::string& in) {
  lcm::LogFile f(in, "r");
  if (!f.good()) {
    std::fprintf(stderr, "rpc_log: %s: cannot read the log\n", in.c_str());
    return 1;
  }
  struct Row {
    std::string type;
    int64_t n = 0, bad = 0, bytes = 0, t0 = 0, t1 = 0;
  };
  std::map<std::string, Row> rows;
  while (const lcm::LogEvent* ev = f.readNextEvent()) {
    Row& r = rows[ev->channel];
    const Struct* s = type_of(*ev);
    if (r.n == 0) r.t0 = ev->timestamp;
    r.t1 = ev->timestamp;
    ++r.n;
    r.bytes += ev->datalen;
    if (!valid(s, *ev)) ++r.bad;
    if (r.type.empty() && s != nullptr) r.type = s->full_name();
  }
  std::printf("%-22s %-28s %9s %7s %10s %8s\n", "channel", "type", "messages", "invalid", "bytes", "span s");
  for (const auto& [ch, r] : rows) {
    std::printf("%-22s %-28s %9lld %7lld %10lld %8.2f\n", ch.c_str(), r.type.empty() ? "(unknown)" : r.type.c_str(),
                static_cast<long long>(r.n), static_cast<long long>(r.bad), static_cast<long long>(r.bytes),
                static_cast<double>(r.t1 - r.t0) * 1e-6);
  }
  return 0;
}

int mcap(const std::string& in, const std::string& out) {
  lcm::LogFile f(in, "r");
  if (!f.good()) {
    std::fprintf(stderr, "rpc_log: %s: cannot read the log\n", in.c_str());
    return 1;
  }
  rpc::tools::McapWriter w(out, "", "rpc_log (rpc over lcm)");
  std::map<const Struct*, uint16_t> schema_ids;
  std::map<std::pair<std::string, const Struct*>, uint16_t> channel_ids;  // (topic, type or null = raw)
  int64_t json_messages = 0, raw_messages = 0;
  while (const lcm::LogEvent* ev = f.readNextEvent()) {
    const Struct* s = type_of(*ev);
    const bool ok = valid(s, *ev);
    const Struct* key = ok ? s : nullptr;
    auto it = channel_ids.find({ev->channel, key});
    if (it == channel_ids.end()) {
      uint16_t schema = 0;
      if (key != nullptr) {
        auto sit = schema_ids.find(key);
        if (sit == schema_ids.end())
          sit = schema_ids.emplace(key, w.add_schema(key->full_name(), "jsonschema", rpc::schema::json_schema(*key).dump())).first;
        schema = sit->second;
      }
      it = channel_ids.emplace(std::make_pair(ev->channel, key), w.add_channel(schema, ev->channel, key ? "json" : "lcm")).first;
    }
    const uint64_t t_ns = static_cast<uint64_t>(ev->timestamp) * 1000u;
    if (key != nullptr) {
      const std::string j =
          rpc::schema::to_json(*key, static_cast<const uint8_t*>(ev->data), static_cast<int>(ev->datalen)).dump();
      w.add_message(it->second, t_ns, t_ns, reinterpret_cast<const uint8_t*>(j.data()), j.size());
      ++json_messages;
    } else {
      w.add_message(it->second, t_ns, t_ns, static_cast<const uint8_t*>(ev->data), static_cast<std::size_t>(ev->datalen));
      ++raw_messages;
    }
  }
  w.finish();
  std::printf("rpc_log: %s: %zu schemas, %zu channels, %lld messages (%lld as JSON, %lld raw LCM)\n", out.c_str(),
              schema_ids.size(), channel_ids.size(), static_cast<long long>(json_messages + raw_messages),
              static_cast<long long>(json_messages), static_cast<long long>(raw_messages));
  return 0;
}

int csv(const std::string& in, const std::vector<std::string>& specs) {
  struct Spec {
    std::string channel, path, text;
  };
  std::vector<Spec> want;
  for (const auto& s : specs) {
    const auto dot = s.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == s.size()) {
      std::fprintf(stderr, "rpc_log: '%s': expected CHANNEL.FIELD (e.g. STATE.base_pos[2])\n", s.c_str());
      return 2;
    }
    want.push_back({s.substr(0, dot), s.substr(dot + 1), s});
  }
  lcm::LogFile f(in, "r");
  if (!f.good()) {
    std::fprintf(stderr, "rpc_log: %s: cannot read the log\n", in.c_str());
    return 1;
  }
  std::vector<int64_t> found(want.size(), 0);
  std::printf("series,t,value\n");
  int64_t t_first = -1;
  while (const lcm::LogEvent* ev = f.readNextEvent()) {
    if (t_first < 0) t_first = ev->timestamp;
    for (std::size_t k = 0; k < want.size(); ++k) {
      if (ev->channel != want[k].channel) continue;
      const Struct* s = type_of(*ev);
      if (!valid(s, *ev)) continue;
      const auto j = rpc::schema::to_json(*s, static_cast<const uint8_t*>(ev->data), static_cast<int>(ev->datalen));
      std::vector<double> v;
      try {
        v = rpc::schema::numbers_at(j, want[k].path);
      } catch (const rpc::schema::SchemaError& e) {
        std::fprintf(stderr, "rpc_log: %s (%s): %s\n", want[k].text.c_str(), s->full_name().c_str(), e.what());
        return 2;
      }
      const double t = j.contains("utime") ? j["utime"].get<double>() * 1e-6
                                           : static_cast<double>(ev->timestamp - t_first) * 1e-6;
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (v.size() == 1) {
          std::printf("%s,%.6f,%.9g\n", want[k].text.c_str(), t, v[i]);
        } else {
          std::printf("%s[%zu],%.6f,%.9g\n", want[k].text.c_str(), i, t, v[i]);
        }
      }
      ++found[k];
    }
  }
  for (std::size_t k = 0; k < want.size(); ++k) {
    if (found[k] == 0) {
      std::fprintf(stderr, "rpc_log: %s: no message on channel %s in %s\n", want[k].text.c_str(), want[k].channel.c_str(),
                   in.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string cmd = argv[1];
  try {
    if (cmd == "info" && argc == 3) return info(argv[2]);
    if (cmd == "mcap" && argc == 4) return mcap(argv[2], argv[3]);
    if (cmd == "csv" && argc >= 4) return csv(argv[2], std::vector<std::string>(argv + 3, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rpc_log: %s\n", e.what());
    return 1;
  }
  return usage();
}
