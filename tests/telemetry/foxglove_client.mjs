// SPDX-License-Identifier: BSD-3-Clause
// A Foxglove WebSocket client nobody here wrote (@foxglove/ws-protocol's FoxgloveClient, on the
// `ws` package) against glidetrack's telemetry server, during a run. It subscribes to every
// channel, checks each message against its channel's JSON Schema (required fields and their
// types), and when the server closes compares what arrived with the log and the events file
// the server's program wrote (run-robot: log.csv; sim-robot: plant.csv, the truth):
//   node foxglove_client.mjs PORT_FILE LOG_CSV EVENTS_LOG NAME [--clients N] [--drop K]
// --clients N connects N clients at once (each checked); --drop K makes K more clients that
// subscribe and then vanish without a close handshake (the socket destroyed), mid-run.
// Exit 0 if every check passed; prints one summary line per client.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';

// The packages come from the build tree (GLIDETRACK_NODE_MODULES, set by run_node_test.sh).
const require = createRequire(path.join(process.env.GLIDETRACK_NODE_MODULES, 'noop.js'));
const WebSocket = require('ws');
const { FoxgloveClient } = require('@foxglove/ws-protocol');

const [portFile, logFile, eventsFile, name, ...rest] = process.argv.slice(2);
const sim = name === 'sim-robot';
const option = (name, fallback) => {
  const i = rest.indexOf(name);
  return i >= 0 ? Number(rest[i + 1]) : fallback;
};
const nClients = option('--clients', 1);
const nDrop = option('--drop', 0);
const failures = [];
const fail = (what) => { failures.push(what); };

async function waitForPort() {
  for (let i = 0; i < 600; ++i) {
    if (fs.existsSync(portFile)) return Number(fs.readFileSync(portFile, 'utf8').trim());
    await new Promise((r) => setTimeout(r, 50));
  }
  throw new Error('no telemetry port file ' + portFile);
}

function checkSchema(topic, schema, message) {
  const walk = (s, v, where) => {
    if (s.type === 'object') {
      if (typeof v !== 'object' || v === null || Array.isArray(v)) return fail(`${topic}: ${where} is not an object`);
      for (const r of s.required || []) if (!(r in v)) fail(`${topic}: ${where}.${r} missing`);
      for (const [k, sub] of Object.entries(s.properties || {})) if (k in v) walk(sub, v[k], where + '.' + k);
      return;
    }
    const types = Array.isArray(s.type) ? s.type : [s.type];
    const kind = v === null ? 'null' : Number.isInteger(v) && types.includes('integer') ? 'integer' : typeof v;
    if (!types.includes(kind) && !(kind === 'integer' && types.includes('number')))
      fail(`${topic}: ${where} is ${kind}, schema says ${types.join('|')}`);
  };
  walk(schema, message, 'message');
}

