#!/usr/bin/env node
// SPDX-License-Identifier: BSD-3-Clause
// Reads what `glidetrack export` writes with a reader nobody here wrote: @mcap/core, the MCAP
// library of Foxglove (package.json pins it). For a simulate run, a study (the whole study in
// one file, and one of its logs alone) and a robot run (sim-robot and run-robot on loopback,
// exported, and recorded live with run-robot --mcap,
// stepped clock, with the plant's truth), it checks
//   - a sequential pass (McapStreamReader, chunk CRCs checked): every record parses, from the
//     Header to the Footer, and the reader ends done;
//   - the indexed reader (McapIndexedReader: Footer, summary and its CRC, chunk indexes,
//     message indexes): the schemas (jsonschema) and channels (json), the Statistics (message
//     count per channel, first and last log time, chunk count), the summary offsets, the data
//     section's CRC, and a seek to a time window returning exactly the messages in it;
//   - every message: its JSON parses and validates against its channel's schema (types,
//     required fields, no field the schema does not describe), its timestamp is its log time,
//     and its values are the log's: each flat channel holds one message per row, row k at
//     sequence k, every column of the log (but t) in exactly one channel, equal to the CSV's
//     number (null where the CSV holds nan or inf); each pose is the row's position and the
//     quaternion of its Euler angles; each event one line of events.log.
// Usage: node check_export.js GLIDETRACK WORK_DIR SOURCE_DIR
// Exit 0 when every check holds, 1 otherwise (CTest runs it through run_test.sh, which reports
// a missing node or missing modules as skipped).
"use strict";

const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { crc32 } = require("@foxglove/crc");
const cp = require("child_process");
const fs = require("fs");
const path = require("path");

const [glidetrack, work, source] = process.argv.slice(2);
if (!glidetrack || !work || !source) {
  console.error("usage: node check_export.js GLIDETRACK WORK_DIR SOURCE_DIR");
  process.exit(2);
}

let failures = 0;
function check(ok, what) {
  if (!ok) {
    failures += 1;
    if (failures <= 40) console.error("FAILED: " + what);
  }
  return ok;
}

function run(args) {
  const r = cp.spawnSync(glidetrack, args, { encoding: "utf8" });
  if (r.status !== 0) throw new Error(`glidetrack ${args.join(" ")} exited ${r.status}:\n${r.stderr}`);
  return r;
}

// A log as the CSV holds it: header and rows of numbers (nan and inf as NaN and +-Infinity).
function readCsv(file) {
  const lines = fs.readFileSync(file, "utf8").split("\n").filter((l) => l.length > 0);
  const header = lines[0].split(",");
  const number = (s) => (s === "inf" ? Infinity : s === "-inf" ? -Infinity : Number(s));
  return { file, header, rows: lines.slice(1).map((l) => l.split(",").map(number)) };
}

function readEvents(file) {
  return fs
    .readFileSync(file, "utf8")
    .split("\n")
    .filter((l) => l.length > 0)
    .map((l) => {
      const m = /^t=([^ ]+) wall=[^ ]+ (.*)$/.exec(l);
      return { t: Number(m[1]), text: m[2] };
    });
}

// The run's start [ns] as the exporter reads it from run.json, else 0.
function startNs(runJson) {
  if (!runJson || !fs.existsSync(runJson)) return 0n;
  const info = JSON.parse(fs.readFileSync(runJson, "utf8"));
  // A robot run's t counts from its mission start; any other run's from the command's start.
  for (const key of ["mission_start_unix_s", "start_unix_s"]) {
    const s = info[key];
    if (typeof s !== "number") continue;
    const whole = Math.floor(s);
    return BigInt(whole) * 1000000000n + BigInt(Math.round((s - whole) * 1e9));
  }
  if (typeof info.start_time_utc === "string") {
    const m = /^(.*?)(\.(\d+))?(Z|\+00:00)$/.exec(info.start_time_utc);
    const frac = m[3] ? BigInt((m[3] + "000000000").slice(0, 9)) : 0n;
    return BigInt(Date.parse(m[1] + "Z")) * 1000000n + frac;
  }
  return 0n;
}

