// The page's "Convert a file" area: the controls, the worker's messages, the
// preview and the download. Only this small part is in the page's script;
// the reading and converting code (convert.mjs) is in the worker's own file
// (file-worker.js), which is fetched when the area is first opened.
import { el } from '../format.mjs';
import { compiledModule } from '../wasm.mjs';

const $ = (s, root = document) => root.querySelector(s);

/**
 * Wire the area. frames: the facade's frames (for the convention lists);
 * onToggle(open): the page keeps the area's state in its link.
 */
export function setupFileArea({ frames, onToggle }) {
  const card = $('#file-card');
  let ready = false;
  let worker = null;
  let file = null;
  let running = null; // { started, rows }
  let url = null;

  const status = $('#file-status');
  const error = $('#file-error');
  const progress = $('#file-progress');
  const rate = $('#file-rate');

  function prepare() {
    if (ready) return;
    ready = true;
    const seqSource = $('#euler-seq');
    for (const select of card.querySelectorAll('select[data-seq]')) {
      for (const o of seqSource.options) select.append(el('option', { value: o.value }, o.textContent));
      select.value = 'ZYX';
    }
    const digits = $('#file-digits');
    for (let d = 3; d <= 17; ++d) digits.append(el('option', { value: String(d) }, String(d)));
    for (const id of ['file-frame-from', 'file-frame-to']) {
      for (const p of frames.list()) $(`#${id}`).append(el('option', { value: p.name }, `${p.name} — ${p.description}`));
    }
    const input = $('#file-input');
    input.addEventListener('change', () => choose(input.files[0]));
    const drop = $('#file-drop');
    drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
    drop.addEventListener('dragleave', () => drop.classList.remove('over'));
    drop.addEventListener('drop', (e) => {
      e.preventDefault();
      drop.classList.remove('over');
      const f = e.dataTransfer?.files?.[0];
      if (f) choose(f);
    });
    $('#file-convert').addEventListener('click', start);
    $('#file-cancel').addEventListener('click', cancel);
    startWorker();
  }

  function startWorker() {
    worker = new Worker('file-worker.js');
    worker.onmessage = (e) => message(e.data);
    worker.onerror = (e) => {
      e.preventDefault?.();
      finish();
      error.textContent = `The converter could not run: ${e.message || 'its worker failed to load'}.`;
    };
  }

  function choose(f) {
    if (!f) return;
    file = f;
    $('#file-name').textContent = `${f.name}: ${f.size.toLocaleString('en')} bytes.`;
    $('#file-convert').disabled = false;
    start();
  }

  function options() {
    const kinds = [...card.querySelectorAll('input[name="file-out-kind"]:checked')].map((x) => x.value);
    const digits = $('#file-digits').value;
    const from = $('#file-frame-from').value;
    const to = $('#file-frame-to').value;
    return {
      input: {
        kind: $('#file-kind').value,
        columns: $('#file-columns').value,
        scalarFirst: $('#file-in-order').value === 'wxyz',
        seq: $('#file-in-seq').value,
        degrees: $('#file-in-deg').checked,
      },
      output: {
        kinds,
        scalarFirst: $('#file-out-order').value === 'wxyz',
        seq: $('#file-out-seq').value,
        degrees: $('#file-out-deg').checked,
        format: $('#file-format').value,
        precision: digits === 'full' ? 'full' : Number(digits),
      },
      frames: from || to ? { from: from || to, to: to || from } : null,
      skipBad: $('#file-skip').checked,
    };
  }

  function start() {
    if (!file) return;
    const module = compiledModule();
    if (!module) {
      error.textContent = 'The calculator\'s core has not started, so files cannot be converted.';
      return;
    }
    if (running) cancel();
    clearResult();
    running = { started: performance.now(), size: file.size };
    $('#file-progress-row').hidden = false;
    progress.value = 0;
    rate.textContent = '';
    $('#file-cancel').hidden = false;
    status.textContent = `Converting ${file.name}…`;
    worker.postMessage({ type: 'start', module, file, options: options() });
  }

  function cancel() {
    if (!running) return;
    const rows = running.rows ?? 0;
    worker.terminate(); // stops at once, wherever it is; a new worker waits for the next file
    startWorker();
    finish();
    status.textContent = `Cancelled after ${rows.toLocaleString('en')} rows; nothing was written.`;
  }

  function finish() {
    running = null;
    $('#file-cancel').hidden = true;
  }

  function clearResult() {
    error.textContent = '';
    $('#file-bad').replaceChildren();
    $('#file-preview').hidden = true;
    const a = $('#file-download');
    a.hidden = true;
    if (url) URL.revokeObjectURL(url);
    url = null;
  }

  function showPreview(preview) {
    const table = (node, part) => {
      const head = el('tr', {}, part.columns.map((c) => el('th', { scope: 'col' }, c)));
      node.replaceChildren(el('thead', {}, head), el('tbody', {}, part.rows.map((r) => el('tr', {}, r.map((c) => el('td', {}, c))))));
    };
    if (!preview.before.columns) return;
    table($('#file-before'), preview.before);
    table($('#file-after'), preview.after);
    $('#file-preview').hidden = false;
  }

  function perSecond(rows, ms) {
    return ms > 0 ? `${Math.round((rows / ms) * 1000).toLocaleString('en')} rows/s` : '';
  }

  function message(m) {
    if (!running) return;
    if (m.type === 'progress') {
      running.rows = m.rows;
      progress.value = running.size ? m.bytes / running.size : 0;
      rate.textContent = `${m.rows.toLocaleString('en')} rows, ${perSecond(m.rows, m.ms)}${m.skipped ? `, ${m.skipped.toLocaleString('en')} skipped` : ''}`;
    } else if (m.type === 'preview') {
      showPreview(m.preview);
    } else if (m.type === 'error') {
      finish();
      progress.value = 0;
      status.textContent = '';
      error.textContent = `${file.name}: ${m.message}`;
    } else if (m.type === 'done') {
      finish();
      progress.value = 1;
      const { stats } = m;
      rate.textContent = `${stats.rows.toLocaleString('en')} rows in ${(m.ms / 1000).toFixed(2)} s, ${perSecond(stats.rows, m.ms)}`;
      showPreview(m.preview);
      const read = describeInput(stats);
      const skipped = stats.skipped ? ` ${stats.skipped.toLocaleString('en')} bad ${stats.skipped === 1 ? 'row was' : 'rows were'} skipped${stats.skipped > stats.bad.length ? ` (the first ${stats.bad.length} are listed)` : ''}.` : '';
      status.textContent = `Converted ${stats.rows.toLocaleString('en')} ${stats.rows === 1 ? 'row' : 'rows'} (${read}).${skipped}`;
      $('#file-bad').replaceChildren(...stats.bad.map((b) => el('li', {}, `${b.where} skipped: ${b.message}: ${b.text}`)));
      url = URL.createObjectURL(m.blob);
      const a = $('#file-download');
      const base = file.name.replace(/\.[^.]*$/, '') || 'rotations';
      a.href = url;
      a.download = `${base}-converted${blobEnding(m.blob)}`;
      a.textContent = `Download ${a.download} (${m.blob.size.toLocaleString('en')} bytes)`;
      a.hidden = false;
    }
  }

  const blobEnding = (blob) => ({ 'text/csv': '.csv', 'application/json': '.json', 'application/octet-stream': '.npy' }[blob.type] ?? '');

  function describeInput(s) {
    const kind = { quaternion: `quaternion [${s.scalarFirst ? 'w, x, y, z' : 'x, y, z, w'}]`, matrix: 'rotation matrix', euler: `Euler ${s.seq}`, rotvec: 'rotation vector', angleAxis: 'angle-axis', mrp: 'modified Rodrigues parameters', rodrigues: 'Rodrigues (Gibbs) vector' }[s.kind] ?? s.kind;
    const unit = s.degrees === null ? '' : s.degrees ? ', degrees' : ', radians';
    const from = { text: s.delimiter === 'whitespace' ? 'text in columns' : s.delimiter === '\t' ? 'TSV' : s.delimiter === ';' ? 'text with semicolons' : 'CSV', npy: '.npy', json: 'JSON' }[s.format];
    return `${from}; ${kind}${unit} from ${s.columns.length === 1 ? `the value ${s.columns[0]}` : `columns ${s.columns.join(', ')}`}`;
  }

  card.addEventListener('toggle', () => {
    if (card.open) prepare();
    onToggle(card.open);
  });
  if (card.open) prepare();
}
