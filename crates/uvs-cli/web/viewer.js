// The uvs viewer: the cell in 3-D, a status strip and two plots, for a run's MCAP log (with a
// timeline) or a live run over the Foxglove WebSocket protocol. Served by `uvs-cli view`.
//
// Both sources deliver the log's messages (topic, time, JSON) to `onMessage`; a log keeps them all
// and shows the ones at the timeline's time, a live run shows the newest. `window.uvs` exposes the
// state the tests read (see docs/viewer.md).
import { THREE, OrbitControls, McapIndexedReader, zstdDecompress } from "./deps.js";

// The default view (docs/viewer.md): z up, the robot base at the origin.
export const VIEW = { position: [0.5, 2.7, 1.6], target: [0.6, -0.2, 0.4], fov: 45 };
const TOPICS = ["/scene", "/tf", "/uvs/tick", "/uvs/events", "/camera/left/image", "/camera/right/image"];
// Where each topic's messages go (a log keeps them in `log[key]`).
const KEY = {
  "/scene": "scene", "/tf": "tf", "/uvs/tick": "tick", "/uvs/events": "events",
  "/camera/left/image": "left", "/camera/right/image": "right",
};
const TICK_EVERY_S = 1 / 30; // ticks kept from a log (it has one per millisecond)
const LIVE_PLOT_S = 20; // seconds of history in the live plots

const uvs = {
  ready: false, // the first frame is drawn (a log: it is loaded)
  kind: null, // "log" | "live"
  messages: 0, // messages received (live) or read (log)
  scenes: 0, // scene updates received or read
  framesDrawn: 0,
  fps: 0,
  t: 0, // time shown (s)
  duration: 0,
  connected: false,
  errors: [],
  seek: (t) => seek(t),
  play: () => setPlaying(true),
  pause: () => setPlaying(false),
  resetView: () => resetView(),
  // The frames drawn now, by name, with their positions (base, m).
  visibleFrames: () => Object.fromEntries(Object.entries(frames).filter(([, o]) => o.visible)
    .map(([name, o]) => [name, o.position.toArray()])),
};
window.uvs = uvs;

const $ = (id) => document.getElementById(id);
const message = (text) => {
  $("message").hidden = !text;
  $("message").textContent = text || "";
};

// ---------------------------------------------------------------- 3-D scene
const canvas = $("scene");
// Multisampling halves the frame rate of a software renderer (SwiftShader: 10 against 5 fps in
// headless Chromium here); with a GPU it is kept.
function softwareRenderer() {
  const gl = document.createElement("canvas").getContext("webgl2");
  const info = gl && gl.getExtension("WEBGL_debug_renderer_info");
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : "";
  gl?.getExtension("WEBGL_lose_context")?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}
