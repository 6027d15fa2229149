// The one number formatter of the page and the CLI (src/js/format.mjs) and
// the page's text and element helpers over it (web/format.mjs), in node: a
// few stand-in DOM classes are enough, since the helpers only create
// elements, set attributes and append children.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { ROUND_OFF, cleanGroup, formatGroup, formatNumber } from '../../src/js/format.mjs';
import {
  angleTexts, display, el, fill, fmt, list, listAngles, listNegated, matrixTable, texts, tuple, unitTexts,
} from '../../web/format.mjs';

test('ROUND_OFF is 4 ulps of 1: 4 * 2^-52', () => {
  assert.equal(ROUND_OFF, 8.881784197001252e-16);
  assert.equal(ROUND_OFF, 2 ** -50);
});

test('formatNumber: significant digits without trailing zeros; zero never signed; the rest as String', () => {
  assert.equal(formatNumber(0.1 + 0.2), '0.30000000000000004'); // default: full
  assert.equal(formatNumber(0.1 + 0.2, 'full'), '0.30000000000000004');
  assert.equal(formatNumber(0.1 + 0.2, 0), '0.30000000000000004'); // 0 digits: full too
  assert.equal(formatNumber(0.1 + 0.2, 6), '0.3');
  assert.equal(formatNumber(2 / 3, 4), '0.6667');
  assert.equal(formatNumber(-2 / 3, 1), '-0.7');
  assert.equal(formatNumber(123456, 2), '120000');
  assert.equal(formatNumber(1.5, 17), '1.5');
  assert.equal(formatNumber(-1.26e-7, 2), '-1.3e-7');
  assert.equal(formatNumber(0), '0');
  assert.equal(formatNumber(-0), '0');
  assert.equal(formatNumber(-0, 3), '0');
  assert.equal(formatNumber(-0, 'full'), '0');
  assert.equal(formatNumber(NaN, 3), 'NaN');
  assert.equal(formatNumber(Infinity, 3), 'Infinity');
  assert.equal(formatNumber(-Infinity), '-Infinity');
  assert.equal(formatNumber(null, 3), 'null');
  assert.equal(formatNumber('0.123456789', 3), '0.123456789'); // not a number: shown as given
});

test('cleanGroup: round-off up to 4 ulps of the largest magnitude becomes 0, pinned on both sides', () => {
  // Largest 1: the limit is 2^-50 exactly; at it is round-off, above it is data.
  assert.deepEqual(cleanGroup([1, 2 ** -50, -(2 ** -50)]), [1, 0, 0]);
  assert.deepEqual(cleanGroup([1, 9e-16, -9e-16]), [1, 9e-16, -9e-16]);
  assert.deepEqual(cleanGroup([-1, 2.2e-16]), [-1, 0]); // the largest magnitude, sign aside
  assert.deepEqual(cleanGroup([-2, 1e-15]), [-2, 0]); // limit 1.8e-15
  assert.ok(Object.is(cleanGroup([-0, 1])[0], 0)); // -0 becomes 0
  // Alone, a small number is its own scale and stays.
  assert.deepEqual(cleanGroup([1e-16]), [1e-16]);
  assert.deepEqual(cleanGroup([]), []);
  // null (no value) is kept and is no magnitude.
  assert.deepEqual(cleanGroup([null, 0.5, 1e-17, null]), [null, 0.5, 0, null]);
  assert.deepEqual(cleanGroup([null, 1e-20]), [null, 1e-20]);
  // A typed array reads as its numbers.
  assert.deepEqual(cleanGroup(Float64Array.of(1, 1e-17)), [1, 0]);
});

test('cleanGroup: a scale sets the least magnitude round-off is relative to', () => {
  assert.deepEqual(cleanGroup([1e-16], { scale: 1 }), [0]);
  assert.deepEqual(cleanGroup([1e-3, 1e-15], { scale: 1 }), [1e-3, 1e-15]); // 1e-15 > 2^-50
  assert.deepEqual(cleanGroup([1e-3, 8e-16], { scale: 1 }), [1e-3, 0]);
  // An entry larger than the scale raises it: limit 4 * 2^-50.
  assert.deepEqual(cleanGroup([4, 3e-15], { scale: 1 }), [4, 0]);
  assert.deepEqual(cleanGroup([4, 3.6e-15], { scale: 1 }), [4, 3.6e-15]);
  // An angle group with a half turn as scale: 2.4e-16 rad of a rounded 2 pi is 0.
  assert.deepEqual(cleanGroup([0.1, 2.4e-16], { scale: Math.PI }), [0.1, 0]);
  assert.deepEqual(cleanGroup([0.1, 2.4e-16]), [0.1, 2.4e-16]);
});

test('formatGroup: cleaned then formatted, unless every digit is asked for', () => {
  assert.deepEqual(formatGroup([0.8660254037844386, 2.2e-16, -0.5], 6), ['0.866025', '0', '-0.5']);
  assert.deepEqual(formatGroup([0.8660254037844386, 2.2e-16], 'full'), ['0.8660254037844386', '2.2e-16']);
  assert.deepEqual(formatGroup([0.8660254037844386, 2.2e-16], 0), ['0.8660254037844386', '2.2e-16']);
  assert.deepEqual(formatGroup([1e-3, 1e-16], 6, { scale: 1 }), ['0.001', '0']);
  assert.deepEqual(formatGroup([1e-3, 1e-16], 6), ['0.001', '1e-16']);
  assert.deepEqual(formatGroup(Float64Array.of(-0, 2), 'full'), ['0', '2']);
});

