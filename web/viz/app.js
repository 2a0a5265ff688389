// rpc viz: the robot from its URDF, CoM / DCM / contact forces / footsteps / MPC prediction,
// the status strip, plots of any numeric field, commands and replay. Everything arrives as JSON
// decoded from the lcmtypes schema by rpc_viz ({type: "msg", ch, t, m}).
// URL options: ?camera=fixed (no orbit, a fixed view: the screenshot tests), &test=1 (flat
// colours: robot red on black, no grid, for pixel checks), &hand=FRAME (the hand the handle
// drives; default the controller's first hand).
// Teleop: a 3D handle (three's TransformControls) sits on the hand's target (CONTROLLER_STATUS
// hand_target_*); dragging it streams TELEOP targets in the world frame through rpc_viz (10 per
// second while dragging, the last on release), acknowledged like the console's commands.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import URDFLoader from 'urdf-loader';

const params = new URLSearchParams(location.search);
const TEST = params.get('test') === '1';
const FIXED = params.get('camera') === 'fixed' || TEST;

// ---- scene (three.js is y-up; the robot world is z-up: one rotated root) ----------------------
const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: !TEST, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(TEST ? 0x000000 : 0x1b1e23);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
camera.up.set(0, 0, 1);
camera.position.set(2.2, -2.2, 1.4);
const target = new THREE.Vector3(0.3, 0, 0.5);
camera.lookAt(target);
const controls = FIXED ? null : new OrbitControls(camera, renderer.domElement);
if (controls) { controls.target.copy(target); controls.update(); }
scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.5);
sun.position.set(3, -2, 5);
scene.add(sun);
if (!TEST) {
  const grid = new THREE.GridHelper(10, 40, 0x556070, 0x30363e);
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
}
const marker = (color, r) => new THREE.Mesh(new THREE.SphereGeometry(r, 16, 12), new THREE.MeshBasicMaterial({ color }));
const com = marker(0xffd23f, 0.025), comGround = marker(0xffd23f, 0.015), dcm = marker(0x3fb8ff, 0.02);
const decorations = new THREE.Group();
decorations.add(com, comGround, dcm);
decorations.visible = !TEST;
scene.add(decorations);
const arrows = [], desiredArrows = [];
const footsteps = new THREE.Group(), mpcPath = new THREE.Group();
decorations.add(footsteps, mpcPath);

// ---- the hand handle (teleop) ---------------------------------------------------------------
const handTarget = new THREE.Object3D();   // what the handle moves: the target, world frame
scene.add(handTarget);
handTarget.add(marker(0xff5fd2, 0.02));
const handPos = marker(0x49d17d, 0.015);     // the hand, measured
scene.add(handPos);
handTarget.visible = handPos.visible = !TEST;
const handle = new TransformControls(camera, renderer.domElement);
handle.setSpace('world');
handle.setSize(0.8);
handle.attach(handTarget);
scene.add(handle.getHelper());
handle.getHelper().visible = false;        // until the controller reports a hand
let handFrame = params.get('hand') || '', dragging = false, lastTeleop = 0;
function sendTeleop(duration) {
  if (!handFrame) return;
  const p = handTarget.position, q = handTarget.quaternion;
  send({ op: 'teleop', frame: handFrame, reference: 'world', pos: [p.x, p.y, p.z], quat: [q.w, q.x, q.y, q.z], duration });
  window.rpcViz.teleopsSent++;
}
handle.addEventListener('dragging-changed', (e) => {
  dragging = e.value;
  if (controls) controls.enabled = !dragging;
  if (!dragging) sendTeleop(0.5);          // the release: the final target
});
handle.addEventListener('objectChange', () => {
  const now = performance.now();
  if (dragging && now - lastTeleop > 100) { lastTeleop = now; sendTeleop(0.3); }
});
function applyHands(st) {
  const n = st.num_hands || 0;
  if (!n) return;
  let i = handFrame ? st.hand_frame.indexOf(handFrame) : 0;
  if (i < 0) return;
  handFrame = st.hand_frame[i];
  handle.getHelper().visible = !TEST;        // (test=1 counts red pixels: the gizmo's x axis is red)
  handle.enabled = !TEST;
  const hp = st.hand_pos[i];
  handPos.position.set(hp[0], hp[1], hp[2]);
  if (!dragging) {
    const tp = st.hand_target_pos[i], tq = st.hand_target_quat[i];
    handTarget.position.set(tp[0], tp[1], tp[2]);
    handTarget.quaternion.set(tq[1], tq[2], tq[3], tq[0]);
  }
  window.rpcViz.hand = { frame: handFrame, pos: hp, target: st.hand_target_pos[i] };
}

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h, false);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