const renderer = new THREE.WebGLRenderer({ canvas, antialias: !softwareRenderer() });
renderer.setPixelRatio(1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1b1f27);
const camera = new THREE.PerspectiveCamera(VIEW.fov, 1, 0.02, 50);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, canvas);
function resetView() {
  camera.position.set(...VIEW.position);
  controls.target.set(...VIEW.target);
  controls.update();
}
resetView();
$("reset").onclick = resetView;
scene.add(new THREE.HemisphereLight(0xffffff, 0x30343c, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(2, -3, 5);
scene.add(sun);
const grid = new THREE.GridHelper(4, 20, 0x3a4250, 0x2a313c);
grid.rotation.x = Math.PI / 2; // into the xy plane
scene.add(grid);
scene.add(new THREE.AxesHelper(0.3));

const geo = {
  sphere: new THREE.SphereGeometry(0.5, 20, 14),
  cube: new THREE.BoxGeometry(1, 1, 1),
  // Foxglove's cylinders and arrows: along z and x of their pose.
  cylinder: new THREE.CylinderGeometry(0.5, 0.5, 1, 20).rotateX(Math.PI / 2),
  shaft: new THREE.CylinderGeometry(0.5, 0.5, 1, 12).rotateZ(-Math.PI / 2).translate(0.5, 0, 0),
  head: new THREE.ConeGeometry(0.5, 1, 16).rotateZ(-Math.PI / 2).translate(0.5, 0, 0),
};

function material(c) {
  return new THREE.MeshStandardMaterial({
    color: new THREE.Color(c.r, c.g, c.b), opacity: c.a, transparent: c.a < 1,
    depthWrite: c.a >= 1, roughness: 0.7, metalness: 0.05,
  });
}

function setColor(mesh, c) {
  mesh.material.color.setRGB(c.r, c.g, c.b);
  mesh.material.opacity = c.a;
  mesh.material.transparent = c.a < 1;
  mesh.material.depthWrite = c.a >= 1;
}

function setPose(obj, p) {
  obj.position.set(p.position.x, p.position.y, p.position.z);
  const o = p.orientation;
  obj.quaternion.set(o.x, o.y, o.z, o.w);
}

// A SceneEntity drawn by pools of meshes, reused from frame to frame.
class EntityView {
  constructor() {
    this.group = new THREE.Group();
    scene.add(this.group);
    this.pools = { spheres: [], cubes: [], cylinders: [], arrows: [] };
  }
  take(kind, i, make) {
    const pool = this.pools[kind];
    while (pool.length <= i) {
      const m = make();
      this.group.add(m);
      pool.push(m);
    }
    pool[i].visible = true;
    return pool[i];
  }
  update(e) {
    const solid = (kind, g) => (e[kind] || []).forEach((s, i) => {
      const m = this.take(kind, i, () => new THREE.Mesh(g, material(s.color)));
      setPose(m, s.pose);
      m.scale.set(s.size.x, s.size.y, s.size.z);
      setColor(m, s.color);
    });
    solid("spheres", geo.sphere);
    solid("cubes", geo.cube);
    solid("cylinders", geo.cylinder);
    (e.arrows || []).forEach((a, i) => {
      const g = this.take("arrows", i, () => {
        const group = new THREE.Group();
        group.add(new THREE.Mesh(geo.shaft, material(a.color)));
        group.add(new THREE.Mesh(geo.head, material(a.color)));
        return group;
      });
      setPose(g, a.pose);
      const [shaft, head] = g.children;
      shaft.scale.set(a.shaft_length, a.shaft_diameter, a.shaft_diameter);
      head.position.x = a.shaft_length;
      head.scale.set(a.head_length, a.head_diameter, a.head_diameter);
      setColor(shaft, a.color);
      setColor(head, a.color);
    });
    for (const [kind, pool] of Object.entries(this.pools)) {
      for (let i = (e[kind] || []).length; i < pool.length; i++) pool[i].visible = false;
    }
  }
}
const entities = new Map();
function showScene(update) {
  for (const e of update.entities || []) {
    let v = entities.get(e.id);
    if (!v) entities.set(e.id, (v = new EntityView()));
    v.update(e);
  }
  for (const d of update.deletions || []) {
    const v = entities.get(d.id);
    if (v) v.group.visible = false;
  }
}

// Camera frusta (optical frame: z forward, x right, y down; a nominal 60° × 45° field, 0.3 m
// deep) and the end-effector marker, placed by /tf.
function frustum(color) {
  const d = 0.3, w = d * Math.tan((30 * Math.PI) / 180), h = d * Math.tan((22.5 * Math.PI) / 180);
  const c = [[-w, -h, d], [w, -h, d], [w, h, d], [-w, h, d]];
  const pts = [];
  for (let i = 0; i < 4; i++) pts.push([0, 0, 0], c[i], c[i], c[(i + 1) % 4]);
  const g = new THREE.BufferGeometry().setFromPoints(pts.map((p) => new THREE.Vector3(...p)));
  const lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color }));
  lines.add(new THREE.AxesHelper(0.08));
  lines.visible = false;
  scene.add(lines);
  return lines;
}
const frames = {
  camera_left: frustum(0xffffff),
  camera_right: frustum(0xffffff),
  camera_left_estimate: frustum(0x37d6ff),
  camera_right_estimate: frustum(0x37d6ff),
  // The last estimate while there is none (a recalibration after the rig moved): where the
  // controller believed the cameras were, beside where they are now.
  camera_left_last: frustum(0x8a6fbf),
  camera_right_last: frustum(0x8a6fbf),
};
const LAST = { camera_left_estimate: "camera_left_last", camera_right_estimate: "camera_right_last" };
// Carry the last estimate's transforms into the /tf messages that have none (`tf.last`).
function carryEstimate() {
  let last = null;
  return (tf) => {
    const est = (tf.transforms || []).filter((f) => f.child_frame_id in LAST);
    if (est.length) last = est;
    else if (last) tf.last = last;
    return tf;
  };
}
const marker = new THREE.Mesh(
  new THREE.BoxGeometry(0.05, 0.05, 0.004),
  new THREE.MeshStandardMaterial({ color: 0xf4f4f4 }),
);
marker.visible = false;
scene.add(marker);
frames.flange = marker;
function showTf(tf) {
  const seen = new Set();
  const place = (name, f) => {
    const obj = frames[name];
    if (!obj) return;
    obj.position.set(f.translation.x, f.translation.y, f.translation.z);
    obj.quaternion.set(f.rotation.x, f.rotation.y, f.rotation.z, f.rotation.w);
    obj.visible = true;
    seen.add(name);
  };
  for (const f of tf.transforms || []) place(f.child_frame_id, f);
  for (const f of tf.last || []) place(LAST[f.child_frame_id], f);
  // An estimate that is gone (recalibrating from scratch) is not drawn where it was.
  for (const [name, obj] of Object.entries(frames)) if (!seen.has(name)) obj.visible = false;
}

