// The batch benchmark (run by ./scripts/bench): eight end-to-end tasks,
// typed array in, typed array out, the same inputs for every contestant, in
// one process and one sitting.
//
// Contestants: rotcalc with HeapArrays in and out (convert, and a
// RotationArray made beforehand for apply and slerp: the data stays in WASM
// memory); rotcalc's convert on plain Float64Arrays; RotationArray built
// from plain arrays and exported (two passes, the older path, the reference
// for the checks); the single-value Rotation API in a
// loop; three.js and gl-matrix loops written the fast way (objects reused,
// no allocation per element); the same C++ kernels compiled natively
// (build/bench/rotcalc_bench_native, reading the inputs this script writes,
// run task by task just before that task's JS contestants, so that all meet
// about the same machine load).
// Each prints ns per rotation: the median of REPS timed runs after WARM
// warm-up runs, the contestants interleaved run by run, gc() (node
// --expose-gc) before each run so one contestant's garbage is not collected
// in another's time. Every output is checked against RotationArray's (as
// rotation matrices, so sign and range conventions do not matter).
//
//   node --expose-gc bench/bench.mjs [--quick] [--sizes 1e5,1e6] [--tasks q2m,m2q] [--native <binary>]
// --tasks runs only the tasks named (ids: q2m m2q m2euler exp log apply1
// applyN slerp) and skips the single-conversion, breakdown and heap checks:
// for measuring a kernel while working on it.
import { execFileSync } from 'node:child_process';
import { cpus, loadavg } from 'node:os';
import { existsSync, mkdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { performance } from 'node:perf_hooks';
import { Euler, Matrix4, Quaternion, Vector3, Vector4 } from 'three';
import glMatrix from 'gl-matrix';
import createRotcalcModule from '../dist/rotcalc_wasm.mjs';
import { init } from '../src/js/index.mjs';

const { quat, mat3, vec3 } = glMatrix;
const root = fileURLToPath(new URL('..', import.meta.url));
const args = process.argv.slice(2);
const quick = args.includes('--quick');
const nativeArg = args.indexOf('--native');
const nativeBinary = nativeArg >= 0 ? args[nativeArg + 1] : `${root}build/bench/rotcalc_bench_native`;

const sizesArg = args.indexOf('--sizes'); // e.g. --sizes 1e5,1e6
const SIZES = sizesArg >= 0 ? args[sizesArg + 1].split(',').map(Number) : quick ? [1e4] : [1e5, 1e6];
const tasksArg = args.indexOf('--tasks');
const ONLY = tasksArg >= 0 ? new Set(args[tasksArg + 1].split(',')) : null;
const REPS = quick ? 3 : 9;
const WARM = quick ? 1 : 2;
const HEAP_N = quick ? 1e5 : 1e7;
const SINGLE_N = quick ? 1e4 : 1e5;
const gc = globalThis.gc ?? (() => {});

const { Rotation, RotationArray, memory, convert } = await init();
const raw = await createRotcalcModule(); // the bare module, for the WASM-store copy floor
const heapAtStart = memory.byteLength;

// ---------------------------------------------------------------- inputs

/** mulberry32: reproducible uniform numbers in [0, 1). */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** N rotations (canonical unit quaternions), their matrices and rotation vectors, N vectors. */
/** count uniform numbers in [-1, 1). */
function uniformArray(count, next) {
  const a = new Float64Array(count);
  for (let i = 0; i < count; ++i) a[i] = 2 * next() - 1;
  return a;
}

function inputs(n, seed) {
  const next = random(seed);
  const uniform = (count) => uniformArray(count, next);
  const q = convert('quaternion', uniform(4 * n), 'quaternion'); // [w, x, y, z], unit, canonical
  return {
    q,
    q2: convert('quaternion', uniform(4 * n), 'quaternion'),
    m: convert('quaternion', q, 'matrix'), // row-major
    e: convert('quaternion', q, 'rotationVector'),
    v: uniform(3 * n),
  };
}

// ---------------------------------------------------------------- tasks
// Each: the output's numbers per rotation, how to read an output as rotation
// matrices for the check (or null: compare the numbers), and per contestant
// a function (inputs, out) writing into out.

const T = 0.3;
const asMatrices = {
  matrices: (out) => out,
  quaternions: (out) => convert('quaternion', out, 'matrix'),
  euler: (out) => convert('euler:ZYX', out, 'matrix'),
  rotationVectors: (out) => convert('rotationVector', out, 'matrix'),
  vectors: null,
};

// three.js and gl-matrix objects, reused across elements.
const tq = new Quaternion(), tq2 = new Quaternion(), tm = new Matrix4(), te = new Euler(), tv = new Vector3(),
  tv4 = new Vector4(), taxis = new Vector3();
const gq = new Float64Array(4), gq2 = new Float64Array(4), gm = new Float64Array(9), gv = new Float64Array(3),
  gaxis = new Float64Array(3);
// Plain reused arrays for the single-value API.
const p4 = [0, 0, 0, 0], p9 = [0, 0, 0, 0, 0, 0, 0, 0, 0], p3 = [0, 0, 0];

/** A row-major 3x3 at m[o] into three.js's column-major Matrix4 (only the 3x3 block is read). */
function loadThreeMatrix(m, o) {
  const e = tm.elements;
  e[0] = m[o]; e[4] = m[o + 1]; e[8] = m[o + 2];
  e[1] = m[o + 3]; e[5] = m[o + 4]; e[9] = m[o + 5];
  e[2] = m[o + 6]; e[6] = m[o + 7]; e[10] = m[o + 8];
}
function storeThreeMatrix(out, o) {
  const e = tm.elements;
  out[o] = e[0]; out[o + 1] = e[4]; out[o + 2] = e[8];
  out[o + 3] = e[1]; out[o + 4] = e[5]; out[o + 5] = e[9];
  out[o + 6] = e[2]; out[o + 7] = e[6]; out[o + 8] = e[10];
}
/** gl-matrix mat3 is column-major. */
function loadGlMatrix(m, o) {
  gm[0] = m[o]; gm[3] = m[o + 1]; gm[6] = m[o + 2];
  gm[1] = m[o + 3]; gm[4] = m[o + 4]; gm[7] = m[o + 5];
  gm[2] = m[o + 6]; gm[5] = m[o + 7]; gm[8] = m[o + 8];
}
function storeGlMatrix(out, o) {
  out[o] = gm[0]; out[o + 1] = gm[3]; out[o + 2] = gm[6];
  out[o + 3] = gm[1]; out[o + 4] = gm[4]; out[o + 5] = gm[7];
  out[o + 6] = gm[2]; out[o + 7] = gm[5]; out[o + 8] = gm[8];
}
function storeNested(out, o, rows) {
  const [a, b, c] = rows;
  out[o] = a[0]; out[o + 1] = a[1]; out[o + 2] = a[2];
  out[o + 3] = b[0]; out[o + 4] = b[1]; out[o + 5] = b[2];
  out[o + 6] = c[0]; out[o + 7] = c[1]; out[o + 8] = c[2];
}
function fill(p, src, o) {
  for (let k = 0; k < p.length; ++k) p[k] = src[o + k];
  return p;
}

const ALL_TASKS = [
  {
    id: 'q2m', moved: 4 + 9, title: '1. quaternions -> matrices', width: 9, check: asMatrices.matrices,
    heap: ({ h }, out) => convert('quaternion', h.q, 'matrix', out),
    convert: ({ q }, out) => convert('quaternion', q, 'matrix', out),
    RotationArray: ({ q }, out) => once(RotationArray.fromQuaternions(q), (rs) => rs.toMatrices(out)),
    Rotation: ({ q }, out) => {
      for (let i = 0, n = q.length / 4; i < n; ++i) storeNested(out, 9 * i, Rotation.fromQuaternion(fill(p4, q, 4 * i)).toMatrix());
    },
    three: ({ q }, out) => {
      for (let i = 0, n = q.length / 4; i < n; ++i) {
        const o = 4 * i;
        tq.set(q[o + 1], q[o + 2], q[o + 3], q[o]);
        tm.makeRotationFromQuaternion(tq);
        storeThreeMatrix(out, 9 * i);
      }
    },
    glMatrix: ({ q }, out) => {
      for (let i = 0, n = q.length / 4; i < n; ++i) {
        const o = 4 * i;
        gq[0] = q[o + 1]; gq[1] = q[o + 2]; gq[2] = q[o + 3]; gq[3] = q[o];
        mat3.fromQuat(gm, gq);
        storeGlMatrix(out, 9 * i);
      }
    },
  },
  {
    id: 'm2q', moved: 9 + 4, title: '2. matrices -> quaternions', width: 4, check: asMatrices.quaternions,
    heap: ({ h }, out) => convert('matrix', h.m, 'quaternion', out),
    convert: ({ m }, out) => convert('matrix', m, 'quaternion', out),
    RotationArray: ({ m }, out) => once(RotationArray.fromMatrices(m), (rs) => rs.toQuaternions(out)),
    Rotation: ({ m }, out) => {
      for (let i = 0, n = m.length / 9; i < n; ++i) out.set(Rotation.fromMatrix(fill(p9, m, 9 * i)).toQuaternion(), 4 * i);
    },
    three: ({ m }, out) => {
      for (let i = 0, n = m.length / 9; i < n; ++i) {
        loadThreeMatrix(m, 9 * i);
        tq.setFromRotationMatrix(tm);
        const o = 4 * i;
        out[o] = tq.w; out[o + 1] = tq.x; out[o + 2] = tq.y; out[o + 3] = tq.z;
      }
    },
    glMatrix: ({ m }, out) => {
      for (let i = 0, n = m.length / 9; i < n; ++i) {
        loadGlMatrix(m, 9 * i);
        quat.fromMat3(gq, gm);
        const o = 4 * i;
        out[o] = gq[3]; out[o + 1] = gq[0]; out[o + 2] = gq[1]; out[o + 3] = gq[2];
      }
    },
  },
  {
    id: 'm2euler', moved: 9 + 3, title: "3. matrices -> Euler 'ZYX'", width: 3, check: asMatrices.euler,
    heap: ({ h }, out) => convert('matrix', h.m, 'euler:ZYX', out),
    convert: ({ m }, out) => convert('matrix', m, 'euler:ZYX', out),
    RotationArray: ({ m }, out) => once(RotationArray.fromMatrices(m), (rs) => rs.toEuler('ZYX', out)),
    Rotation: ({ m }, out) => {
      for (let i = 0, n = m.length / 9; i < n; ++i) out.set(Rotation.fromMatrix(fill(p9, m, 9 * i)).toEuler('ZYX').angles, 3 * i);
    },
    three: ({ m }, out) => {
      // three.js 'ZYX' is R = Rz Ry Rx (intrinsic); its Euler holds the angles about x, y, z.
      for (let i = 0, n = m.length / 9; i < n; ++i) {
        loadThreeMatrix(m, 9 * i);
        te.setFromRotationMatrix(tm, 'ZYX');
        const o = 3 * i;
        out[o] = te.z; out[o + 1] = te.y; out[o + 2] = te.x;
      }
    },
    glMatrix: null, // gl-matrix has no Euler extraction
  },
  {
    id: 'exp', moved: 3 + 9, title: '4. rotation vectors -> matrices (exp)', width: 9, check: asMatrices.matrices,
    heap: ({ h }, out) => convert('rotationVector', h.e, 'matrix', out),
    convert: ({ e }, out) => convert('rotationVector', e, 'matrix', out),
    RotationArray: ({ e }, out) => once(RotationArray.fromRotationVectors(e), (rs) => rs.toMatrices(out)),
    Rotation: ({ e }, out) => {
      for (let i = 0, n = e.length / 3; i < n; ++i) storeNested(out, 9 * i, Rotation.fromRotationVector(fill(p3, e, 3 * i)).toMatrix());
    },
    three: ({ e }, out) => {
      for (let i = 0, n = e.length / 3; i < n; ++i) {
        const o = 3 * i, x = e[o], y = e[o + 1], z = e[o + 2];
        const angle = Math.sqrt(x * x + y * y + z * z);
        if (angle === 0) tm.identity();
        else tm.makeRotationAxis(taxis.set(x / angle, y / angle, z / angle), angle);
        storeThreeMatrix(out, 9 * i);
      }
    },
    glMatrix: ({ e }, out) => {
      for (let i = 0, n = e.length / 3; i < n; ++i) {
        const o = 3 * i, x = e[o], y = e[o + 1], z = e[o + 2];
        const angle = Math.sqrt(x * x + y * y + z * z);
        if (angle === 0) { gaxis[0] = 1; gaxis[1] = 0; gaxis[2] = 0; } else { gaxis[0] = x / angle; gaxis[1] = y / angle; gaxis[2] = z / angle; }
        quat.setAxisAngle(gq, gaxis, angle);
        mat3.fromQuat(gm, gq);
        storeGlMatrix(out, 9 * i);
      }
    },
  },
  {
    id: 'log', moved: 9 + 3, title: '5. matrices -> rotation vectors (log)', width: 3, check: asMatrices.rotationVectors,
    heap: ({ h }, out) => convert('matrix', h.m, 'rotationVector', out),
    convert: ({ m }, out) => convert('matrix', m, 'rotationVector', out),
    RotationArray: ({ m }, out) => once(RotationArray.fromMatrices(m), (rs) => rs.toRotationVectors(out)),
    Rotation: ({ m }, out) => {
      for (let i = 0, n = m.length / 9; i < n; ++i) out.set(Rotation.fromMatrix(fill(p9, m, 9 * i)).toRotationVector(), 3 * i);
    },
    three: ({ m }, out) => {
      for (let i = 0, n = m.length / 9; i < n; ++i) {
        loadThreeMatrix(m, 9 * i);
        tv4.setAxisAngleFromRotationMatrix(tm);
        const o = 3 * i;
        out[o] = tv4.x * tv4.w; out[o + 1] = tv4.y * tv4.w; out[o + 2] = tv4.z * tv4.w;
      }
    },
    glMatrix: ({ m }, out) => {
      for (let i = 0, n = m.length / 9; i < n; ++i) {
        loadGlMatrix(m, 9 * i);
        quat.fromMat3(gq, gm);
        const angle = quat.getAxisAngle(gaxis, gq);
        const o = 3 * i;
        out[o] = gaxis[0] * angle; out[o + 1] = gaxis[1] * angle; out[o + 2] = gaxis[2] * angle;
      }
    },
  },
  {
    id: 'apply1', moved: 3 + 3, title: '6. one rotation applied to N vectors', width: 3, check: asMatrices.vectors,
    heap: ({ h }, out) => h.one.apply(h.v, out),
    convert: ({ h, v }, out) => h.one.apply(v, out), // plain vectors in and out
    RotationArray: ({ q, v }, out) => once(RotationArray.fromQuaternions(q.subarray(0, 4)), (rs) => rs.apply(v, out)),
    Rotation: ({ q, v }, out) => {
      const r = Rotation.fromQuaternion(fill(p4, q, 0));
      for (let i = 0, n = v.length / 3; i < n; ++i) out.set(r.apply(fill(p3, v, 3 * i)), 3 * i);
    },
    three: ({ q, v }, out) => {
      tq.set(q[1], q[2], q[3], q[0]);
      for (let i = 0, n = v.length / 3; i < n; ++i) {
        const o = 3 * i;
        tv.set(v[o], v[o + 1], v[o + 2]).applyQuaternion(tq);
        out[o] = tv.x; out[o + 1] = tv.y; out[o + 2] = tv.z;
      }
    },
    glMatrix: ({ q, v }, out) => {
      gq[0] = q[1]; gq[1] = q[2]; gq[2] = q[3]; gq[3] = q[0];
      for (let i = 0, n = v.length / 3; i < n; ++i) {
        const o = 3 * i;
        gv[0] = v[o]; gv[1] = v[o + 1]; gv[2] = v[o + 2];
        vec3.transformQuat(gv, gv, gq);
        out[o] = gv[0]; out[o + 1] = gv[1]; out[o + 2] = gv[2];
      }
    },
  },
  {
    id: 'applyN', moved: 4 + 3 + 3, title: '7. N rotations, each applied to its vector', width: 3, check: asMatrices.vectors,
    heap: ({ h }, out) => h.rs.apply(h.v, out),
    convert: ({ h, v }, out) => h.rs.apply(v, out), // plain vectors in and out
    RotationArray: ({ q, v }, out) => once(RotationArray.fromQuaternions(q), (rs) => rs.apply(v, out)),
    Rotation: ({ q, v }, out) => {
      for (let i = 0, n = v.length / 3; i < n; ++i) out.set(Rotation.fromQuaternion(fill(p4, q, 4 * i)).apply(fill(p3, v, 3 * i)), 3 * i);
    },
    three: ({ q, v }, out) => {
      for (let i = 0, n = v.length / 3; i < n; ++i) {
        const o = 3 * i, p = 4 * i;
        tq.set(q[p + 1], q[p + 2], q[p + 3], q[p]);
        tv.set(v[o], v[o + 1], v[o + 2]).applyQuaternion(tq);
        out[o] = tv.x; out[o + 1] = tv.y; out[o + 2] = tv.z;
      }
    },
    glMatrix: ({ q, v }, out) => {
      for (let i = 0, n = v.length / 3; i < n; ++i) {
        const o = 3 * i, p = 4 * i;
        gq[0] = q[p + 1]; gq[1] = q[p + 2]; gq[2] = q[p + 3]; gq[3] = q[p];
        gv[0] = v[o]; gv[1] = v[o + 1]; gv[2] = v[o + 2];
        vec3.transformQuat(gv, gv, gq);
        out[o] = gv[0]; out[o + 1] = gv[1]; out[o + 2] = gv[2];
      }
    },
  },
  {
    id: 'slerp', moved: 4 + 4 + 4, title: `8. slerp of N pairs at t = ${T}`, width: 4, check: asMatrices.quaternions,
    // The result is a RotationArray in WASM memory (the previous run's is freed first).
    heap: ({ h }, out) => { out.result?.free(); out.result = h.rs.slerp(h.rs2, T); },
    convert: null, // slerp works on RotationArrays only
    RotationArray: ({ q, q2 }, out) => once(RotationArray.fromQuaternions(q), (a) =>
      once(RotationArray.fromQuaternions(q2), (b) => once(a.slerp(b, T), (s) => s.toQuaternions(out)))),
    Rotation: ({ q, q2 }, out) => {
      for (let i = 0, n = q.length / 4; i < n; ++i) {
        const a = Rotation.fromQuaternion(fill(p4, q, 4 * i));
        const s = a.slerp(Rotation.fromQuaternion(fill(p4, q2, 4 * i)), T).toQuaternion();
        out[4 * i] = s[0]; out[4 * i + 1] = s[1]; out[4 * i + 2] = s[2]; out[4 * i + 3] = s[3];
      }
    },
    three: ({ q, q2 }, out) => {
      for (let i = 0, n = q.length / 4; i < n; ++i) {
        const o = 4 * i;
        tq.set(q[o + 1], q[o + 2], q[o + 3], q[o]);
        tq2.set(q2[o + 1], q2[o + 2], q2[o + 3], q2[o]);
        tq.slerp(tq2, T);
        out[o] = tq.w; out[o + 1] = tq.x; out[o + 2] = tq.y; out[o + 3] = tq.z;
      }
    },
    glMatrix: ({ q, q2 }, out) => {
      for (let i = 0, n = q.length / 4; i < n; ++i) {
        const o = 4 * i;
        gq[0] = q[o + 1]; gq[1] = q[o + 2]; gq[2] = q[o + 3]; gq[3] = q[o];
        gq2[0] = q2[o + 1]; gq2[1] = q2[o + 2]; gq2[2] = q2[o + 3]; gq2[3] = q2[o];
        quat.slerp(gq, gq, gq2, T);
        out[o] = gq[3]; out[o + 1] = gq[0]; out[o + 2] = gq[1]; out[o + 3] = gq[2];
      }
    },
  },
];
const TASKS = ALL_TASKS.filter((task) => !ONLY || ONLY.has(task.id));
if (ONLY && TASKS.length !== ONLY.size) throw new Error(`bench: unknown task in --tasks ${[...ONLY].join(',')}`);

/** f(rs), then rs freed: the RotationArray contestant holds nothing between runs. */
function once(rs, f) {
  try {
    return f(rs);
  } finally {
    rs.free();
  }
}

const JS_CONTESTANTS = [
  ['heap', 'rotcalc, HeapArray in and out'],
  ['convert', 'rotcalc convert, plain Float64Arrays'],
  ['RotationArray', 'RotationArray from and to plain arrays'],
  ['Rotation', 'Rotation loop (single-value API)'],
  ['three', 'three.js (fast loop)'],
  ['glMatrix', 'gl-matrix (fast loop)'],
];

// ---------------------------------------------------------------- timing

function median(values) {
  const s = [...values].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]);
}

