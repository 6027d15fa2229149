// The command-line tool, spawned as users run it. Expected values are derived
// by hand (90 degrees about z; 120 degrees about (1, 1, 1), which maps
// x -> y -> z) or from the textbook formulas in helpers.mjs (Rodrigues'
// formula, elementary rotations), never from rotcalc's own output.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { runCli } from './cli-runner.mjs';
import { ALL_CONVENTIONS, add, assertClose, eulerMatrix, hat, identity3, matmul, scale } from './helpers.mjs';

const root = fileURLToPath(new URL('../..', import.meta.url));
const CLI = join(root, 'src/js/cli.mjs');
const S = Math.SQRT1_2;
const PKG = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));

/** Run the CLI as a process; resolves to { status, stdout, stderr }. */
function spawned(args, input = '') {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [CLI, ...args]);
    let stdout = '';
    let stderr = '';
    child.stdout.setEncoding('utf8').on('data', (d) => { stdout += d; });
    child.stderr.setEncoding('utf8').on('data', (d) => { stderr += d; });
    child.on('error', reject);
    child.on('close', (status) => resolve({ status, stdout, stderr }));
    child.stdin.end(input);
  });
}

/**
 * The CLI's main() in this process, with the same arguments and streams a
 * process gets (spawning ~100 processes would cost seconds). The tests of
 * real processes (exit status, pipes, terminals) use spawned().
 */
const rotcalc = runCli;
async function ok(args, input) {
  const r = await rotcalc(args, input);
  assert.equal(r.status, 0, `rotcalc ${args.join(' ')} exited ${r.status}:\n${r.stderr}`);
  assert.equal(r.stderr, '', 'nothing on stderr');
  return r.stdout;
}
const json = async (args, input) => JSON.parse(await ok([...args, '--json'], input));
const all = (list, f) => Promise.all(list.map(f));
const csvRows = (text) => text.trim().split('\n').map((l) => l.split(',').map(Number));

/** A shell with `rotcalc` on its PATH, as after `npm install -g`. */
function shell(command) {
  const bin = mkdtempSync(join(tmpdir(), 'rotcalc-bin-'));
  try {
    symlinkSync(CLI, join(bin, 'rotcalc'));
    const r = spawnSync('bash', ['-c', command], { encoding: 'utf8', env: { ...process.env, PATH: `${bin}:${process.env.PATH}` } });
    return { status: r.status, stdout: r.stdout, stderr: r.stderr };
  } finally {
    rmSync(bin, { recursive: true, force: true });
  }
}

// Hand-derived references.
const qmul = ([a, b, c, d], [e, f, g, h]) => [a * e - b * f - c * g - d * h, a * f + b * e + c * h - d * g, a * g - b * h + c * e + d * f, a * h + b * g - c * f + d * e];
const halfTurnQ = (axis, deg) => { const t = (deg * Math.PI) / 360; const q = [Math.cos(t), 0, 0, 0]; q['xyz'.indexOf(axis) + 1] = Math.sin(t); return q; };
/** Rodrigues' formula (chapter eq. 1.20): R = I + sin t [v]x + (1 - cos t) [v]x^2. */
function rodrigues(e) {
  const t = Math.hypot(...e);
  const K = hat(e.map((x) => x / t));
  return add(add(identity3(), scale(K, Math.sin(t))), scale(matmul(K, K), 1 - Math.cos(t)));
}
// 120 degrees about (1, 1, 1)/sqrt 3: x -> y, y -> z, z -> x.
const CYCLE = { q: [0.5, 0.5, 0.5, 0.5], R: [[0, 0, 1], [1, 0, 0], [0, 1, 0]], angle: (2 * Math.PI) / 3, axis: [1, 1, 1].map((x) => x / Math.sqrt(3)) };

// ------------------------------------------------------------ the four commands the CLI was specified with, exactly as written

test('example 1: quaternion to ZYX Euler angles in degrees', () => {
  const r = shell('rotcalc quat 0.7071068 0 0 0.7071068 --to euler:ZYX --degrees');
  assert.equal(r.status, 0, r.stderr);
  // 90 degrees about z: yaw 90, pitch 0, roll 0.
  assert.equal(r.stdout, 'euler ZYX (intrinsic, deg)  90  0  0\n');
});

test('example 2: a matrix to every representation, with both angle-axis pairs', () => {
  const r = shell('rotcalc matrix "[[0,-1,0],[1,0,0],[0,0,1]]" --to all');
  assert.equal(r.status, 0, r.stderr);
  // 90 degrees about z, at 10 significant digits: sqrt(1/2) = 0.7071067812, pi/2 = 1.570796327.
  assert.equal(r.stdout, [
    'quaternion [w, x, y, z]           0.7071067812  0  0  0.7071067812',
    "matrix R (rows; v' = R v)         0  -1  0",
    '                                  1   0  0',
    '                                  0   0  1',
    'angle-axis pairs [θ, axis] (rad)   1.570796327  0  0   1    (general rotation: [θ, v] and [−θ, −v])',
    '                                  -1.570796327  0  0  -1',
    'rotation vector θ·v (rad)         0  0  1.570796327',
    'MRP p = v·tan(θ/4)                0  0  0.4142135624', // tan(22.5°) = sqrt 2 - 1
    'Rodrigues g = v·tan(θ/2)          0  0  1', // tan(45°)
    'euler ZYX (intrinsic, rad)        1.570796327  0  0',
    '',
  ].join('\n'));
});

