// The explain view: the chapter's steps (sections 1.1.2 and 1.2) with the
// current rotation's numbers, all of them from Rotation.explain(). Fixed
// words, numbers through textContent.
import { el, fill, fmt, list, matrixTable, tuple, unitTexts } from './format.mjs';

const step = (title, ...body) => el('li', {}, el('h3', {}, title), ...body);
const p = (...parts) => el('p', {}, ...parts);
const eq = (...parts) => el('div', { class: 'eq' }, ...parts);

/**
 * @param {HTMLElement} box
 * @param {ReturnType<import('../src/js/index.mjs').Rotation['prototype']['explain']>} x
 * @param {string} unit '°' or ' rad'
 * @param {object} [conversion] the change of convention chosen on the page:
 *   frames.change(from, to) with from, to, and the facade's numbers of R and
 *   R' = r.changeBasis(from, to): matrix, quaternion (w, x, y, z), angle
 */
export function renderExplanation(box, x, unit, conversion = null) {
  const angle = `${fmt(x.angle)}${unit}`;
  // cos θ and sin θ of an exact quarter turn are 6e-17 and 1 in doubles: shown as 0 and 1.
  const [cosFromTrace, sinNorm, cosAngle, sinAngle] = unitTexts([x.cosFromTrace, x.sinNorm, x.cosAngle, x.sinAngle]);
  const sinAxis = `(${unitTexts(x.sinAxis).join(', ')})`;
  const branch = {
    identity: [
      p('cos θ = 1 and sin θ = 0, so θ = 0 and R = I. ',
        el('strong', {}, 'The axis is undefined: '), 'nothing moves, so every unit vector v is an axis and every pair [0, v] names the identity (the text after eq. 1.41).'),
    ],
    'half-turn': [
      p('cos θ = −1 and sin θ = 0, so θ = π (180°). The antisymmetric part is zero and gives no axis. ',
        'R is symmetric, and R = 2 v vᵀ − I (eq. 1.30), so the axis comes from the symmetric part:'),
      eq('v vᵀ = (R + I) / 2 = ', matrixTable(x.symmetricHalf, '(R + I) / 2')),
      p('v vᵀ fixes v only ', el('strong', {}, 'up to its sign'), `: v = ${tuple(x.axis)} and −v both work, so [π, v] and [π, −v] name the same R (eq. 1.32).`),
    ],
    general: [
      p('−1 < cos θ < 1, the general branch: θ comes from cos θ and |sin θ| together, and v from sin θ · v:'),
      eq(`θ = atan2(|sin θ · v|, cos θ) = ${angle},   v = (sin θ · v) / sin θ = ${tuple(x.axis)}`),
      p('Since sin θ · v = sin(−θ) · (−v) (eq. 1.39), the pair [−θ, −v] names the same R: every rotation other than the identity has two pairs (eq. 1.41).'),
    ],
  }[x.kind];

  fill(box, el('ol', { class: 'steps' },
    step('1. The matrix', p('Start from the rotation matrix R (rows as shown):'), eq('R = ', matrixTable(x.matrix, 'R'))),
    step('2. Trace → cos θ (eq. 1.40)',
      p('Every term of Rodrigues\' formula contributes to the diagonal, and trace R = 1 + 2 cos θ:'),
      eq(`trace R = ${fmt(x.trace)},   cos θ = (trace R − 1) / 2 = ${cosFromTrace}`),
      p(el('small', {}, 'rotcalc does not compute θ as arccos of this: near θ = 0 and θ = π the arccos loses about half the digits. It uses θ = 2 atan2(|u|, w) of the quaternion, which keeps them all.'))),
    step('3. Antisymmetric part → sin θ · v (eqs. 1.35–1.38)',
      p('The symmetric terms cancel in R − Rᵀ, which leaves 2 sin θ [v]×:'),
      eq('R − Rᵀ = ', matrixTable(x.antisymmetric, 'R minus R transposed')),
      eq(`sin θ · v = ½ (r₃₂ − r₂₃, r₁₃ − r₃₁, r₂₁ − r₁₂) = ${sinAxis},   |sin θ| = ${sinNorm}`)),
    step(`4. Which branch applies: ${{ identity: 'θ = 0', 'half-turn': 'θ = π', general: 'general' }[x.kind]}`, ...branch),
    step('5. Back to R: Rodrigues\' formula (eq. 1.18)',
      p(`R = [v]∥ + cos θ [v]⊥ + sin θ [v]×, with θ = ${angle}, cos θ = ${cosAngle}, sin θ = ${sinAngle} and v = ${tuple(x.axis)}:`),
      el('div', { class: 'eq-row' },
        eq('[v]∥ = v vᵀ = ', matrixTable(x.parallel, 'v parallel')),
        eq('[v]⊥ = I − v vᵀ = ', matrixTable(x.perpendicular, 'v perpendicular')),
        eq('[v]× = ', matrixTable(x.cross, 'v cross'))),
      eq('[v]∥ + cos θ [v]⊥ + sin θ [v]× = ', matrixTable(x.rodrigues, 'Rodrigues sum')),
      p('which is R again.')),
    step('6. The exponential map (eqs. 1.42–1.54)',
      p(`The Euler vector e = θ v = ${tuple(x.rotationVector)}${unit === '°' ? ' (degrees)' : ''} and its cross-product matrix (radians):`),
      eq('[e]× = ', matrixTable(x.rotationVectorHat, 'e cross')),
      p('The power series of exp([e]×) folds into sines and cosines (eqs. 1.48–1.53):'),
      eq('exp([e]×) = I + sin θ [v]× + (1 − cos θ) [v]×² = ', matrixTable(x.exponential, 'matrix exponential')),
      p('the same R: the rotation vector and the angle-axis pair describe one rotation.')),
    conversion && conventionStep(conversion, unit)));
}

