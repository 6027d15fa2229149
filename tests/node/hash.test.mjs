// The page's link format (web/hash.mjs) as plain functions: what is read,
// what is refused, and that encoding then decoding gives the state back.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { decodeHash, encodeHash } from '../../web/hash.mjs';

const state = {
  src: 'quaternion', in: [0.7071067811865476, 0, 0, -0.7071067811865476], units: 'deg', order: 'xyzw', digits: 'full',
  seq: 'zxz', theme: 'dark', view: 'slerp', explain: '1', a: '90°, 0, 0, 1', ak: 'angleAxis', b: '<b>x</b>', bk: 'auto',
  v: '1, 2, 3', from: '1 0 0', to: '0 1 0', t: 0.25, cam: [-15, 40], tol: '1e-4', ff: 'unity', ft: 'ros',
};

test('encode then decode gives the state back, numbers to the bit', () => {
  const { settings, problems } = decodeHash(encodeHash(state));
  assert.deepEqual(problems, []);
  for (const [key, value] of Object.entries(state)) assert.deepEqual(settings[key], value, key);
});

test('unknown keys, bad values, prototype names and oversized text are refused, as text', () => {
  const { settings, problems } = decodeHash('#__proto__=1&constructor=2&units=<img src=x>&seq=abc&t=2&cam=1&src=euler&in=1,2&x=<script>');
  assert.deepEqual(Object.keys(settings), ['src']);
  assert.equal(Object.getPrototypeOf(settings), Object.prototype);
  assert.equal(({}).polluted, undefined);
  assert.equal(problems.length, 8);
  assert.match(problems.join('\n'), /unknown part "__proto__"/);
  assert.match(problems.join('\n'), /"units" = "<img src=x>" is not one of rad, deg/);
  assert.match(problems.join('\n'), /a euler takes 3 numbers, the link gives 2/);
  assert.match(decodeHash(`#a=${'x'.repeat(401)}`).problems[0], /longer than 400 characters/);
  assert.match(decodeHash(`#${'a'.repeat(5000)}`).problems[0], /too long/);
  assert.deepEqual(decodeHash('#src=matrix&in=1,0,zz').problems.length, 1);
  assert.deepEqual(decodeHash(''), { settings: {}, problems: [] });
  assert.match(decodeHash('#in=1,0,0,0').problems[0], /not which representation/);
  assert.match(decodeHash('#units=deg&units=rad').problems[0], /appears twice/);
});

test('every enumerated setting: each allowed value is read, anything else is refused with the choices', () => {
  const allowed = {
    units: ['rad', 'deg'], order: ['wxyz', 'xyzw'], theme: ['auto', 'light', 'dark'], view: ['main', 'slerp'],
    tol: ['typed', '1e-9', '1e-6', '1e-4', '1e-3', '1e-2'], explain: ['0', '1'], file: ['0', '1'],
    digits: ['3', '4', '5', '6', '7', '8', '9', '10', '11', '12', '13', '14', '15', '16', '17', 'full'],
    src: ['quaternion', 'matrix', 'angleAxis', 'rotationVector', 'euler', 'mrp', 'rodrigues'],
    ak: ['auto', 'quaternion', 'matrix', 'angleAxis', 'rotationVector', 'euler', 'mrp', 'rodrigues'],
    seq: ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ',
      'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'],
  };
  allowed.bk = allowed.ak;
  for (const [key, values] of Object.entries(allowed)) {
    for (const value of values) {
      assert.deepEqual(decodeHash(`#${key}=${value}`), { settings: { [key]: value }, problems: [] }, `${key}=${value}`);
    }
    const { settings, problems } = decodeHash(`#${key}=nope`);
    assert.deepEqual(settings, {}, key);
    const listed = values.slice(0, 6).join(', ') + (values.length > 6 ? ', …' : '');
    assert.deepEqual(problems, [`"${key}" = "nope" is not one of ${listed}`], key);
  }
  // Case matters where it means something: "Zyx" is neither extrinsic nor intrinsic.
  assert.equal(decodeHash('#seq=Zyx').problems.length, 1);
  assert.equal(decodeHash('#units=DEG').problems.length, 1);
});

