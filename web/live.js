// SPDX-License-Identifier: BSD-3-Clause
// glidetrack's live page: a Foxglove WebSocket protocol client (subprotocol
// foxglove.websocket.v1) that subscribes to every channel the server advertises and draws the
// run with uPlot. Each value shown also carries its raw number (data-value) and the run time of
// its row (data-t), so a test can compare the page with the log.
'use strict';
(function () {
  const MAX_ROWS = 6000;          // rows kept for the charts: 10 min at 10 Hz
  const REDRAW_MS = 250;
  const decoder = new TextDecoder();
  const channels = new Map();     // channel id -> {topic, kind}
  const rows = new Map();         // row time t -> merged fields of every channel at t
  const order = [];               // row times, ascending
  let messages = 0, overruns = 0, dirty = false, limits = null, turn = null, truth = false;
  const charts = {};
  const haveCharts = typeof uPlot !== 'undefined';
  const $ = (id) => document.getElementById(id);

  if (!haveCharts) {
    const n = $('notice');
    n.textContent = 'This build has no chart library (uPlot): the values above are live, the charts are not drawn. ' +
      'Build glidetrack after scripts/setup.sh (npm ci in web/).';
    n.hidden = false;
  }

  function show(id, v, t, digits) {
    const el = $(id);
    if (!el) return;
    el.dataset.value = v === null || v === undefined ? 'null' : String(v);
    el.dataset.t = String(t);
    el.textContent = v === null || v === undefined ? 'n/a' : (typeof v === 'number' ? v.toFixed(digits) : String(v));
  }

  // The channels of loop/log_mcap.h: the last segment of the topic says what a message holds
  // (/estimate of run-robot and /plant/state of sim-robot are both the state shown).
  function kindOf(topic) {
    const last = topic.slice(topic.lastIndexOf('/') + 1);
    return last === 'estimate' ? 'state' : last;
  }

  function record(t) {
    let r = rows.get(t);
    if (!r) {
      r = {};
      rows.set(t, r);
      if (order.length === 0 || t > order[order.length - 1]) {
        order.push(t);
      } else {
        let i = order.length - 1;
        while (i >= 0 && order[i] > t) --i;
        order.splice(i + 1, 0, t);
      }
      while (order.length > MAX_ROWS) rows.delete(order.shift());
    }
    return r;
  }

  function onMessage(kind, m) {
    messages += 1;
    show('v-messages', messages, 0, 0);
    if (kind === 'events') {
      const li = document.createElement('li');
      li.textContent = m.message;
      if (m.level >= 4) li.style.color = '#b3261e';
      $('events').appendChild(li);
      return;
    }
    if (kind === 'pose' || typeof m.t !== 'number') return;
    const t = m.t, r = record(t);
    Object.assign(r, m);
    dirty = true;
    if (kind === 'state') {
      show('v-t', t, t, 1);
      show('v-x', m.x, t, 3);
      show('v-y', m.y, t, 3);
      show('v-z', m.z, t, 3);
      show('v-theta', m.theta, t, 3);
    } else if (kind === 'reference') {
      show('v-z_d', m.z_d, t, 3);
    } else if (kind === 'actuators') {
      if (turn === null) {
        turn = 'delta' in m ? 'delta' : ('gamma' in m ? 'gamma' : '');
        $('turn-name').textContent = turn === 'gamma' ? 'Rolling mass γ' : 'Tail δ';
      }
      show('v-m0', m.m0, t, 4);
      show('v-rp1', m.rp1, t, 4);
      if (turn) show('v-turn', m[turn], t, 3);
    } else if (kind === 'failsafe') {
      show('v-failsafe', m.reason, t, 0);
      $('failsafe-pill').dataset.alarm = m.failsafe ? '1' : '0';
      if ('connected' in m) {
        show('v-connected', m.connected === 1 ? 'up' : 'down', t, 0);
        $('link-pill').dataset.alarm = m.connected === 1 ? '0' : '1';
      }
      if ('owed' in m) show('v-owed', m.owed, t, 0);
    } else if (kind === 'timing') {
      show('v-compute', m.compute * 1e3, t, 2);
      show('v-late', m.late * 1e3, t, 2);
      if (m.overrun) overruns += 1;
      show('v-overruns', overruns, t, 0);
    }
  }

  function connect() {
    const socket = new WebSocket('ws://' + location.host + '/', ['foxglove.websocket.v1']);
    socket.binaryType = 'arraybuffer';
    const pill = $('socket');
    socket.onopen = () => { pill.dataset.state = 'open'; pill.textContent = 'connected'; };
    socket.onclose = () => {
      pill.dataset.state = 'closed';
      pill.textContent = 'disconnected (retrying)';
      setTimeout(connect, 1000);
    };
    socket.onmessage = (event) => {
      if (typeof event.data === 'string') {
        const op = JSON.parse(event.data);
        if (op.op === 'advertise') {
          const subscriptions = [];
          for (const c of op.channels) {
            channels.set(c.id, {topic: c.topic, kind: kindOf(c.topic)});
            if (kindOf(c.topic) === 'state') truth = c.topic.endsWith('/state');
            subscriptions.push({id: c.id, channelId: c.id});
          }
          socket.send(JSON.stringify({op: 'subscribe', subscriptions}));
        } else if (op.op === 'serverInfo') {
          document.title = 'glidetrack live: ' + op.name;
          if (op.metadata && op.metadata.actuator_limits) limits = JSON.parse(op.metadata.actuator_limits);
        }
        return;
      }
      const view = new DataView(event.data);
      if (view.getUint8(0) !== 1) return;
      const channel = channels.get(view.getUint32(1, true));  // subscription id = channel id
      if (!channel) return;
      onMessage(channel.kind, JSON.parse(decoder.decode(new Uint8Array(event.data, 13))));
    };
  }

  function makeChart(id, title, labels, scaleY) {
    const el = $(id);
    const series = [{label: 't [s]'}];
    const colours = ['#1f77b4', '#d62728', '#7f7f7f', '#7f7f7f', '#2ca02c'];
    labels.forEach((label, i) => series.push({
      label, stroke: colours[i % colours.length], width: label.startsWith('limit') ? 1 : 1.5,
      dash: label.endsWith('_d') || label.startsWith('limit') ? [6, 4] : undefined, points: {show: false}}));
    const opts = {width: el.clientWidth || 440, height: 220, scales: {x: {time: false}, y: scaleY || {}},
      series, axes: [{label: 't [s]'}, {}], legend: {live: false}};
    charts[id] = new uPlot(opts, [[], ...labels.map(() => [])], el);
  }

  function column(field, scale) {
    return order.map((t) => {
      const v = rows.get(t)[field];
      return typeof v === 'number' ? v * scale : null;
    });
  }
  function constant(v, scale) { return order.map(() => (typeof v === 'number' ? v * scale : null)); }

  function drawPath() {
    const canvas = $('path');
    const w = canvas.clientWidth, h = canvas.clientHeight;
    canvas.width = w; canvas.height = h;
    const g = canvas.getContext('2d');
    const pts = (fx, fy) => order.map((t) => rows.get(t)).filter((r) => typeof r[fx] === 'number' && typeof r[fy] === 'number')
      .map((r) => [r[fy], r[fx]]);  // east to the right, north up
    const est = pts('x', 'y'), ref = pts('x_d', 'y_d');
    const all = est.concat(ref);
    if (all.length === 0) return;
    let e0 = Math.min(...all.map((p) => p[0])), e1 = Math.max(...all.map((p) => p[0]));
    let n0 = Math.min(...all.map((p) => p[1])), n1 = Math.max(...all.map((p) => p[1]));
    const pad = 30, span = Math.max(e1 - e0, n1 - n0, 1e-3);
    const s = Math.min((w - 2 * pad) / span, (h - 2 * pad) / span);
    const X = (e) => pad + (e - e0) * s, Y = (n) => h - pad - (n - n0) * s;
    g.font = '12px sans-serif';
    g.fillStyle = '#555';
    g.fillText('y east →  (' + e0.toFixed(2) + ' to ' + e1.toFixed(2) + ' m)', pad, h - 8);
    g.fillText('x north ↑ (' + n0.toFixed(2) + ' to ' + n1.toFixed(2) + ' m)', 4, 14);
    const line = (p, colour, dash) => {
      if (p.length < 2) return;
      g.strokeStyle = colour; g.lineWidth = 1.5; g.setLineDash(dash);
      g.beginPath(); g.moveTo(X(p[0][0]), Y(p[0][1]));
      for (const q of p) g.lineTo(X(q[0]), Y(q[1]));
      g.stroke();
    };
    line(ref, '#d62728', [6, 4]);
    line(est, '#1f77b4', []);
    if (est.length) {
      const last = est[est.length - 1];
      g.fillStyle = '#1f77b4';
      g.beginPath(); g.arc(X(last[0]), Y(last[1]), 4, 0, 2 * Math.PI); g.fill();
    }
    g.setLineDash([]);
    g.fillStyle = '#1f77b4'; g.fillText((truth ? 'truth' : 'estimate') + ' —', w - 150, 14);
    g.fillStyle = '#d62728'; g.fillText('reference - -', w - 150, 28);
  }

  function redraw() {
    if (!dirty) return;
    dirty = false;
    drawPath();
    if (!haveCharts) return;
    if (!charts.depth) {
      makeChart('depth', 'depth', ['z', 'z_d'], {dir: -1});
      makeChart('pitch', 'pitch', ['theta', 'theta_d']);
      makeChart('m0', 'm0', ['m0', 'm0_cmd', 'limit min', 'limit max']);
      makeChart('rp1', 'rp1', ['rp1', 'rp1_cmd', 'limit min', 'limit max']);
      makeChart('turn', 'turn', ['achieved', 'command', 'limit min', 'limit max']);
      makeChart('timing', 'timing', ['compute', 'late']);
    }
    const deg = 180 / Math.PI, L = limits || {};
    const lim = (name, side, scale) => constant(L[name] ? L[name][side] : null, scale);
    const x = order.slice();
    charts.depth.setData([x, column('z', 1), column('z_d', 1)]);
    charts.pitch.setData([x, column('theta', deg), column('theta_d', deg)]);
    charts.m0.setData([x, column('m0', 1e3), column('m0_cmd', 1e3), lim('m0', 'min', 1e3), lim('m0', 'max', 1e3)]);
    charts.rp1.setData([x, column('rp1', 1e3), column('rp1_cmd', 1e3), lim('rp1', 'min', 1e3), lim('rp1', 'max', 1e3)]);
    const tn = turn || 'delta';
    charts.turn.setData([x, column(tn, deg), column(tn + '_cmd', deg), lim(tn, 'min', deg), lim(tn, 'max', deg)]);
    charts.timing.setData([x, column('compute', 1e3), column('late', 1e3)]);
  }

  setInterval(redraw, REDRAW_MS);
  connect();
})();