// ---- the robot -----------------------------------------------------------------------------
let robot = null, robotUrl = '', jointNames = [], footFrames = [];
const latest = {};          // channel -> last message
const counts = {};          // channel -> messages since the last rate update
const rates = {};
function loadRobot(url) {
  if (!url || url === robotUrl) return;
  robotUrl = url;
  const loader = new URDFLoader();
  loader.packages = (p) => '/robot/' + p;   // package://NAME/... -> the robot folder
  loader.load(url, (r) => {
    if (robot) scene.remove(robot);
    robot = r;
    if (TEST) r.traverse((o) => { if (o.isMesh) o.material = new THREE.MeshBasicMaterial({ color: 0xff0000 }); });
    scene.add(r);
    window.rpcViz.robotLoaded = true;
  });
}

function setVec(obj, a) { obj.position.set(a[0], a[1], a[2]); }
function applyState() {
  const st = latest.STATE, gt = latest.GROUND_TRUTH, se = latest.SENSORS;
  const base = st ? { p: st.base_pos, q: st.base_quat } : gt ? { p: gt.base_pos, q: gt.base_quat } : null;
  const q = st ? st.q : se ? se.q : null;
  if (robot && base && latest.ROBOT_DESCRIPTION && latest.ROBOT_DESCRIPTION.floating_base) {
    robot.position.set(base.p[0], base.p[1], base.p[2]);
    robot.quaternion.set(base.q[1], base.q[2], base.q[3], base.q[0]);
  }
  if (robot && q) for (let i = 0; i < q.length && i < jointNames.length; ++i) robot.setJointValue(jointNames[i], q[i]);
  if (st) {
    setVec(com, st.com_pos);
    comGround.position.set(st.com_pos[0], st.com_pos[1], 0.001);
    setVec(dcm, [st.dcm[0], st.dcm[1], 0.002]);
  }
  // Contact forces, 400 N per metre: measured (SENSORS, sole frame z-up ~ world for flat feet) as
  // green arrows, the whole-body controller's (CONTROLLER_STATUS.contact_force_des, world) orange.
  const cs = latest.CONTROLLER_STATUS;
  if (robot && footFrames.length && (se || cs)) {
    robot.updateMatrixWorld(true);
    for (let i = 0; i < footFrames.length; ++i) {
      const f = robot.frames[footFrames[i]] || robot.links[footFrames[i]];
      if (!f) continue;
      const p = new THREE.Vector3(); f.getWorldPosition(p);
      const w = se ? se.foot_wrench[i] : null, d = cs && cs.contact_force_des ? cs.contact_force_des[i] : null;
      if (w) arrows[i] = forceArrow(arrows[i], 0x49d17d, p, w);
      if (d) desiredArrows[i] = forceArrow(desiredArrows[i], 0xffa040, p, d);
    }
  }
}

function forceArrow(a, color, p, f) {
  if (!a) { a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, color); decorations.add(a); }
  const v = new THREE.Vector3(f[0], f[1], f[2]);
  const len = v.length() / 400;
  a.position.copy(p);
  if (len > 1e-3) a.setDirection(v.normalize());
  a.setLength(Math.max(len, 1e-3), Math.min(0.04, len * 0.3 + 1e-3), 0.02);
  return a;
}

function drawPlan(p) {
  footsteps.clear();
  if (!p.accepted) return;
  for (const s of p.footsteps) {
    const m = new THREE.Mesh(new THREE.PlaneGeometry(0.16, 0.08),
      new THREE.MeshBasicMaterial({ color: s.side === 0 ? 0x5f8dff : 0xff8d5f, transparent: true, opacity: 0.5, side: THREE.DoubleSide }));
    m.position.set(s.sole.pos[0], s.sole.pos[1], s.sole.pos[2] + 0.002);
    m.quaternion.set(s.sole.quat[1], s.sole.quat[2], s.sole.quat[3], s.sole.quat[0]);
    footsteps.add(m);
  }
}
function drawMpc(p) {
  mpcPath.clear();
  const pts = p.com_pos.map((c) => new THREE.Vector3(c[0], c[1], c[2]));
  if (pts.length > 1) mpcPath.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0xff5fd2 })));
  for (const f of p.foot_target) mpcPath.add(Object.assign(marker(0xff5fd2, 0.015), { position: new THREE.Vector3(f[0], f[1], f[2]) }));
}

