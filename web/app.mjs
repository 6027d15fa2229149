// The calculator page: reads fields, asks the facade, shows the answers.
// No maths here: every number shown comes from the rotcalc module; this file
// only moves numbers between fields, the facade and the text it shows.
import { init } from '../src/js/index.mjs';
import { parseExpression, parseNumber, parseNumbers, parseRotationText, significantDigits } from '../src/js/parse.mjs';
import { angleTexts, display, el, fill, fmt, list, listAngles, listNegated, texts } from './format.mjs';
import { decodeHash, encodeHash, EXTRAS_KEYS, FILE_KEYS, KINDS } from './hash.mjs';
import { startAnnouncer } from './announce.mjs';
import { afterFirstPaint } from './paint.mjs';
import { restoreControls } from './controls.mjs';
import { roving } from './roving.mjs';
import { setupFileArea } from './file/panel.mjs';
import { setupExtras } from './extras/panel.mjs';

const SEQUENCES = ['zyx', 'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz'];
const ANGLED = new Set(['angleAxis', 'rotationVector', 'euler']);
const GREEK = ['α', 'β', 'γ'];
// The sequences whose angles have names: intrinsic ZYX is yaw, pitch, roll
// (aerospace, ROS's RPY read the other way); extrinsic xyz is URDF's rpy,
// roll about the fixed x, pitch about y, yaw about z (the same rotation).
const ANGLE_NAMES = { ZYX: ['yaw', 'pitch', 'roll'], xyz: ['roll', 'pitch', 'yaw'] };
const FORMAT_NAMES = {
  plain: 'plain numbers', brackets: 'a bracketed list', numpy: 'a NumPy array', torch: 'a PyTorch tensor',
  matlab: 'a MATLAB matrix', json: 'JSON', ros: 'a ROS message', keyed: 'named components',
  scipy: 'SciPy code', three: 'three.js code', glmatrix: 'gl-matrix code', tf2: 'ROS tf2 code', eigen: 'Eigen code',
  urdf: 'URDF rpy, extrinsic xyz',
};
const KIND_NAMES = {
  quaternion: 'quaternion', matrix: 'rotation matrix', angleAxis: 'angle-axis', rotationVector: 'rotation vector',
  euler: 'Euler angles', mrp: 'modified Rodrigues parameters', rodrigues: 'Rodrigues (Gibbs) vector',
};

const $ = (sel, root = document) => root.querySelector(sel);
const $$ = (sel, root = document) => [...root.querySelectorAll(sel)];
const panels = Object.fromEntries($$('.panel').map((p) => [p.dataset.kind, p]));

/** Everything a link reproduces, plus the current rotation. */
const state = {
  rotation: null, // the last valid rotation
  source: 'euler', // the panel it came from
  input: null, // the numbers of the source panel, as typed (or at full precision)
  units: 'deg', order: 'wxyz', digits: '6', seq: 'ZYX', theme: 'auto', tol: 'typed',
  view: 'main', explain: '0', file: '0', t: 0.5, cam: [30, 20], ff: 'ros', ft: 'ros',
  a: '90°, 0, 0, 1', ak: 'angleAxis', b: '90°, 1, 0, 0', bk: 'angleAxis', v: '1, 0, 0', from: '1, 0, 0', to: '0, 1, 0',
};
let previousDigits = '6';
let codeFormat = 'scipy'; // the snippet shown below the copy buttons
let matrixNote = ''; // "replaced by the nearest rotation ..." until the next edit
// The translation of a pasted rigid transform, with the rotation it came with:
// the exported code keeps it only while that rotation is the calculator's.
let transform = { rotation: null, translation: null };

let Rotation;
let frames; // coordinate conventions
let has;
let view;
let ops;
let extras; // keyframes and Davenport angles
let linkedExtras = {}; // their state from the link, until they start
let linkedFile = {}; // the file area's options from the link
let fileArea = null;
// Loaded right after the first result (not needed to show the numbers):
// the 3D view, the explain view and the operations.
let renderExplanation = null;
let codeFor = null; // copy as code

const degrees = () => state.units === 'deg';
const unit = () => (degrees() ? '°' : ' rad');
const scalarFirst = () => state.order === 'wxyz';
const active = () => KINDS.filter((k) => !panels[k].hidden);

// ---------------------------------------------------------------- facade glue

/** A rotation from one representation's numbers, with explicit conventions. */
/**
 * How a typed matrix is accepted: by the tolerance chosen, or (the default)
 * by what rounding its entries to the digits typed explains; either way it
 * is read as its nearest rotation, so every way in gives the same rotation.
 */
function matrixOptions(digits = 17) {
  return state.tol === 'typed' ? { digits } : { digits, tolerance: Number(state.tol) };
}

function fromValues(kind, v, { degrees: deg = degrees(), scalarFirst: first = scalarFirst(), seq = state.seq, roundTrip = false, digits } = {}) {
  switch (kind) {
    case 'quaternion': return Rotation.fromQuaternion(v, { scalarFirst: first });
    case 'matrix': return roundTrip
      ? Rotation.fromMatrix(v, { orthonormalize: true }) // rounded digits are rarely orthogonal
      : Rotation.fromMatrix(v, matrixOptions(digits));
    case 'angleAxis': return Rotation.fromAngleAxis(v[0], v.slice(1), { degrees: deg });
    case 'rotationVector': return Rotation.fromRotationVector(v, { degrees: deg });
    case 'euler': return Rotation.fromEuler(seq, v, { degrees: deg });
    case 'mrp': return Rotation.fromMRP(v);
    case 'rodrigues': return Rotation.fromRodrigues(v);
    default: throw new Error(`unknown representation ${kind}`);
  }
}

/** One representation's numbers of a rotation, in the page's conventions. */
function toValues(kind, r) {
  const d = { degrees: degrees() };
  switch (kind) {
    case 'quaternion': return r.toQuaternion({ scalarFirst: scalarFirst() });
    case 'matrix': return r.toMatrix().flat();
    case 'angleAxis': { const { angle, axis } = r.toAngleAxis(d); return [angle, ...axis]; }
    case 'rotationVector': return r.toRotationVector(d);
    case 'euler': {
      // In gimbal lock, the member of the family with the third angle 0
      // (what SciPy and most tools report); the exact triple is shown beside.
      const e = r.toEuler(state.seq, d);
      if (!e.gimbalLock) return e.angles;
      const f = r.eulerFamily(state.seq, d);
      return [f.value, f.middle, 0];
    }
    case 'mrp': return r.toMRP();
    case 'rodrigues': return r.toRodrigues();
    default: throw new Error(`unknown representation ${kind}`);
  }
}

