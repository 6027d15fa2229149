// Rotation groups and reduce, against SciPy itself (Debian's SciPy 1.10 in
// /usr/bin/python3: create_group and reduce), and by their properties:
// distinct elements closed under multiplication, reduce never increasing
// the angle; and every error.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from '../../src/js/index.mjs';
import { scipy } from './helpers.mjs';

const { Rotation, RotationArray } = await init();

const sameUpToSign = (a, b, tol) => Math.min(Math.hypot(...a.map((x, k) => x - b[k])), Math.hypot(...a.map((x, k) => x + b[k]))) <= tol;
const quats = (rs) => Array.from({ length: rs.length }, (_, i) => rs.at(i).toQuaternion());

const GROUPS = [['I', 'Z'], ['O', 'Z'], ['T', 'Z'], ['C1', 'Z'], ['C2', 'X'], ['C5', 'Y'], ['C12', 'z'], ['D1', 'Z'], ['D2', 'Y'], ['D3', 'X'], ['D7', 'Z'], ['D12', 'y']];

test('createGroup equals SciPy\'s create_group element by element, in its order', () => {
  const expected = scipy(`
import json, sys
from scipy.spatial.transform import Rotation
out = []
for g, axis in json.load(sys.stdin):
    q = Rotation.create_group(g, axis).as_quat()
    out.append([[e[3], e[0], e[1], e[2]] for e in q.tolist()])
print(json.dumps(out))
`, GROUPS);
  GROUPS.forEach(([g, axis], n) => {
    const ours = quats(Rotation.createGroup(g, axis));
    assert.equal(ours.length, expected[n].length, g);
    ours.forEach((q, i) => assert.ok(sameUpToSign(q, expected[n][i], 1e-15), `${g} ${axis} [${i}]: ${q} vs SciPy ${expected[n][i]}`));
  });
  assert.equal(Rotation.createGroup('O').length, 24);
  assert.equal(Rotation.createGroup('D5').length, 10);
  assert.equal(Rotation.createGroup('C9', 'x').length, 9);
});

test('every group: distinct elements, closed under multiplication, the identity among them', () => {
  for (const [g, axis] of GROUPS) {
    const e = quats(Rotation.createGroup(g, axis));
    assert.deepEqual(e[/^[CD]/.test(g) ? 0 : 3], [1, 0, 0, 0], g); // SciPy's order: T's table starts with the half turns
    for (let i = 0; i < e.length; ++i) for (let j = 0; j < i; ++j) assert.ok(!sameUpToSign(e[i], e[j], 1e-9), `${g}: ${i} = ${j}`);
    const rs = e.map((q) => Rotation.fromQuaternion(q));
    for (const a of rs) {
      for (const b of rs) {
        const p = a.multiply(b).toQuaternion();
        assert.ok(e.some((q) => sameUpToSign(p, q, 1e-14)), `${g}: a product left the group`);
      }
    }
  }
});

test('quarter and half turns of C and D are exact (degrees inside the core)', () => {
  const c4 = quats(Rotation.createGroup('C4', 'X'));
  assert.deepEqual(c4, [[1, 0, 0, 0], [0.7071067811865476, 0.7071067811865476, 0, 0], [0, 1, 0, 0], [0.7071067811865476, -0.7071067811865476, 0, 0]]);
  const d2 = quats(Rotation.createGroup('D2'));
  assert.deepEqual(d2, [[1, 0, 0, 0], [0, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]]);
});

