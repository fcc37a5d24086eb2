// The page's entry point: the WebSocket to the engine, the controls that send
// commands through it, the text read-outs and the message area. The 3-D view
// and the plots are drawn once per animation frame from the latest tick.
import { SceneView } from './view.js';
import { PlotPanel, magnitude } from './plots.js';

const RECONNECT_FIRST_MS = 250;
const RECONNECT_MAX_MS = 5000;
const MESSAGE_LINES = 50;
const SEEK_SEND_INTERVAL_MS = 100;

const $ = (id) => document.getElementById(id);

const ui = {
  sceneName: $('scene-name'),
  sceneDescription: $('scene-description'),
  status: $('status'),
  time: $('time'),
  force: $('force'),
  stabilizer: $('stabilizer'),
  controls: $('controls'),
  stabilizerSelect: $('stabilizer-select'),
  swap: $('swap'),
  stiffnessObject: $('stiffness-object'),
  stiffnessValue: $('stiffness-value'),
  stiffnessApply: $('stiffness-apply'),
  stop: $('stop'),
  playback: $('playback'),
  play: $('play'),
  seek: $('seek'),
  speed: $('speed'),
  message: $('message'),
};

const state = {
  socket: null,
  connected: false,
  reconnectDelay_ms: RECONNECT_FIRST_MS,
  scene: null,
  tick: null,         // latest tick; older ones are never drawn
  tickDrawn: null,
  nextId: 1,
  seeking: false,     // the user holds the seek slider: do not move it under them
  lastSeekSent_ms: 0,
};

function showMessage(text, kind) {
  const entry = document.createElement('div');
  entry.className = `entry ${kind}`;
  entry.textContent = text;
  ui.message.prepend(entry);
  while (ui.message.childElementCount > MESSAGE_LINES) ui.message.lastElementChild.remove();
}

const view = new SceneView($('viewport'), { onError: (text) => showMessage(text, 'error') });
const plots = new PlotPanel($('plots'));

// --- connection --------------------------------------------------------------

function connect() {
  const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
  const socket = new WebSocket(`${scheme}://${location.host}/ws`);
  state.socket = socket;
  socket.addEventListener('open', () => {
    state.connected = true;
    state.reconnectDelay_ms = RECONNECT_FIRST_MS;
    updateStatus();
    updateEnabled();
  });
  socket.addEventListener('message', (event) => onFrame(event.data));
  socket.addEventListener('close', () => {
    if (state.socket !== socket) return;
    state.connected = false;
    state.socket = null;
    updateStatus();
    updateEnabled();
    // Back off, so a server that is gone is not hammered.
    setTimeout(connect, state.reconnectDelay_ms);
    state.reconnectDelay_ms = Math.min(RECONNECT_MAX_MS, state.reconnectDelay_ms * 2);
  });
}

function send(message) {
  if (!state.socket || state.socket.readyState !== WebSocket.OPEN) {
    showMessage(`${message.type}: not sent, the page is not connected`, 'error');
    return false;
  }
  state.socket.send(JSON.stringify(message));
  return true;
}

function command(message) {
  return send({ ...message, id: state.nextId++ });
}

function onFrame(data) {
  let message;
  try {
    message = JSON.parse(data);
  } catch {
    return; // the server only sends JSON; ignore anything else
  }
  switch (message?.type) {
    case 'scene': onScene(message); break;
    case 'tick':
      state.tick = message;
      plots.pushTick(message); // every tick goes into the history; drawing waits for the frame
      break;
    case 'reply':
      showMessage(`${message.command ?? 'reply'}: ${message.message ?? (message.ok ? 'ok' : 'failed')}`,
        message.ok ? 'ok' : 'error');
      break;
    case 'result':
      showMessage(`${message.command ?? 'result'} done: ${message.message ?? describeResult(message)}`,
        message.ok === false ? 'error' : 'result');
      break;
    default:
      break;
  }
}

// A result without a message still says when and what the force did.
function describeResult(result) {
  const parts = [];
  if (Number.isFinite(result.time_s)) parts.push(`at ${result.time_s.toFixed(3)} s`);
  if (Number.isFinite(result.force_before_N)) parts.push(`|F| ${result.force_before_N.toFixed(3)} N before`);
  if (Number.isFinite(result.force_after_N)) parts.push(`${result.force_after_N.toFixed(3)} N after`);
  return parts.join(', ');
}

// --- scene and controls ------------------------------------------------------

function fillSelect(select, entries, wanted) {
  // Keep what the user picked if it is still offered.
  const keep = select.options.length > 0 ? select.value : null;
  select.replaceChildren(...entries.map(({ value, text }) => {
    const option = document.createElement('option');
    option.value = value;
    option.textContent = text;
    return option;
  }));
  const values = entries.map((e) => e.value);
  if (keep !== null && values.includes(keep)) select.value = keep;
  else if (wanted !== undefined && values.includes(wanted)) select.value = wanted;
}

function selectedObject() {
  const index = Number(ui.stiffnessObject.value);
  return state.scene?.objects?.find((o) => o.index === index);
}

function showObjectStiffness() {
  const object = selectedObject();
  const k = object?.material?.stiffness_N_per_m;
  if (Number.isFinite(k)) ui.stiffnessValue.value = String(Number((k / 1e3).toPrecision(6)));
}