/** Median ns per element of each function, runs interleaved. */
function measure(fns, n, warm = WARM, collect = true) {
  const names = Object.keys(fns);
  for (const name of names) for (let w = 0; w < warm; ++w) fns[name]();
  const times = Object.fromEntries(names.map((k) => [k, []]));
  for (let r = 0; r < REPS; ++r) {
    for (const name of names) {
      if (collect) gc();
      const t0 = performance.now();
      fns[name]();
      times[name].push(((performance.now() - t0) * 1e6) / n);
    }
  }
  return Object.fromEntries(names.map((k) => [k, median(times[k])]));
}

function maxAbsDiff(a, b) {
  let d = 0;
  for (let i = 0; i < a.length; ++i) d = Math.max(d, Math.abs(a[i] - b[i]));
  return d;
}

/** The native harness on one task (run just before that task's JS contestants). */
function runNative(dir, n, task) {
  if (!existsSync(nativeBinary)) return null;
  const text = execFileSync(nativeBinary, [dir, String(n), String(REPS), task], { encoding: 'utf8' });
  const [id, ns, checksum] = text.trim().split(' ');
  if (id !== task) throw new Error(`bench: the native harness answered ${JSON.stringify(text)} for ${task}`);
  return { ns: Number(ns), checksum: Number(checksum) };
}

