// --from-frame and --to-frame on the command line, one value and stdin.
// Expected values are the conversions other projects publish (see
// frames.test.mjs for their sources), not rotcalc's own output.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runCli } from './cli-runner.mjs';

const S = Math.SQRT1_2;

const rotcalc = runCli;

const numbers = (line) => line.split(',').map(Number);
const close = (a, b, tol = 1e-15) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= tol);

test('the worked example: Unity +90 degrees about up is ROS -90 degrees about z', async () => {
  const r = await rotcalc(['quat', '0', '0.7071068', '0', '0.7071068', '--scalar-last', '--from-frame', 'unity', '--to-frame', 'ros', '--to', 'quat', '--format', 'csv']);
  assert.equal(r.status, 0, r.stderr);
  // ROS-TCP-Connector: (x, y, z, w) -> (z, -x, y, -w) = (0, 0, 0.7071068, -0.7071068), the same rotation as its negative.
  assert.ok(close(numbers(r.stdout.trim()), [0, 0, -S, S], 1e-7), r.stdout);
});

test('stdin: every line is converted, in one batch', async () => {
  const lines = ['0 0.7071068 0 0.7071068', '0 0 0 1', '1 0 0 0'];
  const r = await rotcalc(['quat', '-', '--scalar-last', '--from-frame', 'unity', '--to-frame', 'ros', '--to', 'quat', '--format', 'csv'], `${lines.join('\n')}\n`);
  assert.equal(r.status, 0, r.stderr);
  const out = r.stdout.trim().split('\n').map(numbers);
  assert.equal(out.length, 3);
  assert.ok(close(out[0], [0, 0, -S, S], 1e-7));
  assert.ok(close(out[1], [0, 0, 0, 1]));
  // Unity (x, y, z, w) = (1, 0, 0, 0), a half turn about right (x): ROS (z, -x, y, -w) = (0, -1, 0, 0), about -y = right.
  assert.ok(close(out[2], [0, 1, 0, 0]) || close(out[2], [0, -1, 0, 0]), JSON.stringify(out[2]));
});

test('stdin: a ROS camera link at rest is its optical frame turned, with custom signed axes', async () => {
  // ROS (x forward, y left, z up) to REP 103 "_optical" (x right, y down, z forward) = -y-z+x.
  const r = await rotcalc(['quat', '-', '--from-frame', 'ros', '--to-frame', '-y-z+x', '--to', 'matrix', '--format', 'csv'], '1 0 0 0\n');
  assert.equal(r.status, 0, r.stderr);
  assert.deepEqual(numbers(r.stdout.trim()), [1, 0, 0, 0, 1, 0, 0, 0, 1]); // the identity stays (a conjugation)
});

test('bad conventions are usage errors, before any input is read', async () => {
  let r = await rotcalc(['quat', '1', '0', '0', '0', '--from-frame', 'unity']);
  assert.equal(r.status, 2);
  assert.match(r.stderr, /--from-frame needs --to-frame/);
  r = await rotcalc(['quat', '-', '--from-frame', 'unity', '--to-frame', 'rosx'], '1 0 0 0\n');
  assert.equal(r.status, 2);
  assert.equal(r.stdout, '');
  assert.match(r.stderr, /--to-frame is not a known coordinate convention: "rosx" \(known: ros, ned, enu, opencv, opengl, unity, unreal, blender/);
  r = await rotcalc(['quat', '1', '0', '0', '0', '--from-frame', '+x+y', '--to-frame', 'ros']);
  assert.equal(r.status, 2);
  assert.match(r.stderr, /--from-frame "\+x\+y" is not three signed axes/);
});

test('an option where a convention belongs is a usage error naming both, not a convention called --to-frame', async () => {
  let r = await rotcalc(['quat', '1', '0', '0', '0', '--from-frame', '--to-frame', 'ros']);
  assert.equal(r.status, 2);
  assert.equal(r.stdout, '');
  assert.match(r.stderr, /--from-frame needs a convention name, got the option --to-frame/);
  r = await rotcalc(['quat', '1', '0', '0', '0', '--from-frame', 'ros', '--to-frame', '--to', 'quat']);
  assert.equal(r.status, 2);
  assert.match(r.stderr, /--to-frame needs a convention name, got the option --to\b/);
  // A signed-axes convention starts with one dash and stays a value.
  r = await rotcalc(['quat', '1', '0', '0', '0', '--from-frame', '-y+z+x', '--to-frame', 'unity', '--to', 'quat', '--format', 'csv']);
  assert.equal(r.status, 0, r.stderr);
});