/** 7. The same orientation in another coordinate convention: R′ = P R Qᵀ. */
function conventionStep(c, unit) {
  const { from, to, P, Q, before, after } = c;
  const det = c.determinantP;
  const q = (v) => `[${list(v)}]`;
  return step(`7. From ${from} to ${to}: R′ = P R Qᵀ`,
    p(`A convention is a basis: the physical direction each axis points to. P re-expresses the world's coordinates (v in ${to} = P · v in ${from}), Q the body's. `,
      'R takes body coordinates to world coordinates, so v_world′ = P v_world = P R v_body = P R Qᵀ v_body′:'),
    el('div', { class: 'eq-row' },
      eq('P = ', matrixTable(P, 'P, the world\'s change of coordinates')),
      eq('Q = ', matrixTable(Q, 'Q, the body\'s change of coordinates'))),
    eq('R′ = P R Qᵀ = ', matrixTable(after.matrix, 'R prime')),
    c.conjugation
      ? p(el('strong', {}, 'P = Q: a conjugation'), ', R′ = P R Pᵀ. It turns the rotation\'s axis and keeps its angle: ',
        `θ = ${fmt(before.angle)}${unit} before and after. On the quaternion w stays and the vector part turns as a pseudovector, u′ = det(P) P u `,
        `(Rodrigues' formula, eq. 1.18, with P [v]× Pᵀ = det(P) [P v]×): q = ${q(before.quaternion)} becomes q′ = ${q(after.quaternion)} (w, x, y, z; q and −q are one rotation).`)
      : p(el('strong', {}, 'P ≠ Q: world and body change differently'), ' (with P = Q it would be a conjugation, R′ = P R Pᵀ, which keeps the angle), so here R′ is not a conjugate of R and its angle can differ ',
        `(θ = ${fmt(before.angle)}${unit} in ${from}, ${fmt(after.angle)}${unit} in ${to}). On quaternions q′ = p q q_Q*, with p and q_Q the quaternions of det(P) P and det(Q) Q: `,
        `q = ${q(before.quaternion)} becomes q′ = ${q(after.quaternion)} (w, x, y, z).`),
    p(det < 0
      ? 'det P = det Q = −1: the handedness changes. R′ is still a rotation (det R′ = det P · det Q = 1). '
      : 'det P = det Q = 1: the handedness stays. ',
    'The pseudovector rule: under a conjugation the quaternion\'s vector part becomes u′ = det(P) P u, not P u, ',
    'so where the handedness changes it takes an extra minus sign: a tool of the other handedness calls the same physical turn “−90° about up” where this one says “+90°”. ',
    'That is why the sign flips copied between projects look arbitrary. ',
    'A world and a body of opposite handedness (det P ≠ det Q) have no proper answer: det R′ would be −1, a reflection, so rotcalc refuses the pair.'));
}