/** A facade message worded for the page: no function prefix, no echo of the values. */
function pageMessage(error) {
  return error.message
    .replace(/^Rotation\.\w+: /, '')
    .replace(/; pass \{ orthonormalize: true \} for the nearest rotation/, '')
    .replace(/: \[[\s\S]*\]$/, '')
    .replace(/; Rotation\([^)]*\)$/, '')
    .replace(/^m is not a rotation matrix/, 'not a rotation matrix');
}

// ------------------------------------------------------------------- fields

const fields = (panel) => $$('input[data-field]', panel);

/** The texts of a panel's numbers: round-off shown as 0 within each group (angles, axes, entries). */
function fieldTexts(kind, values) {
  switch (kind) {
    case 'angleAxis': return [...angleTexts(values.slice(0, 1)), ...texts(values.slice(1))];
    case 'rotationVector': case 'euler': return angleTexts(values);
    default: return texts(values);
  }
}

function setFields(panel, values) {
  const shown = fieldTexts(panel.dataset.kind, values);
  fields(panel).forEach((input, i) => {
    input.value = shown[i];
    input.removeAttribute('aria-invalid');
  });
}

function labelOf(input) {
  return input.getAttribute('aria-label') || input.closest('label')?.textContent.replace(/\s+/g, ' ').trim() || input.dataset.field;
}

/** Fields that hold angles, in the page's unit: the others take no unit. */
const isAngleField = (input) => ['angle', 'ex', 'ey', 'ez', 'e0', 'e1', 'e2'].includes(input.dataset.field);
const UNIT_WORD = /°|\b(?:deg|degrees?|rad|radians?)\b/i;

/**
 * A field's number: a plain number or an expression the paste box reads too
 * (pi/2, -3π/4, sqrt(2)/2, 90°, 1.2 rad; parseExpression, no eval). A unit
 * is converted to the page's; a field that is no angle refuses one.
 */
function readField(input) {
  const label = labelOf(input);
  const t = input.value;
  if (t.trim() === '') throw new SyntaxError(`${label} is empty: enter a number`);
  if (!isAngleField(input) && UNIT_WORD.test(t)) throw new SyntaxError(`${label} is not an angle: it takes no unit, got ${JSON.stringify(t.trim())}`);
  try {
    return parseExpression(t, { degrees: degrees() });
  } catch (e) {
    // Text that does not try to be an expression gets the plain words.
    if (!/[()*/×·÷√π]|pi|sqrt/i.test(t)) parseNumber(t.replace(UNIT_WORD, ''), label);
    throw new e.constructor(`${label}: ${e.message}`);
  }
}

function readFields(panel) {
  return fields(panel).map((input) => {
    try {
      const x = readField(input);
      input.removeAttribute('aria-invalid');
      return x;
    } catch (e) {
      input.setAttribute('aria-invalid', 'true');
      throw e;
    }
  });
}

/**
 * The precision a matrix was typed with: the most significant digits among
 * its decimal entries (a shorter one, such as 0.5, had its trailing zeros
 * left off), or 17 when every entry is a whole number (taken as exact).
 */
function typedDigits(panel) {
  const decimal = (t) => (/[.eE]/.test(t) ? significantDigits(t) ?? 0 : 0);
  const digits = Math.max(0, ...fields(panel).map((input) => decimal(input.value.trim())));
  return digits === 0 ? 17 : Math.min(digits, 17);
}

function showError(panel, error) {
  $('[data-error]', panel).textContent = error ? pageMessage(error) : '';
  if (!error) for (const input of fields(panel)) input.removeAttribute('aria-invalid');
}

const text = (panel, sel, value) => {
  const node = $(sel, panel);
  if (node) node.textContent = value;
};

// ----------------------------------------------------------------- labels

const SEQUENCE_NOTES = {
  ZYX: ' The same rotation as URDF rpy (extrinsic xyz) with the angles reversed.',
  xyz: ' URDF\'s rpy; the same rotation as intrinsic ZYX with the angles reversed.',
};

function sequenceWords(seq) {
  return sequenceFormula(seq) + (SEQUENCE_NOTES[seq] ?? '');
}

function sequenceFormula(seq) {
  const [a, b, c] = [...seq];
  if (seq === seq.toUpperCase()) {
    return `Intrinsic (moving axes): α about ${a}, then β about the new ${b}, then γ about the newer ${c}: ` +
      `R = R${a.toLowerCase()}(α)·R${b.toLowerCase()}(β)·R${c.toLowerCase()}(γ).`;
  }
  return `Extrinsic (fixed axes): α about ${a}, then β about ${b}, then γ about ${c}, all fixed: ` +
    `R = R${c}(γ)·R${b}(β)·R${a}(α).`;
}

function buildSequencePicker() {
  const select = $('#euler-seq');
  for (const [group, seqs] of [['Intrinsic (moving axes)', SEQUENCES.map((s) => s.toUpperCase())], ['Extrinsic (fixed axes)', SEQUENCES]]) {
    select.append(el('optgroup', { label: group }, seqs.map((seq) =>
      el('option', { value: seq }, `${seq} — ${seq === seq.toUpperCase() ? 'intrinsic' : 'extrinsic'}${ANGLE_NAMES[seq] ? ` (${ANGLE_NAMES[seq].join(', ')})` : ''}`))));
  }
}

function labelAll() {
  const u = degrees() ? '°' : 'rad';
  for (const span of $$('[data-unit]')) span.textContent = `(${u})`;
  const angleNames = ANGLE_NAMES[state.seq];
  [...state.seq].forEach((axis, i) => {
    $(`[data-axis-label="${i}"]`).textContent = `${angleNames ? `${angleNames[i]} ` : ''}${GREEK[i]} · ${axis} (${u})`;
    const input = $(`#panel-euler input[data-field="e${i}"]`);
    input.setAttribute('aria-label', `${angleNames ? `${angleNames[i]}, ` : ''}${['first', 'second', 'third'][i]} angle ${GREEK[i]}, about ${axis}, ${degrees() ? 'degrees' : 'radians'}`);
  });
  $('#euler-words').textContent = sequenceWords(state.seq);
  const names = scalarFirst() ? ['w', 'x', 'y', 'z'] : ['x', 'y', 'z', 'w'];
  names.forEach((n, i) => {
    $(`[data-q-label="${i}"]`).textContent = n;
    $(`#panel-quaternion input[data-field="q${i}"]`).setAttribute('aria-label', `quaternion ${n}`);
  });
  $('#q-formula').textContent = scalarFirst() ? 'q = [w, x, y, z]' : 'q = [x, y, z, w]';
  $('#euler-seq').value = state.seq;
  $(`#units input[value="${state.units}"]`).checked = true;
  $(`#order input[value="${state.order}"]`).checked = true;
  $('#digits').value = state.digits;
  $('#full-precision').setAttribute('aria-pressed', String(state.digits === 'full'));
  $('#theme').value = state.theme;
  $('#tolerance').value = state.tol;
  display.digits = state.digits === 'full' ? 'full' : Number(state.digits);
  display.halfTurn = degrees() ? 180 : Math.PI;
  // Wider fields for more digits (full precision: up to 23 characters).
  document.body.classList.toggle('wide', state.digits === 'full' || Number(state.digits) > 9);
  if (state.theme === 'auto') delete document.documentElement.dataset.theme;
  else document.documentElement.dataset.theme = state.theme;
}

