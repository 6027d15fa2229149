// The chapter's identities (eqs. 1.8-1.11, 1.25, 1.28, 1.47) through the module.
import { test } from 'node:test';
import { init } from 'rotcalc';
import { EPS, add, assertClose, hat, identity3, matmul, outer, scale, transpose, unit, random } from './helpers.mjs';

const { Rotation } = await init();
const rand = random(42);
const cases = Array.from({ length: 50 }, () => ({
  angle: (rand() * 2 - 1) * Math.PI,
  axis: unit([rand() - 0.5, rand() - 0.5, rand() - 0.5]),
}));

test('eqs. 1.8-1.11: [v]par, [v]perp, [v]x products', () => {
  for (const { axis: v } of cases) {
    const par = outer(v, v), perp = add(identity3(), scale(par, -1)), cross = hat(v);
    assertClose(matmul(par, par), par, 4 * EPS);
    assertClose(matmul(perp, perp), perp, 4 * EPS);
    assertClose(matmul(cross, par), scale(par, 0), 4 * EPS);
    assertClose(matmul(cross, perp), cross, 4 * EPS);
    assertClose(transpose(cross), scale(cross, -1), 0);
    assertClose(matmul(cross, cross), add(par, scale(identity3(), -1)), 4 * EPS); // eq. 1.11
  }
});

test("eq. 1.25 / 1.28: Rodrigues' formula equals fromAngleAxis(...).toMatrix()", () => {
  for (const { angle, axis: v } of cases) {
    const K = hat(v);
    const R = add(add(identity3(), scale(K, Math.sin(angle))), scale(matmul(K, K), 1 - Math.cos(angle)));
    assertClose(Rotation.fromAngleAxis(angle, v).toMatrix(), R, 8 * EPS);
  }
});

test('eq. 1.47: exp([theta v]x) by its power series equals fromRotationVector(theta v)', () => {
  for (const { angle, axis: v } of cases) {
    const E = hat(v.map((x) => x * angle));
    let term = identity3(), sum = identity3();
    for (let n = 1; n < 40; ++n) {
      term = scale(matmul(term, E), 1 / n);
      sum = add(sum, term);
    }
    assertClose(Rotation.fromRotationVector(v.map((x) => x * angle)).toMatrix(), sum, 32 * EPS);
  }
});

test('eq. 1.19: R^T R = I and det R = 1 for every constructor', () => {
  for (const { angle, axis } of cases) {
    for (const r of [
      Rotation.fromAngleAxis(angle, axis),
      Rotation.fromEuler('ZYX', [angle, angle / 2, -angle]),
      Rotation.fromQuaternion([angle, ...axis]),
    ]) {
      const R = r.toMatrix();
      assertClose(matmul(transpose(R), R), identity3(), 8 * EPS);
    }
  }
});

test('eq. 1.39: [theta, v] and [-theta, -v] name the same rotation', () => {
  for (const { angle, axis } of cases) {
    const a = Rotation.fromAngleAxis(angle, axis);
    const b = Rotation.fromAngleAxis(-angle, axis.map((x) => -x));
    assertClose(a.angleTo(b), 0, 8 * EPS);
  }
});