const fmt = (x, digits = 1) => (x === undefined || x === null ? 'n/a' : x.toFixed(digits));
const pad = (s, w) => String(s).padEnd(w);
const lpad = (s, w) => String(s).padStart(w);

// ---------------------------------------------------------------- run

const wasmFile = readFileSync(`${root}dist/rotcalc_wasm.mjs`, 'utf8');
const base64 = wasmFile.match(/data:application\/octet-stream;base64,([A-Za-z0-9+/=]+)/)?.[1] ?? '';
const wasmBytes = Buffer.from(base64, 'base64').length;

console.log(`rotcalc batch benchmark${quick ? ' (--quick: small N, few repetitions; numbers are a smoke test only)' : ''}`);
console.log(`node ${process.version}; ${REPS} timed runs per contestant after ${WARM} warm-up, median; ` +
  `ns per rotation; ratio = contestant time / HeapArray time (> 1: rotcalc with HeapArrays faster)`);
console.log(`dist/rotcalc_wasm.mjs ${statSync(`${root}dist/rotcalc_wasm.mjs`).size} bytes, embedded .wasm ${wasmBytes} bytes; ` +
  `native: ${existsSync(nativeBinary) ? nativeBinary.replace(root, '') : 'not built (run ./scripts/bench)'}`);