test('example 3: extrinsic xyz degrees to a scalar-last quaternion as JSON', () => {
  const r = shell('rotcalc euler:xyz 10 20 30 --degrees --to quat --scalar-last --json');
  assert.equal(r.status, 0, r.stderr);
  // Extrinsic x then y then z: q = qz(30) qy(20) qx(10), printed [x, y, z, w].
  const [w, x, y, z] = qmul(qmul(halfTurnQ('z', 30), halfTurnQ('y', 20)), halfTurnQ('x', 10));
  const out = JSON.parse(r.stdout);
  assert.deepEqual(Object.keys(out), ['xyzw']);
  assertClose(out.xyzw, [x, y, z, w], 2e-16);
});

test('example 4: rotation vectors on stdin to matrices as CSV', () => {
  const r = shell("printf '0 0 1.5708\\n0.1 0.2 0.3\\n' | rotcalc rotvec - --to matrix --format csv");
  assert.equal(r.status, 0, r.stderr);
  const rows = csvRows(r.stdout);
  assert.equal(rows.length, 2);
  assertClose(rows[0], rodrigues([0, 0, 1.5708]).flat(), 4e-16);
  assertClose(rows[1], rodrigues([0.1, 0.2, 0.3]).flat(), 4e-16);
});

// ------------------------------------------------------------ inputs and targets

test('every input kind reads the same rotation (120 degrees about (1, 1, 1))', async () => {
  const t = CYCLE.angle;
  const e = CYCLE.axis.map((x) => x * t);
  const inputs = [
    ['quat', '0.5', '0.5', '0.5', '0.5'],
    ['quaternion', '[0.5, 0.5, 0.5, 0.5]'],
    ['quat', '0.5', '0.5', '0.5', '0.5', '--scalar-last'],
    ['matrix', '0', '0', '1', '1', '0', '0', '0', '1', '0'],
    ['matrix', '[[0,0,1],[1,0,0],[0,1,0]]'],
    ['angle-axis', '120', '1', '1', '1', '--degrees'],
    ['angle-axis', '120deg', '2', '2', '2'],
    ['angle-axis', String(t), '1', '1', '1'],
    ['axis-angle', '1', '1', '1', '120', '-d'],
    ['rotvec', ...e.map(String)],
    ['rotation-vector', ...e.map((x) => String((x * 180) / Math.PI)), '--degrees'],
    ['euler:ZYX', '90', '0', '90', '--degrees'], // Rz(90) Rx(90) = [[0,0,1],[1,0,0],[0,1,0]]
    ['euler:xyz', '90', '0', '90', '--degrees'], // extrinsic: Rz(90) Ry(0) Rx(90), the same matrix
    ['euler:ZYX', '[90°, 0°, 90°]'],
    ['auto', '[[0,0,1],[1,0,0],[0,1,0]]'],
    ['auto', '{"quaternion": [0.5, 0.5, 0.5, 0.5]}'],
    // tan(120°/4) = 1/sqrt 3 and tan(120°/2) = sqrt 3, times the axis (1, 1, 1)/sqrt 3.
    ['mrp', ...[1 / 3, 1 / 3, 1 / 3].map(String)],
    ['rodrigues', '1', '1', '1'],
    ['gibbs', '[1, 1, 1]'],
    ['auto', '{"mrp": [0.3333333333333333, 0.3333333333333333, 0.3333333333333333]}'],
    ['auto', '{"rodrigues": [1, 1, 1]}'],
  ];
  await all(inputs, async (args) => {
    const out = await json([...args, '--to', 'matrix']);
    assertClose(out.matrix, CYCLE.R, 1e-15, args.join(' '));
  });
});

test('every target prints the rotation as its representation', async () => {
  const t = CYCLE.angle;
  const [out, euler] = await Promise.all([
    json(['quat', '0.5', '0.5', '0.5', '0.5', '--to', 'quat,matrix,angle-axis,pairs,rotvec,mrp,rodrigues']),
    // All 24 Euler conventions in one call.
    json(['quat', '0.5', '0.5', '0.5', '0.5', '--to', ALL_CONVENTIONS.map((seq) => `euler:${seq}`).join(',')]),
  ]);
  assertClose(out.quaternion, CYCLE.q, 1e-16);
  assertClose(out.matrix, CYCLE.R, 1e-15);
  assertClose(out.angle_axis.angle, t, 1e-15);
  assertClose(out.angle_axis.axis, CYCLE.axis, 1e-15);
  assert.equal(out.angle_axis_pairs.kind, 'general');
  assertClose(out.angle_axis_pairs.pairs.map((p) => [p.angle, ...p.axis]), [[t, ...CYCLE.axis], [-t, ...CYCLE.axis.map((x) => -x)]], 1e-15);
  assertClose(out.rotation_vector, CYCLE.axis.map((x) => x * t), 1e-15);
  assertClose(out.mrp, [1 / 3, 1 / 3, 1 / 3], 1e-15);
  assertClose(out.rodrigues, [1, 1, 1], 1e-15);
  assert.equal(out.degrees, false);
  assert.equal(Object.keys(euler).length, 24 + 1);
  for (const seq of ALL_CONVENTIONS) {
    // Each triple recomposed by hand gives the matrix; every entry of R is 0 or 1, so the
    // middle angle of each convention is at a singular value or far from it.
    const { angles, gimbalLock } = euler[`euler_${seq}`];
    assertClose(eulerMatrix(seq, angles), CYCLE.R, 1e-15, seq);
    const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
    const singular = proper ? Math.min(Math.abs(angles[1]), Math.abs(angles[1] - Math.PI)) : Math.abs(Math.abs(angles[1]) - Math.PI / 2);
    assert.equal(gimbalLock, singular < 1e-7, seq);
  }
  assert.ok(ALL_CONVENTIONS.some((seq) => euler[`euler_${seq}`].gimbalLock) && ALL_CONVENTIONS.some((seq) => !euler[`euler_${seq}`].gimbalLock));
});

