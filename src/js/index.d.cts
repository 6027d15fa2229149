// Declarations for the CommonJS entry (index.cjs). Every type is the ES
// module's (index.d.ts), re-exported so the two cannot drift; the values a
// CommonJS program gets from require('rotcalc') are init and version, and
// the classes come from the resolved init().
export type * from './index.js' with { 'resolution-mode': 'import' };
import type { Rotcalc } from './index.js' with { 'resolution-mode': 'import' };

/** Load the WASM module once (shared with `import 'rotcalc'`); later calls return the same result. */
export declare function init(): Promise<Rotcalc>;
export declare const version: string;