console.log(`machine: ${cpus().length} x ${cpus()[0]?.model ?? 'unknown CPU'}; load average at start ${loadavg().map((x) => x.toFixed(2)).join(' ')} ` +
  '(other processes on the machine share its cores: numbers move with the load)');
if (!globalThis.gc) console.log('(gc() not exposed: run with node --expose-gc for steadier numbers)');

// One conversion through the facade versus three.js with fresh objects,
// measured first, while the JIT has seen nothing else (later, the
// single-value loops of every task make the facade's shared helpers
// polymorphic, and the same call measured about twice as slow).
function single() {
  const { q } = inputs(SINGLE_N, 777);
  let sink = 0;
  const fns = {
    rotcalc: () => {
      for (let i = 0; i < SINGLE_N; ++i) {
        const o = 4 * i;
        sink += Rotation.fromQuaternion([q[o], q[o + 1], q[o + 2], q[o + 3]]).toMatrix()[0][1];
      }
    },
    three: () => {
      for (let i = 0; i < SINGLE_N; ++i) {
        const o = 4 * i;
        sink += new Matrix4().makeRotationFromQuaternion(new Quaternion(q[o + 1], q[o + 2], q[o + 3], q[o])).toArray()[4];
      }
    },
  };
  // Without a forced collection before each run: after one, V8 starts
  // again from a small young generation, and these allocation-heavy loops
  // (both allocate every object afresh) measured up to twice as slow.
  const ns = measure(fns, SINGLE_N, Math.max(WARM, 5), false); // warm: until the JIT has optimised both
  const forced = measure(fns, SINGLE_N, 1, true);
  return { ...ns, forced, sink };
}
const one = ONLY ? null : single();
if (one) {
  console.log(`\n=== one conversion, fresh objects (${SINGLE_N} times)`);
  console.log(`  Rotation.fromQuaternion(q).toMatrix()                      ${fmt(one.rotcalc)} ns`);
  console.log(`  new Matrix4().makeRotationFromQuaternion(new Quaternion()).toArray()  ${fmt(one.three)} ns`);
  console.log(`  ratio rotcalc / three.js: ${(one.rotcalc / one.three).toFixed(2)}` +
    ` (with gc() forced before each run: ${fmt(one.forced.rotcalc)} / ${fmt(one.forced.three)} ns = ${(one.forced.rotcalc / one.forced.three).toFixed(2)})`);
}