// ---- plots ---------------------------------------------------------------------------------
const plots = [];   // {spec, channel, path, t: [], v: [[...]]}
function numbersAt(m, path) {
  let node = m;
  const re = /([A-Za-z_][A-Za-z0-9_]*)|\[(\d+)\]/g;
  let k;
  while ((k = re.exec(path))) {
    node = k[1] !== undefined ? node?.[k[1]] : node?.[Number(k[2])];
    if (node === undefined) return null;
  }
  const out = [];
  (function walk(n) {
    if (typeof n === 'number') out.push(n);
    else if (typeof n === 'boolean') out.push(n ? 1 : 0);
    else if (n === null) out.push(NaN);
    else if (Array.isArray(n)) n.forEach(walk);
    else if (typeof n === 'object') Object.values(n).forEach(walk);
  })(node);
  return out.length ? out : null;
}
function addPlot(spec) {
  const dot = spec.indexOf('.');
  if (dot <= 0) return false;
  plots.push({ spec, channel: spec.slice(0, dot), path: spec.slice(dot + 1), t: [], v: [] });
  return true;
}
function samplePlots(ch, t, m) {
  for (const p of plots) {
    if (p.channel !== ch) continue;
    const v = numbersAt(m, p.path);
    if (!v) continue;
    p.t.push(t); p.v.push(v);
    while (p.t.length > 2000 || (p.t.length && t - p.t[0] > 20)) { p.t.shift(); p.v.shift(); }
  }
}
const colors = ['#4fc3f7', '#ffb74d', '#81c784', '#e57373', '#ba68c8', '#fff176', '#4db6ac', '#f06292'];
function drawPlots() {
  const c = document.getElementById('plot'), g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  let tmin = Infinity, tmax = -Infinity, vmin = Infinity, vmax = -Infinity;
  for (const p of plots) for (let i = 0; i < p.t.length; ++i) {
    tmin = Math.min(tmin, p.t[i]); tmax = Math.max(tmax, p.t[i]);
    for (const x of p.v[i]) if (Number.isFinite(x)) { vmin = Math.min(vmin, x); vmax = Math.max(vmax, x); }
  }
  if (!(tmax > tmin)) return;
  if (vmax - vmin < 1e-9) { vmin -= 1; vmax += 1; }
  const X = (t) => 4 + (c.width - 8) * (t - tmin) / (tmax - tmin), Y = (v) => c.height - 4 - (c.height - 8) * (v - vmin) / (vmax - vmin);
  let color = 0;
  const legend = [];
  for (const p of plots) {
    const n = p.v.length ? p.v[p.v.length - 1].length : 0;
    for (let s = 0; s < n; ++s) {
      g.strokeStyle = colors[color % colors.length];
      legend.push(`<span style="color:${g.strokeStyle}">${p.spec}${n > 1 ? '[' + s + ']' : ''} ${p.v[p.v.length - 1][s].toFixed(4)}</span>`);
      ++color;
      g.beginPath();
      for (let i = 0; i < p.t.length; ++i) { const x = X(p.t[i]), y = Y(p.v[i][s]); i ? g.lineTo(x, y) : g.moveTo(x, y); }
      g.stroke();
    }
  }
  g.fillStyle = '#889'; g.fillText(vmax.toPrecision(4), 6, 12); g.fillText(vmin.toPrecision(4), 6, c.height - 8);
  document.getElementById('legend').innerHTML = legend.join(' ');
}
document.getElementById('plotform').addEventListener('submit', (e) => {
  e.preventDefault();
  const s = document.getElementById('plotspec').value.trim();
  if (addPlot(s)) document.getElementById('plotspec').value = '';
});

