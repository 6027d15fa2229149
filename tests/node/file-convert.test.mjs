// The file converter behind the page's "Convert a file" area (web/file/convert.mjs),
// in Node: files made here (CSV with a header and time stamps, .npy from a
// small writer below, JSON), converted, and read back row by row against the
// single-value Rotation API and hand-derived rotations; bad rows in both
// modes; empty and binary files; chunk boundaries anywhere; the CLI's digits.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { init } from 'rotcalc';
import { convertBytes, createConverter, CHUNK_ROWS, FileError, guessColumns, parseColumnList } from '../../web/file/convert.mjs';
import { runCli } from './cli-runner.mjs';
import { random } from './helpers.mjs';

const lib = await init();
const { Rotation } = lib;
const enc = (s) => new TextEncoder().encode(s);
const dec = (b) => new TextDecoder().decode(b);
const H = Math.SQRT1_2;

const next = random(16);
/** n random quaternions [w, x, y, z] of varied length, each written at full precision. */
const quats = (n) => Array.from({ length: n }, () => [0, 1, 2, 3].map(() => 2 * next() - 1));

/** A tiny .npy writer (format 1.0, C order), as NumPy's np.save lays it out. */
function npy(values, shape, descr = '<f8') {
  let dict = `{'descr': '${descr}', 'fortran_order': False, 'shape': (${shape.join(', ')}${shape.length === 1 ? ',' : ''}), }`;
  dict += ' '.repeat((64 - ((10 + dict.length + 1) % 64)) % 64) + '\n';
  const data = descr === '<f4' ? new Float32Array(values) : new Float64Array(values);
  const out = new Uint8Array(10 + dict.length + data.byteLength);
  out.set([0x93, 0x4e, 0x55, 0x4d, 0x50, 0x59, 1, 0, dict.length & 255, dict.length >> 8]);
  for (let i = 0; i < dict.length; ++i) out[10 + i] = dict.charCodeAt(i);
  out.set(new Uint8Array(data.buffer), 10 + dict.length);
  return out;
}

/** A tiny .npy reader: { descr, shape, data (Float64Array) }. */
function readNpy(bytes) {
  assert.deepEqual(Array.from(bytes.subarray(0, 8)), [0x93, 0x4e, 0x55, 0x4d, 0x50, 0x59, 1, 0]);
  const len = bytes[8] | (bytes[9] << 8);
  assert.equal((10 + len) % 64, 0, 'the data starts 64-byte aligned');
  const header = dec(bytes.subarray(10, 10 + len));
  const shape = /'shape': \(([^)]*)\)/.exec(header)[1].split(',').map((s) => s.trim()).filter(Boolean).map(Number);
  const descr = /'descr': '([^']*)'/.exec(header)[1];
  const data = new Float64Array(bytes.slice(10 + len).buffer);
  return { descr, shape, data };
}

const lines = (bytes) => dec(bytes).split('\n').filter((l) => l !== '');

test('CSV with a header, time stamps and positions: the quaternion columns are found by name, the rest passes through in place', () => {
  const q = quats(40);
  const rows = q.map((v, i) => [`${(i * 0.01).toFixed(2)}`, `${i}.5`, '-2', '3e1', v[1], v[2], v[3], v[0], `"id ${i}, ok"`]);
  // TUM-like: x, y, z are positions (no w), qx..qw the rotation, in x, y, z, w order.
  const text = `timestamp,x,y,z,qx,qy,qz,qw,label\n${rows.map((r) => r.join(',')).join('\n')}\n`;
  const { bytes, stats } = convertBytes(lib, enc(text), { output: { kinds: ['matrix', 'quat'] } });
  assert.deepEqual(stats.columns, ['qw', 'qx', 'qy', 'qz']);
  const out = lines(bytes);
  assert.equal(out[0], 'timestamp,x,y,z,r00,r01,r02,r10,r11,r12,r20,r21,r22,qw,qx,qy,qz,label');
  assert.equal(out.length, 41);
  out.slice(1).forEach((line, i) => {
    const cells = line.split(',');
    assert.deepEqual(cells.slice(0, 4), rows[i].slice(0, 4), `row ${i}: passed through as written`);
    assert.equal(cells.slice(17).join(','), rows[i][8]);
    const r = Rotation.fromQuaternion(q[i]);
    assert.deepEqual(cells.slice(4, 13).map(Number), r.toMatrix().flat(), `row ${i}: matrix`);
    assert.deepEqual(cells.slice(13, 17).map(Number), r.toQuaternion(), `row ${i}: quaternion`);
  });
});