// ----------------------------------------------------------------- render

/**
 * Show the current rotation everywhere. keepSource leaves the source panel
 * as typed; otherwise it is rewritten from the rotation too.
 */
function render({ keepSource = true } = {}) {
  const r = state.rotation;
  for (const kind of active()) {
    const panel = panels[kind];
    const isSource = kind === state.source;
    if (!(isSource && keepSource)) {
      try {
        const values = toValues(kind, r);
        setFields(panel, values);
        text(panel, '[data-unavailable]', '');
        if (isSource) state.input = values;
      } catch (e) {
        // Only the Gibbs vector has a rotation it cannot name (a half turn).
        // (The facade's message quotes |w| as stored: round-off the page shows as 0.)
        for (const input of fields(panel)) input.value = '';
        text(panel, '[data-unavailable]', kind === 'rodrigues'
          ? `A half turn (θ = ${degrees() ? '180°' : 'π'}) has no Rodrigues (Gibbs) vector: g = v·tan(θ/2) is infinite.`
          : pageMessage(e));
      }
      showError(panel, null);
    }
    panel.classList.toggle('source', isSource);
    $('[data-badge]', panel).hidden = !isSource;
    panel.setAttribute('aria-current', isSource ? 'true' : 'false');
  }
  renderQuaternionNotes(r);
  renderMatrixNotes();
  renderPairs(r);
  renderRotationVectorNotes(r);
  renderEulerNotes(r);
  renderRoundTrips(r);
  renderCode(r);
  renderFrames(r);
  renderExplain();
  extras?.update();
  changed();
}

function renderExplain() {
  if (state.explain !== '1' || !renderExplanation) return;
  const r = state.rotation;
  const change = chosenChange();
  let conversion = null;
  if (change) {
    const numbers = (rotation) => ({
      matrix: rotation.toMatrix(), quaternion: rotation.toQuaternion(), angle: rotation.toAngleAxis({ degrees: degrees() }).angle,
    });
    conversion = { ...change, before: numbers(r), after: numbers(r.changeBasis(state.ff, state.ft)) };
  }
  renderExplanation($('#explain-body'), r.explain({ degrees: degrees() }), unit(), conversion);
}

/** A new from or to convention: its card, the code, Explain and the 3D view's insets follow. */
function conventionChanged() {
  renderFrames(state.rotation);
  renderCode(state.rotation);
  renderExplain();
  changed();
}

/** After a change of convention: the operands are read in the page's units and order too. */
function settingsChanged(options) {
  render(options);
  ops?.reset(); // also relabels "quaternion (w, x, y, z)" and "Euler angles (ZYX)"
}

function renderQuaternionNotes(r) {
  const panel = panels.quaternion;
  if (state.source === 'quaternion' && state.input) {
    const { norm } = Rotation.inspectQuaternion(state.input);
    text(panel, '[data-norm]', `|q| = ${fmt(norm)} as typed, before normalisation${norm === 1 ? ' (already unit)' : '; every other panel uses q / |q|'}.`);
  } else {
    text(panel, '[data-norm]', '');
  }
  const q = r.toQuaternion({ scalarFirst: scalarFirst() });
  text(panel, '[data-equiv]', `q = [${list(q)}] and −q = [${listNegated(q)}] are the same rotation; the panels show the sign with w ≥ 0.`);
}

function renderMatrixNotes() {
  if (state.source !== 'matrix') {
    text(panels.matrix, '[data-diagnostics]', '');
    $('[data-reflection]', panels.matrix).hidden = true;
    $('#use-nearest').hidden = true;
  }
  text(panels.matrix, '[data-nearest]', matrixNote);
}

function renderPairs(r) {
  const { kind, pairs } = r.angleAxisPairs({ degrees: degrees() });
  const pair = (p) => `[${listAngles([p.angle])}${unit()}, (${list(p.axis)})]`;
  const lines = {
    identity: () => [['The identity: θ = 0, and ', el('em', {}, 'any'), ' unit axis v names it (nothing moves, so no axis is singled out).']],
    'half-turn': () => [[`A half turn (θ = 180°): two pairs, ${pair(pairs[0])} and ${pair(pairs[1])}.`], ['The axis is defined only up to its sign.']],
    general: () => [[`Two pairs name this rotation: [θ, v] = ${pair(pairs[0])} and [−θ, −v] = ${pair(pairs[1])}.`]],
  }[kind]();
  fill($('[data-pairs]', panels.angleAxis), lines.map((parts) => el('p', {}, ...parts)));
}

function renderRotationVectorNotes(r) {
  const { kind } = r.angleAxisPairs();
  const e = r.toRotationVector({ degrees: degrees() });
  text(panels.rotationVector, '[data-equiv]', {
    identity: 'e = 0: the identity.',
    'half-turn': `|e| = π: a half turn, so e and −e = (${listNegated(e)}) name the same rotation.`,
    general: '|e| = θ < π: the shortest rotation vector (adding 2π·v to it names the same rotation again).',
  }[kind]);
}

function renderEulerNotes(r) {
  const panel = panels.euler;
  const d = { degrees: degrees() };
  const euler = r.toEuler(state.seq, d);
  const warning = $('[data-warning]', panel);
  if (euler.gimbalLock) {
    const f = r.eulerFamily(state.seq, d);
    const [a, , c] = [...state.seq];
    warning.textContent = `Gimbal lock: β is at ${fmt(f.middle)}${unit()}, where the first (${a}) and the third (${c}) rotation turn about the same line. ` +
      `Only their ${f.fixed} is fixed, α ${f.coefficient > 0 ? '+' : '−'} γ = ${fmt(f.value)}${unit()}: ` +
      `every triple (α, ${fmt(f.middle)}, γ) with that ${f.fixed} is this same rotation, and a small change of the rotation can move α and γ a lot. ` +
      `Shown: the member with γ = 0, as SciPy and most tools report it; (${listAngles(euler.angles)})${unit()} is the member that reproduces the rotation to the last digit.`;
    text(panel, '[data-alt]', 'No second solution: at gimbal lock the triples form a one-parameter family instead.');
  } else {
    warning.textContent = '';
    if (has.eulerAlt) {
      const alt = r.toEuler(state.seq, { ...d, alternative: true });
      text(panel, '[data-alt]', `The other solution: (α, β, γ) = (${listAngles(alt.angles)})${unit()}: the same rotation, with β on the other side of its range.`);
    } else {
      text(panel, '[data-alt]', '');
    }
  }
}