/** A HeapArray holding a copy of `values`. */
function onHeap(values) {
  const h = memory.alloc(values.length);
  h.array.set(values);
  return h;
}

const results = {}; // results[n][task][contestant] = ns
const floorOf = {}; // floorOf[n][task] = ns per rotation to move its doubles at copy bandwidth
for (const n of SIZES) {
  const input = inputs(n, 12345);
  const dir = `${root}build/bench/inputs-${n}`;
  mkdirSync(dir, { recursive: true });
  for (const key of ['q', 'q2', 'm', 'e', 'v']) writeFileSync(`${dir}/${key}.f64`, new Uint8Array(input[key].buffer));
  // The HeapArray contestant's inputs, in WASM memory before the clock starts.
  const h = { q: onHeap(input.q), m: onHeap(input.m), e: onHeap(input.e), v: onHeap(input.v) };
  h.rs = RotationArray.fromQuaternions(h.q);
  h.rs2 = RotationArray.fromQuaternions(onHeap(input.q2));
  h.one = RotationArray.fromQuaternions(input.q.subarray(0, 4));
  input.h = h;
  // The copy-bandwidth floor: TypedArray.set of as many bytes as a task
  // reads and writes, timed with the task's contestants (a memmove, which
  // may write around the cache for large sizes), and the same bytes copied
  // by a WASM loop of plain loads and stores (to_quaternions of a second
  // module instance, in its memory): the floor a WASM kernel, whose every
  // store first reads its cache line, can reach.
  const most = Math.max(...TASKS.map((task) => task.moved)) / 2;
  const copyFrom = new Float64Array(most * n), copyTo = new Float64Array(most * n);
  const wasmFrom = raw.heap_alloc(most * n), wasmTo = raw.heap_alloc(most * n);
  raw.HEAPF64.fill(0.5, wasmFrom / 8, wasmFrom / 8 + most * n);
  const heapBefore = memory.byteLength;
  results[n] = {};
  floorOf[n] = {};
  console.log(`\n=== N = ${n.toExponential(0).replace('+', '')} (WASM heap ${heapBefore} bytes with the inputs)`);
  console.log(`${pad('task / contestant', 40)}${lpad('ns/rot', 9)}${lpad('ratio', 9)}   max |difference| vs RotationArray`);
  for (const task of TASKS) {
    const outs = {};
    const fns = {};
    for (const [key] of JS_CONTESTANTS) {
      if (!task[key]) continue;
      outs[key] = key !== 'heap' ? new Float64Array(task.width * n) : task.id === 'slerp' ? {} : memory.alloc(task.width * n);
      fns[key] = () => task[key](input, outs[key]);
    }
    const k = (task.moved * n) / 2; // doubles copied: read k, write k
    fns.floor = () => copyTo.set(copyFrom.subarray(0, k));
    fns.wasmFloor = () => raw.to_quaternions(wasmFrom, Math.floor(k / 4), true, wasmTo);
    const native = runNative(dir, n, task.id);
    const ns = measure(fns, n);
    if (native) ns.native = native.ns;
    results[n][task.id] = ns;
    floorOf[n][task.id] = ns.floor;
    const values = (key) => (key !== 'heap' ? outs[key] : task.id === 'slerp' ? outs.heap.result.toQuaternions() : outs.heap.array);
    const reference = outs.RotationArray;
    const referenceMatrices = task.check ? task.check(reference) : reference;
    console.log(task.title);
    for (const [key, label] of [...JS_CONTESTANTS, ['native', 'native C++ (g++ -O3 -march=native)']]) {
      if (ns[key] === undefined) {
        console.log(`  ${pad(label, 38)}${lpad('n/a', 9)}`);
        continue;
      }
      let note = '';
      if (key === 'native') {
        let sum = 0;
        for (let j = 0; j < reference.length; ++j) sum += reference[j];
        note = `checksum rel. diff ${(Math.abs(sum - native.checksum) / Math.max(1, Math.abs(sum))).toExponential(1)}`;
      } else if (key !== 'RotationArray') {
        note = maxAbsDiff(task.check ? task.check(values(key)) : values(key), referenceMatrices).toExponential(1) +
          (task.check ? ' (as matrices)' : '');
      }
      const ratio = key === 'heap' ? '' : (ns[key] / ns.heap).toFixed(2);
      console.log(`  ${pad(label, 38)}${lpad(fmt(ns[key]), 9)}${lpad(ratio, 9)}   ${note}`);
    }
    const js = Math.min(ns.three ?? Infinity, ns.glMatrix ?? Infinity);
    console.log(`  ${pad(`copy-bandwidth floor (${task.moved} doubles)`, 38)}${lpad(fmt(ns.floor, 2), 9)}` +
      `${lpad((ns.heap / ns.floor).toFixed(2), 9)}   (HeapArray time / floor)`);
    console.log(`  ${pad('  the same copied by a WASM loop', 38)}${lpad(fmt(ns.wasmFloor, 2), 9)}` +
      `${lpad((ns.heap / ns.wasmFloor).toFixed(2), 9)}   (HeapArray time / WASM-store floor)`);
    console.log(`  fastest JS library / rotcalc: HeapArray ${(js / ns.heap).toFixed(2)}` +
      (ns.convert !== undefined ? `, plain arrays ${(js / ns.convert).toFixed(2)}` : ''));
    if (outs.heap?.free) outs.heap.free();
    outs.heap?.result?.free();
  }
  for (const x of [h.q, h.m, h.e, h.v, h.rs, h.rs2, h.one]) x.free();
  raw.heap_free(wasmFrom);
  raw.heap_free(wasmTo);
  console.log(`WASM heap after N = ${n}: ${memory.byteLength} bytes (the inputs and outputs freed; memory never shrinks)`);
}

