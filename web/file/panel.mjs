// The page's "Convert a file" area: the controls, the worker's messages, the
// preview and the download. Only this small part is in the page's script;
// the reading and converting code (convert.mjs) is in the worker's own file
// (file-worker.js), which is fetched when the area is first opened.
import { el } from '../format.mjs';
import { compiledModule } from '../wasm.mjs';

const $ = (s, root = document) => root.querySelector(s);

// The options in the page's link (web/hash.mjs, FILE_KEYS): key -> control;
// fo is the output kinds' checkboxes.
const LINKED = {
  fk: 'kind', fc: 'columns', fio: 'in-order', fis: 'in-seq', fid: 'in-deg', foo: 'out-order',
  fos: 'out-seq', fod: 'out-deg', fof: 'format', fd: 'digits', fcf: 'frame-from', fct: 'frame-to', fsk: 'skip',
};

/**
 * Wire the area. frames: the facade's frames (for the convention lists);
 * onToggle(open): the page keeps the area's state in its link;
 * changed(): an option changed. Returns { state(), apply(settings) }: the
 * options for the link, and a link's options (those it has) set.
 */
export function setupFileArea({ frames, onToggle, changed }) {
  const card = $('#file-card');
  let ready = false;
  let linked = {}; // a link's options, set once the lists are filled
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
    $('#file-body').addEventListener('change', changed);
    startWorker();
    apply(linked);
  }

  const kindBoxes = () => card.querySelectorAll('input[name="file-out-kind"]');
  /** The options as the link writes them (the worker reads them so too). */
  function read() {
    const s = { fo: [...kindBoxes()].filter((x) => x.checked).map((x) => x.value) };
    for (const [key, id] of Object.entries(LINKED)) {
      const control = $(`#file-${id}`);
      s[key] = control.type === 'checkbox' ? (control.checked ? '1' : '0') : control.value;
    }
    return s;
  }
  function apply(s) {
    linked = s;
    if (!ready) return;
    for (const [key, id] of Object.entries(LINKED)) {
      if (!(key in s)) continue;
      const control = $(`#file-${id}`);
      if (control.type === 'checkbox') control.checked = s[key] === '1';
      else control.value = s[key];
    }
    if (s.fo) for (const box of kindBoxes()) box.checked = s.fo.includes(box.value);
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
    worker.postMessage({ type: 'start', module, file, settings: read() });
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

  function message(m) {
    if (!running) return;
    if (m.type === 'progress') {
      running.rows = m.rows;
      progress.value = running.size ? m.bytes / running.size : 0;
      rate.textContent = m.text;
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
      rate.textContent = m.rate;
      showPreview(m.preview);
      status.textContent = m.status;
      $('#file-bad').replaceChildren(...m.bad.map((b) => el('li', {}, b)));
      url = URL.createObjectURL(m.blob);
      const a = $('#file-download');
      const base = file.name.replace(/\.[^.]*$/, '') || 'rotations';
      a.href = url;
      a.download = `${base}-converted${m.ending}`;
      a.textContent = `Download ${a.download} (${m.blob.size.toLocaleString('en')} bytes)`;
      a.hidden = false;
    }
  }

  card.addEventListener('toggle', () => {
    if (card.open) prepare();
    onToggle(card.open);
  });
  if (card.open) prepare();
  return { state: () => (ready ? read() : linked), apply };
}
