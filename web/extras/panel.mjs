// The page's "Keyframes" and "Davenport angles" areas. The page's own WASM
// build leaves these out of its core (its first load stays small), so they
// are computed by the package's full module in a worker (worker.mjs, built
// as extras-worker.js), started the first time either area is opened.
// Rotations cross as quaternions [w, x, y, z]; the page's own facade reads
// what is typed and shows the results.
import { parseNumbers } from '../../src/js/parse.mjs';
import { fmt, list, listAngles } from '../format.mjs';

const $ = (s) => document.querySelector(s);

/** The keyframes typed, one per line "time: rotation": [{ time, rotation }]. */
export function readKeyframes(text, readRotation) {
  const keys = [];
  for (const [i, line] of text.split('\n').entries()) {
    if (!line.trim()) continue;
    const colon = line.indexOf(':');
    if (colon < 0) throw new SyntaxError(`line ${i + 1}: a keyframe is "time: rotation", got "${line.trim()}"`);
    const timeText = line.slice(0, colon).trim();
    const time = Number(timeText);
    if (timeText === '' || !Number.isFinite(time)) throw new SyntaxError(`line ${i + 1}: the time must be a number, got "${timeText}"`);
    let rotation;
    try {
      ({ rotation } = readRotation(line.slice(colon + 1), 'auto'));
    } catch (e) {
      throw new SyntaxError(`line ${i + 1}: ${e.message}`);
    }
    keys.push({ time, rotation });
  }
  if (keys.length < 2) throw new RangeError(`at least two keyframes are needed, got ${keys.length}`);
  return keys;
}

/**
 * @param {object} page Rotation, readRotation(text, kind) -> { rotation },
 *   describe(rotation), load(rotation), rotation() (the calculator's),
 *   degrees() -> boolean, unit() -> '°' | ' rad', changed() (for the link),
 *   settings() -> text that changes with the units, order and digits shown
 */