function client(port, drop) {
  return new Promise((resolve) => {
    const ws = new WebSocket(`ws://127.0.0.1:${port}/`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    const c = new FoxgloveClient({ ws });
    const result = { serverInfo: null, channels: new Map(), byTopic: new Map(), subs: new Map(), errors: 0 };
    c.on('serverInfo', (info) => { result.serverInfo = info; });
    c.on('advertise', (channels) => {
      for (const ch of channels) {
        result.channels.set(ch.id, ch);
        if (ch.schemaEncoding !== 'jsonschema' || ch.encoding !== 'json') fail(`${ch.topic}: not json/jsonschema`);
        ch.parsed = JSON.parse(ch.schema);
        result.subs.set(c.subscribe(ch.id), ch);
        result.byTopic.set(ch.topic, []);
      }
      if (drop) setTimeout(() => { ws._socket.destroy(); resolve(null); }, 200 + 100 * Math.random());
    });
    c.on('message', ({ subscriptionId, timestamp, data }) => {
      const ch = result.subs.get(subscriptionId);
      if (!ch) return fail('message on unknown subscription ' + subscriptionId);
      const m = JSON.parse(new TextDecoder().decode(data));
      checkSchema(ch.topic, ch.parsed, m);
      result.byTopic.get(ch.topic).push({ m, timestamp });
    });
    c.on('error', () => { result.errors += 1; });
    c.on('close', () => resolve(drop ? null : result));
  });
}

function readCsv(file) {
  const lines = fs.readFileSync(file, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  return { header, rows: lines.slice(1).map((l) => l.split(',').map(Number)) };
}

const same = (a, b) => (Number.isNaN(b) ? a === null : a === b);

function compare(result, log, events) {
  const col = (name) => log.header.indexOf(name);
  const it = col('t');
  // The channels of loop/log_mcap.h, as glidetrack export writes them.
  const topics = sim
    ? ['/plant/state', '/plant/state/pose', '/plant/command', '/plant/actuators', '/plant/events']
    : ['/estimate', '/estimate/pose', '/reference', '/command', '/actuators', '/measurements', '/failsafe', '/timing', '/events'];
  const p = sim ? '/plant' : '';
  const stateTopic = sim ? '/plant/state' : '/estimate';
  if (!result.serverInfo || result.serverInfo.name !== name) fail('serverInfo name: ' + JSON.stringify(result.serverInfo));
  for (const t of topics) if (!result.byTopic.has(t)) fail('channel not advertised: ' + t);
  const summary = {};
  for (const [topic, list] of result.byTopic) {
    summary[topic] = list.length;
    if (topic === p + '/events' || topic.endsWith('/pose') || list.length === 0) continue;
    // The rows from the first one received to the end of the log, every one, in order, equal.
    const first = log.rows.findIndex((r) => r[it] === list[0].m.t);
    if (first < 0) { fail(`${topic}: t = ${list[0].m.t} is no row of the log`); continue; }
    if (log.rows.length - first !== list.length)
      fail(`${topic}: ${list.length} messages, the log has ${log.rows.length - first} rows from t = ${list[0].m.t}`);
    list.forEach(({ m }, k) => {
      const row = log.rows[first + k];
      if (!row) return;
      for (const [field, value] of Object.entries(m)) {
        if (field === 'reason' || field === 'timestamp') continue;
        const j = col(field);
        if (j < 0) fail(`${topic}: field ${field} is no column`);
        else if (!same(value, row[j])) fail(`${topic}: ${field} = ${value} at t = ${m.t}, the log has ${row[j]}`);
      }
    });
  }
  // Each pose is the position and attitude of the state row with its timestamp (the two
  // subscriptions may start a few rows apart), and the last of each is the same row.
  const state = result.byTopic.get(stateTopic) || [], pose = result.byTopic.get(stateTopic + '/pose') || [];
  const byStamp = new Map(state.map(({ m, timestamp }) => [timestamp, m]));
  let matched = 0;
  pose.forEach(({ m, timestamp }, k) => {
    if (k > 0 && !(timestamp > pose[k - 1].timestamp)) fail(`${stateTopic}/pose: timestamps not increasing at ${k}`);
    const q = m.pose.orientation, position = m.pose.position;
    if (Math.abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1) > 1e-12) fail(`${stateTopic}/pose: quaternion not unit`);
    const s = byStamp.get(timestamp);
    if (!s) return;
    matched += 1;
    if (position.x !== s.x || position.y !== s.y || position.z !== s.z) fail(`${stateTopic}/pose position differs from the state at t = ${s.t}`);
  });
  if (state.length && (matched < state.length - 10 || pose[pose.length - 1].timestamp !== state[state.length - 1].timestamp))
    fail(`${stateTopic}/pose: ${matched} of ${pose.length} poses are rows of the ${state.length} states, or the last differs`);
  // Events: each one is a line of events.log, and the last line arrived.
  const lines = events.map((l) => l.replace(/^t=\S+ wall=\S+ /, ''));
  const got = (result.byTopic.get(p + '/events') || []).map(({ m }) => m.message);
  for (const e of got) if (!lines.includes(e)) fail('event not in events.log: ' + e);
  if (got[got.length - 1] !== lines[lines.length - 1]) fail('last event: ' + got[got.length - 1] + ' vs ' + lines[lines.length - 1]);
  return summary;
}

const port = await waitForPort();
const runs = [];
for (let i = 0; i < nClients; ++i) runs.push(client(port, false));
for (let i = 0; i < nDrop; ++i) runs.push(client(port, true));
const results = (await Promise.all(runs)).filter((r) => r !== null);
// The server closes as its program ends; wait for the program to have exited (the driver
// writes DONE next to the log).
const done = path.join(path.dirname(logFile), 'DONE');
for (let i = 0; i < 300 && !fs.existsSync(done); ++i) await new Promise((r) => setTimeout(r, 100));
const log = readCsv(logFile);
const events = fs.readFileSync(eventsFile, 'utf8').trim().split('\n');
results.forEach((r, i) => console.log(`client ${i}: ` + JSON.stringify(compare(r, log, events))));
console.log(`log rows ${log.rows.length}; clients checked ${results.length}; dropped ${nDrop}`);
if (failures.length) {
  console.log('FAILED:\n' + [...new Set(failures)].slice(0, 40).join('\n'));
  process.exit(1);
}
