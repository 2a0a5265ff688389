// Logs as other formats (issue 16 item 5): a real run's log recorded by LCM's lcm-logger (the
// humanoid in MuJoCo under the supervisor) exported by `rpc_log mcap` and read back by @mcap/core, the reference
// TypeScript reader (web/tools/read_mcap.mjs): the same channels, the same message count per
// channel, one JSON schema per type, every JSON message parses; the summary readable by the
// indexed reader. The JSON decoder (rpc::schema::to_json, from the .lcm schema alone) agrees with
// lcm-gen's decode on every STATE and SENSORS of the log; malformed and unknown messages are kept
// raw, not dropped. `./rpc plot` writes a PNG.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "../runtime/test_helpers.hpp"
#include "rpc/schema/json.hpp"
#include "rpc/sensors_t.hpp"
#include "rpc/state_t.hpp"

namespace {

using rpc::test::run_capture;

const std::string kRoot = RPC_SOURCE_DIR;

class LogExport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Recorded by LCM's own lcm-logger (the interoperability this checks), beside the run.
    log_ = testing::TempDir() + "/test_log_" + std::to_string(::getpid()) + ".lcm";
    const std::string url = rpc::test::unique_udpm_url(905);
    const pid_t logger = rpc::test::spawn({"/usr/bin/lcm-logger", "-q", "-f", "--lcm-url=" + url, log_});
    const pid_t sup = rpc::test::spawn({rpc::test::bin("rpc_supervisor"), "up", "humanoid_mujoco", "--launch-dir",
                                        kRoot + "/config/launch", "--lcm", url, "--duration", "2"});
    rpc::test::wait_for(sup, 60.0);
    ::kill(logger, SIGINT);
    rpc::test::wait_for(logger, 10.0);
  }
  static void TearDownTestSuite() { std::remove(log_.c_str()); }
  static std::string log_;
};
std::string LogExport::log_;

TEST_F(LogExport, McapReadBackByTheReferenceReaderEqualsTheLog) {
  // What the LCM log holds.
  std::map<std::string, int64_t> counts;
  std::set<std::string> types;
  int64_t total = 0;
  {
    lcm::LogFile f(log_, "r");
    ASSERT_TRUE(f.good()) << log_;
    while (const lcm::LogEvent* ev = f.readNextEvent()) {
      ++counts[ev->channel];
      ++total;
      const auto* s = rpc::schema::Registry::builtin().by_fingerprint(
          rpc::schema::read_fingerprint(static_cast<const uint8_t*>(ev->data), static_cast<int>(ev->datalen)));
      ASSERT_NE(s, nullptr) << ev->channel << ": a type outside lcmtypes/ in our own run";
      types.insert(s->full_name());
    }
  }
  ASSERT_GT(counts["SENSORS"], 500);
  const std::string mcap = log_ + ".mcap";
  int code = -1;
  const std::string conv = run_capture(rpc::test::bin("rpc_log") + " mcap " + log_ + " " + mcap, &code);
  ASSERT_EQ(code, 0) << conv;
  const std::string reader = kRoot + "/web/tools/read_mcap.mjs";
  ASSERT_EQ(::access((kRoot + "/web/node_modules/@mcap/core").c_str(), F_OK), 0)
      << "@mcap/core is not installed: npm ci --prefix web (scripts/bootstrap.sh does it)";
  const std::string js = run_capture("node " + reader + " " + mcap, &code);
  ASSERT_EQ(code, 0) << js;
  const auto j = rpc::schema::Json::parse(js);
  EXPECT_TRUE(j["done"].get<bool>()) << "the stream reader stopped early";
  EXPECT_TRUE(j["footer"].get<bool>());
  EXPECT_TRUE(j["json_ok"].get<bool>()) << "a JSON message does not parse";
  EXPECT_EQ(j["channels"].size(), counts.size());
  EXPECT_EQ(j["schemas"].size(), types.size());
  for (const auto& t : types) {
    ASSERT_TRUE(j["schemas"].contains(t)) << t;
    EXPECT_EQ(j["schemas"][t]["encoding"], "jsonschema");
    EXPECT_TRUE(j["schemas"][t]["parses"].get<bool>()) << t;
  }
  for (const auto& [ch, n] : counts) {
    ASSERT_TRUE(j["messages"].contains(ch)) << ch;
    EXPECT_EQ(j["messages"][ch].get<int64_t>(), n) << ch;
    ASSERT_TRUE(j["channels"].contains(ch + " json")) << ch << " is not a JSON channel";
  }
  EXPECT_EQ(j["statistics"]["messageCount"].get<int64_t>(), total);
  ASSERT_TRUE(j["indexed"].contains("messages")) << j["indexed"].dump();
  EXPECT_EQ(j["indexed"]["messages"].get<int64_t>(), total);
  EXPECT_EQ(j["indexed"]["channels"].get<std::size_t>(), counts.size());
  std::printf("[log] %s: %lld messages on %zu channels, %zu types -> MCAP read back by @mcap/core: %s\n",
              log_.c_str(), static_cast<long long>(total), counts.size(), types.size(), conv.c_str());
  std::remove(mcap.c_str());
}

