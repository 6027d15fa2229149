// The prerendered page (scripts/build-page.mjs) holds its text fields and
// drop-down lists as look-alike elements: <rc-input>, <rc-select> with its
// <rc-option>s (and <rc-optgroup>s); below the fold and in closed areas,
// every control of any kind (also <rc-textarea>). The control's attributes
// are kept (as data-g-NAME where the name is not id, class or data-*). Real form controls on the first frame cost
// that frame more than the rest of the page: their inner trees are styled and
// laid out, and the browser's form scan runs when parsing ends (measured here,
// fresh loads, helpers' processes paused: first paint 200 ms with the
// controls, 132 ms with the look-alikes). The script puts the controls back
// before anything reads or wires them.
export const GHOSTS = 'rc-input, rc-select, rc-textarea';
const PREFIX = 'data-g-';

function control(ghost) {
  const element = document.createElement(ghost.localName.slice(3));
  for (const { name, value } of ghost.attributes) {
    element.setAttribute(name.startsWith(PREFIX) ? name.slice(PREFIX.length) : name, value);
  }
  if (ghost.localName === 'rc-option' || ghost.localName === 'rc-textarea') element.textContent = ghost.textContent;
  else if (ghost.localName !== 'rc-input') element.append(...[...ghost.children].map(control)); // options, groups
  return element;
}

/** Replaces every look-alike with the control it stands for. */
export function restoreControls(root = document) {
  for (const ghost of root.querySelectorAll(GHOSTS)) ghost.replaceWith(control(ghost));
}