function onScene(scene) {
  state.scene = scene;
  ui.sceneName.textContent = scene.name ?? 'haptic view';
  ui.sceneDescription.textContent = scene.description ?? '';
  document.title = `haptic view: ${scene.name ?? ''}`;
  view.setScene(scene);

  const stabilizers = Array.isArray(scene.stabilizers) ? scene.stabilizers : [];
  fillSelect(ui.stabilizerSelect, stabilizers.map((s) => ({ value: s, text: s })),
    state.tick?.stabilizer ?? scene.stabilizer);
  const objects = Array.isArray(scene.objects) ? scene.objects : [];
  fillSelect(ui.stiffnessObject, objects.map((o) => ({ value: String(o.index), text: `${o.index}: ${o.name}` })));
  // A scene after a stiffness change carries the new value; do not overwrite
  // what the user is typing.
  if (document.activeElement !== ui.stiffnessValue) showObjectStiffness();

  ui.controls.hidden = scene.controls !== true;
  ui.playback.hidden = scene.mode !== 'log';
  if (scene.playback && Number.isFinite(scene.playback.duration_s)) {
    ui.seek.max = String(scene.playback.duration_s);
  }
  updateEnabled();
}

function updateEnabled() {
  const live = state.connected && state.scene?.controls === true && state.tick?.running !== false;
  for (const element of [ui.stabilizerSelect, ui.swap, ui.stiffnessObject, ui.stiffnessValue,
    ui.stiffnessApply, ui.stop]) {
    element.disabled = !live;
  }
  const log = state.connected && state.scene?.mode === 'log';
  for (const element of [ui.play, ui.seek, ui.speed]) element.disabled = !log;
}

ui.swap.addEventListener('click', () => {
  command({ type: 'swap', stabilizer: ui.stabilizerSelect.value });
});

ui.stiffnessObject.addEventListener('change', showObjectStiffness);

ui.stiffnessApply.addEventListener('click', () => {
  const text = ui.stiffnessValue.value.trim();
  // The range (0 to 1000 N/mm) is the server's to check: its reply names it.
  if (text === '' || !Number.isFinite(Number(text))) {
    showMessage('stiffness: enter a number of N/mm', 'error');
    return;
  }
  command({ type: 'stiffness', object: Number(ui.stiffnessObject.value), stiffness: `${text} N/mm` });
});

ui.stop.addEventListener('click', () => command({ type: 'stop' }));

ui.play.addEventListener('click', () => {
  const playing = state.tick?.playback?.playing === true;
  send({ type: playing ? 'pause' : 'play' });
});

ui.speed.addEventListener('change', () => send({ type: 'speed', speed: Number(ui.speed.value) }));

ui.seek.addEventListener('pointerdown', () => { state.seeking = true; });
ui.seek.addEventListener('input', () => {
  state.seeking = true;
  const now_ms = performance.now();
  if (now_ms - state.lastSeekSent_ms >= SEEK_SEND_INTERVAL_MS) {
    state.lastSeekSent_ms = now_ms;
    send({ type: 'seek', time_s: Number(ui.seek.value) });
  }
});
ui.seek.addEventListener('change', () => {
  state.seeking = false;
  send({ type: 'seek', time_s: Number(ui.seek.value) });
});

// --- read-outs ---------------------------------------------------------------

function updateStatus() {
  const tick = state.tick;
  let text;
  let kind;
  if (tick && tick.running === false) {
    text = tick.fault ? `run ended: ${tick.fault}` : 'run ended';
    kind = 'ended';
    if (!state.connected) text += ' (disconnected)';
  } else if (state.connected) {
    text = 'connected';
    kind = 'connected';
  } else {
    text = 'disconnected';
    kind = 'disconnected';
  }
  ui.status.textContent = text;
  ui.status.className = kind;
}

function updateReadouts(tick) {
  ui.time.textContent = Number.isFinite(tick.time_s) ? `${tick.time_s.toFixed(3)} s` : '–';
  const force_N = magnitude(tick.force_N);
  ui.force.textContent = Number.isFinite(force_N) ? `${force_N.toFixed(3)} N` : '–';
  let stabilizer = String(tick.stabilizer ?? '–');
  if (Number.isFinite(tick.blend) && tick.blend < 1) stabilizer += ` (blend ${Math.round(tick.blend * 100)} %)`;
  ui.stabilizer.textContent = stabilizer;

  const playback = tick.playback;
  if (playback) {
    ui.play.textContent = playback.playing ? 'Pause' : 'Play';
    // A log need not start at 0 s: use its own span when the server gives it.
    if (Number.isFinite(playback.start_s)) ui.seek.min = String(playback.start_s);
    if (Number.isFinite(playback.end_s)) ui.seek.max = String(playback.end_s);
    else if (Number.isFinite(playback.duration_s)) ui.seek.max = String(playback.duration_s);
    if (!state.seeking && Number.isFinite(tick.time_s)) ui.seek.value = String(tick.time_s);
    if (document.activeElement !== ui.speed && Number.isFinite(playback.speed)) {
      const option = [...ui.speed.options].find((o) => Number(o.value) === playback.speed);
      if (option) ui.speed.value = option.value;
    }
  }
}

// --- frame loop --------------------------------------------------------------

function frame() {
  const tick = state.tick;
  if (tick && tick !== state.tickDrawn) {
    state.tickDrawn = tick;
    view.update(tick);
    updateReadouts(tick);
    updateStatus();
    updateEnabled();
  }
  plots.draw();
  view.render();
  requestAnimationFrame(frame);
}

updateStatus();
connect();
requestAnimationFrame(frame);