function renderRoundTrips(r) {
  for (const kind of active()) {
    const panel = panels[kind];
    const check = $('[data-check]', panel);
    if (kind === state.source) {
      check.textContent = 'This is the input.';
      continue;
    }
    try {
      // The digits as shown (no marking of fields: these are outputs).
      const shown = fields(panel).map((input) => parseNumber(input.value));
      const rebuilt = fromValues(kind, shown, { roundTrip: true });
      const angle = rebuilt.angleTo(r, { degrees: degrees() });
      check.textContent = `Round trip: rebuilt from the digits shown, ${angleTexts([angle], 2)[0]}${unit()} from the input.`;
    } catch {
      check.textContent = '';
    }
  }
}

/**
 * The change of convention chosen in its card, or null when from = to:
 * frames.change's P and Q (R' = P R Q^T) with the names.
 */
function chosenChange() {
  if (state.ff === state.ft) return null;
  try {
    return { ...frames.change(state.ff, state.ft), from: state.ff, to: state.ft };
  } catch {
    return null; // said in the card
  }
}

function renderCode(r) {
  if (codeFor) {
    const urdf = codeFormat === 'urdf'; // only URDF writes rpy
    const change = chosenChange();
    if (change) {
      // The targets that compute nothing (YAML, URDF, JSON) show R' itself.
      const after = r.changeBasis(state.ff, state.ft);
      change.result = { quaternion: after.toQuaternion(), json: after.toJSON(), rpy: urdf ? after.toEuler('xyz').angles : undefined };
    }
    $('#code-text').value = codeFor(codeFormat, {
      quaternion: r.toQuaternion(), matrix: r.toMatrix(), json: r.toJSON(),
      rpy: urdf ? r.toEuler('xyz').angles : undefined,
      translation: transform.rotation === r ? transform.translation : null,
      change,
    });
    $('#code-change').textContent = change
      ? `With the change of convention chosen below: the code writes P and Q and converts ${change.from} to ${change.to}, R′ = P R Qᵀ.`
      : '';
  }
}

// --------------------------------------------------------------- the 3D view

// The direction names of frames.list() as the letters people write (FLU, RDF).
const DIRECTION_LETTERS = { forward: 'F', back: 'B', left: 'L', right: 'R', up: 'U', down: 'D' };

/**
 * The 3D view's corner insets for a chosen change (none when from = to):
 * each convention's body axes in ros's triad (x forward, y left, z up), the
 * columns of frames.basis(name, 'ros', { of: 'body' }), and a sentence
 * saying the same for those who do not see the picture.
 */
function renderInsets() {
  const note = $('#view-conventions');
  if (state.ff === state.ft) {
    view.setInsets([]);
    note.textContent = '';
    return;
  }
  const presets = new Map(frames.list().map((p) => [p.name, p]));
  const insets = [['from', state.ff], ['to', state.ft]].map(([role, name]) => {
    const preset = presets.get(name);
    const M = frames.basis(name, 'ros', { of: 'body' });
    return {
      role, name, preset,
      caption: `${preset.body.directions.map((d) => DIRECTION_LETTERS[d]).join('')}, ${preset.handedness}-handed`,
      axes: [0, 1, 2].map((j) => [M[0][j], M[1][j], M[2][j]]),
    };
  });
  view.setInsets(insets);
  const words = ({ role, name, preset }) => {
    const axes = (side) => side.directions.map((d, i) => `${'xyz'[i]} ${d}`).join(', ');
    const world = preset.world.axes === preset.body.axes ? '' : `; world ${axes(preset.world)}`;
    return `${role} ${name} (${world ? 'body ' : ''}${axes(preset.body)}${world}; ${preset.handedness}-handed)`;
  };
  note.textContent = `Corner insets: ${insets.map(words).join(' and ')}, each axis drawn in its physical direction: forward, left and up along the reference x, y and z.`;
}

function changed() {
  scheduleHash();
  if (!view) return;
  renderInsets();
  const scene = ops?.scene();
  const r = state.rotation;
  if (scene) {
    view.show(scene);
  } else {
    const { angle, axis } = r.toAngleAxis();
    view.show({
      frames: [{ rotation: r, label: '′', style: 'main' }],
      axis: angle === 0 ? null : { angle, axis },
      arcs: angle === 0 ? [] : [{ at: (t) => Rotation.fromAngleAxis(angle * t, axis), style: 'main' }],
    });
  }
  $('#view-mode').textContent = scene
    ? `Showing the interpolation: A (x, y, z with ᴬ) and B (ᴮ) dashed, the rotation at t = ${fmt(state.t, 3)} solid, and the path between them.`
    : 'Showing the calculator\'s rotation.';
  const shown = scene ? scene.frames[2].rotation : r;
  const [x, y, z] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]].map((e) => list(shown.apply(e)));
  $('#view-desc').textContent = `${scene ? 'Interpolated' : 'Rotated'} frame: x′ = (${x}), y′ = (${y}), z′ = (${z}).`;
}

// --------------------------------------------------------------------- input

function onInput(kind) {
  const panel = panels[kind];
  matrixNote = '';
  let values;
  try {
    values = readFields(panel);
  } catch (e) {
    showError(panel, e);
    if (kind === 'matrix') matrixDiagnostics(null);
    markStale(kind);
    return;
  }
  const digits = kind === 'matrix' ? typedDigits(panel) : undefined;
  try {
    const r = fromValues(kind, values, { digits });
    state.rotation = r;
    state.source = kind;
    state.input = values;
    showError(panel, null);
    markStale(null);
    render();
    if (kind === 'matrix') matrixDiagnostics(values, null, digits);
  } catch (e) {
    showError(panel, e);
    markStale(kind);
    if (kind === 'matrix') matrixDiagnostics(values, e, digits);
    else if (kind === 'quaternion') text(panel, '[data-norm]', `|q| = ${fmt(Rotation.inspectQuaternion(values).norm)} as typed.`);
  }
}

/**
 * While the panel `editing` holds no valid rotation, every other panel is
 * marked as showing the last valid one (and says so); null clears the marks.
 */
function markStale(editing) {
  for (const kind of active()) {
    const stale = editing !== null && kind !== editing;
    panels[kind].classList.toggle('stale', stale);
    // The edited panel's own notes describe the last valid rotation: hidden until it is valid again.
    panels[kind].classList.toggle('invalid', kind === editing);
    $('[data-stale]', panels[kind]).hidden = !stale;
  }
  $('#stale-note').hidden = editing === null;
}

