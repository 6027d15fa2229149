// The calculator page: reads fields, asks the facade, shows the answers.
// No maths here: every number shown comes from the rotcalc module.
import { init } from '../src/js/index.mjs';
import { parseNumber } from '../src/js/parse.mjs';

const SEQUENCES = ['zyx', 'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
const DIGITS = 6;

const $ = (sel, root = document) => root.querySelector(sel);
const panels = Object.fromEntries([...document.querySelectorAll('.panel')].map((p) => [p.dataset.kind, p]));

const state = {
  rotation: null, // the last valid rotation
  source: 'quaternion', // the panel it came from
  degrees: false,
  seq: 'ZYX',
};

/** 6 significant digits, no trailing zeros, and no "-0". */
function fmt(x) {
  if (Object.is(x, -0) || x === 0) return '0';
  const s = x.toPrecision(DIGITS);
  if (s.includes('e')) return s.replace(/\.?0+e/, 'e');
  return s.includes('.') ? s.replace(/\.?0+$/, '') : s;
}

const unit = () => (state.degrees ? '°' : ' rad');

function fields(panel) {
  return [...panel.querySelectorAll('input[data-field]')];
}

function setFields(panel, values) {
  fields(panel).forEach((input, i) => {
    input.value = fmt(values[i]);
    input.removeAttribute('aria-invalid');
  });
}

function readFields(panel) {
  return fields(panel).map((input) => {
    const label = input.getAttribute('aria-label') || input.closest('label')?.textContent.trim() || input.dataset.field;
    try {
      const x = parseNumber(input.value, label);
      input.removeAttribute('aria-invalid');
      return x;
    } catch (e) {
      input.setAttribute('aria-invalid', 'true');
      throw e;
    }
  });
}

function showError(panel, error) {
  $('[data-error]', panel).textContent = error ? error.message.replace(/^Rotation\.\w+: /, '') : '';
}

function sequenceWords(seq) {
  const axes = [...seq.toLowerCase()];
  if (seq === seq.toUpperCase()) {
    return `Intrinsic (moving axes): rotate about ${axes[0]}, then about the new ${axes[1]}, then about the newer ${axes[2]}. ` +
      `R = R${axes[0]}(α)·R${axes[1]}(β)·R${axes[2]}(γ).`;
  }
  return `Extrinsic (fixed axes): rotate about the fixed ${axes[0]}, then the fixed ${axes[1]}, then the fixed ${axes[2]}. ` +
    `R = R${axes[2]}(γ)·R${axes[1]}(β)·R${axes[0]}(α).`;
}

function buildSequencePicker() {
  const select = $('#euler-seq');
  for (const [group, list] of [['Intrinsic (moving axes)', SEQUENCES.map((s) => s.toUpperCase())], ['Extrinsic (fixed axes)', SEQUENCES]]) {
    const og = document.createElement('optgroup');
    og.label = group;
    for (const seq of list) {
      const o = document.createElement('option');
      o.value = seq;
      o.textContent = `${seq} — ${seq === seq.toUpperCase() ? 'intrinsic' : 'extrinsic'}`;
      og.append(o);
    }
    select.append(og);
  }
  select.value = state.seq;
}

function labelEulerAxes() {
  [...state.seq].forEach((axis, i) => {
    $(`[data-axis-label="${i}"]`).textContent = `${axis.toLowerCase()}${unit().trim() ? ` (${unit().trim()})` : ''}`;
  });
  $('#euler-words').textContent = sequenceWords(state.seq);
}

/** Read a panel into a Rotation through the facade (throws with a message). */
function readPanel(kind) {
  const panel = panels[kind];
  const options = { degrees: state.degrees };
  const v = readFields(panel);
  switch (kind) {
    case 'quaternion': return Rotation.fromQuaternion(v);
    case 'matrix': return Rotation.fromMatrix([v.slice(0, 3), v.slice(3, 6), v.slice(6, 9)]);
    case 'angleAxis': return Rotation.fromAngleAxis(v[0], v.slice(1), options);
    case 'rotationVector': return Rotation.fromRotationVector(v, options);
    case 'euler': return Rotation.fromEuler(state.seq, v, options);
    default: throw new Error(`unknown panel ${kind}`);
  }
}

function renderPairs(r) {
  const { kind, pairs } = r.angleAxisPairs({ degrees: state.degrees });
  const box = $('[data-pairs]', panels.angleAxis);
  const pair = (p) => `[${fmt(p.angle)}${unit()}, (${p.axis.map(fmt).join(', ')})]`;
  const lines = {
    identity: () => ['The identity: θ = 0 and <em>any</em> unit axis v names it.'],
    'half-turn': () => [`A half turn (θ = π): two pairs, ${pair(pairs[0])} and ${pair(pairs[1])}.`, 'The axis is defined only up to its sign.'],
    general: () => [`Two pairs name this rotation: [θ, v] = ${pair(pairs[0])} and [−θ, −v] = ${pair(pairs[1])}.`],
  }[kind]();
  box.replaceChildren(...lines.map((html) => {
    const p = document.createElement('p');
    // Only our own fixed markup (<em>) and formatted numbers reach innerHTML.
    p.innerHTML = html;
    return p;
  }));
}

function render(except) {
  const r = state.rotation;
  const d = { degrees: state.degrees };
  if (except !== 'quaternion') setFields(panels.quaternion, r.toQuaternion());
  if (except !== 'matrix') setFields(panels.matrix, r.toMatrix().flat());
  if (except !== 'angleAxis') {
    const { angle, axis } = r.toAngleAxis(d);
    setFields(panels.angleAxis, [angle, ...axis]);
  }
  if (except !== 'rotationVector') setFields(panels.rotationVector, r.toRotationVector(d));
  const euler = r.toEuler(state.seq, d);
  if (except !== 'euler') setFields(panels.euler, euler.angles);
  $('[data-warning]', panels.euler).textContent = euler.gimbalLock
    ? `Gimbal lock: the middle angle is at its singular value, so the first and third axes coincide; only the sum or the difference of the first and third angles is determined. The angles shown reproduce the rotation exactly.`
    : '';
  renderPairs(r);
  const q = panels.quaternion;
  $('[data-note]', q).textContent = '';
  for (const [kind, panel] of Object.entries(panels)) {
    panel.classList.toggle('source', kind === state.source);
    if (kind !== except) showError(panel, null);
  }
}

function onInput(kind) {
  const panel = panels[kind];
  try {
    const r = readPanel(kind);
    state.rotation = r;
    state.source = kind;
    showError(panel, null);
    render(kind);
  } catch (e) {
    showError(panel, e);
  }
}

let Rotation;

async function main() {
  ({ Rotation } = await init());
  buildSequencePicker();
  labelEulerAxes();
  state.rotation = Rotation.fromEuler('ZYX', [30, 20, 10], { degrees: true });
  state.source = 'euler';
  render();

  for (const [kind, panel] of Object.entries(panels)) {
    for (const input of fields(panel)) input.addEventListener('input', () => onInput(kind));
  }
  $('#euler-seq').addEventListener('change', (ev) => {
    state.seq = ev.target.value;
    labelEulerAxes();
    if (state.source === 'euler') state.source = 'quaternion';
    render();
  });
  $('#units').addEventListener('change', (ev) => {
    state.degrees = ev.target.value === 'deg';
    labelEulerAxes();
    render();
  });
  $('#status').textContent = 'Ready.';
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  $('#status').textContent = `The calculator could not start: ${e.message}`;
  console.error(e);
});