test('the size limits: 400 characters of free text, 4000 of link', () => {
  for (const key of ['a', 'b', 'v', 'from', 'to']) {
    assert.deepEqual(decodeHash(`#${key}=${'x'.repeat(400)}`).settings, { [key]: 'x'.repeat(400) }, key);
    assert.deepEqual(decodeHash(`#${key}=${'x'.repeat(401)}`), { settings: {}, problems: [`"${key}" is longer than 400 characters; ignored`] }, key);
  }
  // Free texts are kept as written, markup and all: they only ever become an input's value.
  assert.equal(decodeHash('#a=%3Cb%3E1%3C%2Fb%3E').settings.a, '<b>1</b>');
  const filler = (n) => `#a=1&${'b'.repeat(n - 4)}`; // n characters after the '#'
  assert.equal(filler(4000).length, 4001);
  assert.deepEqual(decodeHash(filler(4000)).settings, { a: '1' });
  assert.deepEqual(decodeHash(filler(4001)), { settings: {}, problems: ['the link\'s state is too long (4001 characters); ignored'] });
  // The leading '#' is optional, and a missing hash is an empty state.
  assert.deepEqual(decodeHash('units=deg').settings, { units: 'deg' });
  assert.deepEqual(decodeHash(undefined), { settings: {}, problems: [] });
  assert.deepEqual(decodeHash('#'), { settings: {}, problems: [] });
  // Only the one leading '#' is dropped: a '#' inside a text is kept.
  assert.deepEqual(decodeHash('#a=1%232').settings, { a: '1#2' });
  assert.deepEqual(decodeHash('a=1#2').settings, { a: '1#2' });
});

test('numbers: the rotation by the shared parser, t from 0 to 1, the camera as two angles', () => {
  assert.deepEqual(decodeHash('#src=euler&in=10,-20,30.5').settings, { src: 'euler', in: [10, -20, 30.5] });
  assert.deepEqual(decodeHash('#src=quaternion&in=%E2%88%920.5,0.5,0.5,0.5').settings.in, [-0.5, 0.5, 0.5, 0.5]); // U+2212
  assert.deepEqual(decodeHash('#src=matrix&in=1,0,0,0,1,0,0,0,1').settings.in, [1, 0, 0, 0, 1, 0, 0, 0, 1]);
  const wrong = decodeHash('#src=matrix&in=1,0,0,0,1,0,0,0');
  assert.deepEqual(wrong, { settings: { src: 'matrix' }, problems: ['a matrix takes 9 numbers, the link gives 8; ignored'] });
  assert.match(decodeHash('#src=euler&in=1,x,3').problems[0], /^the rotation in the link could not be read: cannot read "x"/);
  for (const [text, t] of [['0', 0], ['1', 1], ['0.25', 0.25], ['.5', 0.5], ['1.0', 1]]) {
    assert.deepEqual(decodeHash(`#t=${text}`), { settings: { t }, problems: [] }, text);
  }
  for (const text of ['1.01', '-0.1', '2', '1e-3', '', '.', 'NaN', '0x1']) {
    assert.deepEqual(decodeHash(`#t=${text}`), { settings: {}, problems: [`t = "${text}" is not a number from 0 to 1`] }, text);
  }
  assert.deepEqual(decodeHash('#cam=-15,40').settings, { cam: [-15, 40] });
  assert.deepEqual(decodeHash('#cam=15.5 -89').settings, { cam: [15.5, -89] });
  for (const text of ['1', '1,2,3', 'a,b']) {
    assert.deepEqual(decodeHash(`#cam=${text}`), { settings: {}, problems: [`cam = "${text}" is not two angles`] }, text);
  }
});

test('problems quote what they refuse, cut to 30 characters', () => {
  const long = 'k'.repeat(31);
  assert.deepEqual(decodeHash(`#${long}=1`).problems, [`unknown part "${'k'.repeat(29)}…" in the link; ignored`]);
  assert.deepEqual(decodeHash(`#${'k'.repeat(30)}=1`).problems, [`unknown part "${'k'.repeat(30)}" in the link; ignored`]);
  assert.deepEqual(decodeHash(`#units=${'u'.repeat(31)}`).problems, [`"units" = "${'u'.repeat(29)}…" is not one of rad, deg`]);
  // A repeated key: the first is used, and the repeat is reported once per repeat.
  assert.deepEqual(decodeHash('#theme=dark&theme=light&theme=auto'), {
    settings: { theme: 'dark' },
    problems: ['"theme" appears twice in the link; the first is used', '"theme" appears twice in the link; the first is used'],
  });
});

