// convert()'s quaternion -> matrix over 10^6 + 1 random inputs and edge
// cases: the bits of the scalar formula (the WASM build computes two per
// step in f64x2 lanes, the native build one). Kept apart from
// heap.test.mjs: it alone takes most of that file's time.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { bits, random, sameBits } from './helpers.mjs';

const { RotationArray, convert } = await init();

const next = random(13);
const uniform = (count, scale = 1) => Float64Array.from({ length: count }, () => scale * (2 * next() - 1));

test('quaternion -> matrix (f64x2 pairs and an odd last one) has the bits of the scalar formula, on 10^6 + 1 inputs', () => {
  // The core's operations in its order (src/core/quaternion.hpp,
  // matrix_from_quaternion), in JS doubles: no fused multiply-add, so the
  // scalar build's bits. The WASM build computes two per step in f64x2 lanes.
  const n = 1e6 + 1;
  const q = uniform(4 * n);
  const edges = [[1, 0, 0, 0], [0, 0, 0, 1], [-0, 1, -0, 0], [1e-150, 1e-150, 0, 1e-150], [1e150, -1e150, 1e150, 1], [0.5, 0.5, 0.5, 0.5]];
  edges.forEach((e, i) => q.set(e, 4 * (i * 99991)));
  const m = convert('quaternion', q, 'matrix');
  const rs = RotationArray.fromQuaternions(q.subarray(0, 4 * 1001));
  const viaArray = rs.toMatrices();
  const unit = rs.toQuaternions();
  rs.free();
  // (An equivalence check: the f64x2 pairs against the scalar formula, bit
  // for bit. Exact values known by hand are in heap.test.mjs.)
  const formula = (src, i) => {
    const [w, x, y, z] = src.subarray(4 * i, 4 * i + 4);
    const ww = w * w, xx = x * x, yy = y * y, zz = z * z, xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
    const n2 = (ww + xx) + (yy + zz);
    const r = 1 / n2, s = 2 * r;
    return [((ww + xx) - (yy + zz)) * r, (xy - wz) * s, (xz + wy) * s,
      (xy + wz) * s, ((ww + yy) - (xx + zz)) * r, (yz - wx) * s,
      (xz - wy) * s, (yz + wx) * s, ((ww + zz) - (xx + yy)) * r].map((v) => v + 0);
  };
  for (let i = 0; i < n; ++i) {
    const R = formula(q, i);
    for (let k = 0; k < 9; ++k) if (bits(m[9 * i + k]) !== bits(R[k])) assert.fail(`element ${i} entry ${k}: ${m[9 * i + k]} vs ${R[k]}`);
  }
  for (let i = 0; i < 1001; ++i) sameBits(viaArray.subarray(9 * i, 9 * i + 9), formula(unit, i), `RotationArray.toMatrices element ${i}`);
});