// ---------------------------------------------------------------- status strip and plots
const fmt = (x, digits, unit) => (x == null || !Number.isFinite(x) ? "–" : x.toFixed(digits) + unit);
function rigError(tick) {
  const a = tick.rig_true, b = tick.rig_estimate;
  if (!a || !b) return null;
  const d = Math.hypot(a.position.x - b.position.x, a.position.y - b.position.y, a.position.z - b.position.z);
  const qa = a.orientation, qb = b.orientation;
  const dot = Math.abs(qa.x * qb.x + qa.y * qb.y + qa.z * qb.z + qa.w * qb.w);
  return { mm: d * 1000, deg: (2 * Math.acos(Math.min(1, dot)) * 180) / Math.PI };
}
// The estimate's 1-σ: the largest of the camera position's (mm) and the rotation's (deg) about
// the base axes.
function uncertainty(c) {
  const most = (v) => (v ? Math.max(...v.map((x) => (x == null ? Infinity : x))) : null);
  const mm = most(c.base_T_cam_std_mm), deg = most(c.base_T_cam_std_deg);
  return mm == null ? "–" : `${fmt(mm, 1, " mm")}, ${fmt(deg, 2, "°")}`;
}
function trackingError(tick) {
  if (!tick.goal || tick.mode !== "tracking") return null;
  const p = tick.flange.position, g = tick.goal;
  return Math.hypot(p.x - g[0], p.y - g[1], p.z - g[2]) * 1000;
}
function showStatus(tick) {
  const c = tick.controller || {};
  const rig = rigError(tick);
  const human = tick.min_human_m;
  const shortfall = c.separation_shortfall_m;
  const modeClass = tick.mode === "stopped" || tick.mode === "fault" ? "bad" : tick.mode === "tracking" ? "ok" : "warn";
  const calClass = tick.calibration === "calibrated" ? "ok" : tick.calibration === "suspect" ? "bad" : "warn";
  const lines = [
    `t ${tick.t_s.toFixed(2)} s   ${uvs.kind === "live" ? (uvs.connected ? "live" : "live · disconnected") : "log"}`,
    `mode         <b class="${modeClass}">${tick.mode}</b>`,
    `calibration  <b class="${calClass}">${tick.calibration}</b>  (${c.pairs ?? "–"} pairs)`,
    `  1-σ        ${uncertainty(c)}`,
    `rig estimate ${rig ? `${rig.mm.toFixed(1)} mm, ${rig.deg.toFixed(2)}° off the truth` : "–"}`,
    `human        ${fmt(human, 3, " m")}${shortfall != null && shortfall > 0 ? ` <b class="bad">inside the protective separation by ${(shortfall * 1000).toFixed(0)} mm</b>` : ""}`,
    `tracking     ${fmt(trackingError(tick), 1, " mm")} (flange to goal)`,
  ];
  if (c.calibration_stall) lines.push(`<b class="warn">calibration unfinished: ${c.calibration_stall}</b>`);
  if (c.fault) lines.push(`<b class="bad">fault: ${c.fault}</b>`);
  if (c.halt) lines.push(`<b class="bad">halt: ${c.halt}</b>`);
  $("status").innerHTML = lines.join("\n");
}

