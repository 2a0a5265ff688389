// Drives the viewer in headless Chromium (Debian's, through playwright-core) and prints JSON:
//   node viz_check.mjs URL live     : silhouette vs the projected base; walk-forward from the
//                                     page; silhouette again; a live plot series read back
//   node viz_check.mjs URL replay T : seek to T s, silhouette vs the base at that time
//   node viz_check.mjs URL watch S  : keeps the page open S seconds with two live plots (the
//                                     servo-path figures with a page open: bench/viz)
//   node viz_check.mjs URL drag     : drags the hand handle with the mouse (no test=1: the
//                                     handle is shown), prints where the target went and where
//                                     the hand is 3 s later
// The page is opened with ?test=1 (robot flat red on black, fixed camera) so pixels can be
// counted: the silhouette is the red pixels of the rendered frame, its centroid compared with
// the screen projection of the estimated base position.
import { chromium } from 'playwright-core';

const [url, mode, arg] = process.argv.slice(2);
const out = { ok: true, errors: [] };
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
page.on('pageerror', (e) => out.errors.push(String(e)));
page.on('console', (m) => { if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) out.errors.push(m.text()); });
page.on('response', (r) => { if (r.status() >= 400 && !r.url().endsWith('/favicon.ico')) out.errors.push(`${r.status()} ${r.url()}`); });
try {
const flags = mode === 'drag' || mode === 'watch' ? 'camera=fixed' : 'test=1';
await page.goto(url + (url.includes('?') ? '&' : '?') + flags, { waitUntil: 'load' });
if (mode === 'drag') {
  await page.waitForFunction(() => window.rpcViz && window.rpcViz.robotLoaded && window.rpcViz.hand, null, { timeout: 60000 });
} else if (mode === 'watch') {
  await page.waitForFunction(() => window.rpcViz && window.rpcViz.connected, null, { timeout: 60000 });
} else {
  await page.waitForFunction(() => window.rpcViz && window.rpcViz.robotLoaded && window.rpcViz.latest.STATE, null, { timeout: 60000 });
}

async function silhouette(tag) {
  await page.waitForTimeout(300);  // a few frames with the latest state
  const r = await page.evaluate(() => {
    const c = document.querySelector('#view canvas');
    const g = document.createElement('canvas');
    g.width = c.width; g.height = c.height;
    const ctx = g.getContext('2d');
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, g.width, g.height).data;
    let n = 0, sx = 0, sy = 0, minx = 1e9, maxx = -1, miny = 1e9, maxy = -1;
    for (let y = 0; y < g.height; ++y) for (let x = 0; x < g.width; ++x) {
      const i = 4 * (y * g.width + x);
      if (d[i] > 150 && d[i + 1] < 80 && d[i + 2] < 80) { ++n; sx += x; sy += y; minx = Math.min(minx, x); maxx = Math.max(maxx, x); miny = Math.min(miny, y); maxy = Math.max(maxy, y); }
    }
    const st = window.rpcViz.latest.STATE;
    const p = st.base_pos;
    const proj = window.rpcViz.project(p[0], p[1], p[2]);
    const com = window.rpcViz.project(st.com_pos[0], st.com_pos[1], st.com_pos[2]);
    return { pixels: n, cx: n ? sx / n : -1, cy: n ? sy / n : -1, bbox: [minx, miny, maxx, maxy], base: p, base_px: proj, com_px: com,
             utime: st.utime, size: [g.width, g.height] };
  });
  // (a picture for people; the check above is on the rendered pixels)
  await page.screenshot({ path: `/tmp/viz_${tag}.png`, timeout: 15000 }).catch(() => {});
  return r;
}

if (mode === 'live') {
  // Commands are taken from Balance on.
  await page.waitForFunction(() => { const v = window.rpcViz.latest; return v.CONTROLLER_STATUS ? v.CONTROLLER_STATUS.locomotion_state === 'Balance' : v.STATE.utime > 4e6; }, null, { timeout: 60000 });
  out.before = await silhouette('before');
  await page.evaluate(() => window.rpcViz.addPlot('STATE.com_pos[2]'));
  await page.evaluate(() => window.rpcViz.command('walk-forward'));
  await page.waitForFunction(() => window.rpcViz.lastReply, null, { timeout: 10000 });
  out.reply = await page.evaluate(() => window.rpcViz.lastReply);
  const x0 = out.before.base[0];
  await page.waitForFunction((x0) => window.rpcViz.latest.STATE.base_pos[0] > x0 + 0.3, x0, { timeout: 60000 });
  await page.waitForTimeout(1500);
  out.after = await silhouette('after');
  out.plot = await page.evaluate(() => window.rpcViz.plotValues('STATE.com_pos[2]'));
  out.status = await page.evaluate(() => ({ loco: document.getElementById('loco').textContent, mode: document.getElementById('mode').textContent, ack: document.getElementById('ack').textContent }));
} else if (mode === 'watch') {
  await page.evaluate(() => { window.rpcViz.addPlot('STATE.com_pos'); window.rpcViz.addPlot('SENSORS.q'); });
  const f0 = await page.evaluate(() => window.rpcViz.frames);
  await page.waitForTimeout(1000 * Number(arg));
  out.frames_watched = (await page.evaluate(() => window.rpcViz.frames)) - f0;
  out.received = await page.evaluate(() => window.rpcViz.received);
} else if (mode === 'drag') {
  await page.waitForTimeout(1000);  // the hand at rest on its hold target
  out.before = await page.evaluate(() => ({ hand: window.rpcViz.hand, target: window.rpcViz.handleTarget() }));
  const t = out.before.target;
  const [left, top] = await page.evaluate(() => window.rpcViz.viewRect());
  const [sx, sy] = await page.evaluate((t) => window.rpcViz.project(t[0], t[1], t[2]), t);
  out.grab_px = [left + sx, top + sy];
  // A real pointer drag on the handle's centre (free translation in the view plane).
  await page.mouse.move(left + sx, top + sy);
  await page.mouse.down();
  for (let k = 1; k <= 20; ++k) { await page.mouse.move(left + sx - 3 * k, top + sy + 2 * k); await page.waitForTimeout(30); }
  await page.mouse.up();
  out.dragging_after = await page.evaluate(() => window.rpcViz.dragging());
  out.target = await page.evaluate(() => window.rpcViz.handleTarget());
  out.teleops = await page.evaluate(() => window.rpcViz.teleopsSent);
  await page.waitForTimeout(3000);  // the reach (0.5 s) and settling
  out.after = await page.evaluate(() => window.rpcViz.hand);
  out.reply = await page.evaluate(() => window.rpcViz.lastReply);
  await page.screenshot({ path: '/tmp/viz_drag.png', timeout: 15000 }).catch(() => {});
} else if (mode === 'replay') {
  await page.evaluate(() => window.rpcViz.pause());
  const t = Number(arg);
  await page.evaluate((t) => window.rpcViz.seek(t), t);
  await page.waitForFunction((t) => Math.abs(window.rpcViz.clock - t) < 1e-3, t, { timeout: 10000 });
  out.at = await silhouette('replay');
}
out.frames = await page.evaluate(() => window.rpcViz.frames);
} catch (e) {
  out.ok = false;
  out.errors.push(String(e));
  try { out.page = await page.evaluate(() => ({ received: window.rpcViz.received, reply: window.rpcViz.lastReply, ack: document.getElementById('ack').textContent, loco: document.getElementById('loco').textContent })); } catch {}
}
await browser.close();
console.log(JSON.stringify(out));
process.exit(out.ok ? 0 : 1);
