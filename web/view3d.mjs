// The 3D view: canvas 2D, orthographic. Shows the reference frame, the
// rotated frame(s), the rotation axis and the arcs the axis tips sweep.
// Every rotated point comes from the facade (Rotation.apply); the camera is
// itself a Rotation, so this file does no rotation maths: it only maps view
// coordinates to pixels (x right, y up, depth for drawing order).

const AXES = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
const NAMES = ['x', 'y', 'z'];
const STEPS = 32;

export class View3D {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {typeof import('../src/js/index.mjs').Rotation} Rotation
   * @param {(yaw: number, pitch: number) => void} onOrbit called after the user orbits
   */
  constructor(canvas, Rotation, onOrbit) {
    this.canvas = canvas;
    this.Rotation = Rotation;
    this.onOrbit = onOrbit;
    this.yaw = 30; // degrees, about the world z axis
    this.pitch = 20; // degrees above the horizon
    this.scene = { frames: [], axis: null, arcs: [] };
    this.insets = [];
    this.pending = false;
    this.#listen();
  }

  setCamera(yaw, pitch) {
    this.yaw = ((yaw % 360) + 540) % 360 - 180;
    this.pitch = Math.max(-89, Math.min(89, pitch));
    this.#camera = null;
    this.request();
  }

  /**
   * frames: [{ rotation, label, style: 'main' | 'faint' | 'result' }];
   * axis: { angle, axis } (radians) of the main rotation, or null;
   * arcs: [{ at(t) -> Rotation, style }] paths swept by the axis tips.
   */
  show(scene) {
    this.scene = scene;
    this.request();
  }

  /**
   * Small triads in the top corners, one per coordinate convention:
   * [{ role: 'from' | 'to', name, caption, axes: [[dx, dy, dz] of x, y, z] }],
   * each axis its physical direction in the view's reference triad (ros's:
   * x forward, y left, z up), so it is drawn with the same camera. [] hides them.
   */
  setInsets(insets) {
    this.insets = insets;
    this.request();
  }

  /** Draw on the next animation frame (many updates, one drawing). */
  request() {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(() => {
      this.pending = false;
      this.draw();
    });
  }

  #camera = null;
  camera() {
    // View = Rx(pitch - 90 deg) Rz(-yaw) world: z up on screen, x right at yaw 0.
    if (!this.#camera) {
      const { Rotation } = this;
      this.#camera = Rotation.fromAngleAxis(this.pitch - 90, [1, 0, 0], { degrees: true })
        .multiply(Rotation.fromAngleAxis(-this.yaw, [0, 0, 1], { degrees: true }));
    }
    return this.#camera;
  }

  draw() {
    const t0 = performance.now();
    this.#paint();
    this.canvas.dataset.drawMs = (performance.now() - t0).toFixed(3); // read by scripts/page-budget
  }

  #paint() {
    const { canvas } = this;
    const ratio = window.devicePixelRatio || 1;
    const size = canvas.clientWidth || 300;
    if (canvas.width !== Math.round(size * ratio)) {
      canvas.width = Math.round(size * ratio);
      canvas.height = Math.round(size * ratio);
    }
    const g = canvas.getContext('2d');
    if (!g) return;
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    const style = getComputedStyle(canvas);
    const color = (name, fallback) => style.getPropertyValue(name).trim() || fallback;
    const c = {
      bg: color('--view-bg', '#fff'), grid: color('--view-grid', '#ccc'), ref: color('--view-ref', '#999'),
      x: color('--view-x', '#d33'), y: color('--view-y', '#2a2'), z: color('--view-z', '#36d'),
      axis: color('--view-axis', '#a0a'), fg: color('--fg', '#000'),
    };
    g.fillStyle = c.bg;
    g.fillRect(0, 0, size, size);
    const half = size / 2;
    const scale = size * (this.insets.length ? 0.33 : 0.36); // room for the insets in the corners
    const cam = this.camera();
    const screen = ([x, y, z], k = 1) => ({ x: half + k * scale * x, y: half - k * scale * y, depth: z });

    // The unit sphere's outline and the equator, for orientation.
    g.strokeStyle = c.grid;
    g.lineWidth = 1;
    g.beginPath();
    g.arc(half, half, scale, 0, 2 * Math.PI);
    g.stroke();

    const items = [];
    const line = (a, b, stroke, width, dash, label) => items.push({ a, b, stroke, width, dash, label, depth: (a.depth + b.depth) / 2 });
    const origin = screen([0, 0, 0]);

    AXES.forEach((e, i) => line(origin, screen(cam.apply(e)), c.ref, 1.5, [4, 3], NAMES[i]));

    const { axis } = this.scene;
    if (axis) {
      const p = cam.apply(axis.axis);
      line(screen(p, -1.25), screen(p, 1.25), c.axis, 1.5, [1, 3], null);
      items.push({ arrow: screen(p, 1.25), from: origin, stroke: c.axis, depth: p[2], label: 'axis' });
    }

    for (const arc of this.scene.arcs) {
      for (let i = 0; i < 3; ++i) {
        let prev = null;
        for (let k = 0; k <= STEPS; ++k) {
          const r = arc.at(k / STEPS);
          const pt = screen(cam.multiply(r).apply(AXES[i]));
          if (prev) line(prev, pt, [c.x, c.y, c.z][i], 1, arc.style === 'faint' ? [2, 3] : [], null);
          prev = pt;
        }
      }
    }