test('angle-axis and axis-angle orders, degrees, and the identity and half-turn pairs', async () => {
  const [orders, axisAngle, identityText, identityCsv, half] = await Promise.all([
    ok(['axis-angle', '0', '0', '1', '90', '-d', '--to', 'angle-axis,axis-angle', '-d']),
    ok(['rotvec', '0', '0', '0.5', '--to', 'axis-angle', '--format', 'csv']),
    ok(['quat', '1', '0', '0', '0', '--to', 'pairs']),
    ok(['quat', '1', '0', '0', '0', '--to', 'pairs', '--format', 'csv']),
    json(['quat', '0', '1', '0', '0', '--to', 'pairs']),
  ]);
  assert.equal(orders, 'angle-axis [θ, axis] (deg)  90  0  0  1\naxis-angle [axis, θ] (deg)  0  0  1  90\n');
  assert.deepEqual(csvRows(axisAngle), [[0, 0, 1, 0.5]]);
  // Identity: one pair, any axis; csv leaves the second pair's cells empty.
  assert.match(identityText, /0  1  0  0 {4}\(identity: θ = 0 about any axis\)\n$/);
  assert.equal(identityCsv, '0,1,0,0,,,,\n');
  // Half turn about x: [pi, v] and [pi, -v].
  assert.equal(half.angle_axis_pairs.kind, 'half-turn');
  assertClose(half.angle_axis_pairs.pairs.map((p) => [p.angle, ...p.axis]), [[Math.PI, 1, 0, 0], [Math.PI, -1, 0, 0]], 1e-15);
});

test('a half turn has no Rodrigues vector: text says so, csv leaves it empty, json gives null', async () => {
  const [text, csv, out, alone] = await Promise.all([
    ok(['quat', '0', '1', '0', '0', '--to', 'mrp,rodrigues']),
    ok(['quat', '0', '1', '0', '0', '--to', 'rodrigues,mrp', '--format', 'csv']),
    json(['quat', '0', '1', '0', '0', '--to', 'all']),
    json(['rodrigues', '0', '0', '1e15', '--to', 'rodrigues']),
  ]);
  // |g| = 1/|w|: the half-turn band |w| <= 2^-50 starts at |g| = 2^50 = 1.13e15.
  const [inside, huge] = await Promise.all([
    json(['rodrigues', '0', '0', '2e15', '--to', 'rodrigues']),
    json(['rodrigues', '0', '0', '1e300', '--to', 'rodrigues']),
  ]);
  assert.equal(inside.rodrigues, null);
  assert.equal(huge.rodrigues, null);
  // Half turn about x: p = x tan(45°) = [1, 0, 0].
  assert.equal(text, 'MRP p = v·tan(θ/4)        1  0  0\nRodrigues g = v·tan(θ/2)      (none: a half turn has no Rodrigues vector)\n');
  assert.equal(csv, ',,,1,0,0\n');
  assert.equal(out.rodrigues, null);
  assertClose(out.mrp, [1, 0, 0], 1e-16);
  assertClose(alone.rodrigues, [0, 0, 1e15], 1);
});

test('--alternative gives the second Euler solution, which recomposes to the same rotation', async () => {
  const seqs = ['ZYX', 'xyz', 'ZXZ', 'yzy'];
  const [primary, second] = await Promise.all([
    json(['quat', '0.5', '0.5', '0.5', '0.5', '--to', seqs.map((q) => `euler:${q}`).join(',')]),
    json(['quat', '0.5', '0.5', '0.5', '0.5', '--to', seqs.map((q) => `euler:${q}`).join(','), '--alternative']),
  ]);
  for (const seq of seqs) {
    const a = primary[`euler_${seq}`].angles;
    const b = second[`euler_${seq}_alternative`].angles;
    assertClose(eulerMatrix(seq, b), CYCLE.R, 1e-15, seq);
    // (a + pi, pi - b, c + pi) for Tait-Bryan, (a + pi, -b, c + pi) for proper Euler, wrapped.
    const proper = seq[0].toLowerCase() === seq[2].toLowerCase();
    const wrap = (x) => Math.atan2(Math.sin(x), Math.cos(x));
    assertClose([Math.cos(b[0]), Math.sin(b[0])], [Math.cos(a[0] + Math.PI), Math.sin(a[0] + Math.PI)], 1e-15, seq);
    assertClose(wrap(b[1]), wrap(proper ? -a[1] : Math.PI - a[1]), 1e-15, seq);
  }
  assert.equal(await ok(['euler:ZYX', '90', '0', '0', '-d', '--to', 'euler:ZYX', '--alternative', '-d']), 'euler ZYX (intrinsic, second solution, deg)  -90  180  180\n');
});

