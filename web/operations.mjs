// The Operations area: two operands A and B in any representation, and what
// the facade does with them (compose, inverse, apply, angle, interpolate,
// the rotation between two vectors). Every result comes from a facade call.
import { parseNumbers } from '../src/js/parse.mjs';
import { el, fmt, list } from './format.mjs';

const $ = (sel, root = document) => root.querySelector(sel);

/**
 * @param {object} page what the operations need from the page:
 *   Rotation, has (feature flags), state, kindOptions() -> [{ value, label }],
 *   readRotation(text, kind) -> { rotation, note }, describe(rotation) -> string,
 *   load(rotation), changed() (state changed: hash, 3D view), unit() -> '°' | ' rad',
 *   degrees() -> boolean
 */
export function setupOperations(page) {
  const { Rotation, has, state } = page;
  const operands = {
    a: { box: $('#op-a'), key: 'a', kindKey: 'ak', rotation: null },
    b: { box: $('#op-b'), key: 'b', kindKey: 'bk', rotation: null },
  };
  const results = {};

  for (const op of Object.values(operands)) {
    const select = $('[data-op-kind]', op.box);
    const input = $('[data-op-text]', op.box);
    select.setAttribute('aria-label', `${op.box.querySelector('legend').textContent}: representation`);
    input.setAttribute('aria-label', `${op.box.querySelector('legend').textContent}: values`);
    select.addEventListener('change', () => {
      state[op.kindKey] = select.value;
      update();
    });
    input.addEventListener('input', () => {
      state[op.key] = input.value;
      update();
    });
    $('[data-op-use]', op.box).addEventListener('click', () => {
      // The calculator's rotation, exactly, as a quaternion in the page's order.
      state[op.kindKey] = 'quaternion';
      state[op.key] = state.rotation.toQuaternion({ scalarFirst: state.order === 'wxyz' }).map(String).join(', ');
      syncInputs();
      update();
    });
  }
  for (const id of ['op-v', 'op-from', 'op-to']) {
    $(`#${id}`).addEventListener('input', (e) => {
      state[{ 'op-v': 'v', 'op-from': 'from', 'op-to': 'to' }[id]] = e.target.value;
      update();
    });
  }
  $('#op-t').addEventListener('input', (e) => {
    state.t = Number(e.target.value);
    update();
  });
  $('#op-show').addEventListener('change', (e) => {
    state.view = e.target.checked ? 'slerp' : 'main';
    page.changed();
  });
  for (const button of document.querySelectorAll('#ops [data-load]')) {
    button.addEventListener('click', () => {
      const r = results[button.dataset.load];
      if (r) page.load(r);
    });
  }

  if (!has.slerp) {
    $('#op-t').disabled = true;
    $('#op-show').disabled = true;
    $('#op-slerp-note').textContent = 'Interpolation needs Rotation.slerp, which this build of rotcalc does not have yet.';
  }
  if (!has.twoVectors) {
    $('#op-from').disabled = true;
    $('#op-to').disabled = true;
    $('#op-two-error').textContent = '';
    $('#op-two').textContent = 'Needs Rotation.fromTwoVectors, which this build of rotcalc does not have yet.';
    document.querySelector('#ops [data-load="two"]').disabled = true;
  }

  function buildKindOptions() {
    for (const op of Object.values(operands)) {
      const select = $('[data-op-kind]', op.box);
      select.replaceChildren(...page.kindOptions().map(({ value, label }) => el('option', { value }, label)));
      if (![...select.options].some((o) => o.value === state[op.kindKey])) state[op.kindKey] = 'auto';
      select.value = state[op.kindKey];
    }
  }

  function syncInputs() {
    for (const op of Object.values(operands)) {
      $('[data-op-kind]', op.box).value = state[op.kindKey];
      $('[data-op-text]', op.box).value = state[op.key];
    }
    $('#op-v').value = state.v;
    $('#op-from').value = state.from;
    $('#op-to').value = state.to;
    $('#op-t').value = String(state.t);
    $('#op-show').checked = state.view === 'slerp';
  }

  function readVector(text, name) {
    const { values } = parseNumbers(text);
    if (values.length !== 3) throw new SyntaxError(`${name} takes 3 numbers, got ${values.length}`);
    return values;
  }

  /** One vector, or several: "1 0 0; 0 1 0" or any list of 3k numbers. */
  function readVectors(text) {
    const { values } = parseNumbers(text);
    if (values.length === 0 || values.length % 3 !== 0) {
      throw new SyntaxError(`the vector takes 3 numbers (or 3 for each of several vectors), got ${values.length}`);
    }
    const out = [];
    for (let i = 0; i < values.length; i += 3) out.push(values.slice(i, i + 3));
    return out;
  }

  function show(id, key, rotation) {
    results[key] = rotation;
    $(`#${id}`).textContent = rotation ? page.describe(rotation) : '—';
    const load = document.querySelector(`#ops [data-load="${key}"]`);
    if (load) load.disabled = !rotation;
  }

  function update() {
    for (const op of Object.values(operands)) {
      const read = $('[data-op-read]', op.box);
      const error = $('[data-op-error]', op.box);
      const input = $('[data-op-text]', op.box);
      try {
        const { rotation, note } = page.readRotation(state[op.key], state[op.kindKey]);
        op.rotation = rotation;
        read.textContent = note;
        error.textContent = '';
        input.removeAttribute('aria-invalid');
      } catch (e) {
        op.rotation = null;
        read.textContent = '';
        error.textContent = e.message;
        input.setAttribute('aria-invalid', 'true');
      }
    }
    const A = operands.a.rotation;
    const B = operands.b.rotation;
    const both = A && B;
    show('op-ab', 'ab', both ? A.multiply(B) : null);
    show('op-ba', 'ba', both ? B.multiply(A) : null);
    show('op-inv', 'inv', A ? A.inverse() : null);
    $('#op-angle').textContent = both ? `${fmt(A.angleTo(B, { degrees: page.degrees() }))}${page.unit()}` : '—';

    const vError = $('#op-v-error');
    try {
      const vectors = readVectors(state.v);
      vError.textContent = '';
      $('#op-v').removeAttribute('aria-invalid');
      if (!A) {
        $('#op-apply').textContent = '—';
      } else if (vectors.length === 1 || !has.applyMany) {
        const v = readVector(state.v, 'the vector');
        $('#op-apply').textContent = `A v = (${list(A.apply(v))}); passive reading, v in A's frame: Aᵀ v = (${list(A.applyInverse ? A.applyInverse(v) : A.inverse().apply(v))})`;
      } else {
        // Several vectors (one per row or three numbers each): one facade call for all.
        $('#op-apply').textContent = `A v for each: ${A.apply(vectors).map((w) => `(${list(w)})`).join(', ')}`;
      }
    } catch (e) {
      vError.textContent = e.message;
      $('#op-v').setAttribute('aria-invalid', 'true');
      $('#op-apply').textContent = '—';
    }

    $('#op-t-value').textContent = fmt(state.t, 3);
    if (has.slerp) show('op-slerp', 'slerp', both ? A.slerp(B, state.t) : null);
    else show('op-slerp', 'slerp', null);

    if (has.twoVectors) {
      const twoError = $('#op-two-error');
      try {
        const from = readVector(state.from, 'from');
        const to = readVector(state.to, 'to');
        show('op-two', 'two', Rotation.fromTwoVectors(from, to));
        twoError.textContent = '';
      } catch (e) {
        show('op-two', 'two', null);
        twoError.textContent = e.message.replace(/^Rotation\.\w+: /, '');
      }
    }
    page.changed();
  }

  return {
    /** Rebuild the kind lists and inputs from the state (after a link is read). */
    reset() {
      buildKindOptions();
      syncInputs();
      update();
    },
    update,
    /** What the 3D view shows in interpolation mode, or null. */
    scene() {
      const A = operands.a.rotation;
      const B = operands.b.rotation;
      if (state.view !== 'slerp' || !has.slerp || !A || !B) return null;
      return {
        frames: [
          { rotation: A, label: 'ᴬ', style: 'faint' },
          { rotation: B, label: 'ᴮ', style: 'faint' },
          { rotation: A.slerp(B, state.t), label: '′', style: 'main' },
        ],
        axis: null,
        arcs: [{ at: (t) => A.slerp(B, t), style: 'faint' }],
      };
    },
  };
}