test('hand-derived rows: a quarter turn about z, a half turn about x, the identity', () => {
  const text = 'qw qx qy qz\n1 0 0 0\n0.7071067811865476 0 0 0.7071067811865476\n0 1 0 0\n';
  const out = lines(convertBytes(lib, enc(text), { output: { kinds: ['matrix', 'rotvec', 'euler'], degrees: true } }).bytes);
  assert.deepEqual(out[1].split(',').map(Number), [1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0]);
  // Rz(90 deg) = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]; e = (0, 0, 90 deg); ZYX = (90, 0, 0).
  // (The file's 0.7071067811865476 is sqrt(1/2) rounded: e's length is 90 deg within 2 ulps.)
  const row = out[2].split(',').map(Number);
  assert.deepEqual(row.slice(0, 11), [0, -1, 0, 1, 0, 0, 0, 0, 1, 0, 0]);
  assert.ok(Math.abs(row[11] - 90) <= 2 * 90 * Number.EPSILON, `ez = ${row[11]}`);
  assert.deepEqual(row.slice(12), [90, 0, 0]);
  // Rx(180 deg) = diag(1, -1, -1); e = (180, 0, 0).
  assert.deepEqual(out[3].split(',').slice(0, 12).map(Number), [1, 0, 0, 0, -1, 0, 0, 0, -1, 180, 0, 0]);
});

test('the same file gives byte-identical output twice and for any chunk size; more rows than one RotationArray chunk', () => {
  const n = CHUNK_ROWS * 2 + 17;
  const q = quats(n);
  const text = `t,qw,qx,qy,qz\n${q.map((v, i) => `${i},${v.join(',')}`).join('\n')}\n`;
  const options = { output: { kinds: ['matrix', 'euler'], seq: 'xyz' } };
  const a = convertBytes(lib, enc(text), options).bytes;
  const b = convertBytes(lib, enc(text), options).bytes;
  const c = convertBytes(lib, enc(text), options, 4093).bytes;
  assert.equal(Buffer.compare(a, b), 0);
  assert.equal(Buffer.compare(a, c), 0);
  const out = lines(a);
  assert.equal(out.length, n + 1);
  for (const i of [0, CHUNK_ROWS - 1, CHUNK_ROWS, n - 1]) {
    const cells = out[i + 1].split(',').map(Number);
    const r = Rotation.fromQuaternion(q[i]);
    assert.equal(cells[0], i);
    assert.deepEqual(cells.slice(1, 10), r.toMatrix().flat());
    assert.deepEqual(cells.slice(10), r.toEuler('xyz').angles);
  }
  // Small pieces: a line split anywhere, even a UTF-8 character.
  const small = `id;qw;qx;qy;qz\nä;1;0;0;0\nβ;0;0;1;0\n`;
  const whole = convertBytes(lib, enc(small), { output: { kinds: ['quat'] } }).bytes;
  assert.equal(dec(whole), 'id,qw,qx,qy,qz\nä,1,0,0,0\nβ,0,0,1,0\n');
  for (const size of [1, 2, 3, 5]) assert.equal(Buffer.compare(convertBytes(lib, enc(small), { output: { kinds: ['quat'] } }, size).bytes, whole), 0);
});

test('the CLI with the same options prints the same numbers (full digits and 6 significant digits)', async () => {
  const q = quats(50);
  const text = `${q.map((v) => v.join(' ')).join('\n')}\n`;
  for (const [precision, flags] of [[undefined, []], [6, ['--precision', '6']]]) {
    const file = dec(convertBytes(lib, enc(text), { input: { kind: 'quaternion' }, output: { kinds: ['matrix', 'rotvec', 'euler'], seq: 'ZYX', degrees: true, precision } }).bytes);
    const cli = await runCli(['quat', '-', '--to', 'matrix,rotvec,euler:ZYX', '--degrees', '--format', 'csv', ...flags], text);
    assert.equal(cli.status, 0, cli.stderr);
    assert.equal(file, cli.stdout);
  }
});