test('encodeHash: keys in a fixed order, numbers at full precision, empty texts and a missing camera left out', () => {
  const base = { src: 'rotationVector', in: [0.1, -0, 1e-300], units: 'rad', order: 'wxyz', digits: '6', seq: 'ZYX', theme: 'auto', tol: '1e-6', view: 'main', explain: '0', t: 0.5 };
  assert.equal(encodeHash(base),
    '#src=rotationVector&in=0.1%2C0%2C1e-300&units=rad&order=wxyz&digits=6&seq=ZYX&theme=auto&tol=1e-6&view=main&explain=0&t=0.5');
  const full = { ...base, a: '1 0 0 0', ak: 'quaternion', b: '', bk: 'auto', v: undefined, from: '1 0 0', to: '0 1 0', cam: [35, -20] };
  assert.equal(encodeHash(full),
    '#src=rotationVector&in=0.1%2C0%2C1e-300&units=rad&order=wxyz&digits=6&seq=ZYX&theme=auto&tol=1e-6&view=main&explain=0'
    + '&a=1+0+0+0&ak=quaternion&bk=auto&from=1+0+0&to=0+1+0&t=0.5&cam=35%2C-20');
  // The shortest decimal that reads back to the same double.
  const q = [0.1 + 0.2, Math.SQRT1_2, -Math.PI, 5e-324];
  assert.deepEqual(decodeHash(encodeHash({ ...base, src: 'quaternion', in: q })).settings.in, q);
});

test('the Convert a file area: file=1 opens it and is written only while it is open', () => {
  const base = { src: 'euler', in: [30, 20, 10], units: 'deg', order: 'wxyz', digits: '6', seq: 'ZYX', theme: 'auto', tol: 'typed', view: 'main', explain: '0', t: 0.5 };
  assert.doesNotMatch(encodeHash({ ...base, file: '0' }), /file=/);
  assert.doesNotMatch(encodeHash(base), /file=/);
  const open = encodeHash({ ...base, file: '1' });
  assert.match(open, /&file=1&/);
  assert.equal(decodeHash(open).settings.file, '1');
  assert.deepEqual(decodeHash('#file=yes').problems, ['"file" = "yes" is not one of 0, 1']);
});

test('the Keyframes and Davenport areas: their keys are written only while each is open, and read back exactly', () => {
  const base = { src: 'euler', in: [30, 20, 10], units: 'deg', order: 'wxyz', digits: '6', seq: 'ZYX', theme: 'auto', tol: 'typed', view: 'main', explain: '0', t: 0.5 };
  const areas = {
    kf: '1', kfx: '0: 0°, 0, 0, 1\n2: 90°, 0, 0, 1', kfm: 'spline', kft: -1.25e-3,
    dv: '1', dva1: '1, 1, 0', dva2: '0, 0, 1', dva3: '1, -1, 0', dvo: 'extrinsic', dvin: 'pi/2 rad, 0, 0',
  };
  const closed = encodeHash({ ...base, ...areas, kf: '0', dv: '0' });
  for (const key of Object.keys(areas)) assert.doesNotMatch(closed, new RegExp(`[#&]${key}=`), key);
  const { settings, problems } = decodeHash(encodeHash({ ...base, ...areas }));
  assert.deepEqual(problems, []);
  for (const [key, value] of Object.entries(areas)) assert.deepEqual(settings[key], value, key);
  // Only the Davenport area open: none of the keyframes' keys.
  const dvOnly = decodeHash(encodeHash({ ...base, ...areas, kf: '0' })).settings;
  assert.equal(dvOnly.dvo, 'extrinsic');
  assert.equal('kfx' in dvOnly, false);
  // Refused as text: a method or order not in the list, a time that is no number.
  assert.deepEqual(decodeHash('#kfm=cubic&dvo=sideways&kft=1/2&kf=2').problems, [
    '"kfm" = "cubic" is not one of slerp, spline',
    '"dvo" = "sideways" is not one of intrinsic, extrinsic',
    'kft = "1/2" is not a time',
    '"kf" = "2" is not one of 0, 1',
  ]);
  assert.equal(decodeHash('#kft=3').settings.kft, 3);
  assert.equal(decodeHash('#kft=Infinity').problems.length, 1);
  assert.equal(decodeHash(`#kfx=${'x'.repeat(401)}`).problems.length, 1); // free text: at most 400 characters
});