// log near pi: the JS libraries compute less (three.js's acos form, gl-matrix
// through a quaternion); their worst error on rotation vectors of angle
// pi - 10^-u, u in [1, 12] (up to the sign of the axis).
function logNearPi() {
  const n = 1e5;
  const next = random(31);
  const aa = new Float64Array(4 * n), exact = new Float64Array(3 * n);
  for (let i = 0; i < n; ++i) {
    const angle = Math.PI - 10 ** -(1 + 11 * next());
    let x = 2 * next() - 1, y = 2 * next() - 1, z = 2 * next() - 1;
    const l = Math.hypot(x, y, z);
    x /= l, y /= l, z /= l;
    aa.set([angle, x, y, z], 4 * i);
    exact.set([angle * x, angle * y, angle * z], 3 * i);
  }
  const m = convert('angleAxis', aa, 'matrix');
  const task = ALL_TASKS.find((t) => t.id === 'log');
  const worst = {};
  for (const key of ['three', 'glMatrix', 'convert']) {
    const out = new Float64Array(3 * n);
    task[key]({ m }, out);
    let w = 0;
    for (let i = 0; i < 3 * n; i += 3) {
      const d = (s) => Math.hypot(out[i] - s * exact[i], out[i + 1] - s * exact[i + 1], out[i + 2] - s * exact[i + 2]);
      w = Math.max(w, Math.min(d(1), d(-1)));
    }
    worst[key] = w;
  }
  return worst;
}
const nearPi = logNearPi();
console.log(`\n=== log near pi (angle pi - 10^-u, u in [1, 12], 1e5 rotations): worst |e - e_exact|` +
  ` three.js ${nearPi.three.toExponential(1)}, gl-matrix ${nearPi.glMatrix.toExponential(1)}, rotcalc ${nearPi.convert.toExponential(1)}`);

