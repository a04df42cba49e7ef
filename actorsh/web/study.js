// actorsh study page: two walks side by side (a target and the current walk, or two walks to
// compare); keys 1 / 2 choose the walk closer to the target. Drawing reuses viewer.js
// (window.actorshViewer). The page polls /study/pair.json; for tests a JSON status is kept
// in <output id="study-status">.
"use strict";

(function () {
  const V = window.actorshViewer;
  const POLL_MS = 250;
  const sides = [1, 2].map((n) => ({
    n, canvas: document.getElementById(`side${n}`), label: document.getElementById(`label${n}`),
    bvh: null, start: 0, target: [0, 90, 0], drawn: 0,
  }));
  const status = { seq: 0, mode: "idle", frames: [0, 0], drawn: [0, 0], chosen: null, answered: null, errors: 0 };
  const statusEl = document.getElementById("study-status");
  let pair = { seq: 0, mode: "idle", token: "", labels: {}, walks: [] };
  window.addEventListener("error", () => { status.errors += 1; });

  function writeStatus() {
    status.drawn = sides.map((s) => s.drawn);
    status.frames = sides.map((s) => (s.bvh ? s.bvh.frames : 0));
    statusEl.textContent = JSON.stringify(status);
  }

  async function load(next) {
    const texts = await Promise.all(sides.map(async (side) => {
      if (!next.walks.includes(side.n)) return null;
      const response = await fetch(`/study/${side.n}.bvh?seq=${next.seq}`, { cache: "no-store" });
      return response.ok ? response.text() : null;
    }));
    sides.forEach((side, k) => {
      side.bvh = texts[k] ? V.parseBVH(texts[k]) : null;
      side.start = performance.now();
      side.drawn = 0;
      side.label.textContent = (next.labels || {})[String(side.n)] || "";
      side.canvas.parentElement.classList.remove("chosen");
      if (side.bvh) {
        const root = V.pose(side.bvh, 0).joints[0];
        side.target = [root[0], 90, root[2]];
      }
    });
    document.getElementById("prompt").textContent = next.prompt || "";
    document.getElementById("keys").hidden = next.mode !== "compare";
    pair = next;
    status.seq = next.seq;
    status.mode = next.mode;
    status.chosen = null;
    status.answered = null;
  }

  let busy = false;
  async function poll() {
    if (busy) return;
    busy = true;
    try {
      const response = await fetch("/study/pair.json", { cache: "no-store" });
      const next = await response.json();
      if (next.seq !== pair.seq) await load(next);
    } catch (err) {
      status.errors += 1;
    } finally {
      busy = false;
    }
  }

  async function choose(pick) {
    if (pair.mode !== "compare" || status.chosen !== null) return;
    status.chosen = pick;
    sides[pick - 1].canvas.parentElement.classList.add("chosen");
    const url = `/study/choice?seq=${pair.seq}&pick=${pick}&token=${encodeURIComponent(pair.token)}`;
    const response = await fetch(url, { cache: "no-store" });
    status.answered = response.ok ? (await response.json()).ok : false;
    writeStatus();
  }
  window.addEventListener("keydown", (e) => {
    if (e.key === "1" || e.key === "2") choose(Number(e.key));
  });

  function drawSide(side, now) {
    const ratio = window.devicePixelRatio || 1;
    const c = side.canvas, w = Math.max(1, Math.round(c.clientWidth * ratio)), h = Math.max(1, Math.round(c.clientHeight * ratio));
    if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
    const ctx = c.getContext("2d");
    let frame = 0;
    if (side.bvh) {
      frame = Math.floor(Math.max(0, now - side.start) / 1000 / side.bvh.frameTime) % side.bvh.frames;
      const root = V.pose(side.bvh, frame).joints[0];
      side.target[0] += (root[0] - side.target[0]) * 0.15;
      side.target[2] += (root[2] - side.target[2]) * 0.15;
    }
    V.camera.target = side.target.slice();  // viewer.js draws with one camera: aim it at this side
    const view = V.cameraBasis(c.width, c.height);
    ctx.fillStyle = V.BACKGROUND;
    ctx.fillRect(0, 0, c.width, c.height);
    V.drawGrid(ctx, view);
    if (side.bvh) {
      V.drawFigure(ctx, view, side.bvh, frame, true);
      side.drawn += 1;
    }
  }

  function render(now) {
    sides.forEach((side) => drawSide(side, now));
    writeStatus();
    window.requestAnimationFrame(render);
  }

  window.setInterval(poll, POLL_MS);
  poll();
  window.requestAnimationFrame(render);
  window.actorshStudy = { status, choose };
})();