// The subset of JSON Schema the exporter's schemas use: type, enum, minimum, maximum,
// properties, required; a field the schema does not describe is an error too.
function validate(schema, value, where, errors) {
  if (schema.type !== undefined) {
    const types = Array.isArray(schema.type) ? schema.type : [schema.type];
    const ok = types.some(
      (t) =>
        (t === "null" && value === null) ||
        (t === "number" && typeof value === "number" && Number.isFinite(value)) ||
        (t === "integer" && Number.isInteger(value)) ||
        (t === "string" && typeof value === "string") ||
        (t === "boolean" && typeof value === "boolean") ||
        (t === "object" && value !== null && typeof value === "object" && !Array.isArray(value)),
    );
    if (!ok) errors.push(`${where}: expected ${types.join(" or ")}, got ${JSON.stringify(value)}`);
  }
  if (schema.enum !== undefined && !schema.enum.includes(value)) errors.push(`${where}: ${value} is not in the enum`);
  if (schema.minimum !== undefined && typeof value === "number" && value < schema.minimum) errors.push(`${where} < minimum`);
  if (schema.maximum !== undefined && typeof value === "number" && value > schema.maximum) errors.push(`${where} > maximum`);
  if (value !== null && typeof value === "object" && !Array.isArray(value)) {
    const props = schema.properties || {};
    for (const r of schema.required || []) if (!(r in value)) errors.push(`${where}: required field '${r}' missing`);
    for (const [k, v] of Object.entries(value)) {
      if (!(k in props)) errors.push(`${where}: field '${k}' not in the schema`);
      else validate(props[k], v, `${where}.${k}`, errors);
    }
  }
}

// q_IB (w, x, y, z) of ZYX Euler angles, w >= 0 (model/attitude.h).
function quaternion(phi, theta, psi) {
  const [cf, sf, ct, st, cp_, sp] = [phi, phi, theta, theta, psi, psi].map((a, i) => (i % 2 ? Math.sin(a / 2) : Math.cos(a / 2)));
  const q = [cf * ct * cp_ + sf * st * sp, sf * ct * cp_ - cf * st * sp, cf * st * cp_ + sf * ct * sp, cf * ct * sp - sf * st * cp_];
  return q[0] < 0 ? q.map((v) => -v) : q;
}

function sameNumber(json, csv) {
  return Number.isFinite(csv) ? json === csv : json === null;
}

class Buffered {
  constructor(bytes) {
    this.bytes = bytes;
  }
  async size() {
    return BigInt(this.bytes.length);
  }
  async read(offset, size) {
    return this.bytes.subarray(Number(offset), Number(offset + size));
  }
}