/** det R and the orthogonality error of a typed matrix, and what to do about a reject. */
function matrixDiagnostics(values, error, digits = 17) {
  const panel = panels.matrix;
  const reflection = $('[data-reflection]', panel);
  const nearest = $('#use-nearest');
  text(panel, '[data-nearest]', '');
  if (!values) {
    text(panel, '[data-diagnostics]', '');
    reflection.hidden = true;
    nearest.hidden = true;
    return;
  }
  const { orthogonalityError, determinant } = Rotation.inspectMatrix(values);
  const rule = state.tol === 'typed' ? `what rounding to ${digits} digits explains` : `the tolerance ${state.tol}`;
  let verdict = `not a rotation (beyond ${rule})`;
  if (!error) {
    // The angle to the nearest rotation, with the SVD's round-off (6e-15° for
    // an exact rotation matrix) shown as 0, as every other angle.
    const [angle] = angleTexts([Rotation.nearest(values, { degrees: degrees() }).angle], 2);
    verdict = orthogonalityError === 0 && angle === '0' ? 'a rotation'
      : `read as typed to ${digits} digits${state.tol === 'typed' ? '' : ` (accepted by the tolerance ${state.tol})`}; the nearest rotation, used everywhere, is ${angle}${unit()} away`;
  }
  text(panel, '[data-diagnostics]', `As typed: det R = ${fmt(determinant)}, ‖RᵀR − I‖F = ${fmt(orthogonalityError, 3)}: ${verdict}.`);
  reflection.hidden = !(error && determinant < 0);
  if (!reflection.hidden) {
    reflection.textContent = `det R = ${fmt(determinant)} < 0: this matrix is a reflection (it mirrors space, turning a right-handed frame into a left-handed one). ` +
      'No rotation does that, so it is refused rather than “fixed”: check for one flipped sign, a swapped pair of rows or columns, or a left-handed source frame.';
  } else if (error && determinant === 0) {
    reflection.hidden = false;
    reflection.textContent = 'det R = 0: the matrix is singular (it flattens space), so no rotation is near it in a meaningful way.';
  }
  nearest.hidden = !(error && determinant > 0);
}

function useNearest() {
  let values;
  try {
    values = readFields(panels.matrix);
  } catch (e) {
    showError(panels.matrix, e);
    return;
  }
  let rotation;
  let how = '';
  try {
    if (has.nearest) {
      const n = Rotation.nearest(values, { degrees: true });
      rotation = n.rotation;
      how = `: it is ${fmt(n.angle, 3)}° from what was typed (the largest angle between M x and R x over all directions x; ‖R − M‖F = ${fmt(n.distance, 3)})`;
    } else {
      rotation = Rotation.fromMatrix(values, { orthonormalize: true });
    }
  } catch (e) {
    showError(panels.matrix, e);
    return;
  }
  state.rotation = rotation;
  state.source = 'matrix';
  render({ keepSource: false });
  matrixNote = `Replaced the typed matrix M by the nearest rotation R (orthogonal Procrustes)${how}.`;
  renderMatrixNotes();
  text(panels.matrix, '[data-diagnostics]', '');
  $('#use-nearest').hidden = true;
  $('[data-reflection]', panels.matrix).hidden = true;
  $('#use-nearest').blur();
  fields(panels.matrix)[0].focus();
}

// --------------------------------------------------------------- paste box

function choiceLabel(choice) {
  if (choice.kind === 'euler') return `Euler angles (${state.seq}, ${state.seq === state.seq.toUpperCase() ? 'intrinsic' : 'extrinsic'})`;
  return choice.label;
}

const available = (choice) => !panels[choice.kind]?.hidden;

function onPaste() {
  const textValue = $('#paste-text').value;
  const read = $('#paste-read');
  const error = $('#paste-error');
  const choices = $('#paste-choices');
  choices.replaceChildren();
  if (textValue.trim() === '') {
    read.textContent = '';
    error.textContent = '';
    return;
  }
  let parsed;
  try {
    parsed = parseRotationText(textValue);
  } catch (e) {
    read.textContent = '';
    error.textContent = e.message;
    return;
  }
  error.textContent = '';
  const options = parsed.kind ? [parsed] : parsed.choices.filter(available);
  const n = parsed.values.length;
  const units = parsed.degrees === null ? '' : parsed.degrees ? ', in degrees' : ', in radians';
  if (parsed.kind && available(parsed)) {
    const label = parsed.kind === 'quaternion'
      ? `quaternion [${parsed.scalarFirst === false ? 'x, y, z, w' : 'w, x, y, z'}]`
      : KIND_NAMES[parsed.kind];
    read.textContent = parsed.transform
      ? `Read a ${parsed.transform === '4x4' ? '4×4' : '3×4'} rigid transform (${FORMAT_NAMES[parsed.format] ?? parsed.format}): its rotation block is the input; the translation t = (${list(parsed.translation)}) is kept in the exported code.`
      : `Read ${n} numbers (${FORMAT_NAMES[parsed.format] ?? parsed.format}) as: ${label}${units}.`;
    applyParsed(parsed.kind, parsed.values, parsed);
    transform = { rotation: state.rotation, translation: parsed.translation ?? null };
    renderCode(state.rotation);
    return;
  }
  if (options.length === 0) {
    read.textContent = '';
    error.textContent = `Found ${n} numbers, but no representation of this page takes them.`;
    return;
  }
  read.textContent = `Read ${n} numbers (${FORMAT_NAMES[parsed.format] ?? parsed.format}${units}). Which is it?`;
  for (const choice of options) {
    const button = el('button', { type: 'button' }, choiceLabel(choice));
    button.addEventListener('click', () => {
      read.textContent = `Read ${n} numbers as ${choiceLabel(choice)}${units}.`;
      choices.replaceChildren();
      applyParsed(choice.kind, parsed.values, { scalarFirst: choice.scalarFirst ?? null, degrees: parsed.degrees });
      $('#paste-text').focus();
    });
    choices.append(button);
  }
}