export function setupExtras(page) {
  const { Rotation } = page;
  let worker = null;
  let nextId = 0;
  const pending = new Map();

  function call(op, args) {
    if (!worker) {
      worker = new Worker('extras-worker.js');
      worker.onmessage = ({ data }) => {
        const p = pending.get(data.id);
        pending.delete(data.id);
        if ('error' in data) p.reject(new Error(data.error));
        else p.resolve(data.result);
      };
      worker.onerror = (e) => {
        e.preventDefault?.();
        for (const p of pending.values()) p.reject(new Error(`its worker failed to load${e.message ? `: ${e.message}` : ''}`));
        pending.clear();
      };
    }
    const id = ++nextId;
    return new Promise((resolve, reject) => {
      pending.set(id, { resolve, reject });
      worker.postMessage({ id, op, args });
    });
  }

  // ------------------------------------------------------------ keyframes
  const kf = { keys: null, at: null, serial: 0, shownWith: null };
  const kfError = $('#kf-error');
  const slider = $('#kf-t');
  const method = () => document.querySelector('input[name="kf-method"]:checked').value;

  function readKeys() {
    try {
      kf.keys = readKeyframes($('#kf-text').value, page.readRotation);
      const [first, last] = [kf.keys[0].time, kf.keys[kf.keys.length - 1].time];
      slider.min = String(first);
      slider.max = String(last);
      const t = Number(slider.value);
      if (!(t >= first && t <= last)) slider.value = String((first + last) / 2);
      kfError.textContent = '';
      return true;
    } catch (e) {
      kf.keys = null;
      ++kf.serial; // an answer still on its way is for keyframes no longer typed
      kfError.textContent = e.message;
      $('#kf-at').textContent = '';
      $('#kf-rate').textContent = '';
      return false;
    }
  }

  async function interpolate() {
    if (!kf.keys) return;
    const serial = ++kf.serial; // the slider moves faster than answers come
    const t = Number(slider.value);
    kf.shownWith = page.settings();
    $('#kf-t-value').textContent = `t = ${fmt(t)}`;
    try {
      const result = await call('keyframes', {
        method: method(),
        times: kf.keys.map((k) => k.time),
        quaternions: kf.keys.flatMap((k) => k.rotation.toQuaternion()),
        at: [t],
      });
      if (serial !== kf.serial) return;
      kf.at = Rotation.fromQuaternion(result.quaternions);
      $('#kf-at').textContent = `At t = ${fmt(t)}: ${page.describe(kf.at)}`;
      if (result.rates) {
        const k = page.degrees() ? 180 / Math.PI : 1;
        $('#kf-rate').textContent = `angular rate, in the body frame: (${list(result.rates.map((w) => w * k))})${page.unit()} per unit of time`;
      } else {
        $('#kf-rate').textContent = '';
      }
      kfError.textContent = '';
    } catch (e) {
      if (serial !== kf.serial) return;
      kf.at = null;
      kfError.textContent = `The keyframes could not be interpolated: ${e.message}`;
    }
  }

  $('#kf-text').addEventListener('input', () => { if (readKeys()) interpolate(); });
  slider.addEventListener('input', interpolate);
  for (const radio of document.querySelectorAll('input[name="kf-method"]')) radio.addEventListener('change', interpolate);
  $('#kf-add').addEventListener('click', () => {
    const box = $('#kf-text');
    const lines = box.value.split('\n').filter((l) => l.trim());
    const times = lines.map((l) => Number(l.slice(0, l.indexOf(':')))).filter(Number.isFinite);
    const next = times.length ? Math.max(...times) + 1 : 0;
    const [w, x, y, z] = page.rotation().toQuaternion({ scalarFirst: true });
    box.value = [...lines, `${next}: w: ${w}, x: ${x}, y: ${y}, z: ${z}`].join('\n');
    if (readKeys()) interpolate();
  });
  $('#kf-load').addEventListener('click', () => { if (kf.at) page.load(kf.at); });

  // ------------------------------------------------------ Davenport angles
  const dvError = $('#dv-error');
  let dvSerial = 0;

  function readAxes() {
    return ['#dv-a1', '#dv-a2', '#dv-a3'].map((id, i) => {
      const { values } = parseNumbers($(id).value);
      if (values.length !== 3) throw new SyntaxError(`axis ${i + 1} takes 3 numbers, got ${values.length}`);
      return values;
    });
  }

  async function davenportOfRotation() {
    const serial = ++dvSerial;
    try {
      const { angles, gimbalLock } = await call('toDavenport', {
        axes: readAxes(), order: $('#dv-order').value,
        quaternion: page.rotation().toQuaternion(), degrees: page.degrees(),
      });
      if (serial !== dvSerial) return;
      $('#dv-angles').textContent = `(${listAngles(angles)})${page.unit()}${gimbalLock ? ' — gimbal lock: the first and third turns share an axis; the third is set to 0' : ''}`;
      dvError.textContent = '';
    } catch (e) {
      if (serial !== dvSerial) return;
      $('#dv-angles').textContent = '';
      dvError.textContent = e.message;
    }
  }

  for (const id of ['#dv-a1', '#dv-a2', '#dv-a3', '#dv-order']) $(id).addEventListener('input', davenportOfRotation);
  $('#dv-load').addEventListener('click', async () => {
    try {
      const parsed = parseNumbers($('#dv-in').value);
      if (parsed.values.length !== 3) throw new SyntaxError(`Davenport angles take 3 numbers, got ${parsed.values.length}`);
      const degrees = parsed.degrees ?? page.degrees(); // units typed win over the switch
      const q = await call('fromDavenport', { axes: readAxes(), order: $('#dv-order').value, angles: parsed.values, degrees });
      dvError.textContent = '';
      page.load(Rotation.fromQuaternion(q));
    } catch (e) {
      dvError.textContent = e.message;
    }
  });

  const kfCard = $('#keyframes-card');
  const dvCard = $('#davenport-card');
  kfCard.addEventListener('toggle', () => { if (kfCard.open && readKeys()) interpolate(); });
  dvCard.addEventListener('toggle', () => { if (dvCard.open) davenportOfRotation(); });
  for (const card of [kfCard, dvCard]) {
    card.addEventListener('toggle', page.changed);
    card.addEventListener('input', page.changed);
    card.addEventListener('change', page.changed);
  }

  // The link: each area's keys (web/hash.mjs, EXTRAS_KEYS), written while it is open.
  const TEXT_FIELDS = { kfx: '#kf-text', dva1: '#dv-a1', dva2: '#dv-a2', dva3: '#dv-a3', dvin: '#dv-in', dvo: '#dv-order' };

  return {
    state() {
      const s = { kf: kfCard.open ? '1' : '0', dv: dvCard.open ? '1' : '0', kfm: method(), kft: Number(slider.value) };
      for (const [key, sel] of Object.entries(TEXT_FIELDS)) s[key] = $(sel).value;
      return s;
    },
    /** A link's keys (only those it has). */
    apply(s) {
      for (const [key, sel] of Object.entries(TEXT_FIELDS)) if (key in s) $(sel).value = s[key];
      if ('kfm' in s) document.querySelector(`input[name="kf-method"][value="${s.kfm === 'spline' ? 'spline' : 'slerp'}"]`).checked = true;
      if ('kft' in s && readKeys()) slider.value = String(s.kft);
      if ('kf' in s) kfCard.open = s.kf === '1';
      if ('dv' in s) dvCard.open = s.dv === '1';
    },
    /**
     * The calculator's rotation or the page's settings changed: the Davenport
     * angles follow the rotation; the keyframes only the units, order and
     * digits they are read and shown with (not every keystroke).
     */
    update() {
      if (dvCard.open) davenportOfRotation();
      if (kfCard.open && page.settings() !== kf.shownWith && readKeys()) interpolate();
    },
  };
}