// Checks one MCAP file against the logs it was made from. logs: [{csv, prefix, estimate}],
// events: [{file, prefix}].
async function checkFile(file, logs, events, runJson) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const start = startNs(runJson);
  const name = path.relative(work, file);

  // The sequential pass.
  const stream = new McapStreamReader({ includeChunks: true, validateCrcs: true });
  stream.append(bytes);
  const types = {};
  const sequence = [];
  let streamMessages = 0;
  try {
    for (let r; (r = stream.nextRecord()); ) {
      types[r.type] = (types[r.type] || 0) + 1;
      sequence.push(r.type);
      if (r.type === "Message") streamMessages += 1;
    }
  } catch (e) {
    check(false, `${name}: McapStreamReader: ${e.message}`);
    return;
  }
  check(stream.done(), `${name}: the sequential reader did not reach the Footer`);
  check(sequence[0] === "Header" && sequence[sequence.length - 1] === "Footer", `${name}: Header first, Footer last`);
  check(types.DataEnd === 1, `${name}: one DataEnd`);
  check(types.Statistics === 1, `${name}: one Statistics record`);

  // The indexed reader.
  let reader;
  try {
    reader = await McapIndexedReader.Initialize({ readable: new Buffered(bytes) });
  } catch (e) {
    check(false, `${name}: McapIndexedReader: ${e.message}`);
    return;
  }
  const stats = reader.statistics;
  check(stats !== undefined, `${name}: Statistics in the summary`);
  check(reader.dataSectionCrc === crc32(bytes.subarray(0, Number(reader.dataEndOffset))), `${name}: data section CRC`);
  for (const op of [0x03, 0x04, 0x08, 0x0b, 0x0d])
    check(reader.summaryOffsetsByOpcode.has(op), `${name}: a summary offset for opcode ${op}`);
  check(stats.chunkCount === reader.chunkIndexes.length && stats.chunkCount === types.Chunk, `${name}: chunk count`);
  check(types.MessageIndex >= types.Chunk, `${name}: message indexes after the chunks`);
  check(stats.channelCount === reader.channelsById.size && stats.schemaCount === reader.schemasById.size, `${name}: counts`);
  check(Number(stats.messageCount) === streamMessages, `${name}: Statistics message count ${stats.messageCount} vs ${streamMessages} read`);
  const schemas = new Map();
  for (const [id, s] of reader.schemasById) {
    check(s.encoding === "jsonschema", `${name}: schema ${s.name} encoding ${s.encoding}`);
    schemas.set(id, JSON.parse(new TextDecoder().decode(s.data)));
  }
  const topics = new Map();
  for (const [id, c] of reader.channelsById) {
    check(c.messageEncoding === "json", `${name}: ${c.topic} encoding ${c.messageEncoding}`);
    check(schemas.has(c.schemaId), `${name}: ${c.topic} has its schema`);
    topics.set(c.topic, id);
  }

  // Which log a topic is of: the longest prefix it starts with.
  const byPrefix = [...logs].sort((a, b) => b.prefix.length - a.prefix.length);
  const seen = logs.map((l) => new Map(l.csv.header.filter((h) => h !== "t").map((h) => [h, 0])));
  const counts = new Map();
  let previous = -1n;
  let first = undefined;
  let last = undefined;
  for await (const m of reader.readMessages()) {
    const ch = reader.channelsById.get(m.channelId);
    const schema = schemas.get(ch.schemaId);
    counts.set(ch.topic, (counts.get(ch.topic) || 0) + 1);
    check(m.logTime >= previous, `${name}: messages in log-time order`);
    previous = m.logTime;
    first = first === undefined ? m.logTime : first;
    last = m.logTime;
    check(m.publishTime === m.logTime, `${name}: publish time`);
    let msg;
    try {
      msg = JSON.parse(new TextDecoder().decode(m.data));
    } catch (e) {
      check(false, `${name}: ${ch.topic} #${m.sequence}: JSON: ${e.message}`);
      continue;
    }
    const errors = [];
    validate(schema, msg, ch.topic, errors);
    check(errors.length === 0, `${name}: ${errors.slice(0, 3).join("; ")}`);
    if (msg.timestamp) check(BigInt(msg.timestamp.sec) * 1000000000n + BigInt(msg.timestamp.nsec) === m.logTime, `${name}: ${ch.topic} timestamp`);

    if (ch.topic === "/tf") continue;
    const li = logs.indexOf(byPrefix.find((l) => ch.topic.startsWith(l.prefix + "/")));
    const log = logs[li];
    const kind = ch.topic.slice(log.prefix.length + 1);
    if (kind === "events") {
      const ev = events.find((e) => e.prefix === log.prefix).lines[m.sequence];
      check(ev && ev.text === msg.message, `${name}: ${ch.topic} #${m.sequence} is the events file's line`);
      check(ev && m.logTime === start + BigInt(Math.round(ev.t * 1e9)), `${name}: ${ch.topic} #${m.sequence} log time`);
      continue;
    }
    const row = log.csv.rows[m.sequence];
    if (!check(row !== undefined, `${name}: ${ch.topic} #${m.sequence}: the log has no such row`)) continue;
    const at = (c) => row[log.csv.header.indexOf(c)];
    check(m.logTime === start + BigInt(Math.round(at("t") * 1e9)), `${name}: ${ch.topic} #${m.sequence} log time is t`);
    if (kind.endsWith("pose")) {
      const s = kind === "estimate/pose" && !log.estimate ? "_hat" : "";
      const p = msg.pose.position;
      check(p.x === at("x" + s) && p.y === at("y" + s) && p.z === at("z" + s), `${name}: ${ch.topic} position`);
      const q = quaternion(at("phi" + s), at("theta" + s), at("psi" + s));
      const o = msg.pose.orientation;
      const err = Math.max(...[o.w, o.x, o.y, o.z].map((v, i) => Math.abs(v - q[i])));
      check(err < 1e-12, `${name}: ${ch.topic} #${m.sequence} orientation off by ${err}`);
      continue;
    }
    check(msg.t === at("t"), `${name}: ${ch.topic} t`);
    for (const [k, v] of Object.entries(msg)) {
      if (k === "timestamp" || k === "t" || k === "reason") continue;
      if (!check(seen[li].has(k), `${name}: ${ch.topic}.${k} is no column of ${log.csv.file}`)) continue;
      if (m.sequence === 0) seen[li].set(k, seen[li].get(k) + 1);
      check(sameNumber(v, at(k)), `${name}: ${ch.topic} #${m.sequence} ${k} = ${v}, log ${at(k)}`);
    }
  }
  check(first === stats.messageStartTime && last === stats.messageEndTime, `${name}: Statistics start and end time`);

  // Counts: one message per row on every channel of a log, one per line of its events file.
  let total = 0;
  for (const [topic, id] of topics) {
    const n = counts.get(topic) || 0;
    total += n;
    check(BigInt(n) === stats.channelMessageCounts.get(id), `${name}: ${topic}: Statistics count vs ${n} read`);
    if (topic === "/tf") {
      check(n === 1, `${name}: /tf holds one transform`);
      continue;
    }
    const log = byPrefix.find((l) => topic.startsWith(l.prefix + "/"));
    const kind = topic.slice(log.prefix.length + 1);
    const expected = kind === "events" ? events.find((e) => e.prefix === log.prefix).lines.length : log.csv.rows.length;
    check(n === expected && n > 0, `${name}: ${topic}: ${n} messages, expected ${expected}`);
  }
  check(total === streamMessages, `${name}: the index finds every message (${total} of ${streamMessages})`);
  for (let i = 0; i < logs.length; ++i)
    for (const [col, n] of seen[i]) check(n === 1, `${name}: column ${col} of ${logs[i].csv.file} in ${n} channels`);
  for (const e of events) check(topics.has(e.prefix + "/events"), `${name}: ${e.prefix}/events`);

  // Seeking: a window of the run through the index holds exactly the messages in it.
  const span = stats.messageEndTime - stats.messageStartTime;
  const w0 = stats.messageStartTime + span / 3n;
  const w1 = stats.messageStartTime + (2n * span) / 3n;
  let inWindow = 0;
  for await (const m of reader.readMessages({ startTime: w0, endTime: w1 })) {
    check(m.logTime >= w0 && m.logTime <= w1, `${name}: a seek returned a message outside its window`);
    inWindow += 1;
  }
  let expectedInWindow = 0;
  for await (const m of reader.readMessages()) if (m.logTime >= w0 && m.logTime <= w1) expectedInWindow += 1;
  check(inWindow === expectedInWindow && inWindow > 0, `${name}: a seek to the middle third found ${inWindow} of ${expectedInWindow}`);
  console.log(`mcap check: ${name}: ${streamMessages} messages on ${topics.size} channels in ${stats.chunkCount} chunks` +
              ` (${[...topics.keys()].join(" ")})`);
  return topics;
}