test('the Convert a file area\'s options: written only while it is open, read back exactly, refused as text', () => {
  const base = { src: 'euler', in: [30, 20, 10], units: 'deg', order: 'wxyz', digits: '6', seq: 'ZYX', theme: 'auto', tol: 'typed', view: 'main', explain: '0', t: 0.5 };
  const options = {
    fk: 'angleAxis', fc: 'qw, qx, qy, qz', fio: 'xyzw', fis: 'zxz', fid: '1', fo: ['quat', 'euler'], foo: 'xyzw', fos: 'XYZ',
    fod: '1', fof: 'json', fd: '6', fcf: 'ros', fct: 'ned', fsk: '1',
  };
  const closed = encodeHash({ ...base, ...options, file: '0' });
  for (const key of Object.keys(options)) assert.doesNotMatch(closed, new RegExp(`[#&]${key}=`), key);
  const open = encodeHash({ ...base, ...options, file: '1' });
  const { settings, problems } = decodeHash(open);
  assert.deepEqual(problems, []);
  for (const [key, value] of Object.entries(options)) assert.deepEqual(settings[key], value, key);
  assert.match(open, /&fo=quat%2Ceuler&/);
  // No coordinate change, no columns, no output kind: empty values, read back as such.
  const empty = decodeHash(encodeHash({ ...base, ...options, file: '1', fc: '', fcf: '', fct: '', fo: [] }));
  assert.deepEqual(empty.problems, []);
  assert.deepEqual([empty.settings.fc, empty.settings.fcf, empty.settings.fct, empty.settings.fo], ['', '', '', []]);
  // Each list's values, and what is not in it.
  const allowed = {
    fk: ['auto', 'quaternion', 'matrix', 'euler', 'rotvec', 'angleAxis', 'mrp', 'rodrigues'],
    fio: ['wxyz', 'xyzw'], foo: ['wxyz', 'xyzw'], fid: ['0', '1'], fod: ['0', '1'], fsk: ['0', '1'],
    fof: ['csv', 'npy', 'json'], fd: ['3', '9', '17', 'full'], fis: ['ZYX', 'zxz'], fos: ['XYX', 'yzx'],
    fcf: ['', 'ros', 'ned', 'enu', 'opencv', 'opengl', 'unity', 'unreal', 'blender'], fct: ['', 'blender'],
  };
  for (const [key, values] of Object.entries(allowed)) {
    for (const value of values) assert.deepEqual(decodeHash(`#${key}=${value}`), { settings: { [key]: value }, problems: [] }, `${key}=${value}`);
  }
  assert.deepEqual(decodeHash('#fk=quat&fof=xlsx&fd=2&fd=18&fcf=ecef&fsk=yes&fis=Zyx').problems, [
    '"fk" = "quat" is not one of auto, quaternion, matrix, euler, rotvec, angleAxis, …',
    '"fof" = "xlsx" is not one of csv, npy, json',
    '"fd" = "2" is not one of 3, 4, 5, 6, 7, 8, …',
    '"fd" appears twice in the link; the first is used',
    '"fcf" = "ecef" is not one of , ros, ned, enu, opencv, opengl, …',
    '"fsk" = "yes" is not one of 0, 1',
    '"fis" = "Zyx" is not one of XYZ, XZY, YXZ, YZX, ZXY, ZYX, …',
  ]);
  // The output kinds: a list of known kinds, each once.
  assert.deepEqual(decodeHash('#fo=matrix').settings.fo, ['matrix']);
  assert.deepEqual(decodeHash('#fo=rotvec,quat,matrix,euler').settings.fo, ['rotvec', 'quat', 'matrix', 'euler']);
  assert.deepEqual(decodeHash('#fo=matrix,matrix').problems, ['fo = "matrix,matrix" is not a list of quat, matrix, rotvec, euler']);
  assert.deepEqual(decodeHash('#fo=matrix,dcm').problems, ['fo = "matrix,dcm" is not a list of quat, matrix, rotvec, euler']);
  assert.deepEqual(decodeHash('#fo=matrix,').settings, {});
  assert.equal(decodeHash(`#fc=${'1'.repeat(401)}`).problems.length, 1); // the columns: free text, at most 400 characters
});
