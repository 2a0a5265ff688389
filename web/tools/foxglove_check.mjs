// A Foxglove WebSocket client (@foxglove/ws-protocol's FoxgloveClient, on Node's WebSocket:
// run with `node --experimental-websocket` on Node 20) against rpc_foxglove; prints one JSON line.
//   node --experimental-websocket foxglove_check.mjs ws://127.0.0.1:PORT [TASK.FIELD VALUE]
// Connects, waits for the advertised STATE, CONTROLLER_STATUS and /tf channels, decodes STATE
// (base height, message rate), reads /tf (world -> the root link and the links), reads the task
// gains (getParameters), sets one (setParameters) and waits for the controller's acknowledgement
// in CONTROLLER_STATUS; sends malformed messages and checks the server still answers; a gain
// outside the console's limits is refused and leaves the value as it was.
import ws from '@foxglove/ws-protocol';

const { FoxgloveClient } = ws;
const [url, gainName = 'com.kp', gainValue = '120'] = process.argv.slice(2);
const out = { ok: true, errors: [], statuses: [] };
const t0 = Date.now();
const elapsed = () => (Date.now() - t0) / 1000;

if (typeof WebSocket !== 'function') {
  console.log(JSON.stringify({ ok: false, errors: ['no global WebSocket: run node with --experimental-websocket'] }));
  process.exit(1);
}

const socket = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws: socket });
const decoder = new TextDecoder();
const channels = new Map();  // topic -> channel
const subs = new Map();      // subscription id -> topic
const latest = {};           // topic -> last decoded message
const received = {};         // topic -> [{t (receive s), m}]
const waiters = [];
let serverInfo = null;
const paramReplies = [];

function poke() {
  for (let i = waiters.length - 1; i >= 0; --i) {
    if (waiters[i].pred()) { waiters[i].resolve(); waiters.splice(i, 1); }
  }
}
function until(what, pred, timeoutS) {
  if (pred()) return Promise.resolve();
  return new Promise((resolve, reject) => {
    const w = { pred, resolve };
    waiters.push(w);
    setTimeout(() => {
      const i = waiters.indexOf(w);
      if (i >= 0) { waiters.splice(i, 1); reject(new Error(`timeout (${timeoutS} s) waiting for ${what}`)); }
    }, timeoutS * 1000);
  });
}

client.on('error', (e) => out.errors.push(`client: ${e.message ?? e}`));
client.on('serverInfo', (i) => { serverInfo = i; poke(); });
client.on('status', (s) => { out.statuses.push({ level: s.level, message: s.message }); poke(); });
client.on('advertise', (cs) => { for (const c of cs) channels.set(c.topic, c); poke(); });
client.on('parameterValues', (p) => { paramReplies.push(p); poke(); });
client.on('message', ({ subscriptionId, timestamp, data }) => {
  const topic = subs.get(subscriptionId);
  if (topic === undefined) { out.errors.push(`message for unknown subscription ${subscriptionId}`); return; }
  let m;
  try {
    m = JSON.parse(decoder.decode(data));
  } catch (e) {
    out.errors.push(`${topic}: not JSON: ${e}`);
    return;
  }
  latest[topic] = m;
  (received[topic] ??= []).push({ t: elapsed(), stamp_ns: String(timestamp) });
  poke();
});
// Quaternion helpers for composing /tf (x, y, z, w).
const qmul = (a, b) => ({
  w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
  y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
  z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
});
const rotate = (q, v) => {
  const r = qmul(qmul(q, { w: 0, ...v }), { w: q.w, x: -q.x, y: -q.y, z: -q.z });
  return { x: r.x, y: r.y, z: r.z };
};
// The position of `frame` in world, composing its transforms up to "world" (null when the chain breaks).
function inWorld(byChild, frame) {
  let p = { x: 0, y: 0, z: 0 };
  for (let f = frame, n = 0; f !== 'world'; ++n) {
    const t = byChild.get(f);
    if (!t || n > 100) return null;
    const r = rotate(t.rotation, p);
    p = { x: r.x + t.translation.x, y: r.y + t.translation.y, z: r.z + t.translation.z };
    f = t.parent_frame_id;
  }
  return [p.x, p.y, p.z];
}
const subscribe = (topic) => subs.set(client.subscribe(channels.get(topic).id), topic);
const reply = (id) => paramReplies.find((p) => p.id === id);

