// The package as a user gets it: `npm pack`, installed from the tarball into
// an empty project (offline, no Emscripten there), imported from Node.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('../..', import.meta.url));

test('npm pack tarball installs into an empty project and imports', () => {
  const dir = mkdtempSync(join(tmpdir(), 'rotcalc-pack-'));
  try {
    const out = execFileSync('npm', ['pack', '--silent', '--pack-destination', dir], { cwd: root, encoding: 'utf8' });
    const tarball = join(dir, out.trim().split('\n').pop());
    const app = join(dir, 'app');
    execFileSync('mkdir', ['-p', app]);
    writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'app', private: true, type: 'module' }));
    execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--silent', tarball], { cwd: app });
    writeFileSync(join(app, 'main.mjs'), `
      import { init } from 'rotcalc';
      const { Rotation } = await init();
      const m = Rotation.fromAngleAxis(90, [0, 0, 1], { degrees: true }).toMatrix();
      console.log(JSON.stringify(m.flat().map((x) => Math.round(x))));
    `);
    const printed = execFileSync(process.execPath, ['main.mjs'], { cwd: app, encoding: 'utf8' });
    assert.equal(printed.trim(), JSON.stringify([0, -1, 0, 1, 0, 0, 0, 0, 1]));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
