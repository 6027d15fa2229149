// Number formatting and DOM building for the page. No maths: these only turn
// numbers the facade returned into text, and text into elements: text is
// never parsed as HTML, so no string from a link or a paste becomes markup.

/** Significant digits shown; 'full' shows the shortest text that reads back to the same double. */
export const display = { digits: 6 };

/** x at the chosen precision, without trailing zeros and without "-0". */
export function fmt(x, digits = display.digits) {
  if (typeof x !== 'number' || !Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  if (digits === 'full') return String(x);
  const s = x.toPrecision(digits);
  if (s.includes('e')) return s.replace(/\.?0+e/, 'e');
  return s.includes('.') ? s.replace(/\.?0+$/, '') : s;
}

/** The number with its sign flipped, as text: for showing -q next to q. */
export function fmtNegated(x) {
  return fmt(x === 0 ? 0 : -x);
}

export const list = (values, digits) => values.map((v) => fmt(v, digits)).join(', ');

/**
 * el('p', { class: 'note', 'aria-label': '...' }, 'text', child, ...):
 * attributes are set with setAttribute, children appended as text nodes or
 * elements. Event handlers are not attributes here: use addEventListener.
 */
export function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === false || value === null || value === undefined) continue;
    if (/^on/i.test(name)) throw new Error(`el(): no inline handlers (${name})`);
    node.setAttribute(name, value === true ? '' : String(value));
  }
  append(node, children);
  return node;
}

function append(node, children) {
  for (const child of children.flat()) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
}

/** Replace an element's content with text and elements. */
export function fill(node, ...children) {
  node.replaceChildren();
  append(node, children);
  return node;
}

/** A 3x3 matrix as a small table (rows as given). */
export function matrixTable(m, label) {
  return el('table', { class: 'mat', 'aria-label': label },
    el('tbody', {}, m.map((row) => el('tr', {}, row.map((v) => el('td', {}, fmt(v)))))));
}

/** "(a, b, c)" */
export const tuple = (values) => `(${list(values)})`;
