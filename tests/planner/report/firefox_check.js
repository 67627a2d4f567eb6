// Loads a report in Firefox (Debian firefox-esr) through WebDriver BiDi and prints one JSON object
// with what the report's Firefox test asserts. Headless Firefox has no WebGL on Linux (Mozilla bug
// 1375585), so Firefox runs in a virtual X server (xvfb-run) and draws with Mesa's llvmpipe.
// node --experimental-websocket firefox_check.js FIREFOX REPORT.html OUT_DIR
'use strict';
const {spawn} = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

const [firefox, page, outDir] = process.argv.slice(2);
fs.mkdirSync(outDir, {recursive: true});
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'manitour-firefox-'));
// No network, no first-run pages, no updates: the report must work offline.
fs.writeFileSync(path.join(profile, 'user.js'), [
  'user_pref("browser.shell.checkDefaultBrowser", false);',
  'user_pref("browser.startup.homepage_override.mstone", "ignore");',
  'user_pref("datareporting.policy.dataSubmissionEnabled", false);',
  'user_pref("toolkit.telemetry.reportingpolicy.firstRun", false);',
  'user_pref("app.update.disabledForTesting", true);',
  'user_pref("network.proxy.type", 1);',  // a proxy that does not exist: nothing leaves the machine
  'user_pref("network.proxy.http", "127.0.0.1");', 'user_pref("network.proxy.http_port", 9);',
  'user_pref("network.proxy.ssl", "127.0.0.1");', 'user_pref("network.proxy.ssl_port", 9);',
  'user_pref("network.proxy.allow_hijacking_localhost", false);',
  'user_pref("remote.prefs.recommended", true);',
].join('\n') + '\n');
const proc = spawn('xvfb-run', ['-a', '-s', '-screen 0 1280x1100x24', firefox, '--remote-debugging-port=0',
                                '--profile', profile, '--no-remote', '--new-instance',
                                '--width=1200', '--height=1000', 'about:blank'],
                   {stdio: ['ignore', 'pipe', 'pipe'], detached: true});
let stderr = '';
const listening = new Promise((resolve) => {
  const onData = (d) => {
    stderr += d;
    const m = /WebDriver BiDi listening on (ws:\/\/[^\s]+)/.exec(stderr);
    if (m) resolve(m[1]);
  };
  proc.stderr.on('data', onData);
  proc.stdout.on('data', onData);
});
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const url = await listening;
  const ws = new WebSocket(url.replace(/\/?$/, '') + '/session');
  await new Promise((resolve, reject) => { ws.onopen = resolve; ws.onerror = () => reject(new Error('cannot connect to ' + url)); });
  let nextId = 1;
  const pending = new Map(), errors = [];
  ws.onmessage = (event) => {
    const msg = JSON.parse(event.data);
    if (msg.id && pending.has(msg.id)) {
      const {resolve, reject} = pending.get(msg.id);
      pending.delete(msg.id);
      if (msg.type === 'error') reject(new Error(msg.error + ': ' + msg.message)); else resolve(msg.result);
    } else if (msg.method === 'log.entryAdded' && msg.params.level === 'error') {
      errors.push(msg.params.type + ': ' + msg.params.text);
    }
  };
  const send = (method, params) => {
    const id = nextId++;
    ws.send(JSON.stringify({id, method, params: params || {}}));
    return new Promise((resolve, reject) => pending.set(id, {resolve, reject}));
  };
  await send('session.new', {capabilities: {}});
  await send('session.subscribe', {events: ['log.entryAdded']});
  const {contexts} = await send('browsingContext.getTree', {});
  const context = contexts[0].context;
  await send('browsingContext.setViewport', {context, viewport: {width: 1200, height: 1000}}).catch(() => {});
  // Values cross as JSON text: BiDi's own serialisation of objects is verbose.
  const eval_ = async (expr) => {
    const r = await send('script.evaluate', {expression: `(async () => JSON.stringify(await (${expr})))()`,
                                            target: {context}, awaitPromise: true});
    if (r.type === 'exception') throw new Error('evaluate ' + expr + ': ' + JSON.stringify(r.exceptionDetails));
    return JSON.parse(r.result.value);
  };
  const t0 = Date.now();
  await send('browsingContext.navigate', {context, url: 'file://' + path.resolve(page), wait: 'complete'});
  while (!(await eval_('!!(window.manitourViewer && window.manitourViewer.ready)')) && Date.now() - t0 < 120000) await sleep(50);
  const out = await eval_(`(async () => {
    const V = window.manitourViewer, m = document.getElementById('viewer-message');
    while (V.webgl && V.frames < 3) await new Promise((r) => setTimeout(r, 20));
    window.scrollTo(0, 0);
    const r = document.querySelector('#viewer canvas'), box = r ? r.getBoundingClientRect() : null;
    return {webgl: V.webgl, task_markers: V.taskMarkers,
            plan_tasks: JSON.parse(document.getElementById('viewer-data').textContent).tasks.length,
            message: getComputedStyle(m).display !== 'none' ? m.textContent : '',
            summary: !!document.getElementById('summary'),
            timeline_bars: document.querySelectorAll('svg.timeline rect.leg').length,
            first_frame_ms: V.firstFrameMs, frames: V.frames,
            canvas: box && {x: box.left, y: box.top, width: box.width, height: box.height}};
  })()`);
  if (out.webgl && out.canvas) {
    // What the 3D view drew: the pixels of its canvas on the screen that are not the background.
    const shot = await send('browsingContext.captureScreenshot', {context, clip: Object.assign({type: 'box'}, out.canvas)});
    out.shot = path.join(outDir, 'firefox_viewer.png');
    fs.writeFileSync(out.shot, Buffer.from(shot.data, 'base64'));
    out.drawn_pixels = await eval_(`(async () => {
      const im = new Image();
      await new Promise((res) => { im.onload = res; im.src = 'data:image/png;base64,${shot.data}'; });
      const c = document.createElement('canvas'); c.width = im.width; c.height = im.height;
      const g = c.getContext('2d'); g.drawImage(im, 0, 0);
      const p = g.getImageData(0, 0, c.width, c.height).data;
      let n = 0;  // the background is #eef2f6
      for (let i = 0; i < p.length; i += 4) if (Math.abs(p[i] - 0xee) + Math.abs(p[i + 1] - 0xf2) + Math.abs(p[i + 2] - 0xf6) > 40) ++n;
      return n;
    })()`);
  }
  const full = await send('browsingContext.captureScreenshot', {context});
  out.page_shot = path.join(outDir, 'firefox_page.png');
  fs.writeFileSync(out.page_shot, Buffer.from(full.data, 'base64'));
  out.console_errors = errors;
  await send('session.end', {}).catch(() => {});
  ws.close();
  return out;
}

function stop() {
  try { process.kill(-proc.pid, 'SIGTERM'); } catch (e) {}
  setTimeout(() => {
    try { process.kill(-proc.pid, 'SIGKILL'); } catch (e) {}
    try { fs.rmSync(profile, {recursive: true, force: true}); } catch (e) {}
    process.exit(process.exitCode || 0);
  }, 500);
}
const timer = setTimeout(() => { console.log(JSON.stringify({error: 'timeout', stderr: stderr.slice(-2000)})); process.exitCode = 1; stop(); }, 180000);  // a guard for a stuck browser, not a timing test
main().then((out) => {
  console.log(JSON.stringify(out));
}).catch((e) => {
  console.log(JSON.stringify({error: String(e), stderr: stderr.slice(-2000)}));
  process.exitCode = 1;
}).finally(() => { clearTimeout(timer); stop(); });