function sleep(ms) {
  Atomics.wait(new Int32Array(new SharedArrayBuffer(4)), 0, 0, ms);
}

async function robotRun(dir) {
  const portFile = path.join(dir, "port");
  const server = cp.spawn(glidetrack, ["sim-robot", "sim_tank", "--port", "0", "--port-file", portFile, "--out",
                                       path.join(dir, "sim"), "--quiet", "--lifetime", "600"], { stdio: "inherit" });
  const exited = new Promise((resolve) => server.on("exit", resolve));
  try {
    const deadline = Date.now() + 60000;
    while (!(fs.existsSync(portFile) && fs.readFileSync(portFile, "utf8").trim())) {
      if (Date.now() > deadline || server.exitCode !== null) throw new Error("sim-robot did not start");
      sleep(10);
    }
    run(["run-robot", "run_eq21", "--port", fs.readFileSync(portFile, "utf8").trim(), "--duration", "20", "--out",
         path.join(dir, "robot"), "--quiet", "--mcap"]);
  } finally {
    server.kill("SIGTERM");  // sim-robot writes the rest of plant.csv as it stops
    await exited;
  }
}

async function main() {
  fs.rmSync(work, { recursive: true, force: true });
  fs.mkdirSync(work, { recursive: true });

  // A simulate run: the whole 600 s of straight_glide.
  run(["simulate", "straight_glide", "--out", path.join(work, "straight_glide"), "--quiet"]);
  run(["export", path.join(work, "straight_glide"), "--format", "mcap", "--quiet"]);
  const sim = readCsv(path.join(work, "straight_glide", "log.csv"));
  const simTopics = await checkFile(path.join(work, "straight_glide", "straight_glide.mcap"), [{ csv: sim, prefix: "" }], [],
                                    path.join(work, "straight_glide", "run.json"));
  for (const t of ["/state", "/state/pose", "/command", "/actuators", "/tf"])
    check(simTopics && simTopics.has(t), `simulate: topic ${t}`);

  // The same run with its start recorded in run.json, as Unix time and as UTC: log time is
  // the start plus t, 2026-12-22T10:00:00.25Z for the first row both ways.
  const info = JSON.parse(fs.readFileSync(path.join(work, "straight_glide", "run.json"), "utf8"));
  const starts = { unix: { start_unix_s: 1797933600.25 }, utc: { start_time_utc: "2026-12-22T10:00:00.25Z" } };
  for (const [kind, start] of Object.entries(starts)) {
    const dir = path.join(work, "start_" + kind);
    fs.mkdirSync(dir);
    fs.copyFileSync(path.join(work, "straight_glide", "log.csv"), path.join(dir, "log.csv"));
    // Only the one start: the run's own start_unix_s and start_time_utc left out.
    const { start_unix_s: _u, start_time_utc: _c, ...rest } = info;
    fs.writeFileSync(path.join(dir, "run.json"), JSON.stringify({ ...rest, ...start }));
    run(["export", dir, "--quiet"]);
    await checkFile(path.join(dir, "start_" + kind + ".mcap"), [{ csv: sim, prefix: "" }], [], path.join(dir, "run.json"));
    const reader = await McapIndexedReader.Initialize({
      readable: new Buffered(new Uint8Array(fs.readFileSync(path.join(dir, "start_" + kind + ".mcap")))),
    });
    check(reader.statistics.messageStartTime === 1797933600250000000n,
          `start_time_${kind}: the first log time is ${reader.statistics.messageStartTime}`);
  }

  // A study, 20 s per run: the whole study in one file, and one of its logs alone.
  let study = fs.readFileSync(path.join(source, "config", "studies", "paper_simulation.yaml"), "utf8");
  study = study.replace(/\.\.\//g, path.join(source, "config") + "/").replace(/duration: 600\.0/, "duration: 20.0");
  fs.writeFileSync(path.join(work, "study.yaml"), study);
  run(["study", path.join(work, "study.yaml"), "--out", path.join(work, "study"), "--quiet", "--no-plots"]);
  run(["export", path.join(work, "study"), "--out", path.join(work, "study.mcap"), "--quiet"]);
  const studyLogs = [];
  for (const traj of fs.readdirSync(path.join(work, "study")).sort()) {
    const tdir = path.join(work, "study", traj);
    if (!fs.statSync(tdir).isDirectory()) continue;
    for (const ctrl of fs.readdirSync(tdir).sort())
      if (fs.existsSync(path.join(tdir, ctrl, "log.csv")))
        studyLogs.push({ csv: readCsv(path.join(tdir, ctrl, "log.csv")), prefix: `/${traj}/${ctrl}` });
  }
  check(studyLogs.length === 16, `study: 16 logs, found ${studyLogs.length}`);
  const studyTopics = await checkFile(path.join(work, "study.mcap"), studyLogs, [], path.join(work, "study", "run.json"));
  check(studyTopics && studyTopics.has("/sawtooth/pid/reference"), "study: topic /sawtooth/pid/reference");
  const one = path.join(work, "study", "linear", "proposed", "log.csv");
  run(["export", one, "--quiet"]);
  await checkFile(path.join(work, "study", "linear", "proposed", "log.mcap"), [{ csv: readCsv(one), prefix: "" }], [],
                  path.join(work, "study", "linear", "proposed", "run.json"));

  // A robot run: sim-robot and run-robot on loopback (stepped clock), with the plant's truth.
  await robotRun(work);
  run(["export", path.join(work, "robot"), "--plant", path.join(work, "sim", "plant.csv"), "--out",
       path.join(work, "robot.mcap"), "--quiet"]);
  const robotTopics = await checkFile(
      path.join(work, "robot.mcap"),
      [{ csv: readCsv(path.join(work, "robot", "log.csv")), prefix: "", estimate: true },
       { csv: readCsv(path.join(work, "sim", "plant.csv")), prefix: "/plant" }],
      [{ prefix: "", lines: readEvents(path.join(work, "robot", "events.log")) }], path.join(work, "robot", "run.json"));
  for (const t of ["/estimate", "/estimate/pose", "/reference", "/command", "/actuators", "/failsafe", "/measurements",
                   "/timing", "/events", "/plant/state", "/plant/state/pose", "/tf"])
    check(robotTopics && robotTopics.has(t), `robot: topic ${t}`);
  check(robotTopics && !robotTopics.has("/state"), "robot: the runtime's state columns are its estimate, not /state");

  // The same run recorded live (run-robot --mcap): the same channels but the plant's, every
  // message equal to its row of log.csv, at the same log times as the export's.
  const liveTopics = await checkFile(
      path.join(work, "robot", "log.mcap"),
      [{ csv: readCsv(path.join(work, "robot", "log.csv")), prefix: "", estimate: true }],
      [{ prefix: "", lines: readEvents(path.join(work, "robot", "events.log")) }], path.join(work, "robot", "run.json"));
  const exported = [...(robotTopics ? robotTopics.keys() : [])].filter((t) => !t.startsWith("/plant")).sort();
  const live = [...(liveTopics ? liveTopics.keys() : [])].sort();
  check(JSON.stringify(live) === JSON.stringify(exported),
        `robot live: topics ${live.join(" ")} against the export's ${exported.join(" ")}`);

  if (failures > 0) {
    console.error(`mcap check: ${failures} checks failed`);
    process.exit(1);
  }
  console.log("mcap check: every check holds");
}

main().catch((e) => {
  console.error("mcap check: " + (e.stack || e.message));
  process.exit(1);
});