    for (const frame of this.scene.frames) {
      const view = cam.multiply(frame.rotation);
      const width = frame.style === 'faint' ? 1.5 : 3;
      AXES.forEach((e, i) => line(origin, screen(view.apply(e)), [c.x, c.y, c.z][i], width,
        frame.style === 'faint' ? [5, 3] : [], `${NAMES[i]}${frame.label ?? '′'}`));
    }

    items.sort((p, q) => p.depth - q.depth); // far first
    g.lineCap = 'round';
    g.font = '12px system-ui, sans-serif';
    for (const it of items) {
      if (it.arrow) {
        g.fillStyle = it.stroke;
        g.beginPath();
        g.arc(it.arrow.x, it.arrow.y, 3.5, 0, 2 * Math.PI);
        g.fill();
        continue;
      }
      g.strokeStyle = it.stroke;
      g.lineWidth = it.width;
      g.setLineDash(it.dash);
      g.beginPath();
      g.moveTo(it.a.x, it.a.y);
      g.lineTo(it.b.x, it.b.y);
      g.stroke();
      if (it.label) {
        g.fillStyle = it.stroke;
        g.fillText(it.label, it.b.x + 4, it.b.y - 4);
      }
    }
    g.setLineDash([]);
    this.#paintInsets(g, size, cam, c);
  }

  /** The conventions' triads, and what was drawn as data-insets (read by the browser tests). */
  #paintInsets(g, size, cam, c) {
    const drawn = [];
    const width = Math.max(96, Math.min(124, size * 0.28));
    const radius = width * 0.3;
    const colours = [c.x, c.y, c.z];
    this.insets.forEach((inset, k) => {
      const left = k === 0 ? 4 : size - width - 4;
      const top = 4;
      const height = radius * 2 + 60;
      g.fillStyle = c.bg;
      g.strokeStyle = c.grid;
      g.lineWidth = 1;
      g.beginPath();
      g.rect(left + 0.5, top + 0.5, width - 1, height - 1);
      g.fill();
      g.stroke();
      g.fillStyle = c.fg;
      g.textAlign = 'center';
      g.textBaseline = 'alphabetic';
      g.font = 'bold 12px system-ui, sans-serif';
      g.fillText(`${inset.role} ${inset.name}`, left + width / 2, top + 14, width - 6);
      g.font = '11px system-ui, sans-serif';
      g.fillText(inset.caption, left + width / 2, top + height - 6, width - 6);
      const cx = left + width / 2;
      const cy = top + 32 + radius; // room for a letter above an axis pointing up
      const view = inset.axes.map((d) => cam.apply(d)); // x right, y up, depth
      const axes = view.map(([vx, vy, depth], i) => ({ i, vx, vy, depth })).sort((p, q) => p.depth - q.depth); // far first
      g.lineCap = 'round';
      g.font = 'bold 13px system-ui, sans-serif';
      g.textBaseline = 'middle';
      for (const { i, vx, vy } of axes) {
        const tip = { x: cx + radius * vx, y: cy - radius * vy };
        g.strokeStyle = colours[i];
        g.fillStyle = colours[i];
        g.lineWidth = 2.5;
        g.beginPath();
        g.moveTo(cx, cy);
        g.lineTo(tip.x, tip.y);
        g.stroke();
        g.beginPath();
        g.arc(tip.x, tip.y, 2.5, 0, 2 * Math.PI);
        g.fill();
        // The letter beyond the tip, or beside the centre for an axis seen end-on.
        const length = Math.hypot(vx, vy);
        const [ux, uy] = length > 0.2 ? [vx / length, vy / length] : [0.7, 0.7];
        g.fillText(NAMES[i], tip.x + 9 * ux, tip.y - 9 * uy);
      }
      g.textAlign = 'start';
      g.textBaseline = 'alphabetic';
      drawn.push({
        role: inset.role, name: inset.name, caption: inset.caption,
        axes: inset.axes.map((d, i) => ({ letter: NAMES[i], direction: d, screen: view[i].slice(0, 2) })),
      });
    });
    this.canvas.dataset.insets = JSON.stringify(drawn);
  }

  #listen() {
    const { canvas } = this;
    let drag = null;
    canvas.addEventListener('pointerdown', (e) => {
      drag = { x: e.clientX, y: e.clientY, yaw: this.yaw, pitch: this.pitch };
      canvas.setPointerCapture?.(e.pointerId);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!drag) return;
      this.setCamera(drag.yaw - (e.clientX - drag.x) * 0.5, drag.pitch + (e.clientY - drag.y) * 0.5);
    });
    const end = () => {
      if (drag) this.onOrbit(this.yaw, this.pitch);
      drag = null;
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    canvas.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 15 : 5;
      const moves = { ArrowLeft: [step, 0], ArrowRight: [-step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
      if (e.key === 'Home') {
        this.setCamera(30, 20);
      } else if (moves[e.key]) {
        this.setCamera(this.yaw + moves[e.key][0], this.pitch + moves[e.key][1]);
      } else {
        return;
      }
      e.preventDefault();
      this.onOrbit(this.yaw, this.pitch);
    });
    window.matchMedia?.('(prefers-color-scheme: dark)').addEventListener?.('change', () => this.request());
  }
}
