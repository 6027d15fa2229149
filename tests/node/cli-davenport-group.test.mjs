// The command line's davenport:AXES:ORDER target and --group reduce.
// Expected values by hand: Davenport angles about z, x, z are the Euler
// angles 'zxz'; a turn of 100° about z reduced by C4 (quarter turns about z)
// is 10°; by D2 (half turns about x, y, z), Rz(180°) Rz(100°) = Rz(-80°).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runCli } from './cli-runner.mjs';
import { assertClose } from './helpers.mjs';

async function ok(args, input) {
  const r = await runCli(args, input);
  assert.equal(r.status, 0, `rotcalc ${args.join(' ')} exited ${r.status}:\n${r.stderr}`);
  assert.equal(r.stderr, '');
  return r.stdout;
}
const json = async (args, input) => JSON.parse(await ok([...args, '--json'], input));
async function usage(args, message) {
  const r = await runCli(args);
  assert.equal(r.status, 2, `rotcalc ${args.join(' ')}: ${r.stdout}${r.stderr}`);
  assert.equal(r.stdout, '');
  assert.ok(r.stderr.includes(message), `stderr: ${r.stderr}\nwanted: ${message}`);
}

test('davenport:zxz:intrinsic gives the ZXZ Euler angles back; letters, vectors and separators', async () => {
  const text = await ok(['euler:ZXZ', '10', '20', '30', '--degrees', '--to', 'davenport:zxz:intrinsic']);
  assert.equal(text, 'davenport zxz (intrinsic, deg)  10  20  30\n');
  // The same axes as vectors of any length, separated by ';'.
  const out = await json(['euler:ZXZ', '10', '20', '30', '-d', '--to', 'davenport:[0,0,2];[3,0,0];z:intrinsic']);
  assertClose(out['davenport_intrinsic_[0,0,2];[3,0,0];z'].angles, [10, 20, 30], 1e-12);
  assert.equal(out['davenport_intrinsic_[0,0,2];[3,0,0];z'].gimbalLock, false);
  assert.equal(out.degrees, true);
  // Extrinsic xyz about the coordinate axes: euler:xyz, in csv with other targets (comma-separated).
  const csv = await ok(['euler:xyz', '0.1', '0.2', '0.3', '--to', 'quat,davenport:xyz:extrinsic', '--format', 'csv', '--header']);
  const [header, row] = csv.trim().split('\n');
  assert.equal(header, 'qw,qx,qy,qz,davenport_extrinsic_xyz_1,davenport_extrinsic_xyz_2,davenport_extrinsic_xyz_3');
  assertClose(row.split(',').map(Number).slice(4), [0.1, 0.2, 0.3], 1e-15);
  // A signed letter: about -z by 90° is about z by -90°.
  const minus = await json(['euler:ZXZ', '90', '0', '0', '-d', '--to', 'davenport:-z;x;-z:intrinsic']);
  assertClose(minus['davenport_intrinsic_-z;x;-z'].angles, [-90, 0, 0], 1e-12);
});

test('davenport: tilted axes, the gimbal-lock note, and many lines from standard input', async () => {
  // Axes n1 = (1, 1, 0)/sqrt 2, n2 = z, n3 = n1: a turn of 0.5 about n1 alone.
  const c = Math.SQRT1_2;
  const q = [Math.cos(0.25), Math.sin(0.25) * c, Math.sin(0.25) * c, 0];
  const text = await ok(['quat', ...q.map(String), '--to', 'davenport:[1,1,0];z;[1,1,0]:extrinsic']);
  // Middle angle 0 is gimbal lock for n3 = n1: the note says so; the first and third sum to 0.5.
  assert.match(text, /^davenport \[1,1,0\];z;\[1,1,0\] \(extrinsic, rad\) +\S+ +\S+ +\S+ +\(gimbal lock: the middle angle is at its singular value\)\n$/);
  const angles = text.trim().split(/\s+/).slice(4, 7).map(Number);
  assertClose(angles[0] + angles[2], 0.5, 1e-9);
  assertClose(angles[1], 0, 1e-9);
  const lines = await ok(['euler:zxz', '-', '-d', '--to', 'davenport:z;x;z:extrinsic', '--format', 'csv'], '10 20 30\n-40 50 60\n');
  assertClose(lines.trim().split('\n').map((l) => l.split(',').map(Number)), [[10, 20, 30], [-40, 50, 60]], 1e-12);
});

