// The command line's davenport:AXES:ORDER reading and --group beyond
// cli-davenport-group.test.mjs, from the mutation run of cli.mjs: the
// empty parts of a target, signed letters in a message, blanks around the
// parts, and --group and the frame change on the line-by-line path
// (--skip-bad). Values by hand: ros is east, north, up and ned north, east,
// down, so a yaw of a degrees in ros is 90 - a in ned; C4 (quarter turns
// about z) then takes it to within 45 degrees.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runCli } from './cli-runner.mjs';

const FORM = 'davenport:AXES:ORDER, e.g. davenport:zxz:intrinsic or davenport:[1,1,0];z;[1,-1,0]:extrinsic';
const AGAIN = '\n(rotcalc --help shows the usage)\n';

async function usage(args, stderr) {
  const r = await runCli(args);
  assert.equal(r.status, 2, `rotcalc ${args.join(' ')}: ${r.stdout}${r.stderr}`);
  assert.equal(r.stdout, '');
  assert.equal(r.stderr, `rotcalc: ${stderr}${AGAIN}`);
}
const identity = ['quat', '1', '0', '0', '0', '--to'];

test('davenport targets: an empty axes part, empty or blank vector entries, anything after the third axis', async () => {
  await usage([...identity, 'davenport::intrinsic'],
    `target "davenport::intrinsic" needs three axes, each a letter x, y, z (signed: -x) or a vector [a,b,c]: ${FORM}`);
  await usage([...identity, 'davenport:[1,,0];y;z:extrinsic'],
    'target "davenport:[1,,0];y;z:extrinsic": the axis [1,,0] must be 3 finite numbers separated by commas');
  await usage([...identity, 'davenport:[1, ,0];y;z:extrinsic'],
    'target "davenport:[1, ,0];y;z:extrinsic": the axis [1, ,0] must be 3 finite numbers separated by commas');
  await usage([...identity, 'davenport:xyzq:extrinsic'],
    `target "davenport:xyzq:extrinsic" needs three axes, each a letter x, y, z (signed: -x) or a vector [a,b,c]: ${FORM}`);
  // A signed letter is the axis times -1, with no -0 in it.
  await usage([...identity, 'davenport:-x;-x;z:extrinsic'],
    'target davenport:-x;-x;z:extrinsic: consecutive axes must be orthogonal, but axes[0] and axes[1] have cosine 1 (at most 1e-7 in size is accepted): [[-1, 0, 0], [-1, 0, 0], [0, 0, 1]]');
});

test('davenport targets: blanks around the axes are read', async () => {
  // (the label shows the axes as typed, without the blanks around them)
  for (const [target, label] of [['davenport:x;y;z :extrinsic', 'davenport x;y;z (extrinsic, rad)'],
    ['davenport: x ; y ; z :intrinsic', 'davenport x ; y ; z (intrinsic, rad)']]) {
    const r = await runCli([...identity, target]);
    assert.equal(r.status, 0, r.stderr);
    assert.equal(r.stdout, `${label}  0  0  0\n`);
  }
});

test('--group with blanks around its parts, and with the frame change on the line-by-line path', async () => {
  const one = await runCli(['euler:ZYX', '100', '0', '0', '-d', '--group', ' C4 : z ', '--to', 'euler:ZYX']);
  assert.equal(one.status, 0, one.stderr);
  assert.equal(one.stdout, 'euler ZYX (intrinsic, deg)  10  0  0\n');
  const input = '100 0 0\nbad\n200 0 0\n';
  const notice = 'rotcalc: line 2 skipped: cannot read "bad" in the text\nrotcalc: skipped 1 bad line, converted 2\n';
  const framed = await runCli(['euler:ZYX', '-', '-d', '--from-frame', 'ros', '--to-frame', 'ned', '--to', 'euler:ZYX', '--skip-bad'], input);
  assert.equal(framed.status, 0);
  assert.equal(framed.stdout, '-10 0 0\n-110 0 0\n');
  assert.equal(framed.stderr, notice);
  const grouped = await runCli(['euler:ZYX', '-', '-d', '--from-frame', 'ros', '--to-frame', 'ned', '--group', 'C4', '--to', 'euler:ZYX', '--skip-bad'], input);
  assert.equal(grouped.status, 0);
  assert.equal(grouped.stdout, '-10 0 0\n-20 0 0\n');
  assert.equal(grouped.stderr, notice);
  const plain = await runCli(['euler:ZYX', '-', '-d', '--group', 'C4', '--to', 'euler:ZYX', '--skip-bad'], input);
  assert.equal(plain.stdout, '10 0 0\n20 0 0\n');
});

test('euler targets and input kinds without a sequence, or with one that is no Euler sequence', async () => {
  const needs = 'needs its sequence, as euler:ZYX (upper case: intrinsic) or euler:xyz (lower case: extrinsic)';
  const notOne = 'is not an Euler sequence: use 3 letters of x, y, z, all lower case (extrinsic) or all upper case (intrinsic), no letter twice in a row';
  await usage([...identity, 'euler'], `target "euler" ${needs}`);
  await usage([...identity, 'euler:'], `target "euler:" ${needs}`);
  await usage([...identity, 'euler:xyq'], `target "euler:xyq": "xyq" ${notOne}`);
  await usage(['euler', '1', '2', '3'], `input kind "euler" ${needs}`);
  await usage(['euler:', '1', '2', '3'], `input kind "euler:" ${needs}`);
  await usage(['euler:XYQ', '1', '2', '3'], `input kind "euler:XYQ": "XYQ" ${notOne}`);
});