test('headers of other kinds: r11..r33 (and r00..r22), roll/pitch/yaw in degrees, rotvec_x..z', () => {
  const r = Rotation.fromEuler('ZYX', [30, 20, 10], { degrees: true });
  const m = r.toMatrix().flat();
  const names = [1, 2, 3].flatMap((i) => [1, 2, 3].map((j) => `R${i}${j}`));
  const out1 = lines(convertBytes(lib, enc(`frame,${names.join(',')}\n7,${m.join(',')}\n`), { output: { kinds: ['quat'] } }).bytes);
  assert.equal(out1[0], 'frame,qw,qx,qy,qz');
  assert.deepEqual(out1[1].split(',').slice(1).map(Number), Rotation.fromMatrix(m).toQuaternion());

  // roll, pitch, yaw about x, y, z: the ZYX angles are (yaw, pitch, roll); the names say degrees.
  const out2 = lines(convertBytes(lib, enc('t\troll_deg\tpitch_deg\tyaw_deg\n0\t10\t20\t30\n'), { output: { kinds: ['quat'] } }).bytes);
  assert.deepEqual(out2[1].split(',').slice(1).map(Number), r.toQuaternion());
  assert.deepEqual(guessColumns(['roll', 'pitch', 'yaw']), { kind: 'euler', columns: [2, 1, 0], seq: 'ZYX', degrees: undefined });

  const e = r.toRotationVector();
  const out3 = lines(convertBytes(lib, enc(`rotvec_x,rotvec_y,rotvec_z\n${e.join(',')}\n`), { output: { kinds: ['quat'] } }).bytes);
  assert.deepEqual(out3[1].split(',').map(Number), Rotation.fromRotationVector(e).toQuaternion());
  assert.deepEqual(guessColumns(['orientation.x', 'orientation.y', 'orientation.z', 'orientation.w']), { kind: 'quaternion', columns: [3, 0, 1, 2], scalarFirst: true });
  assert.equal(guessColumns(['t', 'x', 'y', 'z']), null, 'positions are no rotation');
});

test('explicit columns: numbers, ranges and names, in the rotation order chosen', () => {
  const q = [0.5, 0.5, 0.5, 0.5]; // 120 deg about (1, 1, 1)
  const text = `1.0 9 ${q[1]} ${q[2]} ${q[3]} ${q[0]} 8\n`;
  const options = (columns) => ({ input: { kind: 'quaternion', columns, scalarFirst: false }, output: { kinds: ['matrix'] } });
  const expected = [0, 0, 1, 1, 0, 0, 0, 1, 0]; // x -> y -> z -> x
  for (const columns of ['3-6', '3,4,5,6', '3 4 5 6']) {
    const cells = lines(convertBytes(lib, enc(text), options(columns)).bytes)[0].split(',');
    assert.deepEqual(cells, ['1.0', '9', ...expected.map(String), '8']);
  }
  assert.deepEqual(parseColumnList('qw, qx,qy qz', ['t', 'qx', 'qy', 'qz', 'qw'], 4), [4, 1, 2, 3]);
  assert.throws(() => parseColumnList('1-3', null, 4), /3 given .* needs 4/);
  assert.throws(() => convertBytes(lib, enc('1 0 0 0 5\n'), { input: { kind: 'quaternion' } }), /say which 4 columns hold the quaternion \(such as 2-5\)/);
  assert.throws(() => convertBytes(lib, enc('1 0 0\n'), {}), /Euler angles or a rotation vector: choose the input kind/);
});