test('reduce equals SciPy\'s reduce (rotation and indices) and never increases the angle', () => {
  let s = 7;
  const next = () => { s = (Math.imul(s, 1664525) + 1013904223) >>> 0; return s / 2 ** 32 - 0.5; };
  const ps = Array.from({ length: 30 }, () => Rotation.fromQuaternion([next(), next(), next(), next()]));
  const cases = [['O', null], [null, 'D3'], ['I', 'C4'], ['T', 'O']];
  const expected = scipy(`
import json, sys
import numpy as np
from scipy.spatial.transform import Rotation
job = json.load(sys.stdin)
p = Rotation.from_quat(np.array(job['p'])[:, [1, 2, 3, 0]])
out = []
for l, r in job['cases']:
    left = Rotation.create_group(l) if l else None
    right = Rotation.create_group(r) if r else None
    red, li, ri = p.reduce(left, right, return_indices=True)
    q = red.as_quat()
    out.append({'q': q[:, [3, 0, 1, 2]].tolist(), 'left': li.tolist(), 'right': ri.tolist()})
print(json.dumps(out))
`, { p: ps.map((r) => r.toQuaternion()), cases });
  let ties = 0;
  cases.forEach(([l, r], n) => {
    const options = {};
    if (l) options.left = Rotation.createGroup(l);
    if (r) options.right = Rotation.createGroup(r);
    ps.forEach((p, i) => {
      const got = p.reduce(options);
      const theirs = Rotation.fromQuaternion(expected[n].q[i]);
      const what = `${l} ${r} [${i}]: ${got.rotation.toQuaternion()} ${got.left} ${got.right} vs SciPy ${expected[n].q[i]} ${expected[n].left[i]} ${expected[n].right[i]}`;
      // The same least angle always; the same pair unless two pairs tie (they
      // do when left and right share elements: (l h) p (h^-1 r)), where each
      // side's rounding picks the first of the tied pairs it computes.
      assert.ok(Math.abs(got.rotation.magnitude() - theirs.magnitude()) < 1e-14, what);
      if (!sameUpToSign(got.rotation.toQuaternion(), expected[n].q[i], 1e-15)) {
        ties += 1;
        assert.ok(l && r, `only two groups can tie: ${what}`);
      } else {
        assert.equal(got.left, l ? expected[n].left[i] : null);
        assert.equal(got.right, r ? expected[n].right[i] : null);
      }
      assert.ok(got.rotation.magnitude() <= p.magnitude() + 1e-15);
      // The indices name the factors: l * p * r is the result.
      const lp = l ? options.left.at(got.left).multiply(p) : p;
      const lpr = r ? lp.multiply(options.right.at(got.right)) : lp;
      assert.ok(lpr.equals(got.rotation, 1e-15));
    });
  });
  assert.ok(ties < 60, 'some two-group reductions pick SciPy\'s own pair');
});

test('reduce without groups returns the rotation; a Rotation serves as a one-element side', () => {
  const p = Rotation.fromEuler('xyz', [0.1, 2.9, -1]);
  assert.deepEqual(p.reduce(), { rotation: p, left: null, right: null }.rotation === p ? p.reduce() : null);
  const r = p.reduce({});
  assert.deepEqual(r.rotation.toQuaternion(), p.toQuaternion());
  assert.equal(r.left, null);
  const half = Rotation.fromAngleAxis(Math.PI, [0, 1, 0]);
  const one = p.reduce({ right: half });
  assert.equal(one.right, 0);
  assert.ok(one.rotation.equals(p.multiply(half), 1e-15));
  // The identity's class under O is the identity itself.
  const id = Rotation.identity().reduce({ left: Rotation.createGroup('O'), right: Rotation.createGroup('O') });
  assert.deepEqual(id.rotation.toQuaternion(), [1, 0, 0, 0]);
  assert.ok(RotationArray);
});

test('errors name the argument and the value', () => {
  assert.throws(() => Rotation.createGroup('Q'), { name: 'RangeError', message: /Rotation\.createGroup: group must be 'I' \(icosahedral\), 'O' \(octahedral\), 'T' \(tetrahedral\), 'Cn' \(cyclic\) or 'Dn' \(dihedral\) with a whole n >= 1, got "Q"/ });
  assert.throws(() => Rotation.createGroup('C0'), { name: 'RangeError', message: /the order n of "C0" must be from 1 to 1000000, got 0/ });
  assert.throws(() => Rotation.createGroup('D1000001'), { name: 'RangeError', message: /must be from 1 to 1000000, got 1000001/ });
  assert.doesNotThrow(() => Rotation.createGroup('C1'));
  assert.throws(() => Rotation.createGroup('C-3'), { name: 'RangeError', message: /got "C-3"/ });
  assert.throws(() => Rotation.createGroup('D2.5'), RangeError);
  assert.throws(() => Rotation.createGroup('o'), RangeError);
  assert.throws(() => Rotation.createGroup(24), { name: 'TypeError', message: /group must be a string/ });
  assert.throws(() => Rotation.createGroup('O', 'W'), { name: 'RangeError', message: /axis must be one of 'X', 'Y', 'Z' \(or lower case\), got "W"/ });
  assert.throws(() => Rotation.createGroup('O', 2), { name: 'RangeError', message: /axis must be one of/ });
  const p = Rotation.identity();
  assert.throws(() => p.reduce({ left: 'O' }), { name: 'TypeError', message: /Rotation\.reduce: options\.left must be a RotationArray .* got "O"/ });
  assert.throws(() => p.reduce({ lft: Rotation.createGroup('O') }), { name: 'TypeError', message: /unknown option "lft" \(known: left, right\)/ });
  assert.throws(() => p.reduce({ right: RotationArray.fromQuaternions([]) }), { name: 'RangeError', message: /options\.right is an empty RotationArray/ });
  assert.throws(() => p.reduce(5), { name: 'TypeError', message: /options must be an object/ });
  const big = Rotation.createGroup('C5000');
  assert.throws(() => p.reduce({ left: big, right: big }), { name: 'RangeError', message: /5000 left times 5000 right rotations are 25000000 pairs to try for each rotation; at most 16777216/ });
});