test('davenport: each malformed target is named', async () => {
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:xyz'], 'target "davenport:xyz" needs its order after the axes, :extrinsic (fixed axes) or :intrinsic (moving axes)');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:xyz:sideways'], 'needs its order after the axes');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:xy:extrinsic'], 'target "davenport:xy:extrinsic" needs three axes, each a letter x, y, z (signed: -x) or a vector [a,b,c]');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:xyzx:extrinsic'], 'needs three axes');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:xqz:extrinsic'], 'needs three axes');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:x[1,1]z:extrinsic'], 'the axis [1,1] must be 3 finite numbers separated by commas');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:x[1,a,0]z:extrinsic'], 'the axis [1,a,0] must be 3 finite numbers');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:x;[1,1,0];z:extrinsic'],
    'target davenport:x;[1,1,0];z:extrinsic: consecutive axes must be orthogonal, but axes[0] and axes[1] have cosine 0.7071067811865475');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:[0,0,0];x;z:extrinsic'], 'axes[0] has zero length');
  await usage(['quat', '1', '0', '0', '0', '--to', 'davenport:xyz:extrinsic,davenport:zxz:extrinsic'], 'one Davenport target per run');
});

test('--group G: the rotation of least angle l r, l from G', async () => {
  // 100° about z: C4 takes off a quarter turn, leaving 10°.
  const c4 = await json(['euler:xyz', '0', '0', '100', '-d', '--group', 'C4', '--to', 'euler:xyz']);
  assertClose(c4.euler_xyz.angles, [0, 0, 10], 1e-12);
  // D2 about x: {I, Rx(180°), Ry(180°), Rz(180°)}; Rz(180°) Rz(100°) = Rz(-80°), angle 80 < 100.
  const d2 = await json(['euler:xyz', '0', '0', '100', '-d', '--group', 'D2:x', '--to', 'euler:xyz']);
  assertClose(d2.euler_xyz.angles, [0, 0, -80], 1e-12);
  // C3 about x (third turns about x): 100° about x leaves -20°.
  const c3 = await json(['euler:xyz', '100', '0', '0', '-d', '--group', 'C3:X', '--to', 'rotvec']);
  assertClose(c3.rotation_vector, [-20, 0, 0], 1e-12);
  // A quarter turn about y is in the octahedral group: it reduces to the identity.
  const o = await json(['angle-axis', '90', '0', '1', '0', '-d', '--group', 'O', '--to', 'quat']);
  assertClose(o.quaternion, [1, 0, 0, 0], 1e-15);
  // Standard input, in chunks: each line reduced.
  const lines = await ok(['euler:xyz', '-', '-d', '--group', 'C4', '--to', 'euler:xyz', '--format', 'csv'], '0 0 100\n0 0 -100\n0 0 30\n');
  assertClose(lines.trim().split('\n').map((l) => l.split(',').map(Number)), [[0, 0, 10], [0, 0, -10], [0, 0, 30]], 1e-12);
  // With a coordinate change the group acts after it: the identity stays the identity.
  const framed = await json(['quat', '1', '0', '0', '0', '--from-frame', 'ros', '--to-frame', 'ned', '--group', 'O', '--to', 'quat']);
  assertClose(framed.quaternion, [1, 0, 0, 0], 1e-15);
});

test('--group: each bad group is named', async () => {
  await usage(['quat', '1', '0', '0', '0', '--group', 'Q'], "--group: group must be 'I' (icosahedral), 'O' (octahedral), 'T' (tetrahedral), 'Cn' (cyclic) or 'Dn' (dihedral) with a whole n >= 1, got \"Q\"");
  await usage(['quat', '1', '0', '0', '0', '--group', 'C0'], '--group: the order n of "C0" must be from 1 to');
  await usage(['quat', '1', '0', '0', '0', '--group', 'O:w'], "--group: axis must be one of 'X', 'Y', 'Z' (or lower case), got \"w\"");
  await usage(['quat', '1', '0', '0', '0', '--group', 'O:x:y'], '--group: give the group as G or G:AXIS, got "O:x:y"');
});
