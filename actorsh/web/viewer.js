// actorsh web view: draws the current walk with canvas 2D and our own perspective projection.
// No third-party code. The server sends a "walk" event (server-sent events) for every new
// walk; the page fetches /walk.bvh, parses it and loops it. Drag to orbit, wheel to zoom.
// For tests, a JSON status is kept in <output id="status">.
"use strict";

(function () {
  // ---------------------------------------------------------------- BVH parsing

  /**
   * Parse a BVH document (any rotation order; position channels replace the OFFSET axis).
   * @param {string} text
   * @returns {{joints: Array, frameTime: number, frames: number, channels: number, data: Float64Array}}
   */
  function parseBVH(text) {
    const lines = text.split(/\r\n|\r|\n/);
    const motionAt = lines.findIndex((line) => line.trim() === "MOTION");
    if (motionAt < 0) throw new Error("BVH: no MOTION section");
    const tokens = lines.slice(0, motionAt).join("\n").replace(/[{}]/g, " $& ").split(/\s+/).filter(Boolean);
    let pos = 0;
    const next = () => {
      if (pos >= tokens.length) throw new Error("BVH: hierarchy ends early");
      return tokens[pos++];
    };
    const expect = (word) => {
      const got = next();
      if (got !== word) throw new Error(`BVH: expected ${word}, got ${got}`);
    };
    const number = () => {
      const value = Number(next());
      if (!Number.isFinite(value)) throw new Error("BVH: bad number in hierarchy");
      return value;
    };
    const joints = [];
    let channelCount = 0;
    function joint(parent) {
      const index = joints.length;
      const item = { name: next(), parent, offset: [0, 0, 0], channels: [], first: channelCount, end: null };
      joints.push(item);
      expect("{");
      for (;;) {
        const word = next();
        if (word === "}") return;
        if (word === "OFFSET") item.offset = [number(), number(), number()];
        else if (word === "CHANNELS") {
          const n = number();
          for (let k = 0; k < n; k++) item.channels.push(next());
          channelCount += n;
        } else if (word === "JOINT") joint(index);
        else if (word === "End") {
          expect("Site");
          expect("{");
          expect("OFFSET");
          item.end = [number(), number(), number()];
          expect("}");
        } else throw new Error(`BVH: unexpected ${word}`);
      }
    }
    expect("HIERARCHY");
    expect("ROOT");
    joint(-1);
    const header = (k, key) => {
      const line = (lines[k] || "").trim();
      if (!line.startsWith(key)) throw new Error(`BVH: expected ${key}`);
      return Number(line.slice(key.length));
    };
    const frames = header(motionAt + 1, "Frames:");
    const frameTime = header(motionAt + 2, "Frame Time:");
    if (!(frames >= 1) || !(frameTime > 0)) throw new Error("BVH: bad Frames or Frame Time");
    const data = new Float64Array(frames * channelCount);
    for (let f = 0; f < frames; f++) {
      const row = (lines[motionAt + 3 + f] || "").trim().split(/\s+/);
      if (row.length < channelCount) throw new Error(`BVH: frame ${f + 1} is short`);
      for (let c = 0; c < channelCount; c++) data[f * channelCount + c] = Number(row[c]);
    }
    return { joints, frameTime, frames, channels: channelCount, data };
  }

  // ---------------------------------------------------------------- 3x3 math, row-major

  function mul(a, b) {
    const out = new Array(9);
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) {
        out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
      }
    }
    return out;
  }
  function apply(m, v) {
    return [
      m[0] * v[0] + m[1] * v[1] + m[2] * v[2],
      m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
      m[6] * v[0] + m[7] * v[1] + m[8] * v[2],
    ];
  }
  function axisRotation(axis, degrees) {
    const r = (degrees * Math.PI) / 180, c = Math.cos(r), s = Math.sin(r);
    if (axis === "X") return [1, 0, 0, 0, c, -s, 0, s, c];
    if (axis === "Y") return [c, 0, s, 0, 1, 0, -s, 0, c];
    return [c, -s, 0, s, c, 0, 0, 0, 1];
  }
  const IDENTITY = [1, 0, 0, 0, 1, 0, 0, 0, 1];

  /** World positions of every joint and End Site at one frame: {joints: [[x,y,z]], ends: [[x,y,z]|null]}. */
  function pose(bvh, frame) {
    const base = frame * bvh.channels;
    const rot = [], posW = [], ends = [];
    bvh.joints.forEach((j, k) => {
      let local = IDENTITY;
      const t = j.offset.slice();
      j.channels.forEach((name, c) => {
        const value = bvh.data[base + j.first + c];
        const axis = name[0];
        if (name.endsWith("rotation")) local = mul(local, axisRotation(axis, value));
        else t["XYZ".indexOf(axis)] = value;
      });
      if (j.parent < 0) {
        rot[k] = local;
        posW[k] = t;
      } else {
        const pr = rot[j.parent], pp = posW[j.parent], moved = apply(pr, t);
        rot[k] = mul(pr, local);
        posW[k] = [pp[0] + moved[0], pp[1] + moved[1], pp[2] + moved[2]];
      }
      if (j.end) {
        const e = apply(rot[k], j.end);
        ends[k] = [posW[k][0] + e[0], posW[k][1] + e[1], posW[k][2] + e[2]];
      } else ends[k] = null;
    });
    return { joints: posW, ends };
  }

  // ---------------------------------------------------------------- camera

  const DEFAULT_VIEW = { yaw: 55, pitch: 14, distance: 430 };
  const camera = Object.assign({ target: [0, 90, 0] }, DEFAULT_VIEW);
  const FOV = (40 * Math.PI) / 180;
  const NEAR = 10;

  function cameraBasis(width, height) {
    const yaw = (camera.yaw * Math.PI) / 180, pitch = (camera.pitch * Math.PI) / 180;
    const dir = [Math.cos(pitch) * Math.sin(yaw), Math.sin(pitch), Math.cos(pitch) * Math.cos(yaw)];
    const eye = camera.target.map((v, i) => v + camera.distance * dir[i]);
    const f = dir.map((v) => -v);
    let r = [f[1] * 0 - f[2] * 1, f[2] * 0 - f[0] * 0, f[0] * 1 - f[1] * 0]; // f × up
    const rl = Math.hypot(r[0], r[1], r[2]) || 1;
    r = r.map((v) => v / rl);
    const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
    const focal = height / 2 / Math.tan(FOV / 2);
    return { eye, f, r, u, focal, cx: width / 2, cy: height / 2 };
  }
  function toView(b, p) {
    const d = [p[0] - b.eye[0], p[1] - b.eye[1], p[2] - b.eye[2]];
    return [d[0] * b.r[0] + d[1] * b.r[1] + d[2] * b.r[2], d[0] * b.u[0] + d[1] * b.u[1] + d[2] * b.u[2],
      d[0] * b.f[0] + d[1] * b.f[1] + d[2] * b.f[2]];
  }
  function toScreen(b, v) {
    return [b.cx + (b.focal * v[0]) / v[2], b.cy - (b.focal * v[1]) / v[2]];
  }
  /** Clip a view-space segment to the near plane; null when wholly behind. */
  function clip(a, c) {
    if (a[2] < NEAR && c[2] < NEAR) return null;
    if (a[2] >= NEAR && c[2] >= NEAR) return [a, c];
    const t = (NEAR - a[2]) / (c[2] - a[2]);
    const m = [a[0] + t * (c[0] - a[0]), a[1] + t * (c[1] - a[1]), NEAR];
    return a[2] < NEAR ? [m, c] : [a, m];
  }

  // ---------------------------------------------------------------- drawing

  const BACKGROUND = "#f4f1ea";
  const COLORS = { left: "#d9534f", right: "#3f7fbf", center: "#4a4a4a", head: "#e8c39e" };

  function boneStyle(name) {
    const side = name.startsWith("Left") ? "left" : name.startsWith("Right") ? "right" : "center";
    let width = 7;
    if (/Spine|Chest|Hips/.test(name)) width = 14;
    else if (/UpLeg/.test(name)) width = 11;
    else if (/Leg/.test(name)) width = 9;
    else if (/ForeArm|Hand|Toe/.test(name)) width = 5.5;
    else if (/Arm|Neck|Foot/.test(name)) width = 7;
    return { color: COLORS[side], width };
  }

  function drawGrid(ctx, b) {
    const step = 50, half = 700;
    const cx = Math.round(camera.target[0] / step) * step, cz = Math.round(camera.target[2] / step) * step;
    for (let k = -half; k <= half; k += step) {
      for (const [p, q, major] of [
        [[cx + k, 0, cz - half], [cx + k, 0, cz + half], (cx + k) % 100 === 0],
        [[cx - half, 0, cz + k], [cx + half, 0, cz + k], (cz + k) % 100 === 0],
      ]) {
        const seg = clip(toView(b, p), toView(b, q));
        if (!seg) continue;
        const s = toScreen(b, seg[0]), e = toScreen(b, seg[1]);
        ctx.strokeStyle = major ? "rgba(90, 80, 60, 0.35)" : "rgba(90, 80, 60, 0.15)";
        ctx.lineWidth = major ? 1.2 : 0.8;
        ctx.beginPath();
        ctx.moveTo(s[0], s[1]);
        ctx.lineTo(e[0], e[1]);
        ctx.stroke();
      }
    }
  }

  function segments(bvh, p) {
    const out = [];
    bvh.joints.forEach((j, k) => {
      if (j.parent >= 0) out.push({ a: p.joints[j.parent], b: p.joints[k], style: boneStyle(bvh.joints[j.parent].name), name: j.name });
      if (p.ends[k] && !/Head/.test(j.name)) out.push({ a: p.joints[k], b: p.ends[k], style: boneStyle(j.name), name: j.name });
    });
    return out;
  }

  function drawFigure(ctx, b, bvh, frame, withShadow) {
    const p = pose(bvh, frame);
    const items = [];
    for (const s of segments(bvh, p)) {
      const seg = clip(toView(b, s.a), toView(b, s.b));
      if (seg) items.push({ depth: (seg[0][2] + seg[1][2]) / 2, seg, style: s.style, shadow: [s.a, s.b] });
    }
    const head = bvh.joints.findIndex((j) => j.name === "Head");
    if (withShadow) {
      ctx.strokeStyle = "rgba(40, 30, 20, 0.13)";
      ctx.lineCap = "round";
      for (const it of items) {
        const g = clip(toView(b, [it.shadow[0][0], 0.2, it.shadow[0][2]]), toView(b, [it.shadow[1][0], 0.2, it.shadow[1][2]]));
        if (!g) continue;
        const s = toScreen(b, g[0]), e = toScreen(b, g[1]);
        ctx.lineWidth = Math.max(1, (b.focal * it.style.width) / ((g[0][2] + g[1][2]) / 2));
        ctx.beginPath();
        ctx.moveTo(s[0], s[1]);
        ctx.lineTo(e[0], e[1]);
        ctx.stroke();
      }
    }
    if (head >= 0) {
      const h = p.joints[head], e = p.ends[head] || [h[0], h[1] + 18, h[2]];
      const centre = [(h[0] + e[0]) / 2, (h[1] + e[1]) / 2, (h[2] + e[2]) / 2];
      const v = toView(b, centre);
      if (v[2] > NEAR) items.push({ depth: v[2], head: v });
    }
    items.sort((x, y) => y.depth - x.depth);
    ctx.lineCap = "round";
    for (const it of items) {
      if (it.head) {
        const c = toScreen(b, it.head), radius = (b.focal * 11) / it.head[2];
        ctx.fillStyle = COLORS.head;
        ctx.strokeStyle = COLORS.center;
        ctx.lineWidth = Math.max(1, radius * 0.12);
        ctx.beginPath();
        ctx.arc(c[0], c[1], radius, 0, 2 * Math.PI);
        ctx.fill();
        ctx.stroke();
        continue;
      }
      const s = toScreen(b, it.seg[0]), e = toScreen(b, it.seg[1]);
      ctx.strokeStyle = it.style.color;
      ctx.lineWidth = Math.max(1.5, (b.focal * it.style.width) / it.depth);
      ctx.beginPath();
      ctx.moveTo(s[0], s[1]);
      ctx.lineTo(e[0], e[1]);
      ctx.stroke();
    }
    return p;
  }

  // ---------------------------------------------------------------- state, status

  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const statusEl = document.getElementById("status");
  const state = { bvh: null, meta: null, start: 0, drawn: 0, errors: 0, connected: false, pixels: 0, figurePixels: 0 };
  window.addEventListener("error", () => { state.errors += 1; });

  function writeStatus(frame) {
    const s = {
      seq: state.meta ? state.meta.seq : 0,
      word: state.meta && state.meta.info ? state.meta.info.word || null : null,
      frames: state.bvh ? state.bvh.frames : 0,
      joints: state.bvh ? state.bvh.joints.length : 0,
      fps: state.bvh ? 1 / state.bvh.frameTime : 0,
      frame,
      drawn: state.drawn,
      pixels: state.pixels,
      figurePixels: state.figurePixels,
      yaw: camera.yaw, pitch: camera.pitch, distance: camera.distance,
      width: canvas.width, height: canvas.height,
      connected: state.connected,
      errors: state.errors,
    };
    statusEl.textContent = JSON.stringify(s);
  }

  /** Count pixels that differ from the background, and pixels of the figure alone. */
  function countPixels(frame) {
    const w = canvas.width, h = canvas.height;
    const img = ctx.getImageData(0, 0, w, h).data;
    let lit = 0;
    for (let i = 0; i < img.length; i += 4) {
      if (Math.abs(img[i] - 0xf4) + Math.abs(img[i + 1] - 0xf1) + Math.abs(img[i + 2] - 0xea) > 30) lit++;
    }
    state.pixels = lit;
    const off = document.createElement("canvas");
    off.width = w;
    off.height = h;
    const octx = off.getContext("2d");
    drawFigure(octx, cameraBasis(w, h), state.bvh, frame, false);
    const fig = octx.getImageData(0, 0, w, h).data;
    let count = 0;
    for (let i = 3; i < fig.length; i += 4) if (fig[i] > 0) count++;
    state.figurePixels = count;
  }

  function resize() {
    const ratio = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(canvas.clientWidth * ratio)), h = Math.max(1, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
  }

  function render(now) {
    resize();
    let frame = 0;
    if (state.bvh) {
      // rAF's timestamp may precede the moment the walk was loaded: clamp, never negative.
      const elapsed = Math.max(0, now - state.start) / 1000;
      frame = Math.floor(elapsed / state.bvh.frameTime) % state.bvh.frames;
      const root = pose(state.bvh, frame).joints[0];
      // Follow the walker smoothly over the ground; the grid stays put, so travel is visible.
      if (Number.isFinite(root[0]) && Number.isFinite(root[2])) {
        camera.target[0] += (root[0] - camera.target[0]) * 0.15;
        camera.target[2] += (root[2] - camera.target[2]) * 0.15;
      }
    }
    const view = cameraBasis(canvas.width, canvas.height);
    ctx.fillStyle = BACKGROUND;
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    drawGrid(ctx, view);
    if (state.bvh) {
      drawFigure(ctx, view, state.bvh, frame, true);
      state.drawn += 1;
      if (state.drawn === 2 || state.drawn % 30 === 0) countPixels(frame);
    }
    writeStatus(frame);
    window.requestAnimationFrame(render);
  }

  // ---------------------------------------------------------------- labels

  const BASIC_JA = { joy: "喜び", sad: "悲しみ", angry: "怒り", fear: "恐怖" };
  function showLabels(meta) {
    const info = (meta && meta.info) || {};
    document.getElementById("word").textContent = info.word || info.id || "—";
    const basic = info.basic ? `${BASIC_JA[info.basic] || info.basic} (${info.basic})` : "";
    document.getElementById("basic").textContent = basic;
    const parts = [];
    if (info.cluster18 !== undefined && info.cluster18 !== null) parts.push(`18: ${info.cluster18}`);
    if (info.cluster72 !== undefined && info.cluster72 !== null) parts.push(`72: ${info.cluster72}`);
    document.getElementById("cluster").textContent = parts.length ? `クラスタ cluster ${parts.join(" / ")}` : "";
    document.title = `actorsh — ${info.word || info.id || "walk"}`;
  }

  // ---------------------------------------------------------------- live updates

  let loading = Promise.resolve();
  async function loadWalk(meta) {
    const response = await fetch(`/walk.bvh?seq=${meta.seq}`, { cache: "no-store" });
    if (!response.ok) return;
    const text = await response.text();
    const served = Number(response.headers.get("X-Walk-Seq"));
    if (served && served !== meta.seq) {
      const again = await fetch("/info.json", { cache: "no-store" });
      meta = await again.json();
    }
    if (state.meta && meta.seq < state.meta.seq) return;
    const bvh = parseBVH(text);
    state.bvh = bvh;
    state.meta = meta;
    state.start = performance.now();
    state.drawn = 0;
    const root = pose(bvh, 0).joints[0];
    camera.target = [root[0], 90, root[2]];
    showLabels(meta);
  }

  function setConnected(on) {
    state.connected = on;
    const el = document.getElementById("connection");
    el.textContent = on ? "接続 connected" : "切断 — 再接続中 disconnected, retrying";
    el.classList.toggle("lost", !on);
  }

  const events = new EventSource("/events");
  events.addEventListener("open", () => setConnected(true));
  events.addEventListener("error", () => setConnected(false));
  events.addEventListener("walk", (event) => {
    const meta = JSON.parse(event.data);
    loading = loading.then(() => loadWalk(meta)).catch((err) => {
      state.errors += 1;
      console.error(`actorsh: cannot show walk ${meta.seq}: ${err.message}`);
    });
  });

  // ---------------------------------------------------------------- orbit and zoom

  let drag = null;
  canvas.addEventListener("pointerdown", (e) => {
    drag = { x: e.clientX, y: e.clientY, yaw: camera.yaw, pitch: camera.pitch };
    canvas.classList.add("dragging");
    if (canvas.setPointerCapture) {
      try { canvas.setPointerCapture(e.pointerId); } catch (_) { /* synthetic events */ }
    }
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!drag) return;
    camera.yaw = drag.yaw - (e.clientX - drag.x) * 0.4;
    camera.pitch = Math.max(-5, Math.min(85, drag.pitch + (e.clientY - drag.y) * 0.3));
  });
  const endDrag = () => { drag = null; canvas.classList.remove("dragging"); };
  canvas.addEventListener("pointerup", endDrag);
  canvas.addEventListener("pointercancel", endDrag);
  canvas.addEventListener("wheel", (e) => {
    e.preventDefault();
    camera.distance = Math.max(120, Math.min(2500, camera.distance * Math.exp(e.deltaY * 0.001)));
  }, { passive: false });
  canvas.addEventListener("dblclick", () => Object.assign(camera, DEFAULT_VIEW));

  window.actorshViewer = { parseBVH, pose, camera, state, cameraBasis, toView, toScreen, clip, drawFigure, drawGrid, BACKGROUND };
  window.requestAnimationFrame(render);
})();