/** Put pasted numbers into their panel, as if typed there. */
function applyParsed(kind, values, { scalarFirst: first = null, degrees: deg = null, seq = null }) {
  const panel = panels[kind];
  let v = values;
  if (kind === 'quaternion' && first !== null && first !== scalarFirst()) {
    // Reorder (w, x, y, z) <-> (x, y, z, w) into the page's order: a permutation.
    v = first ? [values[1], values[2], values[3], values[0]] : [values[3], values[0], values[1], values[2]];
  }
  const otherSeq = kind === 'euler' && seq !== null && seq !== state.seq;
  if ((ANGLED.has(kind) && deg !== null && deg !== degrees()) || otherSeq) {
    // The text's unit (or Euler sequence, as URDF's rpy) differs from the page's: convert through the facade.
    try {
      state.rotation = fromValues(kind, v, { degrees: deg ?? degrees(), seq: seq ?? state.seq });
      state.source = kind;
      matrixNote = '';
      render({ keepSource: false });
      $('#paste-read').textContent += ` Converted to ${degrees() ? 'degrees' : 'radians'}${otherSeq ? ` and ${state.seq}` : ''}, the page's ${otherSeq ? 'conventions' : 'unit'}.`;
    } catch (e) {
      $('#paste-error').textContent = pageMessage(e);
    }
    return;
  }
  fields(panel).forEach((input, i) => { input.value = String(v[i]); });
  onInput(kind);
  const err = $('[data-error]', panel).textContent;
  $('#paste-error').textContent = err ? `${KIND_NAMES[kind]}: ${err}` : '';
}

// ------------------------------------------------------ coordinate conventions

function buildFramePickers() {
  const presets = frames.list();
  for (const id of ['frame-from', 'frame-to']) {
    const select = $(`#${id}`);
    for (const p of presets) select.append(el('option', { value: p.name }, `${p.name} — ${p.description}`));
  }
  $('#frame-from').addEventListener('change', (e) => { state.ff = e.target.value; conventionChanged(); });
  $('#frame-to').addEventListener('change', (e) => { state.ft = e.target.value; conventionChanged(); });
  $('#frame-load').addEventListener('click', () => {
    try {
      load(state.rotation.changeBasis(state.ff, state.ft));
    } catch (e) {
      $('#frame-problem').textContent = pageMessage(e);
    }
  });
}

/** The rotation in the other convention, P and Q, from the facade (R′ = P R Qᵀ). */
function renderFrames(r) {
  if (!frames) return;
  $('#frame-from').value = state.ff;
  $('#frame-to').value = state.ft;
  $('#frame-problem').textContent = '';
  try {
    const change = frames.change(state.ff, state.ft);
    const mat = (m) => `[${m.map((row) => texts(row).join(' ')).join('; ')}]`;
    $('#frame-words').textContent = `${state.ff === state.ft ? 'The same convention: nothing changes (choose another “to”). ' : ''}${change.world === change.body ? `World and body: ${change.world}` : `World ${change.world}, body ${change.body}`}; ` +
      `det P = ${change.determinantP}${change.determinantP < 0 ? ' (the handedness changes: the quaternion\'s vector part turns as a pseudovector, v′ = det(P) P v)' : ''}.`;
    $('#frame-formula').textContent = change.conjugation
      ? `R′ = P R Pᵀ, P = ${mat(change.P)}`
      : `R′ = P R Qᵀ, P = ${mat(change.P)}, Q = ${mat(change.Q)}`;
    const q = r.changeBasis(state.ff, state.ft).toQuaternion({ scalarFirst: scalarFirst() });
    $('#frame-result').textContent = `In ${state.ft}: q = [${list(q)}] (${scalarFirst() ? 'w, x, y, z' : 'x, y, z, w'})`;
  } catch (e) {
    $('#frame-formula').textContent = '';
    $('#frame-result').textContent = '';
    $('#frame-problem').textContent = pageMessage(e);
  }
}

/** "Use these axes": the rotation whose frame has the two axes given. */
function useFrameAxes() {
  const error = $('#frame-error');
  const read = $('#frame-read');
  error.textContent = '';
  read.textContent = '';
  const axes = {};
  try {
    for (const k of ['x', 'y', 'z']) {
      const t = $(`#frame-${k}`).value;
      if (t.trim() !== '') axes[k] = parseNumbers(t).values;
    }
    const { rotation, angle } = Rotation.fromFrameAxes(axes, { degrees: degrees() });
    state.rotation = rotation;
    state.source = 'matrix';
    matrixNote = '';
    markStale(null);
    render({ keepSource: false });
    const given = Object.keys(axes).map((k) => `${k}′`).join(' and ');
    read.textContent = angleTexts([angle])[0] === '0' // round-off of the polar factor is no distance
      ? `The frame with ${given} as given: now in the matrix panel.`
      : `${given} are not exactly orthogonal: the nearest rotation, ${fmt(angle, 2)}${unit()} from them, is now in the matrix panel.`;
  } catch (e) {
    error.textContent = pageMessage(e);
  }
}

/** An operand or any text: a rotation and what was read. */
function readRotation(textValue, kind) {
  const hint = kind === 'auto' ? {} : kind === 'quaternion' ? { kind, scalarFirst: scalarFirst() } : { kind };
  const parsed = parseRotationText(textValue, hint);
  if (!parsed.kind) {
    const options = parsed.choices.filter(available).map(choiceLabel);
    throw new SyntaxError(`${parsed.values.length} numbers could be ${options.join(', or ')}: choose under “Given as”.`);
  }
  if (!available(parsed)) throw new SyntaxError(`this build of rotcalc has no ${KIND_NAMES[parsed.kind]}`);
  const deg = parsed.degrees ?? degrees();
  const first = parsed.scalarFirst ?? scalarFirst();
  const rotation = fromValues(parsed.kind, parsed.values, { degrees: deg, scalarFirst: first });
  const label = parsed.kind === 'quaternion' ? `quaternion [${first ? 'w, x, y, z' : 'x, y, z, w'}]` : choiceLabel({ kind: parsed.kind, label: KIND_NAMES[parsed.kind] });
  return { rotation, note: `Read as ${label}${ANGLED.has(parsed.kind) ? `, ${deg ? 'degrees' : 'radians'}` : ''}.` };
}

function describe(r) {
  const q = r.toQuaternion({ scalarFirst: scalarFirst() });
  const { angle, axis } = r.toAngleAxis({ degrees: degrees() });
  return `q = [${list(q)}];  θ = ${listAngles([angle])}${unit()} about (${list(axis)})`;
}

function load(r) {
  state.rotation = r;
  state.source = 'quaternion';
  matrixNote = '';
  render({ keepSource: false });
  $('#status').textContent = 'Loaded into the calculator.';
  fields(panels.quaternion)[0].focus();
}

// ----------------------------------------------------------------- the link

let hashTimer = 0;
let lastHash = '';

function currentHash() {
  // (before the areas have started, the link's own options for them)
  return encodeHash({ ...state, ...(extras ? extras.state() : linkedExtras), ...(fileArea ? fileArea.state() : linkedFile), src: state.source, in: state.input });
}

function scheduleHash() {
  clearTimeout(hashTimer);
  hashTimer = setTimeout(writeHash, 250);
}

