// The package as a user gets it: the `npm pack` tarball, installed offline
// into an empty project (no Emscripten, no repository), used from Node as an
// ES module, as CommonJS, from TypeScript and through `npx rotcalc`.
// (The two browser uses are in tests/browser/package.test.mjs.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { copyFileSync, readFileSync, writeFileSync, existsSync } from 'node:fs';
import { join } from 'node:path';
import { installedProject, root } from '../packaging.mjs';

let project;
before(() => { project = installedProject('node'); });
after(() => project?.remove());

const S = Math.SQRT1_2;
// Size budget: the module embeds its WASM (about 100 KB, base64 in the JS).
// Measured 97.6 KB packed before this year's core additions; exact degrees
// and typed matrices made it 103 KB, the coordinate conventions 105.5 KB on
// their own; 128 KB packed left room for them together. Keyframe
// interpolation (Slerp, RotationSpline: 12 KB of .wasm, 2 KB of JS) made it
// 132.9 KB, heap arrays and convert (with SIMD q -> R) 139.0 KB. Davenport
// angles, rotation groups and reduce add 15.9 KB of .wasm (5.3 KB of it
// gzipped as base64), 3.8 KB of JS and 1.9 KB of d.ts, CHANGELOG and facade
// gzipped: 149.6 KB packed, 443.9 KB unpacked; the batch forms of the
// single-value methods on RotationArray 151.9 KB and 455.5 KB. The f64x2
// kernels of convert (matrix check and quaternion, Euler angles, rotation
// vectors, exp) and slerp add 13.7 KB of .wasm (7.4 KB gzipped as base64):
// 158.7 KB packed, 472.1 KB unpacked. SciPy 1.15's alignVectors, the
// Davenport/eulerFamily/reduce batch forms, the CLI's davenport target and
// --group, and their docs add about 1 KB of .wasm, 15 KB of JS and d.ts and
// 4.5 KB of README and CHANGELOG: 165.4 KB packed, 496.6 KB unpacked. Shipping the
// .wasm beside the module instead of as base64 would free about 15 KB (but
// needs a loader that Node, browsers and bundlers all resolve).
const MAX_PACKED = 168 * 1024;
const MAX_UNPACKED = 504 * 1024; // 496.6 KB now (the CHANGELOG ships too)

function run(file, cwd = project.app) {
  const r = spawnSync(process.execPath, [file], { cwd, encoding: 'utf8' });
  assert.equal(r.status, 0, `node ${file} failed:\n${r.stdout}${r.stderr}`);
  return r.stdout;
}

function tsc(tsconfig) {
  return spawnSync(process.execPath, [join(root, 'node_modules/typescript/bin/tsc'), '-p', tsconfig], { cwd: project.app, encoding: 'utf8' });
}

const TSCONFIG = {
  compilerOptions: {
    strict: true, noEmit: true, target: 'ES2022', module: 'NodeNext', moduleResolution: 'NodeNext',
    skipLibCheck: false, skipDefaultLibCheck: true, types: [], lib: ['ES2022', 'DOM'],
  },
};

test('the tarball holds only what users need, within its size budget', (t) => {
  const allowed = /^(?:package\.json|README\.md|LICENSE|CHANGELOG\.md|dist\/[^/]+\.(?:mjs|wasm)|src\/js\/[^/]+\.(?:mjs|cjs|d\.ts|d\.cts))$/;
  const unexpected = project.files.filter((f) => !allowed.test(f));
  assert.deepEqual(unexpected, [], 'files outside the whitelist');
  for (const f of ['package.json', 'README.md', 'LICENSE', 'CHANGELOG.md', 'dist/rotcalc_wasm.mjs', 'src/js/index.mjs',
    'src/js/index.cjs', 'src/js/index.d.ts', 'src/js/index.d.cts', 'src/js/cli.mjs', 'src/js/parse.mjs']) {
    assert.ok(project.files.includes(f), `${f} is missing from the tarball`);
  }
  t.diagnostic(`tarball ${(project.size / 1024).toFixed(1)} KB packed, ${(project.unpackedSize / 1024).toFixed(1)} KB unpacked, ${project.files.length} files`);
  assert.ok(project.size <= MAX_PACKED, `packed size ${project.size} exceeds ${MAX_PACKED}`);
  assert.ok(project.unpackedSize <= MAX_UNPACKED, `unpacked size ${project.unpackedSize} exceeds ${MAX_UNPACKED}`);
});

