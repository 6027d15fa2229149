// The page's stand-in for src/js/keyframes.mjs (scripts/build-page.mjs
// resolves the facade's import to this file): the calculator page has no
// keyframe interpolation, and its WASM build leaves the kernels out.
const absent = (name) => class {
  constructor() {
    throw new Error(`new ${name}: this build of rotcalc has no keyframe interpolation (the calculator page's build leaves it out)`);
  }
};
export const Slerp = absent('Slerp');
export const RotationSpline = absent('RotationSpline');
export function connectKeyframes() {}
