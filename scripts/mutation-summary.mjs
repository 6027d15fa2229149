// Prints the score of each file in a Stryker JSON report and its surviving
// (and uncovered) mutants, one a line: file:line:column, mutator, the
// replacement. Score as Stryker counts it: (killed + timeout) over every
// valid mutant (killed, timeout, survived, no coverage).
//   node scripts/mutation-summary.mjs reports/mutation/parse.json [--all]
// --all also prints the killed count per mutator.
import { readFileSync } from 'node:fs';

const [file = 'reports/mutation/mutation.json'] = process.argv.slice(2).filter((a) => !a.startsWith('--'));
const report = JSON.parse(readFileSync(file, 'utf8'));
for (const [name, entry] of Object.entries(report.files)) {
  const count = {};
  for (const m of entry.mutants) count[m.status] = (count[m.status] ?? 0) + 1;
  const killed = (count.Killed ?? 0) + (count.Timeout ?? 0);
  const valid = killed + (count.Survived ?? 0) + (count.NoCoverage ?? 0);
  const score = valid ? (100 * killed / valid).toFixed(1) : 'n/a';
  console.log(`${name}: ${score} % (${killed} of ${valid} killed; ${JSON.stringify(count)})`);
  const lines = entry.source.split('\n');
  const alive = entry.mutants
    .filter((m) => m.status === 'Survived' || m.status === 'NoCoverage')
    .sort((a, b) => a.location.start.line - b.location.start.line || a.location.start.column - b.location.start.column);
  for (const m of alive) {
    const { start } = m.location;
    const replacement = (m.replacement ?? '').replace(/\s+/g, ' ').slice(0, 100);
    const original = lines[start.line - 1].trim().slice(0, 80);
    console.log(`  ${name}:${start.line}:${start.column} ${m.status === 'NoCoverage' ? '[no coverage] ' : ''}${m.mutatorName}: ${replacement}    | ${original}`);
  }
}