// A small line plot of one series; `cursor` marks the time shown.
function plot(canvasId, title, series, t0, t1, cursor, yMax) {
  const cv = $(canvasId), g = cv.getContext("2d"), W = cv.width, H = cv.height;
  g.fillStyle = "#14181f"; g.fillRect(0, 0, W, H);
  g.fillStyle = "#9aa4b2"; g.font = "22px monospace"; g.fillText(title, 10, 26);
  let top = yMax;
  for (const [, y] of series) if (y != null && Number.isFinite(y)) top = Math.max(top, y);
  top = Math.min(top, yMax * 4);
  g.fillText(top.toPrecision(3), W - 90, 26);
  const X = (t) => ((t - t0) / Math.max(1e-9, t1 - t0)) * (W - 20) + 10;
  const Y = (y) => H - 8 - (Math.min(y, top) / top) * (H - 40);
  g.strokeStyle = "#58a6ff"; g.lineWidth = 2; g.beginPath();
  let pen = false;
  for (const [t, y] of series) {
    if (y == null || !Number.isFinite(y) || t < t0) { pen = false; continue; }
    if (pen) g.lineTo(X(t), Y(y)); else g.moveTo(X(t), Y(y));
    pen = true;
  }
  g.stroke();
  if (cursor != null) {
    g.strokeStyle = "#e3b341"; g.beginPath(); g.moveTo(X(cursor), 32); g.lineTo(X(cursor), H); g.stroke();
  }
}
const errorSeries = [], humanSeries = [];
function pushSeries(tick) {
  errorSeries.push([tick.t_s, trackingError(tick)]);
  humanSeries.push([tick.t_s, tick.min_human_m]);
}
function drawPlots(t) {
  const [t0, t1] = uvs.kind === "live" ? [Math.max(0, t - LIVE_PLOT_S), Math.max(t, LIVE_PLOT_S)] : [0, uvs.duration];
  const cursor = uvs.kind === "live" ? null : t;
  plot("plot-error", "tracking error (mm)", errorSeries, t0, t1, cursor, 50);
  plot("plot-human", "min human distance (m)", humanSeries, t0, t1, cursor, 1);
}
function trimLive(t) {
  for (const s of [errorSeries, humanSeries]) {
    let n = 0;
    while (n < s.length && s[n][0] < t - LIVE_PLOT_S) n++;
    if (n) s.splice(0, n);
  }
}

// Camera images (rendered mode: foxglove.CompressedImage, JPEG in base64).
function showImage(key, msg) {
  const img = $(`image-${key}`);
  img.src = `data:image/${msg.format || "jpeg"};base64,${msg.data}`;
  $("images").hidden = false;
}

// Apply one message of `key` (the newest of a live run, or the one at the timeline's time).
function show(key, msg) {
  if (key === "scene") showScene(msg);
  else if (key === "tf") showTf(msg);
  else if (key === "tick") showStatus(msg);
  else if (key === "left" || key === "right") showImage(key, msg);
}