test('package.json carries the fields a published package needs, and the versions agree', async () => {
  const pkg = JSON.parse(readFileSync(join(project.app, 'node_modules/rotcalc/package.json'), 'utf8'));
  assert.equal(pkg.name, 'rotcalc');
  assert.match(pkg.version, /^\d+\.\d+\.\d+(?:-[\w.]+)?$/);
  assert.ok(pkg.description.length > 20);
  assert.ok(Array.isArray(pkg.keywords) && pkg.keywords.includes('quaternion'));
  assert.equal(pkg.license, 'MIT');
  assert.ok(pkg.repository?.url);
  assert.equal(pkg.engines?.node, '>=20');
  assert.equal(pkg.sideEffects, false);
  assert.deepEqual(Object.keys(pkg.exports['.']), ['import', 'require']);
  assert.deepEqual(Object.keys(pkg.exports['.'].import), ['types', 'default']); // types first, as TypeScript wants
  assert.deepEqual(Object.keys(pkg.exports['.'].require), ['types', 'default']);
  assert.equal(pkg.bin.rotcalc, 'src/js/cli.mjs');
  assert.match(readFileSync(join(project.app, 'node_modules/rotcalc/LICENSE'), 'utf8'), /^MIT License/);
  assert.match(readFileSync(join(project.app, 'node_modules/rotcalc/CHANGELOG.md'), 'utf8'), new RegExp(`## \\[${pkg.version.replace(/\./g, '\\.')}\\]`));
  writeFileSync(join(project.app, 'versions.mjs'), `
    import { createRequire } from 'node:module';
    import { version as esm } from 'rotcalc';
    const { version: cjs } = createRequire(import.meta.url)('rotcalc');
    console.log(JSON.stringify([esm, cjs]));
  `);
  assert.deepEqual(JSON.parse(run('versions.mjs')), [pkg.version, pkg.version]);
});

test('ES module in Node 20: import { init } from "rotcalc" converts a rotation', () => {
  writeFileSync(join(project.app, 'esm.mjs'), `
    import { init } from 'rotcalc';
    const { Rotation } = await init();
    const r = Rotation.fromAngleAxis(90, [0, 0, 1], { degrees: true });
    console.log(JSON.stringify({ q: r.toQuaternion(), m: r.toMatrix() }));
  `);
  const { q, m } = JSON.parse(run('esm.mjs'));
  // 90 degrees about z: q = [cos 45°, 0, 0, sin 45°], R = [[0, -1, 0], [1, 0, 0], [0, 0, 1]].
  [S, 0, 0, S].forEach((x, i) => assert.ok(Math.abs(q[i] - x) < 1e-15, JSON.stringify(q)));
  [[0, -1, 0], [1, 0, 0], [0, 0, 1]].flat().forEach((x, i) => assert.ok(Math.abs(m.flat()[i] - x) < 1e-15, JSON.stringify(m)));
});

test('CommonJS in Node 20: const { init } = require("rotcalc") converts a rotation', () => {
  writeFileSync(join(project.app, 'cjs.cjs'), `
    const { init } = require('rotcalc');
    init().then(({ Rotation }) => {
      const r = Rotation.fromEuler('ZYX', [90, 0, 0], { degrees: true });
      console.log(JSON.stringify(r.toQuaternion()));
    });
  `);
  const q = JSON.parse(run('cjs.cjs'));
  [S, 0, 0, S].forEach((x, i) => assert.ok(Math.abs(q[i] - x) < 1e-15, JSON.stringify(q)));
});

test('require and import in one process share one loaded WASM module', () => {
  writeFileSync(join(project.app, 'both.cjs'), `
    const cjs = require('rotcalc');
    (async () => {
      const a = await cjs.init();
      const esm = await import('rotcalc');
      const b = await esm.init();
      const c = await cjs.init();
      console.log(JSON.stringify({ sameResult: a === b && b === c, sameClass: a.Rotation === esm.Rotation }));
    })();
  `);
  assert.deepEqual(JSON.parse(run('both.cjs')), { sameResult: true, sameClass: true });
});

test('TypeScript --strict --noEmit: every public name type-checks (ESM and CommonJS); fromQuaternion("x") does not', () => {
  // .mts and .cts fix each file's module format whatever the app's package.json says.
  copyFileSync(join(root, 'tests/types/usage.ts'), join(project.app, 'usage.mts'));
  copyFileSync(join(root, 'tests/types/usage.cts'), join(project.app, 'usage.cts'));
  writeFileSync(join(project.app, 'misuse.mts'), [
    "import { init } from 'rotcalc';",
    'const { Rotation } = await init();',
    "Rotation.fromQuaternion('x');",
    'export {};',
  ].join('\n'));
  // One tsc run (it costs seconds): the only error must be the misuse.
  writeFileSync(join(project.app, 'tsconfig.json'), JSON.stringify({ ...TSCONFIG, files: ['usage.mts', 'usage.cts', 'misuse.mts'] }));
  const r = tsc('tsconfig.json');
  const errors = r.stdout.trim().split('\n').filter((l) => /error TS/.test(l));
  assert.equal(errors.length, 1, `expected exactly the misuse to fail:\n${r.stdout}${r.stderr}`);
  assert.match(errors[0], /^misuse\.mts\(3,\d+\): error TS2345: Argument of type 'string' is not assignable/);
  assert.notEqual(r.status, 0);
});

test('npx rotcalc runs the installed command-line tool', () => {
  assert.ok(existsSync(join(project.app, 'node_modules/.bin/rotcalc')));
  const out = execFileSync('npx', ['--offline', 'rotcalc', 'quat', '0.7071068', '0', '0', '0.7071068', '--to', 'euler:ZYX', '--degrees'],
    { cwd: project.app, encoding: 'utf8' });
  assert.equal(out, 'euler ZYX (intrinsic, deg)  90  0  0\n');
  const version = execFileSync(join(project.app, 'node_modules/.bin/rotcalc'), ['--version'], { encoding: 'utf8' });
  const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8'));
  assert.equal(version, `rotcalc ${pkg.version}\n`);
});