// ---- the connection ------------------------------------------------------------------------
const modeNames = ['normal', 'damping', 'e-stop', 'fixture', 'fault', 'hold'];
let ws = null, replay = false;
function send(obj) { if (ws && ws.readyState === 1) ws.send(JSON.stringify(obj)); }
function command(line) { send({ op: 'command', line }); }
function connect() {
  ws = new WebSocket(`ws://${location.host}/ws`);
  ws.onopen = () => { document.getElementById('conn').textContent = 'connected'; window.rpcViz.connected = true; };
  ws.onclose = () => { document.getElementById('conn').textContent = 'disconnected'; window.rpcViz.connected = false; setTimeout(connect, 1000); };
  ws.onmessage = (ev) => {
    const j = JSON.parse(ev.data);
    if (j.type === 'hello') {
      document.getElementById('robot').textContent = j.robot || '?';
      replay = j.mode === 'replay';
      document.getElementById('replay').hidden = !replay;
      window.rpcViz.mode = j.mode;
      window.rpcViz.duration = j.duration || 0;
      if (j.urdf) loadRobot(j.urdf);
    } else if (j.type === 'msg') {
      latest[j.ch] = j.m;
      counts[j.ch] = (counts[j.ch] || 0) + 1;
      window.rpcViz.received[j.ch] = (window.rpcViz.received[j.ch] || 0) + 1;
      const t = j.m.utime !== undefined ? j.m.utime * 1e-6 : j.t;
      samplePlots(j.ch, t, j.m);
      if (j.ch === 'ROBOT_DESCRIPTION') { jointNames = j.m.joint_names; footFrames = j.m.foot_frames; }
      if (j.ch === 'SENSORS') { document.getElementById('mode').textContent = modeNames[j.m.bridge_mode] || j.m.bridge_mode; document.getElementById('time').textContent = t.toFixed(3); }
      if (j.ch === 'CONTROLLER_STATUS') {
        applyHands(j.m);
        document.getElementById('loco').textContent = j.m.locomotion_state;
        document.getElementById('manip').textContent = j.m.manipulation_state;
        if (j.m.last_operator_id) {
          const a = document.getElementById('ack');
          a.textContent = `#${j.m.last_operator_id} ${j.m.last_operator_command}: ${j.m.last_operator_accepted ? 'ACCEPTED' : 'REFUSED'} ${j.m.last_operator_reason}`;
          a.className = j.m.last_operator_accepted ? '' : 'refused';
        }
      }
      if (j.ch === 'LOCOMOTION_PLAN') drawPlan(j.m);
      if (j.ch === 'MPC_PLAN') drawMpc(j.m);
    } else if (j.type === 'clock') {
      document.getElementById('scrub').value = String(Math.round(1000 * j.t / Math.max(j.duration, 1e-6)));
      document.getElementById('play').textContent = j.playing ? 'pause' : 'play';
      document.getElementById('rtime').textContent = `${j.t.toFixed(2)} / ${j.duration.toFixed(2)} s`;
      window.rpcViz.clock = j.t;
    } else if (j.type === 'sent' || j.type === 'refused') {
      const a = document.getElementById('ack');
      a.textContent = j.type === 'sent' ? `sent #${j.id} ${j.text}` : `refused: ${j.error}`;
      a.className = j.type === 'sent' ? '' : 'refused';
      window.rpcViz.lastReply = j;
    }
  };
}
document.querySelectorAll('button[data-cmd]').forEach((b) => b.addEventListener('click', () => command(b.dataset.cmd)));
document.getElementById('cmdform').addEventListener('submit', (e) => { e.preventDefault(); command(document.getElementById('cmdline').value); });
document.getElementById('scrub').addEventListener('input', (e) => send({ op: 'seek', t: (Number(e.target.value) / 1000) * (window.rpcViz.duration || 0) }));
document.getElementById('play').addEventListener('click', () => send(document.getElementById('play').textContent === 'pause' ? { op: 'pause' } : { op: 'play', speed: Number(document.getElementById('speed').value) }));
document.getElementById('speed').addEventListener('change', (e) => send({ op: 'play', speed: Number(e.target.value) }));

// ---- test hooks and the loop ---------------------------------------------------------------
window.rpcViz = {
  connected: false, robotLoaded: false, received: {}, latest, mode: '', clock: 0,
  command, seek: (t) => send({ op: 'seek', t }), pause: () => send({ op: 'pause' }), play: (speed) => send({ op: 'play', speed }),
  addPlot, plotValues: (spec) => { const p = plots.find((x) => x.spec === spec); return p ? p.v.map((v, i) => [p.t[i], ...v]) : []; },
  /** Screen position (CSS px, in the view) of a world point. */
  project: (x, y, z) => { const v = new THREE.Vector3(x, y, z).project(camera); return [(v.x + 1) / 2 * view.clientWidth, (1 - v.y) / 2 * view.clientHeight]; },
  viewRect: () => { const r = view.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; },
  frames: 0,
  hand: null, teleopsSent: 0, dragging: () => dragging,
  /** The handle's target in the world (where a drag left it). */
  handleTarget: () => [handTarget.position.x, handTarget.position.y, handTarget.position.z],
};
let lastRate = performance.now();
function loop() {
  applyState();
  if (controls) controls.update();
  renderer.render(scene, camera);
  window.rpcViz.frames++;
  const now = performance.now();
  if (now - lastRate > 1000) {
    for (const k of Object.keys(counts)) { rates[k] = counts[k] * 1000 / (now - lastRate); counts[k] = 0; }
    document.getElementById('rates').textContent = Object.entries(rates).filter(([, r]) => r > 0).map(([k, r]) => `${k} ${r.toFixed(0)}/s`).join('  ');
    lastRate = now;
    drawPlots();
  }
  requestAnimationFrame(loop);
}
connect();
loop();