test('.npy in: float64 (N, 4), float32 (N, 3, 3), (N, 8) with columns; .npy out read back', () => {
  const q = quats(30);
  const a = convertBytes(lib, npy(q.flat(), [30, 4]), { output: { kinds: ['matrix'], format: 'npy' } });
  assert.equal(a.stats.format, 'npy');
  const m = readNpy(a.bytes);
  assert.equal(m.descr, '<f8');
  assert.deepEqual(m.shape, [30, 9]);
  q.forEach((v, i) => assert.deepEqual(Array.from(m.data.subarray(9 * i, 9 * i + 9)), Rotation.fromQuaternion(v).toMatrix().flat()));

  // float32 matrices: read as the float32 values are (within 1e-6 of a rotation).
  const r = Rotation.fromEuler('xyz', [0.1, 0.2, 0.3]);
  const f32 = Array.from(new Float32Array(r.toMatrix().flat()));
  const b = convertBytes(lib, npy([...f32, ...f32], [2, 3, 3], '<f4'), { output: { kinds: ['quat'] } });
  const cells = lines(b.bytes)[0].split(',').map(Number);
  assert.deepEqual(cells, Rotation.fromMatrix(f32).toQuaternion());

  // (N, 8): t, x, y, z, then the quaternion; everything else passes through.
  const rows = q.slice(0, 5).map((v, i) => [i / 10, 1, 2, 3, ...v]);
  const c = convertBytes(lib, npy(rows.flat(), [5, 8]), { input: { kind: 'quaternion', columns: '5-8' }, output: { kinds: ['rotvec'], format: 'npy' } });
  const back = readNpy(c.bytes);
  assert.deepEqual(back.shape, [5, 7]);
  rows.forEach((row, i) => {
    assert.deepEqual(Array.from(back.data.subarray(7 * i, 7 * i + 4)), row.slice(0, 4));
    assert.deepEqual(Array.from(back.data.subarray(7 * i + 4, 7 * i + 7)), Rotation.fromQuaternion(row.slice(4)).toRotationVector());
  });
  assert.throws(() => convertBytes(lib, npy([1, 2, 3, 4], [4]), {}), /shape \(4,\); I read \(N, K\) rows and \(N, 3, 3\) matrices/);
  assert.throws(() => convertBytes(lib, npy([1, 2, 3, 4], [1, 4], '<i8'), {}), /holds "<i8"; I read float64/);
  assert.throws(() => convertBytes(lib, npy([1, 0, 0, 0], [1, 4]).subarray(0, 130), {}), /ends inside row 1/);
});

test('JSON in and out: arrays of numbers, 3x3 nested matrices, objects with a packed quaternion', () => {
  const q = quats(6);
  const a = convertBytes(lib, enc(JSON.stringify(q)), { output: { kinds: ['quat', 'matrix'], format: 'json' } });
  const back = JSON.parse(dec(a.bytes));
  back.forEach((row, i) => {
    const r = Rotation.fromQuaternion(q[i]);
    assert.deepEqual(row, [...r.toQuaternion(), ...r.toMatrix().flat()]);
  });
  const mats = q.map((v) => Rotation.fromQuaternion(v).toMatrix());
  const b = JSON.parse(dec(convertBytes(lib, enc(JSON.stringify(mats)), { output: { kinds: ['quat'], format: 'json' } }).bytes));
  b.forEach((row, i) => assert.deepEqual(row, Rotation.fromMatrix(mats[i]).toQuaternion()));

  const objects = q.map((v, i) => ({ t: i * 0.5, name: `p"${i}`, q: v, extra: { a: [i] } }));
  const c = convertBytes(lib, enc(JSON.stringify(objects, null, 2)), { output: { kinds: ['matrix', 'euler'], format: 'json', degrees: true } }, 11);
  assert.deepEqual(c.stats.columns, ['q']);
  const got = JSON.parse(dec(c.bytes));
  got.forEach((o, i) => {
    const r = Rotation.fromQuaternion(q[i]);
    assert.deepEqual(Object.keys(o), ['t', 'name', 'matrix', 'euler_ZYX', 'extra']);
    assert.equal(o.t, objects[i].t);
    assert.equal(o.name, objects[i].name);
    assert.deepEqual(o.extra, objects[i].extra);
    assert.deepEqual(o.matrix, r.toMatrix());
    assert.deepEqual(o.euler_ZYX, r.toEuler('ZYX', { degrees: true }).angles);
  });
  // Objects with one key per component, to CSV.
  const d = lines(convertBytes(lib, enc('[{"t": 1, "qx": 0, "qy": 0, "qz": 1, "qw": 0}]'), { output: { kinds: ['rotvec'] } }).bytes);
  assert.deepEqual(d, ['t,ex,ey,ez', `1,0,0,${Math.PI}`]);
  assert.throws(() => convertBytes(lib, enc('{"q": [1, 0, 0, 0]}'), {}), /holds an object; I read an array of rows/);
  assert.throws(() => convertBytes(lib, enc('[[1, 0, 0, 0], [0, 1'), {}), /not closed: the file ends inside element 2 \(line 1\)/);
});

