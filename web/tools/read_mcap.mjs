// Reads an MCAP file with @mcap/core (the reference TypeScript reader) and prints what it holds as
// JSON: schemas (name, encoding, valid JSON for jsonschema), channels (topic, encodings, schema
// name), messages per topic (and whether every JSON message parses), the Statistics record, and
// whether the indexed reader accepts the summary. Used by tests/log/test_log.cpp.
import { McapStreamReader, McapIndexedReader } from "@mcap/core";
import { readFileSync } from "node:fs";

const path = process.argv[2];
const bytes = new Uint8Array(readFileSync(path));
const reader = new McapStreamReader({ validateCrcs: true });
reader.append(bytes);
const out = { schemas: {}, channels: {}, messages: {}, json_ok: true, statistics: null, footer: false, records: 0 };
const schemaName = new Map();
const channelTopic = new Map();
const channelJson = new Map();
for (let rec; (rec = reader.nextRecord()); ) {
  out.records++;
  switch (rec.type) {
    case "Schema": {
      const text = new TextDecoder().decode(rec.data);
      let ok = true;
      if (rec.encoding === "jsonschema") {
        try { JSON.parse(text); } catch { ok = false; }
      }
      out.schemas[rec.name] = { encoding: rec.encoding, parses: ok };
      schemaName.set(rec.id, rec.name);
      break;
    }
    case "Channel": {
      const key = `${rec.topic} ${rec.messageEncoding}`;
      out.channels[key] = { topic: rec.topic, messageEncoding: rec.messageEncoding, schema: schemaName.get(rec.schemaId) ?? null };
      channelTopic.set(rec.id, rec.topic);
      channelJson.set(rec.id, rec.messageEncoding === "json");
      break;
    }
    case "Message": {
      const t = channelTopic.get(rec.channelId);
      out.messages[t] = (out.messages[t] ?? 0) + 1;
      if (channelJson.get(rec.channelId)) {
        try { JSON.parse(new TextDecoder().decode(rec.data)); } catch { out.json_ok = false; }
      }
      break;
    }
    case "Statistics":
      out.statistics = { messageCount: Number(rec.messageCount), schemaCount: rec.schemaCount, channelCount: rec.channelCount };
      break;
    case "Footer":
      out.footer = true;
      break;
  }
}
out.done = reader.done();
// The indexed reader reads the summary section through the footer.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};
try {
  const idx = await McapIndexedReader.Initialize({ readable });
  out.indexed = { schemas: idx.schemasById.size, channels: idx.channelsById.size, messages: Number(idx.statistics?.messageCount ?? -1) };
} catch (e) {
  out.indexed = { error: String(e) };
}
console.log(JSON.stringify(out));
