// SPDX-License-Identifier: BSD-3-Clause
// The built-in live page in headless Chromium (Debian's chromium, driven by playwright-core)
// during a paced stepped mission: the page loads, its values update, every value it shows
// equals the log's at the row time the page says it is from, and a screenshot is saved.
//   node live_page.mjs PORT_FILE RUN_DIR SCREENSHOT.png
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

// The packages come from the build tree (GLIDETRACK_NODE_MODULES, set by run_node_test.sh).
const require = createRequire(path.join(process.env.GLIDETRACK_NODE_MODULES, 'noop.js'));
const { chromium } = require('playwright-core');

const [portFile, runDir, screenshot] = process.argv.slice(2);
const failures = [];
const fail = (what) => failures.push(what);

let port = 0;
for (let i = 0; i < 600 && !port; ++i) {
  if (fs.existsSync(portFile)) port = Number(fs.readFileSync(portFile, 'utf8').trim());
  else await new Promise((r) => setTimeout(r, 50));
}
if (!port) throw new Error('no telemetry port file ' + portFile);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
});
const page = await browser.newPage({ viewport: { width: 1500, height: 1150 } });
const consoleErrors = [];
page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
page.on('pageerror', (e) => consoleErrors.push(String(e)));
await page.goto(`http://127.0.0.1:${port}/`);

const ids = ['v-t', 'v-z', 'v-z_d', 'v-theta', 'v-m0', 'v-rp1', 'v-turn', 'v-failsafe', 'v-connected', 'v-compute', 'v-late'];
const read = () => page.evaluate((ids) => Object.fromEntries(ids.map((id) => {
  const el = document.getElementById(id);
  return [id, { value: el.dataset.value, t: el.dataset.t, text: el.textContent }];
})), ids);

// Samples while the run goes on: the shown time must move forward.
const samples = [];
for (let k = 0; k < 12; ++k) {
  await page.waitForTimeout(500);
  samples.push(await read());
}
const times = samples.map((s) => Number(s['v-t'].value)).filter((t) => Number.isFinite(t));
if (times.length < 8) fail(`the page showed a time in ${times.length} of 12 samples`);
if (!(times[times.length - 1] > times[0])) fail(`the shown time did not advance: ${times.join(', ')}`);
const charts = await page.evaluate(() => document.querySelectorAll('.uplot').length);
if (charts < 6) fail(`${charts} charts drawn, expected 6`);
await page.screenshot({ path: screenshot, fullPage: true });

// Wait for the run's end, then compare every sample with the log.
for (let i = 0; i < 600 && !fs.existsSync(path.join(runDir, 'DONE')); ++i) await new Promise((r) => setTimeout(r, 100));
const lines = fs.readFileSync(path.join(runDir, 'log.csv'), 'utf8').trim().split('\n');
const header = lines[0].split(',');
const rows = new Map(lines.slice(1).map((l) => { const v = l.split(',').map(Number); return [v[0], v]; }));
const col = (name) => header.indexOf(name);
const fields = { 'v-z': 'z', 'v-z_d': 'z_d', 'v-theta': 'theta', 'v-m0': 'm0', 'v-rp1': 'rp1', 'v-turn': 'delta' };
let compared = 0;
for (const s of samples) {
  for (const [id, field] of Object.entries(fields)) {
    const { value, t } = s[id];
    if (value === undefined) continue;
    const row = rows.get(Number(t));
    if (!row) { fail(`${id}: t = ${t} is no row of the log`); continue; }
    if (Number(value) !== row[col(field)]) fail(`${id}: the page shows ${value} at t = ${t}, the log has ${row[col(field)]}`);
    compared += 1;
  }
  const f = s['v-failsafe'];
  if (f.value !== undefined && rows.get(Number(f.t))[col('failsafe')] !== 0) fail('failsafe shown ' + f.value);
  if (f.value !== undefined && f.value !== 'none') fail('failsafe shown as ' + f.value);
  if (s['v-connected'].value !== undefined && s['v-connected'].value !== 'up') fail('link shown as ' + s['v-connected'].value);
}
if (compared < 40) fail(`only ${compared} values compared with the log`);
if (consoleErrors.length) fail('console errors: ' + consoleErrors.join('; '));
await browser.close();
console.log(`live page: ${samples.length} samples, shown t from ${times[0]} to ${times[times.length - 1]} s, ${compared} values equal to the log, ${charts} charts; screenshot ${screenshot}`);
if (failures.length) {
  console.log('FAILED:\n' + [...new Set(failures)].slice(0, 40).join('\n'));
  process.exit(1);
}