TEST_F(LogExport, JsonFromTheSchemaEqualsTheGeneratedDecode) {
  const auto& reg = rpc::schema::Registry::builtin();
  lcm::LogFile f(log_, "r");
  ASSERT_TRUE(f.good());
  int checked = 0;
  while (const lcm::LogEvent* ev = f.readNextEvent()) {
    const auto* d = static_cast<const uint8_t*>(ev->data);
    const int n = static_cast<int>(ev->datalen);
    if (ev->channel == "STATE") {
      rpc::state_t m;
      ASSERT_EQ(m.decode(d, 0, n), n);
      const auto j = rpc::schema::to_json(*reg.find("state_t"), d, n);
      ASSERT_EQ(j["seq"].get<int64_t>(), m.seq);
      for (int i = 0; i < 3; ++i) ASSERT_EQ(j["base_pos"][i].get<double>(), m.base_pos[i]);
      for (int i = 0; i < 4; ++i) ASSERT_EQ(j["base_quat"][i].get<double>(), m.base_quat[i]);
      ASSERT_EQ(j["q"].size(), m.q.size());
      for (std::size_t i = 0; i < m.q.size(); ++i) ASSERT_EQ(j["q"][i].get<double>(), m.q[i]);
      for (std::size_t i = 0; i < m.foot_contact.size(); ++i) ASSERT_EQ(j["foot_contact"][i].get<bool>(), m.foot_contact[i]);
      ++checked;
    } else if (ev->channel == "SENSORS") {
      rpc::sensors_t m;
      ASSERT_EQ(m.decode(d, 0, n), n);
      const auto j = rpc::schema::to_json(*reg.find("sensors_t"), d, n);
      ASSERT_EQ(j["qd"].size(), m.qd.size());
      for (std::size_t i = 0; i < m.qd.size(); ++i) ASSERT_EQ(j["qd"][i].get<double>(), m.qd[i]);
      ASSERT_EQ(j["foot_wrench"].size(), m.foot_wrench.size());
      for (std::size_t k = 0; k < m.foot_wrench.size(); ++k)
        for (int i = 0; i < 6; ++i) ASSERT_EQ(j["foot_wrench"][k][i].get<double>(), m.foot_wrench[k][i]);
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST_F(LogExport, MalformedAndUnknownMessagesAreKeptRaw) {
  const std::string junk = testing::TempDir() + "/test_log_junk_" + std::to_string(::getpid()) + ".lcm";
  {
    lcm::LogFile in(log_, "r"), out(junk, "w");
    ASSERT_TRUE(in.good() && out.good());
    int kept = 0;
    while (const lcm::LogEvent* ev = in.readNextEvent()) {
      if (kept++ > 200) break;
      lcm::LogEvent e = *ev;
      out.writeEvent(&e);
      if (ev->channel == "SENSORS" && kept % 7 == 0) {  // a truncated copy
        e.datalen = ev->datalen / 2;
        out.writeEvent(&e);
      }
    }
    uint8_t bytes[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    lcm::LogEvent e;
    e.eventnum = 0;
    e.timestamp = 1;
    e.channel = "NOT_OURS";
    e.datalen = sizeof(bytes);
    e.data = bytes;
    out.writeEvent(&e);
  }
  int code = -1;
  const std::string conv = run_capture(rpc::test::bin("rpc_log") + " mcap " + junk + " " + junk + ".mcap", &code);
  ASSERT_EQ(code, 0) << conv;
  const std::string js = run_capture("node " + kRoot + "/web/tools/read_mcap.mjs " + junk + ".mcap", &code);
  ASSERT_EQ(code, 0) << js;
  const auto j = rpc::schema::Json::parse(js);
  EXPECT_TRUE(j["channels"].contains("NOT_OURS lcm")) << js;
  EXPECT_TRUE(j["channels"].contains("SENSORS lcm")) << "the truncated SENSORS kept raw";
  EXPECT_TRUE(j["channels"].contains("SENSORS json"));
  EXPECT_NE(conv.find("raw LCM"), std::string::npos) << conv;
  std::remove(junk.c_str());
  std::remove((junk + ".mcap").c_str());
}

TEST_F(LogExport, PlotWritesAPngAndCsvHasEverySample) {
  int code = -1;
  const std::string csv = run_capture(rpc::test::bin("rpc_log") + " csv " + log_ + " 'STATE.base_pos[2]'", &code);
  ASSERT_EQ(code, 0) << csv;
  int64_t states = 0;
  {
    lcm::LogFile f(log_, "r");
    while (const lcm::LogEvent* ev = f.readNextEvent()) states += ev->channel == "STATE";
  }
  std::istringstream rows(csv);
  std::string line;
  int64_t n = -1;  // header
  while (std::getline(rows, line)) ++n;
  EXPECT_EQ(n, states);
  const std::string bad = run_capture(rpc::test::bin("rpc_log") + " csv " + log_ + " STATE.no_such_field 2>&1", &code);
  EXPECT_NE(code, 0);
  EXPECT_NE(bad.find("no member 'no_such_field'"), std::string::npos) << bad;
  const std::string png = log_ + ".png";
  const std::string out =
      run_capture(kRoot + "/rpc plot " + log_ + " 'STATE.base_pos[2]' SENSORS.q -o " + png + " 2>&1", &code);
  ASSERT_EQ(code, 0) << out;
  std::ifstream f(png, std::ios::binary);
  char magic[8] = {};
  f.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  f.seekg(0, std::ios::end);
  EXPECT_GT(static_cast<long>(f.tellg()), 20000) << "a plot, not an empty canvas";
  std::remove(png.c_str());
}

}  // namespace