// Where RotationArray's time goes: the core's kernels called directly on
// data already in the WASM heap (a second instance of the module, so the
// facade's state is untouched), and the cost of moving doubles in and out.
// Each timed call gets 2048 rotations not seen by the previous ones (64
// slices in turn, copied in untimed): on one slice repeated, the branch
// predictor learns its data-dependent branches, and from_matrices measured
// 2.5x faster than on the fresh data of a real batch.
function breakdown() {
  return createRotcalcModule().then((M) => {
    const n = 2048, slices = 64;
    const base = M.scratch_address();
    const at = (k) => base + 8 * k * n; // k * n doubles in: 33 n < scratch_doubles()
    if (33 * n > M.scratch_doubles()) throw new Error('bench: breakdown regions exceed the scratch buffer');
    const h = M.HEAPF64;
    const src = inputs(slices * n, 4242);
    const regions = [['q', 0, 4], ['q2', 4, 4], ['m', 8, 9], ['e', 17, 3], ['v', 20, 3]];
    const load = (k) => {
      for (const [key, slot, width] of regions) h.set(src[key].subarray(k * n * width, (k + 1) * n * width), at(slot) / 8);
      h[at(23) / 8] = T;
    };
    const out = at(24), tmp = new Float64Array(9 * n);
    const zyx = [2, 1, 0, true];
    const kernels = {
      'from_quaternions (normalise, canonical)': () => M.from_quaternions(at(0), n, true, out),
      'to_matrices': () => M.to_matrices(at(0), n, out),
      'from_matrices (check R, Shepperd)': () => M.from_matrices(at(8), n, 1e-6, false, out, 0),
      "to_euler 'ZYX' (3 atan2)": () => M.to_euler(...zyx, at(0), n, 1, out, 0),
      'from_rotation_vectors (exp: sin, cos)': () => M.from_rotation_vectors(at(17), n, 1, out),
      'to_rotation_vectors (log: 1 atan2)': () => M.to_rotation_vectors(at(0), n, 1, out),
      'apply_checked (one rotation per vector)': () => M.apply_checked(at(0), 4, at(20), 3, n, out),
      'multiply (Hamilton product, normalise)': () => M.multiply(at(0), 4, at(4), 4, n, out),
      'slerp (kernel)': () => M.slerp(at(0), 4, at(4), 4, at(23), 0, n, out),
      'copy 9 doubles in and out (HEAPF64.set, Float64Array.set)': () => {
        h.set(src.m.subarray(0, 9 * n), at(8) / 8);
        tmp.set(h.subarray(at(8) / 8, at(8) / 8 + 9 * n));
      },
    };
    const best = {};
    load(0); // the checked kernels stop at a bad element: warm them on real data
    for (let w = 0; w < 20; ++w) for (const f of Object.values(kernels)) f();
    for (let r = 0; r < (quick ? 5 : 2 * slices + 1); ++r) {
      for (const [name, f] of Object.entries(kernels)) {
        load(r % slices);
        const t0 = performance.now();
        f();
        const t = ((performance.now() - t0) * 1e6) / n;
        (best[name] ??= []).push(t);
      }
    }
    return Object.fromEntries(Object.entries(best).map(([k, v]) => [k, median(v)]));
  });
}
const parts = ONLY ? {} : await breakdown();
console.log(`\n=== where RotationArray's time goes: core kernels on data already in the WASM heap (2048 fresh rotations per call, median)`);
for (const [name, ns] of Object.entries(parts)) console.log(`  ${pad(name, 58)}${lpad(fmt(ns, 2), 8)} ns per rotation`);