function writeHash() {
  clearTimeout(hashTimer);
  lastHash = currentHash();
  if (location.hash !== lastHash) history.replaceState(null, '', lastHash);
}

/** Apply a link's state; true when it set the rotation (and filled its panel). */
function applyHash(hash) {
  const { settings, problems } = decodeHash(hash);
  const problemList = $('#link-problems');
  problemList.replaceChildren(...problems.map((p) => el('li', {}, `From the link: ${p}.`)));
  for (const key of ['units', 'order', 'digits', 'seq', 'theme', 'tol', 'view', 'explain', 'file', 'a', 'ak', 'b', 'bk', 'v', 'from', 'to', 't', 'cam', 'ff', 'ft']) {
    if (key in settings) state[key] = settings[key];
  }
  if (state.digits !== 'full') previousDigits = state.digits;
  linkedExtras = Object.fromEntries(Object.values(EXTRAS_KEYS).flat().filter((k) => k in settings).map((k) => [k, settings[k]]));
  extras?.apply(linkedExtras);
  linkedFile = Object.fromEntries(FILE_KEYS.filter((k) => k in settings).map((k) => [k, settings[k]]));
  fileArea?.apply(linkedFile);
  if (settings.src && settings.in && !panels[settings.src].hidden) {
    try {
      state.rotation = fromValues(settings.src, settings.in);
      state.source = settings.src;
      state.input = settings.in;
      fields(panels[settings.src]).forEach((input, i) => { input.value = String(settings.in[i]); });
      return true;
    } catch (e) {
      problemList.append(el('li', {}, `From the link: the rotation was not used: ${pageMessage(e)}.`));
    }
  } else if (settings.src && panels[settings.src]?.hidden) {
    problemList.append(el('li', {}, `From the link: this build has no ${KIND_NAMES[settings.src]} panel; the rotation was not used.`));
  }
  return false;
}

function loadFromHash() {
  // The source panel shows the numbers as the link gives them; without a
  // rotation in the link it is rewritten in the (maybe new) conventions.
  const filled = applyHash(location.hash);
  labelAll();
  $('#explain').open = state.explain === '1';
  $('#file-card').open = state.file === '1';
  view?.setCamera(state.cam[0], state.cam[1]);
  render({ keepSource: filled });
  ops?.reset();
  lastHash = location.hash;
}

// ------------------------------------------------------------------ set-up

function featureFlags() {
  const r = Rotation.identity();
  let eulerAlt = false;
  try {
    r.toEuler('ZYX', { alternative: true });
    eulerAlt = true;
  } catch { /* this facade has no second solution */ }
  return {
    mrp: typeof Rotation.fromMRP === 'function' && typeof r.toMRP === 'function',
    rodrigues: typeof Rotation.fromRodrigues === 'function' && typeof r.toRodrigues === 'function',
    eulerAlt,
    slerp: typeof r.slerp === 'function',
    twoVectors: typeof Rotation.fromTwoVectors === 'function',
    nearest: typeof Rotation.nearest === 'function',
    applyMany: (() => {
      try {
        return Array.isArray(r.apply([[1, 0, 0], [0, 1, 0]])[0]);
      } catch {
        return false; // this facade applies one vector at a time
      }
    })(),
  };
}

function wire() {
  for (const kind of KINDS) {
    for (const input of fields(panels[kind])) input.addEventListener('input', () => onInput(kind));
  }
  $('#euler-seq').addEventListener('change', (e) => {
    state.seq = e.target.value;
    labelAll();
    settingsChanged({ keepSource: state.source !== 'euler' });
  });
  $('#units').addEventListener('change', (e) => {
    state.units = e.target.value;
    labelAll();
    settingsChanged({ keepSource: !ANGLED.has(state.source) });
  });
  $('#order').addEventListener('change', (e) => {
    const before = scalarFirst();
    state.order = e.target.value;
    labelAll();
    if (state.source === 'quaternion' && state.input && before !== scalarFirst()) {
      const q = state.input;
      state.input = before ? [q[1], q[2], q[3], q[0]] : [q[3], q[0], q[1], q[2]];
      fields(panels.quaternion).forEach((input, i) => { input.value = String(state.input[i]); });
      state.rotation = fromValues('quaternion', state.input);
    }
    settingsChanged();
  });
  $('#digits').addEventListener('change', (e) => {
    state.digits = e.target.value;
    if (state.digits !== 'full') previousDigits = state.digits;
    labelAll();
    settingsChanged({ keepSource: true });
  });
  $('#full-precision').addEventListener('click', () => {
    state.digits = state.digits === 'full' ? previousDigits : 'full';
    labelAll();
    settingsChanged({ keepSource: false });
  });
  $('#theme').addEventListener('change', (e) => {
    state.theme = e.target.value;
    labelAll();
    view?.request();
    scheduleHash();
  });
  $('#tolerance').addEventListener('change', (e) => {
    state.tol = e.target.value;
    if (state.source === 'matrix') onInput('matrix');
    scheduleHash();
  });
  $('#use-nearest').addEventListener('click', useNearest);
  $('#frame-use').addEventListener('click', useFrameAxes);
  $('#paste-text').addEventListener('input', onPaste);
  $('#copy-link').addEventListener('click', () => {
    writeHash();
    copy(location.href, 'Link copied: it holds the rotation and every setting.');
  });
  $('#view-reset').addEventListener('click', () => {
    view?.setCamera(30, 20);
    state.cam = [30, 20];
    scheduleHash();
  });
  $('#explain').addEventListener('toggle', () => {
    state.explain = $('#explain').open ? '1' : '0';
    renderExplain();
    scheduleHash();
  });
  window.addEventListener('hashchange', () => {
    if (location.hash !== lastHash) loadFromHash();
  });
}

/** A panel's numbers as shown, as one line of text (three rows for the matrix). */
function panelText(kind) {
  const shown = fields(panels[kind]).map((input) => input.value.trim());
  const u = degrees() ? 'degrees' : 'radians';
  switch (kind) {
    case 'quaternion': return `q [${scalarFirst() ? 'w, x, y, z' : 'x, y, z, w'}] = ${shown.join(', ')}`;
    case 'matrix': return `R (rows) =\n${[0, 3, 6].map((i) => shown.slice(i, i + 3).join(' ')).join('\n')}`;
    case 'angleAxis': return `θ = ${shown[0]} ${u}, v = (${shown.slice(1).join(', ')})`;
    case 'rotationVector': return `e = θ·v = (${shown.join(', ')}) ${u}`;
    case 'euler': {
      const names = ANGLE_NAMES[state.seq];
      return `Euler ${state.seq} (${state.seq === state.seq.toUpperCase() ? 'intrinsic' : 'extrinsic'}${names ? `; ${names.join(', ')}` : ''}), ${u}: ${shown.join(', ')}`;
    }
    default: return `${KIND_NAMES[kind]}: ${shown.join(', ')}`;
  }
}

