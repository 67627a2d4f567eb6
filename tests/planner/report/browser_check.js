// Loads a report in headless Chromium through the DevTools protocol over a pipe (no npm package:
// Chromium's --remote-debugging-pipe reads and writes NUL-separated JSON on fds 3 and 4) and prints
// one JSON object with what the report's tests assert.
// node browser_check.js CHROMIUM REPORT.html OUT_DIR [--no-webgl] [--bench]
// --bench: only the timings (tools/bench_report.sh): the time from navigation to the 3D view's
// first frame (performance.now() in the page), the page's load events, and the frames drawn with
// requestAnimationFrame during 3 s of playback.
'use strict';
const {spawn} = require('child_process');
const fs = require('fs');
const path = require('path');

const [chromium, page, outDir, ...flags] = process.argv.slice(2);
const noWebgl = flags.includes('--no-webgl');
const bench = flags.includes('--bench');
fs.mkdirSync(outDir, {recursive: true});
const profile = fs.mkdtempSync(path.join(require('os').tmpdir(), 'manitour-chromium-'));
const args = ['--headless=new', '--remote-debugging-pipe', '--no-sandbox', '--no-first-run',
              '--disable-gpu-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
              '--window-size=1200,1000', '--user-data-dir=' + profile, '--disable-extensions',
              '--disable-background-networking'];