// 10^7 rotations through each kind of call: the heap must not grow.
function heapCheck() {
  const n = HEAP_N;
  const next = random(99);
  const raw = uniformArray(4 * n, next);
  const before = memory.byteLength;
  const t0 = performance.now();
  const m = convert('quaternion', raw, 'matrix');
  const e = convert('matrix', m, 'euler:ZYX');
  const back = convert('euler:ZYX', e, 'quaternion');
  const v = convert('quaternion', back, 'rotationVector');
  convert('rotationVector', v, 'quaternion', raw);
  const seconds = (performance.now() - t0) / 1000;
  const after = memory.byteLength;
  // HeapArrays: 10^5 alloc/free pairs, at most 1000 alive at once.
  const allocBefore = memory.byteLength;
  const live = [];
  for (let i = 0; i < 1e5; ++i) {
    live.push(memory.alloc(16 + (i % 100)));
    if (live.length === 1000) for (const x of live.splice(0)) x.free();
  }
  for (const x of live) x.free();
  return { n, before, after, seconds, allocGrowth: memory.byteLength - allocBefore, ok: v.length === 3 * n };
}
const heap = ONLY ? null : heapCheck();
if (heap) {
console.log(`\n=== heap growth: ${heap.n.toExponential(0).replace('+', '')} rotations of plain Float64Arrays through convert ` +
  `quaternion -> matrix -> euler:ZYX -> quaternion -> rotationVector -> quaternion (${heap.seconds.toFixed(1)} s)`);
console.log(`  WASM heap before ${heap.before} bytes, after ${heap.after} bytes: growth ${((heap.after - heap.before) / 2 ** 20).toFixed(2)} MiB` +
  ` (at start of this process: ${heapAtStart})`);
console.log(`  10^5 memory.alloc/free pairs (at most 1000 alive): growth ${heap.allocGrowth} bytes`);
}

// ---------------------------------------------------------------- targets

console.log('\n=== targets (ratios from the runs above; ratio = fastest of three.js and gl-matrix / rotcalc, same run)');
const lines = [];
const verdict = (ok) => (ok ? 'met   ' : 'MISSED');
const HEAP_TARGETS = { q2m: 1.4, m2q: 1.7, m2euler: 1.6, exp: 1.6, log: 0.9, applyN: 1.4, apply1: 1.8, slerp: 1.2 };
const PLAIN_TARGETS = { m2q: 1.3, m2euler: 1.4, exp: 1.25 };
const tag = (n) => `N=${n.toExponential(0).replace('+', '')}`;
for (const n of SIZES) {
  const r = results[n];
  for (const task of TASKS) {
    const ns = r[task.id];
    const js = Math.min(ns.three ?? Infinity, ns.glMatrix ?? Infinity);
    const heapRatio = js / ns.heap;
    const need = HEAP_TARGETS[task.id];
    const extra = task.id === 'log' ? ` (JS peers' worst error near pi: three.js ${nearPi.three.toExponential(1)}, gl-matrix ${nearPi.glMatrix.toExponential(1)}; rotcalc ${nearPi.convert.toExponential(1)})` : '';
    lines.push(`${verdict(heapRatio >= need)} ${tag(n)} ${pad(task.title, 42)} HeapArray: ${heapRatio.toFixed(2)} (need >= ${need})${extra}`);
    if (ns.convert !== undefined) {
      const plain = js / ns.convert;
      const p = PLAIN_TARGETS[task.id];
      lines.push(`${p ? verdict(plain >= p) : 'shown '} ${tag(n)} ${pad(task.title, 42)} plain arrays: ${plain.toFixed(2)}${p ? ` (need >= ${p})` : ''}`);
    }
  }
  const q2m = r.q2m;
  if (q2m) lines.push(`${verdict(q2m.heap / q2m.floor <= 1.6)} ${tag(n)} ${pad(ALL_TASKS[0].title, 42)} HeapArray / copy-bandwidth floor = ${(q2m.heap / q2m.floor).toFixed(2)} (${fmt(q2m.heap, 2)} / ${fmt(q2m.floor, 2)} ns; need <= 1.6)`);
  if (q2m) lines.push(`shown  ${tag(n)} ${pad(ALL_TASKS[0].title, 42)} HeapArray / WASM-store copy floor = ${(q2m.heap / q2m.wasmFloor).toFixed(2)} (${fmt(q2m.heap, 2)} / ${fmt(q2m.wasmFloor, 2)} ns)`);
  for (const id of ['m2euler', 'exp', 'log', 'slerp']) {
    const ns = r[id];
    if (ns?.native === undefined) continue;
    lines.push(`shown  ${tag(n)} ${pad(TASKS.find((t) => t.id === id).title, 42)} HeapArray / native = ${(ns.heap / ns.native).toFixed(2)}`);
  }
}
if (one) lines.push(`${verdict(one.rotcalc / one.three <= 3)} one Rotation.fromQuaternion(q).toMatrix() / three.js fresh objects = ${(one.rotcalc / one.three).toFixed(2)} (need <= 3)`);
const growth = heap ? (heap.after - heap.before) / 2 ** 20 : 0;
if (heap) lines.push(`${verdict(growth <= 4)} WASM heap growth for ${heap.n.toExponential(0).replace('+', '')} rotations of plain arrays through convert = ${growth.toFixed(2)} MiB (need <= 4)`);
if (heap) lines.push(`${verdict(heap.allocGrowth === 0)} WASM heap growth for 10^5 alloc/free pairs = ${heap.allocGrowth} bytes (need 0 beyond the largest live set)`);
for (const line of lines) console.log(line);
console.log(`load average at the end ${loadavg().map((x) => x.toFixed(2)).join(' ')}`);
if (heap && !heap.ok) {
  console.error('bench: the heap-check results have the wrong shape');
  process.exit(1);
}
