// The CommonJS face of rotcalc: `const { init } = require('rotcalc')`.
//
// There is one implementation, the ES module next to this file. init() loads
// it with a dynamic import(), which Node resolves to the same module instance
// as `import ... from 'rotcalc'`, so a program that mixes require and import
// still loads and instantiates the WASM once, and both get the same Rotation.
'use strict';

/** Same string as the ES module's `version` (a test checks that they agree). */
const version = '0.1.0';

/**
 * Load the WASM module once; later calls (from require or import) return the
 * same result.
 * @returns {Promise<import('./index.d.ts').Rotcalc>}
 */
function init() {
  return import('./index.mjs').then((esm) => esm.init());
}

module.exports = { init, version };