test('a bad row stops the conversion with its line number and text', () => {
  const good = Array.from({ length: 999 }, () => '1,0,0,0');
  const at = (k, line) => { const l = [...good]; l.splice(k, 0, line); return `qw,qx,qy,qz\n${l.join('\n')}\n`; };
  // A zero quaternion at line 500 (the header is line 1): found by the core, named with its line.
  assert.throws(() => convertBytes(lib, enc(at(498, '0,0,0,0')), {}),
    (e) => e instanceof FileError && e.message === 'line 500: q has zero length and names no rotation: [0, 0, 0, 0]: "0,0,0,0"' && e.text === '0,0,0,0');
  assert.throws(() => convertBytes(lib, enc(at(700, '1,0,zero,0')), {}), /^FileError: line 702: column "qy" is not a finite number: "zero": "1,0,zero,0"$/);
  assert.throws(() => convertBytes(lib, enc(at(3, '1,0,0')), {}), /^FileError: line 5: 3 values, the first row has 4: "1,0,0"$/);
  assert.throws(() => convertBytes(lib, enc(at(3, '1,0,0,NaN')), {}), /line 5: column "qz" is not a finite number: "NaN"/);
  // The first bad row is named, also when a later row fails to read.
  assert.throws(() => convertBytes(lib, enc(`qw,qx,qy,qz\n1,0,0,0\n0,0,0,0\nx,0,0,0\n`), {}), /^FileError: line 3: q has zero length/);
  // A matrix that is no rotation, with the core's reason.
  assert.throws(() => convertBytes(lib, enc('1 0 0 0 1 0 0 0 -1\n'), {}), /^FileError: line 1: m is not a rotation matrix: det R = -1 is not positive \(a reflection/);
});

test('skip bad rows: the first 100 listed, all counted, the rest converted, no NaN written', () => {
  const rows = [];
  const expected = [];
  for (let i = 0; i < 1000; ++i) {
    if (i % 7 === 3) rows.push(i % 2 ? '0 0 0 0' : `nan ${i} 0 0`);
    else {
      const q = [1, i, 0, 0];
      rows.push(q.join(' '));
      expected.push(q);
    }
  }
  const { bytes, stats } = convertBytes(lib, enc(`${rows.join('\n')}\n`), { skipBad: true, output: { kinds: ['quat', 'rotvec'] } });
  const bad = rows.filter((_, i) => i % 7 === 3).length;
  assert.equal(stats.skipped, bad);
  assert.equal(stats.rows, 1000 - bad);
  assert.equal(stats.bad.length, 100);
  assert.deepEqual(stats.bad[0], { where: 'line 4', text: '0 0 0 0', message: 'q has zero length and names no rotation: [0, 0, 0, 0]' });
  assert.deepEqual(stats.bad[1], { where: 'line 11', text: 'nan 10 0 0', message: 'column 1 is not a finite number: "nan"' });
  assert.equal(stats.bad[99].where, `line ${7 * 99 + 4}`);
  const out = lines(bytes);
  assert.equal(out.length, expected.length);
  assert.doesNotMatch(dec(bytes), /NaN|Infinity|undefined/);
  out.forEach((line, k) => {
    const r = Rotation.fromQuaternion(expected[k]);
    assert.deepEqual(line.split(',').map(Number), [...r.toQuaternion(), ...r.toRotationVector()]);
  });
});

test('an empty file, a binary file, non-UTF-8 text and a file of comments get clear messages', () => {
  assert.throws(() => convertBytes(lib, new Uint8Array(0), {}), /^FileError: the file is empty \(0 bytes\): nothing to convert$/);
  const png = Uint8Array.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 0x49, 0x48, 0x44, 0x52]);
  assert.throws(() => convertBytes(lib, png, {}), /^FileError: this is a binary file \(byte 0x1a at offset 6\), not text \(CSV, TSV, whitespace\), NumPy \.npy or JSON$/);
  assert.throws(() => convertBytes(lib, Uint8Array.from([0x31, 0x20, 0xff, 0x0a]), {}), /not UTF-8 text/);
  assert.throws(() => convertBytes(lib, enc('# nothing\n\n'), {}), /holds no rows/);
  assert.throws(() => convertBytes(lib, enc('a,b,c\n1,2,3\n'), {}), /names no rotation columns I know/);
});

test('.npy output: numbers only, and a text column says so', () => {
  assert.throws(() => convertBytes(lib, enc('name,qw,qx,qy,qz\nA,1,0,0,0\n'), { output: { format: 'npy' } }),
    /line 2: a \.npy file holds numbers only, and column "name" holds "A": choose CSV or JSON output/);
  const empty = readNpy(convertBytes(lib, enc('qw,qx,qy,qz\n'), { output: { format: 'npy' } }).bytes);
  assert.deepEqual(empty.shape, [0, 9]);
});