/** A "Copy" button on each panel: its numbers as shown, as text. */
function setupPanelCopy() {
  for (const kind of KINDS) {
    const panel = panels[kind];
    const button = el('button', { type: 'button', class: 'copy-panel', 'data-copy-panel': kind, 'aria-label': `Copy the ${KIND_NAMES[kind]} as text` }, 'Copy');
    button.addEventListener('click', () => copy(panelText(kind), `Copied the ${KIND_NAMES[kind]} as text.`));
    panel.prepend(button);
  }
}

/** One button per target: a click shows the snippet and copies it. */
function setupCode({ FORMATS, codeFor: forTarget }) {
  codeFor = forTarget;
  for (const f of FORMATS) {
    const button = el('button', {
      type: 'button', 'data-format': f.id, 'aria-label': `Copy as ${f.label}`, 'aria-pressed': String(f.id === codeFormat),
    }, f.short);
    button.addEventListener('click', () => {
      codeFormat = f.id;
      for (const b of $$('#code-buttons button')) b.setAttribute('aria-pressed', String(b === button));
      renderCode(state.rotation);
      copy($('#code-text').value, `Copied as ${f.label}.`);
    });
    $('#code-buttons').append(button);
  }
  renderCode(state.rotation);
}

async function copy(value, done) {
  const status = $('#copy-status');
  try {
    await navigator.clipboard.writeText(value);
    status.textContent = done;
  } catch {
    // No clipboard permission (e.g. an insecure origin): select it for Ctrl+C.
    const box = $('#code-text');
    if (value === box.value) {
      box.focus();
      box.select();
    }
    status.textContent = 'The browser did not allow copying: the text is selected, press Ctrl+C.';
  }
  $('#status').textContent = status.textContent;
}

// The built page holds what main() showed for the default rotation when
// scripts/build-page.mjs ran it (prerendered), so its first paint has the
// numbers before this script has run, its fields and lists as look-alikes
// (web/controls.mjs). The controls are put back, and what main() builds is
// removed here and built again with its handlers.
const prerendered = document.documentElement.hasAttribute('data-prerendered');

function clearPrerendered() {
  restoreControls();
  for (const id of ['euler-seq', 'digits', 'frame-from', 'frame-to']) $(`#${id}`).replaceChildren();
  for (const badge of $$('[data-stale]')) {
    if (badge.previousSibling?.nodeValue === ' ') badge.previousSibling.remove();
    badge.remove();
  }
  for (const button of $$('[data-copy-panel]')) button.remove();
}

async function main() {
  if (prerendered) clearPrerendered();
  ({ Rotation, frames } = await init());
  performance.mark('rotcalc:module-ready');
  has = featureFlags();
  panels.mrp.hidden = !has.mrp;
  panels.rodrigues.hidden = !has.rodrigues;
  buildSequencePicker();
  setupPanelCopy(); // before the first layout: the buttons share the headings' line
  buildFramePickers();
  for (const panel of Object.values(panels)) {
    $('h2', panel).append(' ', el('span', { class: 'badge stale', 'data-stale': '', hidden: true }, 'last valid'));
  }
  const digits = $('#digits');
  for (let d = 3; d <= 17; ++d) digits.append(el('option', { value: String(d) }, String(d)));
  digits.append(el('option', { value: 'full' }, 'full'));

  state.rotation = Rotation.fromEuler('ZYX', [30, 20, 10], { degrees: true });
  state.source = 'euler';
  const fromLink = applyHash(location.hash);
  labelAll();
  $('#explain').open = state.explain === '1';
  render({ keepSource: fromLink });
  performance.mark('rotcalc:first-result');
  document.documentElement.classList.remove('from-link');
  wire();
  lastHash = location.hash;
  // The paste box is a real control from the first frame (its look-alike
  // would need its rows): text pasted before the script started is read now.
  const paste = $('#paste-text');
  if (prerendered && paste.value !== paste.defaultValue) paste.dispatchEvent(new Event('input', { bubbles: true }));

  // The rest is not needed to show the numbers. Unprerendered (web/ served
  // as it is), all of the above runs before the first layout: waiting lets
  // the browser lay out and paint the numbers first.
  await afterFirstPaint();
  const [{ View3D }, explain, { setupOperations }, code] = await Promise.all([
    import('./view3d.mjs'), import('./explain.mjs'), import('./operations.mjs'), import('./code.mjs')]);
  renderExplanation = explain.renderExplanation;
  renderExplain();
  setupCode(code);
  for (const group of $$('[role="toolbar"]')) roving(group);
  view = new View3D($('#view'), Rotation, (yaw, pitch) => {
    state.cam = [Math.round(yaw), Math.round(pitch)];
    scheduleHash();
  });
  view.setCamera(state.cam[0], state.cam[1]);
  ops = setupOperations({
    Rotation, has, state, readRotation, describe, load, changed, unit, degrees,
    kindOptions: () => [{ value: 'auto', label: 'detect from the text' },
      ...KINDS.filter((k) => !panels[k].hidden).map((k) => ({
        value: k,
        label: k === 'quaternion' ? `quaternion (${scalarFirst() ? 'w, x, y, z' : 'x, y, z, w'})` : k === 'euler' ? `Euler angles (${state.seq})` : KIND_NAMES[k],
      }))],
  });
  ops.reset();
  extras = setupExtras({
    Rotation, readRotation, describe, load, degrees, unit, changed: scheduleHash,
    rotation: () => state.rotation,
    settings: () => `${state.units} ${state.order} ${state.digits}`,
  });
  extras.apply(linkedExtras);
  $('#file-card').open = state.file === '1';
  fileArea = setupFileArea({
    frames,
    onToggle: (open) => {
      state.file = open ? '1' : '0';
      scheduleHash();
    },
    changed: scheduleHash,
  });
  fileArea.apply(linkedFile);
  startAnnouncer();
  $('#status').textContent = 'Ready. Edit any panel: the others follow.';
  document.body.dataset.ready = 'true';
}

// Prerendered, the first frame shows the default rotation: a link's own
// rotation is hidden until computed, never shown wrong. The script then
// starts once that frame is on the screen: started when the frame was made,
// its work ran beside the frame's raster on this 2-core machine and the
// frame reached the screen 20-30 ms later (medians of 40 fresh loads).
if (prerendered && location.hash.length > 1) document.documentElement.classList.add('from-link');
(prerendered ? afterFirstPaint().then(main) : main()).catch((e) => {
  document.documentElement.classList.remove('from-link'); // the message must be seen
  $('#status').textContent = `The calculator could not start: ${e.message}`;
  console.error(e);
});