test('page texts: 6 digits by default; angles cleaned against a half turn of 180, unit values against 1', () => {
  assert.deepEqual(display, { digits: 6, halfTurn: 180 });
  assert.equal(fmt(Math.PI), '3.14159');
  assert.equal(fmt(Math.PI, 3), '3.14');
  assert.equal(fmt(Math.PI, 'full'), '3.141592653589793');
  assert.deepEqual(texts([1 / 3, 2e-17]), ['0.333333', '0']);
  assert.deepEqual(texts([1 / 3, 2e-17], 'full'), ['0.3333333333333333', '2e-17']);
  assert.deepEqual(texts([1, 1e-14]), ['1', '1e-14']);
  // 180 * 2^-50 = 1.6e-13: an angle of 1e-14 beside 1 is round-off of a half turn.
  assert.deepEqual(angleTexts([1, 1e-14]), ['1', '0']);
  assert.deepEqual(angleTexts([1, 2e-13]), ['1', '2e-13']);
  assert.deepEqual(angleTexts([1, 1e-14], 'full'), ['1', '1e-14']);
  assert.deepEqual(unitTexts([1e-3, 1e-16]), ['0.001', '0']);
  assert.deepEqual(unitTexts([1e-3, 1e-15]), ['0.001', '1e-15']);
  assert.deepEqual(unitTexts([1e-3, 1e-16], 'full'), ['0.001', '1e-16']);
  assert.equal(list([0.5, 1 / 3, 1e-17]), '0.5, 0.333333, 0');
  assert.equal(list([0.5, 1 / 3], 2), '0.5, 0.33');
  assert.equal(listAngles([90, 1e-14, 45.5]), '90, 0, 45.5');
  assert.equal(listAngles([1, 1e-14], 'full'), '1, 1e-14');
  assert.equal(listNegated([0.5, 0, -0.25, 1e-17, -1 / 3]), '-0.5, 0, 0.25, 0, 0.333333');
  assert.equal(tuple([1, -2, 1 / 3]), '(1, -2, 0.333333)');
});

// ---- elements, with stand-ins for the few DOM classes the helpers use

class FakeNode {}
class FakeText extends FakeNode {
  constructor(text) { super(); this.text = text; }
}
class FakeElement extends FakeNode {
  constructor(tag) { super(); this.tag = tag; this.attributes = {}; this.children = []; }
  setAttribute(name, value) { this.attributes[name] = value; }
  append(...nodes) { this.children.push(...nodes); }
  replaceChildren(...nodes) { this.children = nodes; }
}
const withDom = (f) => () => {
  const saved = { document: globalThis.document, Node: globalThis.Node };
  globalThis.document = { createElement: (tag) => new FakeElement(tag), createTextNode: (text) => new FakeText(text) };
  globalThis.Node = FakeNode;
  try { f(); } finally { Object.assign(globalThis, saved); }
};
const textOf = (node) => (node instanceof FakeText ? node.text : node.children.map(textOf).join(''));

test('el: attributes set as text (true as empty, false/null/undefined left out), children as text nodes or elements', withDom(() => {
  const child = new FakeElement('b');
  const p = el('p', { class: 'note', hidden: true, 'aria-label': 'x', off: false, none: null, gone: undefined, count: 3 },
    'text', child, null, false, undefined, ['a', ['b']], 0);
  assert.equal(p.tag, 'p');
  assert.deepEqual(p.attributes, { class: 'note', hidden: '', 'aria-label': 'x', count: '3' });
  assert.equal(p.children[1], child);
  assert.deepEqual(p.children.map((c) => (c instanceof FakeText ? c.text : c.tag)), ['text', 'b', 'a', 'b', '0']);
  assert.deepEqual(el('span').attributes, {});
  assert.deepEqual(el('span').children, []);
  assert.throws(() => el('a', { onclick: 'alert(1)' }), /^Error: el\(\): no inline handlers \(onclick\)$/);
  assert.throws(() => el('a', { ONLOAD: 'x' }), /no inline handlers \(ONLOAD\)/);
  assert.deepEqual(el('a', { 'data-on': 'x' }).attributes, { 'data-on': 'x' }); // "on" only at the start
}));

test('fill replaces the content and returns the node; matrixTable is rows of cells cleaned against 1', withDom(() => {
  const node = el('div', {}, 'old');
  assert.equal(fill(node, 'new', null, [1, 2]), node);
  assert.deepEqual(node.children.map(textOf), ['new', '1', '2']);
  assert.deepEqual(fill(node).children, []);
  const table = matrixTable([[1e-3, 1e-16, 0], [0, 1, -0.5], [2 / 3, 0, -1]], 'R');
  assert.equal(table.tag, 'table');
  assert.deepEqual(table.attributes, { class: 'mat', 'aria-label': 'R' });
  const [tbody] = table.children;
  assert.equal(tbody.tag, 'tbody');
  assert.deepEqual(tbody.children.map((tr) => [tr.tag, ...tr.children.map((td) => `${td.tag}:${textOf(td)}`)]), [
    ['tr', 'td:0.001', 'td:0', 'td:0'],
    ['tr', 'td:0', 'td:1', 'td:-0.5'],
    ['tr', 'td:0.666667', 'td:0', 'td:-1'],
  ]);
}));