test('--scalar-last reads and writes [x, y, z, w]', async () => {
  const [out, text, csv] = await Promise.all([
    json(['quat', '0', '0', String(S), String(S), '--scalar-last', '--to', 'quat,euler:ZYX', '--degrees']),
    ok(['quat', '0', '0', '0', '1', '--scalar-last', '--to', 'quat', '--scalar-last']),
    ok(['rotvec', '0', '0', '0', '--to', 'quat', '--scalar-last', '--format', 'csv', '--header']),
  ]);
  assertClose(out.xyzw, [0, 0, S, S], 2e-16);
  assertClose(out.euler_ZYX.angles, [90, 0, 0], 1e-13);
  assert.equal(text, 'quaternion [x, y, z, w]  0  0  0  1\n');
  assert.equal(csv, 'qx,qy,qz,qw\n0,0,0,1\n');
});

test('pasted formats go through the shared parser: NumPy, MATLAB, JSON, ROS, units', async () => {
  const R90 = [[0, -1, 0], [1, 0, 0], [0, 0, 1]];
  const texts = ['array([[ 0., -1.,  0.],\n       [ 1.,  0.,  0.],\n       [ 0.,  0.,  1.]])', '[0 -1 0; 1 0 0; 0 0 1]', '{"matrix": [[0,-1,0],[1,0,0],[0,0,1]]}', 'R = [[0,-1,0],[1,0,0],[0,0,1]]'];
  await all(texts, async (text) => assertClose((await json(['matrix', text, '--to', 'matrix'])).matrix, R90, 3e-16, text));
  const ros = 'orientation:\n  x: 0.0\n  y: 0.0\n  z: 0.7071067811865476\n  w: 0.7071067811865476';
  const [a, b, c, d, e] = await Promise.all([
    json(['quat', ros, '--to', 'euler:ZYX', '-d']),
    json(['auto', ros, '--to', 'euler:ZYX', '-d']),
    // A ROS block names its components, so --scalar-last does not reorder it.
    json(['quat', ros, '--scalar-last', '--to', 'rotvec']),
    // Units in the text win over the flag's default for the input; output follows --degrees.
    json(['euler:ZYX', '90deg 0 0', '--to', 'rotvec']),
    json(['euler:ZYX', '1.5707963267948966rad 0 0', '-d', '--to', 'rotvec']),
  ]);
  assertClose(a.euler_ZYX.angles, [90, 0, 0], 1e-13);
  assertClose(b.euler_ZYX.angles, [90, 0, 0], 1e-13);
  assertClose(c.rotation_vector, [0, 0, Math.PI / 2], 1e-15);
  assertClose(d.rotation_vector, [0, 0, Math.PI / 2], 1e-15);
  assertClose(e.rotation_vector, [0, 0, 90], 1e-13);
  // A whole ROS pose (its position has x, y, z too) and a PyTorch tensor.
  const pose = 'pose:\n  position:\n    x: 1.0\n    y: 2.0\n    z: 3.0\n  orientation:\n    x: 0.0\n    y: 0.0\n    z: 0.7071067811865476\n    w: 0.7071067811865476';
  const [f, g] = await Promise.all([
    json(['auto', pose, '--to', 'euler:ZYX', '-d']),
    json(['quat', 'tensor([0.7071, 0.0000, 0.0000, 0.7071], dtype=torch.float64)', '--to', 'euler:ZYX', '-d']),
  ]);
  assertClose(f.euler_ZYX.angles, [90, 0, 0], 1e-13);
  assertClose(g.euler_ZYX.angles, [90, 0, 0], 1e-13);
});

test('negative numbers are values, not options', async () => {
  const [a, b, c] = await Promise.all([
    json(['rotvec', '-1.5707963267948966', '0', '0', '--to', 'quat']),
    json(['euler:ZYX', '-90', '-0', '-.0', '-d', '--to', 'quat']),
    json(['--to', 'quat', 'rotvec', '0', '0', '-1e-12']),
  ]);
  assertClose(a.quaternion, [S, -S, 0, 0], 2e-16);
  assertClose(b.quaternion, [S, 0, 0, -S], 2e-16);
  assertClose(c.quaternion, [1, 0, 0, -5e-13], 1e-28);
});