if (noWebgl) args.push('--disable-webgl', '--disable-3d-apis');
const proc = spawn(chromium, args.concat(['about:blank']), {stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe']});
let stderr = '';
proc.stderr.on('data', (d) => { stderr += d; });
const toBrowser = proc.stdio[3], fromBrowser = proc.stdio[4];
let nextId = 1, buffer = '';
const pending = new Map(), listeners = [];
fromBrowser.on('data', (chunk) => {
  buffer += chunk.toString('utf8');
  let end;
  while ((end = buffer.indexOf('\0')) >= 0) {
    const msg = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (msg.id && pending.has(msg.id)) {
      const {resolve, reject} = pending.get(msg.id);
      pending.delete(msg.id);
      if (msg.error) reject(new Error(JSON.stringify(msg.error))); else resolve(msg.result);
    } else if (msg.method) {
      for (const l of listeners) l(msg);
    }
  }
});
function send(method, params, sessionId) {
  const id = nextId++;
  const msg = {id, method, params: params || {}};
  if (sessionId) msg.sessionId = sessionId;
  toBrowser.write(JSON.stringify(msg) + '\0');
  return new Promise((resolve, reject) => pending.set(id, {resolve, reject}));
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const {targetId} = await send('Target.createTarget', {url: 'about:blank'});
  const {sessionId} = await send('Target.attachToTarget', {targetId, flatten: true});
  const s = (m, p) => send(m, p, sessionId);
  const errors = [];
  let loaded = null;
  listeners.push((msg) => {
    if (msg.sessionId !== sessionId) return;
    if (msg.method === 'Runtime.consoleAPICalled' && (msg.params.type === 'error' || msg.params.type === 'assert')) {
      errors.push('console.' + msg.params.type + ': ' + msg.params.args.map((a) => a.value || a.description).join(' '));
    } else if (msg.method === 'Runtime.exceptionThrown') {
      errors.push('exception: ' + (msg.params.exceptionDetails.exception || {}).description);
    } else if (msg.method === 'Log.entryAdded' && msg.params.entry.level === 'error') {
      errors.push('log: ' + msg.params.entry.text);
    } else if (msg.method === 'Page.loadEventFired') {
      loaded = Date.now();
    }
  });
  await s('Runtime.enable');
  await s('Log.enable');
  await s('Page.enable');
  await s('Emulation.setDeviceMetricsOverride', {width: 1200, height: 1000, deviceScaleFactor: 1, mobile: false});
  const eval_ = async (expr) => {
    const r = await s('Runtime.evaluate', {expression: expr, returnByValue: true, awaitPromise: true});
    if (r.exceptionDetails) throw new Error('evaluate ' + expr + ': ' + JSON.stringify(r.exceptionDetails));
    return r.result.value;
  };
  if (flags.includes('--warm')) {
    // A browser already running: its GPU process is up (the first WebGL context of a fresh
    // headless Chromium takes seconds to start SwiftShader, whatever the page).
    await eval_(`!!document.createElement('canvas').getContext('webgl')`);
  }
  const t0 = Date.now();
  await s('Page.navigate', {url: 'file://' + path.resolve(page)});
  while (!loaded && Date.now() - t0 < 120000) await sleep(20);
  while (!(await eval_('!!(window.manitourViewer && window.manitourViewer.ready)')) && Date.now() - t0 < 120000) await sleep(20);
  const out = {load_ms: (loaded || Date.now()) - t0, ready_ms: Date.now() - t0};
  // Timings in the page's clock (ms since navigation started), once the first frame is drawn.
  const timings = `(async () => {
    const V = window.manitourViewer;
    while (V.webgl && V.completeFrameMs === null) await new Promise((r) => setTimeout(r, 10));
    while (performance.getEntriesByType('navigation')[0].loadEventEnd === 0) await new Promise((r) => setTimeout(r, 10));
    const n = performance.getEntriesByType('navigation')[0];
    return {first_frame_ms: V.firstFrameMs, complete_frame_ms: V.completeFrameMs, dom_content_loaded_ms: n.domContentLoadedEventEnd,
            load_event_ms: n.loadEventEnd, draw_calls: V.drawCalls, triangles: V.triangles, programs: V.programs, antialias: V.antialias,
            marks: Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name, m.startTime]))};
  })()`;
  // Frames drawn during `ms` of playback, counted in the page.
  const playback = (ms) => `(async () => {
    const V = window.manitourViewer, play = document.getElementById('viewer-play');
    V.setTime(0);
    play.click();
    const f0 = V.frames, t0 = performance.now(), stamps0 = V.frameTimes.length;
    await new Promise((r) => setTimeout(r, ${ms}));
    const frames = V.frames - f0, elapsed = performance.now() - t0;
    const stamps = V.frameTimes.slice(-Math.min(frames, V.frameTimes.length)), played = V.time;
    play.click();
    const gaps = stamps.slice(1).map((t, i) => t - stamps[i]).sort((a, b) => a - b);
    return {fps: 1000 * frames / elapsed, frames, play_ms: elapsed, played_s: played,
            frame_gap_ms: {median: gaps.length ? gaps[gaps.length >> 1] : null,
                           max: gaps.length ? gaps[gaps.length - 1] : null}};
  })()`;
  if (bench) {
    Object.assign(out, await eval_(timings));
    if (out.first_frame_ms !== null) Object.assign(out, await eval_(playback(3000)));
    out.console_errors = errors;
    return out;
  }
  Object.assign(out, await eval_(`(() => {
    const V = window.manitourViewer, m = document.getElementById('viewer-message');
    return {webgl: V.webgl, task_markers: V.taskMarkers,
            plan_tasks: JSON.parse(document.getElementById('viewer-data').textContent).tasks.length,
            message: getComputedStyle(m).display !== 'none' ? m.textContent : '',
            summary: !!document.getElementById('summary'),
            timeline_bars: document.querySelectorAll('svg.timeline rect.leg').length,
            sections: Array.from(document.querySelectorAll('h2')).map((h) => h.textContent),
            duration: V.duration};
  })()`));
  Object.assign(out, await eval_(timings));
  if (out.webgl) {
    // Frame rate while playing (a figure, not asserted: timings are benchmarks).
    Object.assign(out, await eval_(playback(1500)));
    const rect = await eval_(`(() => { const r = document.querySelector('#viewer canvas').getBoundingClientRect();
      window.scrollTo(0, 0); return {x: r.left, y: r.top, width: r.width, height: r.height}; })()`);
    const shots = [], boxes = [];
    for (const [i, frac] of [[0, 0.02], [1, 0.6]]) {
      await eval_(`window.manitourViewer.setTime(${frac} * window.manitourViewer.duration)`);
      await eval_(`new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)))`);
      boxes.push(await eval_(`window.manitourViewer.robotScreenBox()`));
      const shot = await s('Page.captureScreenshot', {format: 'png', clip: Object.assign({scale: 1}, rect)});
      const file = path.join(outDir, 'viewer_' + i + '.png');
      fs.writeFileSync(file, Buffer.from(shot.data, 'base64'));
      shots.push(shot.data);
      out['shot_' + i] = file;
    }
    // Pixels that differ inside the robot's boxes (both times) and elsewhere, compared in the page.
    out.diff = await eval_(`(async () => {
      const load = (d) => new Promise((res) => { const im = new Image(); im.onload = () => res(im); im.src = 'data:image/png;base64,' + d; });
      const a = await load(${JSON.stringify(shots[0])}), b = await load(${JSON.stringify(shots[1])});
      const c = document.createElement('canvas'); c.width = a.width; c.height = a.height;
      const g = c.getContext('2d');
      g.drawImage(a, 0, 0); const pa = g.getImageData(0, 0, c.width, c.height).data;
      g.drawImage(b, 0, 0); const pb = g.getImageData(0, 0, c.width, c.height).data;
      const boxes = ${JSON.stringify(boxes)};
      const inside = (x, y) => boxes.some((r) => r && x >= r.x0 - 4 && x <= r.x1 + 4 && y >= r.y0 - 4 && y <= r.y1 + 4);
      let robot = 0, elsewhere = 0;
      for (let y = 0; y < c.height; ++y) for (let x = 0; x < c.width; ++x) {
        const i = 4 * (y * c.width + x);
        if (Math.abs(pa[i] - pb[i]) + Math.abs(pa[i + 1] - pb[i + 1]) + Math.abs(pa[i + 2] - pb[i + 2]) > 30) {
          if (inside(x, y)) ++robot; else ++elsewhere;
        }
      }
      return {robot, elsewhere, boxes};
    })()`);
    // A click on a task's arrow shows that task's leg.
    out.click = await eval_(`(() => { const d = JSON.parse(document.getElementById('viewer-data').textContent);
      const i = d.tasks.findIndex((t) => t.leg >= 0); const p = window.manitourViewer.taskScreenPosition(i);
      return {task: i < 0 ? '' : d.tasks[i].name, x: p.x, y: p.y}; })()`);
    for (const type of ['mouseMoved', 'mousePressed', 'mouseReleased']) {
      await s('Input.dispatchMouseEvent', {type, x: out.click.x, y: out.click.y, button: 'left', clickCount: 1});
    }
    await sleep(100);
    Object.assign(out.click, await eval_(`(() => { const e = document.getElementById('viewer-info');
      return {shown: getComputedStyle(e).display !== 'none', shown_task: e.dataset.task || '', text: e.textContent}; })()`));
  }
  const full = await s('Page.captureScreenshot', {format: 'png', captureBeyondViewport: false});
  out.page_shot = path.join(outDir, noWebgl ? 'page_no_webgl.png' : 'page.png');
  fs.writeFileSync(out.page_shot, Buffer.from(full.data, 'base64'));
  out.console_errors = errors;
  return out;
}

const timer = setTimeout(() => { console.log(JSON.stringify({error: 'timeout', stderr: stderr.slice(-2000)})); proc.kill('SIGKILL'); process.exit(1); }, 180000);  // a guard for a stuck browser, not a timing test
main().then((out) => {
  console.log(JSON.stringify(out));
  clearTimeout(timer);
  return send('Browser.close').catch(() => {});
}).catch((e) => {
  console.log(JSON.stringify({error: String(e), stderr: stderr.slice(-2000)}));
  clearTimeout(timer);
  proc.kill('SIGKILL');
  process.exitCode = 1;
}).finally(() => {
  proc.on('exit', () => { try { fs.rmSync(profile, {recursive: true, force: true}); } catch (e) {} });
  setTimeout(() => { try { proc.kill('SIGKILL'); } catch (e) {} }, 300);
});