test('the coordinate convention change agrees with Rotation.changeBasis, and a bad one is named first', () => {
  const q = quats(10);
  const out = lines(convertBytes(lib, enc(q.map((v) => v.join(',')).join('\n')), { frames: { from: 'ros', to: 'ned' }, output: { kinds: ['quat'] } }).bytes);
  out.forEach((line, i) => assert.deepEqual(line.split(',').map(Number), Rotation.fromQuaternion(q[i]).changeBasis('ros', 'ned').toQuaternion()));
  // Hand-derived: in ROS (x east, y north, z up; body forward-left-up) yaw +90 deg faces
  // north; in NED (x north, z down; body forward-right-down) facing north is the identity,
  // and the ROS identity (facing east) is NED yaw +90 deg.
  const ned = (q) => lines(convertBytes(lib, enc(`${q.join(',')}\n`), { frames: { from: 'ros', to: 'ned' }, output: { kinds: ['euler'], degrees: true } }).bytes)[0].split(',').map(Number);
  assert.deepEqual(ned([H, 0, 0, H]), [0, 0, 0]);
  assert.deepEqual(ned([1, 0, 0, 0]), [90, 0, 0]);
  assert.throws(() => createConverter(lib, { frames: { from: 'ros', to: 'mars' } }), /coordinate conventions:.*mars/);
});

test('angle-axis, MRP and Rodrigues input: hand-derived rows, and every row as the single-value API gives it', () => {
  // 90 degrees about z (the axis of any length), 180 about x, 0 about y.
  const aa = 't,angle,ax,ay,az\n0,90,0,0,2\n1,180,1,0,0\n2,0,0,1,0\n';
  const out = lines(convertBytes(lib, enc(aa), { input: { kind: 'angleAxis', columns: '2-5', degrees: true }, output: { kinds: ['quat', 'matrix'], precision: 6 } }).bytes);
  assert.deepEqual(out.slice(1).map((l) => l.split(',')), [
    ['0', '0.707107', '0', '0', '0.707107', '0', '-1', '0', '1', '0', '0', '0', '0', '1'],
    ['1', '0', '1', '0', '0', '1', '0', '0', '0', '-1', '0', '0', '0', '-1'],
    ['2', '1', '0', '0', '0', '1', '0', '0', '0', '1', '0', '0', '0', '1'],
  ]);
  // MRP p = tan(theta/4) v: (0, 0, tan 22.5 deg) is 90 about z; Rodrigues g = tan(theta/2) v: (0, 0, 1) is 90 about z too.
  const t = Math.tan(Math.PI / 8);
  for (const [kind, row] of [['mrp', [0, 0, t]], ['rodrigues', [0, 0, 1]]]) {
    const o = lines(convertBytes(lib, enc(`${row.join(' ')}\n`), { input: { kind }, output: { kinds: ['quat'], precision: 6 } }).bytes);
    assert.deepEqual(o, ['0.707107,0,0,0.707107'], kind);
  }
  // Random rows: exactly what Rotation.fromAngleAxis / fromMRP / fromRodrigues give, at full digits.
  const rows = Array.from({ length: 50 }, () => [360 * next() - 180, 2 * next() - 1, 2 * next() - 1, 2 * next() - 1]);
  const full = lines(convertBytes(lib, enc(rows.map((r) => r.join(',')).join('\n')), { input: { kind: 'angleAxis', degrees: true }, output: { kinds: ['quat'] } }).bytes);
  rows.forEach((r, i) => assert.deepEqual(full[i].split(',').map(Number), Rotation.fromAngleAxis(r[0], r.slice(1), { degrees: true }).toQuaternion(), `row ${i}`));
  const small = rows.map((r) => r.slice(1).map((x) => x / 2));
  for (const [kind, from] of [['mrp', (v) => Rotation.fromMRP(v)], ['rodrigues', (v) => Rotation.fromRodrigues(v)]]) {
    const got = lines(convertBytes(lib, enc(small.map((r) => r.join(' ')).join('\n')), { input: { kind }, output: { kinds: ['quat'] } }).bytes);
    small.forEach((r, i) => assert.deepEqual(got[i].split(',').map(Number), from(r).toQuaternion(), `${kind} row ${i}`));
  }
  // A zero axis names no rotation: a bad row, with its line.
  assert.throws(() => convertBytes(lib, enc('90,0,0,0\n'), { input: { kind: 'angleAxis', degrees: true }, output: { kinds: ['quat'] } }),
    (e) => e instanceof FileError && /line 1/.test(e.message) && /axis/.test(e.message));
});
