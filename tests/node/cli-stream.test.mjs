// The CLI's standard-input mode in-process, with the stream events the
// mutation run of cli.mjs found unchecked: the progress line (documented:
// shown on a terminal after 100000 lines, --progress always, --no-progress
// never) at the 8192-line chunks and at the ends of input chunks, a writer
// that asks to wait for 'drain', the longest line without an end, and the
// notice after the 100th skipped line. Expected texts follow from the
// documented rules: a chunk of 8192 lines is converted and printed at once,
// and whatever has arrived is converted when an input chunk ends.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { EventEmitter } from 'node:events';
import { Readable } from 'node:stream';
import { main } from '../../src/js/cli.mjs';
import { MAX_TEXT_LENGTH } from '../../src/js/parse.mjs';

/** rotcalc ARGS with standard input arriving as the given chunks. */
async function run(args, chunks, { tty = false, drain = false } = {}) {
  let stdout = '';
  let stderr = '';
  const out = new EventEmitter();
  // A writer whose buffer is always full: the CLI must wait for 'drain'.
  out.write = (s) => {
    stdout += s;
    if (drain) setImmediate(() => out.emit('drain'));
    return !drain;
  };
  const io = {
    stdin: Readable.from(chunks),
    stdout: out,
    stderr: { write: (s) => { stderr += s; return true; }, isTTY: tty },
  };
  const status = await main(args, io);
  return { status, stdout, stderr };
}

const lines = (n) => '0 0 0\n'.repeat(n);
const shown = (n, converted = n) => `\rrotcalc: ${n} lines read, ${converted} converted`;
const ARGS = ['rotvec', '-', '--to', 'quat', '--format', 'csv'];

test('progress: after each 8192-line chunk beyond 100000 lines, at each input chunk\'s end, and once more at the end', async () => {
  // One input chunk of 110000 lines: chunks end at 8192 k; 13 * 8192 = 106496
  // is the first beyond 100000; then the rest (3504 lines) when the input
  // chunk ends, and the final pass (no lines left) shows the count again.
  const r = await run([...ARGS, '--progress'], [lines(110000)]);
  assert.equal(r.status, 0);
  assert.equal(r.stdout, '1,0,0,0\n'.repeat(110000));
  assert.equal(r.stderr, `${shown(106496)}${shown(110000)}${shown(110000)}\n`);
  // On a terminal the same line is shown without --progress; --no-progress hides it.
  assert.equal((await run(ARGS, [lines(110000)], { tty: true })).stderr, `${shown(106496)}${shown(110000)}${shown(110000)}\n`);
  assert.equal((await run([...ARGS, '--no-progress'], [lines(110000)], { tty: true })).stderr, '');
  assert.equal((await run(ARGS, [lines(110000)])).stderr, '', 'not a terminal: no progress line');
});

test('progress: exactly 100000 lines read is not yet beyond 100000; an input chunk ending on a full chunk adds no pass', async () => {
  const at = await run([...ARGS, '--progress'], [lines(100000), lines(1)]);
  assert.equal(at.stdout.length, '1,0,0,0\n'.length * 100001);
  assert.equal(at.stderr, `${shown(100001)}${shown(100001)}\n`);
  // The first input chunk is 13 full chunks: converted inside, nothing left at its end.
  const even = await run([...ARGS, '--progress'], [lines(106496), lines(1)]);
  assert.equal(even.stderr, `${shown(106496)}${shown(106497)}${shown(106497)}\n`);
});

test('a writer that asks to wait gets every line once it drains', async () => {
  const r = await run(['rotvec', '-', '--to', 'rotvec', '--format', 'csv', '--header'], ['0 0 0.5\n0 0.25 0\n', '0.125 0 0\n'], { drain: true });
  assert.equal(r.status, 0);
  assert.equal(r.stdout, 'ex,ey,ez\n0,0,0.5\n0,0.25,0\n0.125,0,0\n');
});

test('a line without an end: the longest rotcalc reads is converted, one character more is refused naming its line', async () => {
  const longest = `0 0 1${' '.repeat(MAX_TEXT_LENGTH - 5)}`;
  const ok = await run(['rotvec', '-', '--to', 'rotvec'], ['0 0 0\n', longest]);
  assert.equal(ok.status, 0, ok.stderr);
  assert.equal(ok.stdout, '0 0 0\n0 0 1\n');
  const over = await run(['rotvec', '-', '--to', 'rotvec'], ['0 0 0\n', `${longest} `]);
  assert.equal(over.status, 1);
  assert.equal(over.stdout, '0 0 0\n', 'the lines before it are printed');
  assert.equal(over.stderr, `rotcalc: line 2: longer than ${MAX_TEXT_LENGTH} characters, the longest line rotcalc reads\n`);
});

test('--skip-bad: the notice that further bad lines are silent is written once, after the 100th', async () => {
  const input = ['0 0 0', ...Array.from({ length: 103 }, () => 'x'), '0 0 1', ''].join('\n');
  const r = await run(['rotvec', '-', '--to', 'rotvec', '--skip-bad'], [input]);
  assert.equal(r.status, 0);
  assert.equal(r.stdout, '0 0 0\n0 0 1\n');
  const messages = r.stderr.trim().split('\n');
  assert.equal(messages.length, 102);
  assert.equal(messages[99], 'rotcalc: line 101 skipped: cannot read "x" in the text');
  assert.equal(messages[100], 'rotcalc: further bad lines are skipped without a message');
  assert.equal(messages[101], 'rotcalc: skipped 103 bad lines, converted 2');
});
