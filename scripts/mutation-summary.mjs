// Prints the score of each file in a Stryker JSON report and its surviving
// (and uncovered) mutants, one a line: file:line:column, mutator, the
// replacement. Score as Stryker counts it: (killed + timeout) over every
// valid mutant (killed, timeout, survived, no coverage).
//   node scripts/mutation-summary.mjs reports/mutation/parse.json
//   node scripts/mutation-summary.mjs A.json B.json ...
// With several reports of the same source (runs with different test
// subsets, e.g. one limited to line ranges), a mutant counts as killed when
// any run killed it: each subset is part of the suite, so the suite kills at
// least their union. The first report gives the set of mutants.
//   node scripts/mutation-summary.mjs A.json B.json --recheck C.json
// A mutant that only timed out (a timeout while the machine's processes
// were paused counts as killed) counts as survived when C, a rerun of its
// lines, found it alive.
import { readFileSync } from 'node:fs';

const args = process.argv.slice(2);
const rechecks = [];
for (let i = args.indexOf('--recheck'); i >= 0; i = args.indexOf('--recheck')) rechecks.push(...args.splice(i, 2).slice(1));
const files = args.filter((a) => !a.startsWith('--'));
if (files.length === 0) files.push('reports/mutation/mutation.json');
const [first, ...others] = files.map((f) => JSON.parse(readFileSync(f, 'utf8')));
const again = rechecks.map((f) => JSON.parse(readFileSync(f, 'utf8')));
const key = (m) => `${m.location.start.line}:${m.location.start.column}:${m.mutatorName}:${m.replacement}`;

for (const [name, entry] of Object.entries(first.files)) {
  // Per mutant: killed outright in any run; timed out in some run and not
  // found alive by a recheck; else as the first report has it.
  const dead = new Set(), timedOut = new Set(), foundAlive = new Set();
  for (const [r, isRecheck] of [[first, false], ...others.map((o) => [o, false]), ...again.map((o) => [o, true])]) {
    const o = r.files[name];
    if (!o) continue;
    if (o.source !== entry.source) {
      console.error(`${name}: a report holds another version of the source; it is not merged`);
      continue;
    }
    for (const m of o.mutants) {
      if (m.status === "Killed") dead.add(key(m));
      if (m.status === 'Timeout') timedOut.add(key(m));
      if (isRecheck && (m.status === 'Survived' || m.status === 'NoCoverage')) foundAlive.add(key(m));
    }
  }
  const mutants = entry.mutants.map((m) => {
    const k = key(m);
    if (dead.has(k)) return { ...m, status: 'Killed' };
    if (timedOut.has(k) && !foundAlive.has(k)) return { ...m, status: 'Timeout' };
    if (timedOut.has(k)) return { ...m, status: 'Survived' };
    return m;
  });
  const count = {};
  for (const m of mutants) count[m.status] = (count[m.status] ?? 0) + 1;
  const killed = (count.Killed ?? 0) + (count.Timeout ?? 0);
  const valid = killed + (count.Survived ?? 0) + (count.NoCoverage ?? 0);
  const score = valid ? (100 * killed / valid).toFixed(1) : 'n/a';
  console.log(`${name}: ${score} % (${killed} of ${valid} killed; ${JSON.stringify(count)})`);
  const lines = entry.source.split('\n');
  const alive = mutants
    .filter((m) => m.status === 'Survived' || m.status === 'NoCoverage')
    .sort((a, b) => a.location.start.line - b.location.start.line || a.location.start.column - b.location.start.column);
  for (const m of alive) {
    const { start } = m.location;
    const replacement = (m.replacement ?? '').replace(/\s+/g, ' ').slice(0, 100);
    const original = lines[start.line - 1].trim().slice(0, 80);
    console.log(`  ${name}:${start.line}:${start.column} ${m.status === 'NoCoverage' ? '[no coverage] ' : ''}${m.mutatorName}: ${replacement}    | ${original}`);
  }
}
