// What the page's own WASM build leaves out (keyframe interpolation and
// Davenport angles), computed in a Web Worker by the package's full module:
// dist/page/extras-worker.js, loaded the first time one of these areas is
// opened, so the page's first load does not carry it. Rotations cross as
// quaternions [w, x, y, z]; every number comes from a facade call.
//
// Messages in: { id, op, args }; out: { id, result } or { id, error }.
import { init } from '../../src/js/index.mjs';

const lib = init();

const OPS = {
  /** Rotations (and, for the spline, angular rates in rad/s) at the times `at`. */
  keyframes({ Slerp, RotationSpline, RotationArray }, { method, times, quaternions: q, at }) {
    const keys = RotationArray.fromQuaternions(new Float64Array(q));
    try {
      const curve = method === 'spline' ? new RotationSpline(times, keys) : new Slerp(times, keys);
      const rotations = curve.at(at);
      const result = { quaternions: [...rotations.toQuaternions()] };
      rotations.free?.();
      if (method === 'spline') result.rates = [...curve.at(at, 1)];
      return result;
    } finally {
      keys.free?.();
    }
  },
  fromDavenport({ Rotation }, { axes, order, angles, degrees }) {
    return Rotation.fromDavenport(axes, order, angles, { degrees }).toQuaternion();
  },
  toDavenport({ Rotation }, { axes, order, quaternion, degrees }) {
    return Rotation.fromQuaternion(quaternion).toDavenport(axes, order, { degrees });
  },
};

self.onmessage = async ({ data: { id, op, args } }) => {
  try {
    self.postMessage({ id, result: OPS[op](await lib, args) });
  } catch (e) {
    self.postMessage({ id, error: e.message });
  }
};