test('output formats and precision: text rounds and hides round-off, csv and json keep every digit', async () => {
  const outputs = await Promise.all([
    ok(['rotvec', '1e-12', '0', '0', '--to', 'quat,rotvec']),
    ok(['quat', String(S), '0', '0', String(S), '--to', 'matrix']),
    ok(['quat', String(S), '0', '0', String(S), '--to', 'matrix', '--format', 'csv']),
    ok(['rotvec', '0', '0', '1', '--to', 'rotvec', '--format', 'csv', '--precision', '3']),
    ok(['angle-axis', '1', '0', '0', '1', '--to', 'quat', '--precision', '3']),
    ok(['angle-axis', '1', '0', '0', '1', '--to', 'quat', '--json', '--precision', '3']),
    ok(['quat', '1', '0', '0', '0', '--to', 'rotvec,euler:zxz', '--format', 'csv', '--header']),
    ok(['euler:ZYX', '10', '90', '0', '-d', '--to', 'euler:ZYX', '-d']),
    json(['euler:ZYX', '10', '90', '0', '-d', '--to', 'euler:ZYX']),
  ]);
  const [tiny, matrixText, matrixCsv, csv3, text3, json3, header, lockText, lockJson] = outputs;
  // rotvec 1e-12 about x: small values are kept, not rounded to zero (q = [cos 5e-13, sin 5e-13, 0, 0]).
  assert.equal(tiny, 'quaternion [w, x, y, z]    1  5e-13  0  0\nrotation vector θ·v (rad)  1e-12  0  0\n');
  // The matrix of 90 degrees about z may carry round-off in its diagonal: text prints 0,
  // csv prints the doubles as they are, within an ulp of the exact values.
  assert.match(matrixText, /^matrix R \(rows; v' = R v\)  0 {2}-1 {2}0\n/);
  assertClose(csvRows(matrixCsv)[0], [0, -1, 0, 1, 0, 0, 0, 0, 1], 3e-16);
  assert.equal(csv3, '0,0,1\n');
  // cos 0.5 = 0.8775825619, sin 0.5 = 0.4794255386.
  assert.equal(text3, 'quaternion [w, x, y, z]  0.878  0  0  0.479\n');
  assert.equal(json3, '{"quaternion": [0.878, 0, 0, 0.479]}\n');
  assert.equal(header, 'ex,ey,ez,zxz_1,zxz_2,zxz_3\n0,0,0,0,0,0\n');
  // Gimbal lock (pitch 90 degrees) is reported in text and json.
  assert.match(lockText, /\(gimbal lock/);
  assert.equal(lockJson.euler_ZYX.gimbalLock, true);
});

// ------------------------------------------------------------ errors and exit status

test('usage errors exit 2 and say what is wrong', async () => {
  const cases = [
    [[], /give an input kind/],
    [['quat'], /give the values of the quaternion/],
    [['bogus', '1', '2'], /unknown input kind "bogus"/],
    [['quat', '1', '0', '0', '0', '--to', 'bogus'], /unknown target "bogus"/],
    [['quat', '1', '0', '0', '0', '--frobnicate'], /unknown option --frobnicate/],
    [['quat', '1', '0', '0', '0', '--to'], /--to/],
    [['euler', '1', '2', '3'], /needs its sequence, as euler:ZYX/],
    [['euler:xyy', '1', '2', '3'], /"xyy" is not an Euler sequence/],
    [['euler:xYz', '1', '2', '3'], /"xYz" is not an Euler sequence/],
    [['quat', '1', '0', '0', '0', '--to', 'euler:ab'], /target "euler:ab"/],
    [['quat', '1', '0', '0', '0', '--precision', '0'], /--precision must be a whole number .* from 1 to 17, got "0"/],
    [['quat', '1', '0', '0', '0', '--precision', '2.5'], /--precision/],
    [['quat', '1', '0', '0', '0', '--format', 'xml'], /--format must be text, csv or json, got "xml"/],
    [['quat', '1', '0', '0', '0', '--json', '--format', 'csv'], /disagree/],
    [['matrix', '1', '0', '0', '0', '1', '0', '0', '0', '1', '--tolerance', '-1'], /--tolerance must be a finite number >= 0/],
    [['quat', '1', '0', '-', '0'], /- \(standard input\) must be the only value/],
    [['quat', '1', '0', '0', '0', '--skip-bad'], /apply to - \(standard input\) only/],
  ];
  await all(cases, async ([args, message]) => {
    const r = await rotcalc(args);
    assert.equal(r.status, 2, `rotcalc ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
    assert.match(r.stderr, message, `rotcalc ${args.join(' ')}`);
    assert.match(r.stderr, /rotcalc --help/);
    assert.equal(r.stdout, '');
  });
  // ... and so does the process.
  const r = await spawned(['quat', '1', '0', '0', '0', '--to', 'bogus']);
  assert.deepEqual([r.status, r.stdout], [2, '']);
  assert.match(r.stderr, /unknown target "bogus"/);
});

test('bad input exits 1 with a message naming the problem and the value; never a NaN', async () => {
  const cases = [
    [['quat', '0', '0', '0', '0'], /zero length .* \[0, 0, 0, 0\]/],
    [['quat', '1', '0', '0'], /a quaternion takes 4 numbers, but the text has 3/],
    [['rotvec', '1', '2'], /a rotation vector takes 3 numbers, but the text has 2/],
    [['quat', 'nan', '0', '0', '0'], /cannot read "nan".*NaN/],
    [['rotvec', '1e400', '0', '0'], /e\[0\] must be a finite number, got Infinity/],
    [['rotvec', '[1e400, 0, 0]'], /too large/],
    [['rotvec', '1.5e308', '1.5e308', '0'], /the length of e overflows a double/],
    [['matrix', '1', '0', '0', '0', '1', '0', '0', '0', '-1'], /det R = -1 is not positive \(a reflection/],
    [['matrix', '1', '0', '0', '0', '1', '0', '0', '0', '1.01'], /exceeds the tolerance .* pass --orthonormalize/],
    [['quat', '1deg', '0', '0', '0'], /a quaternion has no angles/],
    [['auto', '1', '0', '0', '0'], /fit several representations .*name the kind/],
    [['quat', '{"matrix": [1,0,0,0,1,0,0,0,1]}'], /holds a matrix, not a quaternion/],
    [['angle-axis', '1', '0', '0', '0'], /axis has zero length/],
  ];
  await all(cases, async ([args, message]) => {
    const r = await rotcalc(args);
    assert.equal(r.status, 1, `rotcalc ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
    assert.match(r.stderr, message, `rotcalc ${args.join(' ')}`);
    assert.equal(r.stdout, '');
  });
  const r = await spawned(['quat', '0', '0', '0', '0']);
  assert.deepEqual([r.status, r.stdout], [1, '']);
  assert.match(r.stderr, /^rotcalc: .*zero length/);
  // Accepted with --orthonormalize or a wider tolerance.
  const [a, b] = await Promise.all([
    json(['matrix', '1 0 0 0 1 0 0 0 1.01', '--orthonormalize', '--to', 'quat']),
    json(['matrix', '1 0 0 0 1 0 0 0 1.01', '--tolerance', '0.05', '--to', 'quat']),
  ]);
  assertClose(a.quaternion, [1, 0, 0, 0], 1e-15);
  assertClose(b.quaternion, [1, 0, 0, 0], 1e-15);
});

test('--help shows usage with the examples; --version prints the package version', async () => {
  const [help, h, version, v] = await Promise.all([ok(['--help']), ok(['-h']), ok(['--version']), ok(['-v'])]);
  assert.equal(help, h);
  assert.match(help, /^rotcalc \d+\.\d+\.\d+: convert a 3D rotation/);
  for (const example of [
    'rotcalc quat 0.7071068 0 0 0.7071068 --to euler:ZYX --degrees',
    'rotcalc matrix "[[0,-1,0],[1,0,0],[0,0,1]]" --to all',
    'rotcalc euler:xyz 10 20 30 --degrees --to quat --scalar-last --json',
    "printf '0 0 1.5708\\n0.1 0.2 0.3\\n' | rotcalc rotvec - --to matrix --format csv",
  ]) assert.ok(help.includes(example), `--help lacks: ${example}`);
  assert.equal(version, `rotcalc ${PKG.version}\n`);
  assert.equal(v, version);
  // The repository's wrapper runs the same program.
  const r = spawnSync(join(root, 'scripts/rotcalc'), ['--version'], { encoding: 'utf8' });
  assert.equal(r.stdout, version);
});

// ------------------------------------------------------------ standard input

test('stdin: one rotation per line; blank lines, # comments, CRLF and a last line without newline', async () => {
  const input = '# yaw angles\n0 0 0.5\n\n  0 0 -0.5  \r\n[0, 0, 1]';
  const [mixed, csv, text, jsonLines] = await Promise.all([
    // A line may name its own units (then the chunk is read line by line).
    ok(['euler:ZYX', '-', '--to', 'rotvec', '--format', 'csv'], '90deg 0 0\n1.5707963267948966 0 0\n[0, 0, 90°]\n'),
    ok(['rotvec', '-', '--to', 'euler:ZYX', '--format', 'csv'], input),
    ok(['quat', '-', '--to', 'rotvec'], '1 0 0 0\n0 0 0 1\n'),
    ok(['quat', '-', '--to', 'quat', '--json'], '1 0 0 0\n0 0 0 -2\n'),
  ]);
  assertClose(csvRows(mixed), [[0, 0, Math.PI / 2], [0, 0, Math.PI / 2], [Math.PI / 2, 0, 0]], 1e-15);
  assertClose(csvRows(csv), [[0.5, 0, 0], [-0.5, 0, 0], [1, 0, 0]], 1e-15);
  // Text rows and JSON Lines.
  assert.equal(text, '0 0 0\n0 0 3.141592654\n');
  const lines = jsonLines.trim().split('\n').map(JSON.parse);
  assert.deepEqual(lines, [{ quaternion: [1, 0, 0, 0] }, { quaternion: [0, 0, 0, 1] }]);
});

test('stdin: a malformed line stops the run with its line number, after the lines before it', async () => {
  const input = '0 0 0.5\n0 0 0.25\n0 0\n0 0 1\n';
  const r = await spawned(['rotvec', '-', '--to', 'rotvec', '--format', 'csv'], input);
  assert.equal(r.status, 1);
  assert.equal(r.stdout, '0,0,0.5\n0,0,0.25\n');
  assert.equal(r.stderr, 'rotcalc: line 3: a rotation vector takes 3 numbers, but the text has 2\n');
  await all([['0 0 nan', /line 2: cannot read "nan"/], ['0 0 1e999', /line 2: .*finite number, got Infinity/], ['0 0 0 0', /line 2: a rotation vector takes 3/]], async ([bad, message]) => {
    const s = await rotcalc(['rotvec', '-', '--to', 'quat'], `0 0 0\n${bad}\n`);
    assert.equal(s.status, 1);
    assert.match(s.stderr, message);
    assert.equal(s.stdout, '1 0 0 0\n');
  });
  const z = await rotcalc(['quat', '-', '--to', 'quat'], '1 0 0 0\n\n0 0 0 0\n');
  assert.equal(z.status, 1);
  assert.match(z.stderr, /^rotcalc: line 3: .*zero length/);
});

test('stdin: --skip-bad reports each bad line on stderr, skips it and goes on', async () => {
  const r = await spawned(['rotvec', '-', '--to', 'rotvec', '--format', 'csv', '--skip-bad'], '0 0 0.5\nx y z\n0 0 0.25\n1 2\n');
  assert.equal(r.status, 0);
  assert.equal(r.stdout, '0,0,0.5\n0,0,0.25\n');
  assert.equal(r.stderr, [
    'rotcalc: line 2 skipped: cannot read "x" in the text',
    'rotcalc: line 4 skipped: a rotation vector takes 3 numbers, but the text has 2',
    'rotcalc: skipped 2 bad lines, converted 2',
    '',
  ].join('\n'));
});

test('stdin streams: a line is answered before the input ends', async () => {
  const child = spawn(process.execPath, [CLI, 'quat', '-', '--to', 'rotvec', '--format', 'csv']);
  child.stdout.setEncoding('utf8');
  let out = '';
  const first = new Promise((resolve) => child.stdout.on('data', (d) => { out += d; if (out.includes('\n')) resolve(); }));
  child.stdin.write('0 0 0 1\n'); // the input stays open
  await first;
  assert.equal(out, '0,0,3.141592653589793\n');
  child.stdin.end('1 0 0 0\n');
  const status = await new Promise((resolve) => child.on('close', resolve));
  assert.equal(status, 0);
  assert.equal(out, '0,0,3.141592653589793\n0,0,0\n');
});

test('stdin: many lines across chunks, with the progress line on a terminal', async () => {
  const n = 120001; // more than 1e5 lines, across many chunks
  const input = Array.from({ length: n }, (_, i) => `0 0 ${(i % 1000) / 1000}`).join('\n');
  const dir = mkdtempSync(join(tmpdir(), 'rotcalc-cli-'));
  try {
    const file = join(dir, 'in.txt');
    writeFileSync(file, input);
    const hasScript = spawnSync('script', ['--version']).error?.code !== 'ENOENT';
    const [plain, forced, tty] = await Promise.all([
      // Not a terminal: no progress line unless asked for.
      spawned(['rotvec', '-', '--to', 'rotvec', '--format', 'csv'], input),
      spawned(['rotvec', '-', '--to', 'quat', '--progress'], input),
      // On a terminal (script(1) gives the process one): shown without asking.
      hasScript ? new Promise((resolve) => {
        const child = spawn('script', ['-qec', `${process.execPath} ${CLI} rotvec - --to quat <${file} >/dev/null`, '/dev/null'], { stdio: ['ignore', 'pipe', 'pipe'] });
        let out = '';
        child.stdout.setEncoding('utf8').on('data', (d) => { out += d; });
        child.on('close', (status) => resolve({ status, stdout: out }));
      }) : null,
    ]);
    assert.equal(plain.status, 0);
    assert.equal(plain.stderr, '');
    const rows = plain.stdout.trim().split('\n');
    assert.equal(rows.length, n);
    for (const i of [0, 8191, 8192, 8199, 65537, n - 1]) {
      assertClose(rows[i].split(',').map(Number), [0, 0, (i % 1000) / 1000], 1e-16, `row ${i}`);
    }
    assert.equal(forced.status, 0);
    assert.match(forced.stderr, /\rrotcalc: 1\d{5} lines read, 1\d{5} converted/);
    assert.match(forced.stderr, /\rrotcalc: 120001 lines read, 120001 converted\n$/);
    if (tty) {
      assert.equal(tty.status, 0, tty.stdout);
      assert.match(tty.stdout, /rotcalc: 120001 lines read, 120001 converted/);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('stdin --skip-bad: lines the core rejects (zero quaternion, reflection, zero axis) are skipped too', async () => {
  const [quat, matrix, axis, mixed] = await Promise.all([
    rotcalc(['quat', '-', '--to', 'quat', '--skip-bad'], '1 0 0 0\n0 0 0 0\n0 0 0 1\n'),
    rotcalc(['matrix', '-', '--to', 'quat', '--skip-bad'], '1 0 0 0 1 0 0 0 -1\n1 0 0 0 1 0 0 0 1\n'),
    rotcalc(['angle-axis', '-', '--to', 'quat', '--skip-bad'], '0 0 0 0\n3.141592653589793 1 0 0\n'),
    // One line the parser rejects and one the core rejects in the same run.
    rotcalc(['quat', '-', '--to', 'quat', '--skip-bad'], '0 0 0 0\n1 0 0\n0 1 0 0\n'),
  ]);
  assert.deepEqual([quat.status, quat.stdout], [0, '1 0 0 0\n0 0 0 1\n']);
  assert.equal(quat.stderr, 'rotcalc: line 2 skipped: Rotation.fromQuaternion: q has zero length and names no rotation: [0, 0, 0, 0]\n'
    + 'rotcalc: skipped 1 bad line, converted 2\n');
  assert.deepEqual([matrix.status, matrix.stdout], [0, '1 0 0 0\n']);
  assert.match(matrix.stderr, /^rotcalc: line 1 skipped: .*det R = -1 is not positive \(a reflection/);
  assert.match(matrix.stderr, /rotcalc: skipped 1 bad line, converted 1\n$/);
  assert.deepEqual([axis.status, axis.stdout], [0, '0 1 0 0\n']);
  assert.match(axis.stderr, /^rotcalc: line 1 skipped: .*axis has zero length/);
  assert.deepEqual([mixed.status, mixed.stdout], [0, '0 1 0 0\n']);
  assert.match(mixed.stderr, /line 1 skipped: .*zero length/);
  assert.match(mixed.stderr, /line 2 skipped: a quaternion takes 4 numbers, but the text has 3/);
  assert.match(mixed.stderr, /rotcalc: skipped 2 bad lines, converted 1\n$/);
  // Without --skip-bad, the earlier of the two stops the run.
  const stop = await rotcalc(['quat', '-', '--to', 'quat'], '1 0 0 0\n0 0 0 0\n1 0 0\n');
  assert.deepEqual([stop.status, stop.stdout], [1, '1 0 0 0\n']);
  assert.match(stop.stderr, /^rotcalc: line 2: .*zero length/);
});

test('stdin: the chunk boundary (8192 lines) loses, repeats and misnumbers nothing', async () => {
  const CHUNK = 8192;
  const good = (n) => Array.from({ length: n }, (_, i) => `0 0 ${(i % 4) / 4}`); // exact round trips
  const expected = (n) => good(n).map((l) => l.replaceAll(' ', ','));
  const lines = (text) => text.trim().split('\n');
  const [lastOfFirst, firstOfSecond, skipped, core, comments] = await Promise.all([
    // A bad last line of the first chunk: the lines before it, then the error.
    rotcalc(['rotvec', '-', '--to', 'rotvec', '--format', 'csv'], [...good(CHUNK - 1), '0 0', ...good(3)].join('\n')),
    // A bad first line of the second chunk: the whole first chunk is printed.
    rotcalc(['rotvec', '-', '--to', 'rotvec', '--format', 'csv'], [...good(CHUNK), 'x', ...good(3)].join('\n')),
    // --skip-bad across the boundary: every good line once, in order.
    rotcalc(['rotvec', '-', '--to', 'rotvec', '--format', 'csv', '--skip-bad'], [...good(CHUNK - 1), '0 0', 'y', ...good(2)].join('\n')),
    // A line the core rejects on the boundary.
    rotcalc(['quat', '-', '--to', 'rotvec', '--format', 'csv', '--skip-bad'], [...Array(CHUNK - 1).fill('1 0 0 0'), '0 0 0 0', '0 0 0 1'].join('\n')),
    // Blank lines and comments count in line numbers, not in a chunk.
    rotcalc(['rotvec', '-', '--to', 'rotvec', '--format', 'csv'], ['# header', '', ...good(CHUNK), '1 2'].join('\n')),
  ]);
  assert.equal(lastOfFirst.status, 1);
  assert.deepEqual(lines(lastOfFirst.stdout), expected(CHUNK - 1));
  assert.equal(lastOfFirst.stderr, `rotcalc: line ${CHUNK}: a rotation vector takes 3 numbers, but the text has 2\n`);
  assert.equal(firstOfSecond.status, 1);
  assert.deepEqual(lines(firstOfSecond.stdout), expected(CHUNK));
  assert.equal(firstOfSecond.stderr, `rotcalc: line ${CHUNK + 1}: cannot read "x" in the text\n`);
  assert.equal(skipped.status, 0);
  assert.deepEqual(lines(skipped.stdout), [...expected(CHUNK - 1), ...expected(2)]);
  assert.equal(skipped.stderr, [
    `rotcalc: line ${CHUNK} skipped: a rotation vector takes 3 numbers, but the text has 2`,
    `rotcalc: line ${CHUNK + 1} skipped: cannot read "y" in the text`,
    `rotcalc: skipped 2 bad lines, converted ${CHUNK + 1}`, ''].join('\n'));
  assert.equal(core.status, 0);
  assert.equal(lines(core.stdout).length, CHUNK);
  assert.equal(lines(core.stdout).at(-1), '0,0,3.141592653589793');
  assert.match(core.stderr, new RegExp(`^rotcalc: line ${CHUNK} skipped: .*zero length.*\\nrotcalc: skipped 1 bad line, converted ${CHUNK}\\n$`));
  assert.equal(comments.status, 1);
  assert.equal(lines(comments.stdout).length, CHUNK);
  assert.equal(comments.stderr, `rotcalc: line ${CHUNK + 3}: a rotation vector takes 3 numbers, but the text has 2\n`);
});

test('--skip-bad lists the first 100 bad lines, then says the rest are skipped silently', async () => {
  const input = ['0 0 0', ...Array.from({ length: 102 }, () => 'x'), '0 0 1'].join('\n');
  const r = await rotcalc(['rotvec', '-', '--to', 'rotvec', '--skip-bad'], input);
  assert.equal(r.status, 0);
  assert.equal(r.stdout, '0 0 0\n0 0 1\n');
  const messages = r.stderr.trim().split('\n');
  assert.equal(messages.length, 102);
  assert.equal(messages[0], 'rotcalc: line 2 skipped: cannot read "x" in the text');
  assert.equal(messages[99], 'rotcalc: line 101 skipped: cannot read "x" in the text');
  assert.equal(messages[100], 'rotcalc: further bad lines are skipped without a message');
  assert.equal(messages[101], 'rotcalc: skipped 102 bad lines, converted 2');
});

test('a typographic minus (U+2212) is read in arguments, quoted text and standard input', async () => {
  const M = '\u2212';
  const [args, quoted, stdin, degrees] = await Promise.all([
    ok(['rotvec', `${M}0.5`, '0', '0', '--to', 'rotvec', '--format', 'csv']),
    ok(['quat', `[0.5, ${M}0.5, 0.5, ${M}0.5]`, '--to', 'quat', '--format', 'csv']),
    ok(['rotvec', '-', '--to', 'rotvec', '--format', 'csv'], `${M}0.5 0 0\n0 ${M}25e${M}2 0\n`),
    ok(['euler:ZYX', `${M}90°`, '0', '0', '--to', 'quat', '--format', 'csv']),
  ]);
  assert.equal(args, '-0.5,0,0\n');
  assert.equal(quoted, '0.5,-0.5,0.5,-0.5\n');
  assert.equal(stdin, '-0.5,0,0\n0,-0.25,0\n');
  // -90 degrees about z: [cos(-pi/4), 0, 0, sin(-pi/4)].
  assertClose(csvRows(degrees)[0], [Math.SQRT1_2, 0, 0, -Math.SQRT1_2], 2.3e-16);
});