// ---------------------------------------------------------------- a log: load, timeline
const log = { scene: [], tf: [], tick: [], events: [], left: [], right: [] };
const SHOWN = ["scene", "tf", "tick", "left", "right"];
let playing = false, speed = 1;
const shown = Object.fromEntries(SHOWN.map((k) => [k, -1]));

function lastAtOrBefore(list, t) {
  let lo = 0, hi = list.length - 1, best = -1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    if (list[mid].t <= t) { best = mid; lo = mid + 1; } else hi = mid - 1;
  }
  return best;
}
function seek(t) {
  uvs.t = Math.min(Math.max(0, Number(t)), uvs.duration);
  $("slider").value = String(uvs.t);
  $("clock").textContent = `${uvs.t.toFixed(2)} / ${uvs.duration.toFixed(1)} s`;
  for (const k of SHOWN) {
    const i = lastAtOrBefore(log[k], uvs.t);
    if (i < 0 || i === shown[k]) continue;
    shown[k] = i;
    show(k, log[k][i].msg);
  }
  drawPlots(uvs.t);
}
function setPlaying(on) {
  playing = on && uvs.duration > 0;
  if (playing && uvs.t >= uvs.duration) seek(0);
  $("play").textContent = playing ? "pause" : "play";
}
const EVENT_COLORS = {
  mode: "#e3b341", calibration: "#7ee787", rig_move_started: "#ff7b72", rig_move_ended: "#ff7b72",
  calibration_stalled: "#ffa657", protective_entered: "#d2a8ff", contact: "#f85149",
};
function drawMarks() {
  const marks = $("marks");
  marks.innerHTML = "";
  for (const e of log.events) {
    const color = EVENT_COLORS[e.msg.kind];
    if (!color || uvs.duration <= 0) continue;
    const i = document.createElement("i");
    i.style.left = `${(100 * e.t) / uvs.duration}%`;
    i.style.background = color;
    const detail = e.msg.to ? ` → ${e.msg.to}` : e.msg.reason ? `: ${e.msg.reason}` : e.msg.part ? `: ${e.msg.part}` : "";
    i.title = `${e.t.toFixed(2)} s: ${e.msg.kind}${detail}`;
    marks.appendChild(i);
  }
}

async function loadLog(source) {
  uvs.kind = "log";
  message(`loading ${source.name}…`);
  const response = await fetch(source.url);
  if (!response.ok) throw new Error(`${source.url}: HTTP ${response.status}`);
  const bytes = new Uint8Array(await response.arrayBuffer());
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({
    readable,
    decompressHandlers: { zstd: (data, size) => zstdDecompress(data, new Uint8Array(Number(size))) },
  });
  const decoder = new TextDecoder();
  const carry = carryEstimate();
  let nextTick = -Infinity;
  for await (const m of reader.readMessages({ topics: TOPICS })) {
    const topic = reader.channelsById.get(m.channelId).topic;
    const t = Number(m.logTime) / 1e9;
    uvs.messages++;
    if (topic === "/uvs/tick") {
      if (t < nextTick) continue;
      nextTick = t + TICK_EVERY_S;
    }
    const key = KEY[topic];
    let msg = JSON.parse(decoder.decode(m.data));
    if (key === "tf") msg = carry(msg);
    log[key].push({ t, msg });
    if (key === "scene") uvs.scenes++;
    if (key === "tick") pushSeries(msg);
  }
  if (!log.scene.length) throw new Error(`${source.name}: no /scene messages`);
  uvs.duration = Math.max(...SHOWN.map((k) => (log[k].length ? log[k][log[k].length - 1].t : 0)));
  $("slider").max = String(uvs.duration);
  $("timeline").hidden = false;
  drawMarks();
  $("slider").addEventListener("input", (e) => seek(e.target.value));
  $("play").onclick = () => setPlaying(!playing);
  $("speed").onchange = (e) => { speed = Number(e.target.value); };
  message("");
  seek(0);
}