try {
  await until('serverInfo', () => serverInfo !== null, 5);
  out.server = { name: serverInfo.name, capabilities: serverInfo.capabilities, metadata: serverInfo.metadata };
  await until('STATE, CONTROLLER_STATUS and /tf advertised',
    () => ['STATE', 'CONTROLLER_STATUS', '/tf'].every((t) => channels.has(t)), 10);
  const st = channels.get('STATE');
  const schema = JSON.parse(st.schema);
  out.channels = { count: channels.size, topics: [...channels.keys()].sort(),
                   state: { encoding: st.encoding, schemaName: st.schemaName, schemaEncoding: st.schemaEncoding,
                            schema_has_base_pos: !!(schema.properties && schema.properties.base_pos) },
                   tf: { schemaName: channels.get('/tf').schemaName } };
  for (const t of ['STATE', 'CONTROLLER_STATUS', '/tf']) subscribe(t);

  // STATE: the robot standing, at the rate limit.
  await until('Balance in CONTROLLER_STATUS', () => latest.CONTROLLER_STATUS?.locomotion_state === 'Balance', 10);
  const n0 = received.STATE?.length ?? 0;
  const w0 = elapsed();
  await new Promise((r) => setTimeout(r, 1000));
  const window = received.STATE.slice(n0);
  out.state = { count: received.STATE.length, rate_hz: window.length / (elapsed() - w0),
                base_z: [], utime: latest.STATE.utime };
  await until('5 more STATE', () => received.STATE.length >= n0 + window.length + 5, 5);
  out.state.base_z = [latest.STATE.base_pos[2]];
  for (let i = 0; i < 4; ++i) {
    const k = received.STATE.length;
    await until('STATE', () => received.STATE.length > k, 2);
    out.state.base_z.push(latest.STATE.base_pos[2]);
  }

  // /tf: world -> root from STATE, links below.
  await until('/tf', () => latest['/tf'] !== undefined, 3);
  const tfs = latest['/tf'].transforms;
  const root = tfs.find((x) => x.parent_frame_id === 'world');
  out.tf = { count: tfs.length, root_child: root?.child_frame_id, root_z: root?.translation.z,
             state_z: latest.STATE.base_pos[2],
             quat_norm: root ? Math.hypot(root.rotation.x, root.rotation.y, root.rotation.z, root.rotation.w) : 0,
             frames: tfs.slice(0, 4).map((x) => `${x.parent_frame_id}->${x.child_frame_id}`),
             stamp: tfs[0]?.timestamp };

  // The feet through the chain of /tf: on the ground when standing (the links' kinematics).
  const byChild = new Map(tfs.map((x) => [x.child_frame_id, x]));
  out.tf.feet = Object.fromEntries(['l_foot_contact', 'r_foot_contact'].map((f) => [f, inWorld(byChild, f)]));

  // Bad input: not JSON, an unknown op, an unknown channel, a malformed subscribe.
  const nStatus = out.statuses.length;
  socket.send('this is not json {');
  socket.send(JSON.stringify({ op: 'fly', to: 'moon' }));
  socket.send(JSON.stringify({ op: 'subscribe', subscriptions: [{ id: 77, channelId: 99999 }] }));
  socket.send(JSON.stringify({ op: 'subscribe', subscriptions: 'all' }));
  socket.send(JSON.stringify([1, 2, 3]));
  socket.send(new Uint8Array([9, 9, 9]));

  // Parameters: the task gains.
  client.getParameters([], 'all');
  await until('parameterValues all', () => reply('all') !== undefined, 3);
  const all = reply('all').parameters;
  const before = all.find((p) => p.name === gainName);
  out.bad = { statuses_after: out.statuses.length - nStatus, server_alive: true };
  out.params = { count: all.length, names: all.map((p) => p.name).slice(0, 6), before };
  const last0 = latest.CONTROLLER_STATUS.last_gains_request_id;
  const v = Number(gainValue);
  const newValue = Array.isArray(before.value) ? before.value.map(() => v) : v;
  client.setParameters([{ name: gainName, value: newValue, type: before.type }], 'set');
  await until('parameterValues set', () => reply('set') !== undefined, 3);
  out.params.set_reply = reply('set').parameters;
  // The controller's acknowledgement of that change.
  await until(`the controller's acknowledgement of ${gainName}`,
    () => latest.CONTROLLER_STATUS.last_gains_request_id !== last0 &&
          latest.CONTROLLER_STATUS.last_gains_reply.startsWith(`${gainName} =`), 5);
  const cs = latest.CONTROLLER_STATUS;
  out.ack = { request_id: cs.last_gains_request_id, ok: cs.last_gains_ok, reply: cs.last_gains_reply, after_s: elapsed() };
  client.getParameters([gainName], 'after');
  await until('parameterValues after', () => reply('after') !== undefined, 3);
  out.params.after = reply('after').parameters[0];
  // Outside the console's limits (kp >= 0): refused, nothing sent, the value unchanged.
  const nStatus2 = out.statuses.length;
  client.setParameters([{ name: gainName, value: -5 }], 'refused');
  await until('parameterValues refused', () => reply('refused') !== undefined, 3);
  out.params.refused = { reply: reply('refused').parameters[0], status: out.statuses.slice(nStatus2).map((s) => s.message) };
  await new Promise((r) => setTimeout(r, 300));
  out.params.refused.controller_reply = latest.CONTROLLER_STATUS.last_gains_reply;
  out.params.refused.controller_id = latest.CONTROLLER_STATUS.last_gains_request_id;
  out.counts = Object.fromEntries(Object.entries(received).map(([k, v]) => [k, v.length]));
} catch (e) {
  out.ok = false;
  out.errors.push(String(e));
  out.seen = { channels: [...channels.keys()], latest_status: latest.CONTROLLER_STATUS };
}
out.elapsed_s = elapsed();
client.close();
console.log(JSON.stringify(out));
process.exit(out.ok ? 0 : 1);