// ---------------------------------------------------------------- live: Foxglove WebSocket
function connectLive(source) {
  uvs.kind = "live";
  message(`connecting to ${source.url}…`);
  const ws = new WebSocket(source.url, ["foxglove.sdk.v1"]);
  ws.binaryType = "arraybuffer";
  const topicOfSubscription = new Map();
  const decoder = new TextDecoder();
  const carry = carryEstimate();
  let nextSubscription = 1;
  let latest = {};
  ws.onopen = () => { uvs.connected = true; message("waiting for the run…"); };
  ws.onclose = () => { uvs.connected = false; message(uvs.scenes ? "" : `${source.url}: closed`); };
  ws.onerror = () => uvs.errors.push(`websocket ${source.url}: error`);
  ws.onmessage = (event) => {
    if (typeof event.data === "string") {
      const op = JSON.parse(event.data);
      if (op.op === "advertise") {
        const subscriptions = [];
        for (const c of op.channels) {
          if (!TOPICS.includes(c.topic) || c.encoding !== "json") continue;
          const id = nextSubscription++;
          topicOfSubscription.set(id, c.topic);
          subscriptions.push({ id, channelId: c.id });
        }
        if (subscriptions.length) ws.send(JSON.stringify({ op: "subscribe", subscriptions }));
      } else if (op.op === "unadvertise") {
        // The server forgets the channels; their subscriptions lapse with them.
      }
      return;
    }
    const view = new DataView(event.data);
    if (view.getUint8(0) !== 1) return; // messageData only
    const topic = topicOfSubscription.get(view.getUint32(1, true));
    if (!topic) return;
    const key = KEY[topic];
    let msg = JSON.parse(decoder.decode(new Uint8Array(event.data, 13)));
    if (key === "tf") msg = carry(msg);
    uvs.messages++;
    if (key === "scene") uvs.scenes++;
    if (key === "tick") pushSeries(msg);
    if (key !== "events") latest[key] = msg;
  };
  // Applied once per drawn frame: a burst of messages costs one update.
  return () => {
    if (latest.scene) message("");
    for (const [key, msg] of Object.entries(latest)) show(key, msg);
    if (latest.tick) {
      uvs.t = latest.tick.t_s;
      trimLive(uvs.t);
      drawPlots(uvs.t);
    }
    latest = {};
  };
}

// ---------------------------------------------------------------- the loop
function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) {
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
  }
}
let liveUpdate = null, last = performance.now(), fpsWindow = { t: last, frames: 0 };
function frame(now) {
  // The frame's real duration, so that playback keeps the wall clock at a low frame rate too;
  // capped at 0.25 s, so that a page that was hidden does not jump.
  const dt = Math.min(0.25, (now - last) / 1000);
  last = now;
  if (playing) {
    seek(uvs.t + dt * speed);
    if (uvs.t >= uvs.duration) setPlaying(false);
  }
  if (liveUpdate) liveUpdate();
  resize();
  controls.update();
  renderer.render(scene, camera);
  uvs.framesDrawn++;
  fpsWindow.frames++;
  if (now - fpsWindow.t >= 1000) {
    uvs.fps = (fpsWindow.frames * 1000) / (now - fpsWindow.t);
    fpsWindow = { t: now, frames: 0 };
  }
  if (!uvs.ready && (uvs.kind === "log" ? uvs.duration > 0 : uvs.scenes > 0)) uvs.ready = true;
  requestAnimationFrame(frame);
}

async function main() {
  const source = await (await fetch("/source.json")).json();
  if (source.kind === "log") await loadLog(source);
  else liveUpdate = connectLive(source);
  requestAnimationFrame(frame);
}
main().catch((e) => {
  uvs.errors.push(String(e));
  message(`cannot show it: ${e.message || e}`);
  console.error(e);
});
