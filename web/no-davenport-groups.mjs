// The page's stand-in for src/js/davenport.mjs and src/js/groups.mjs
// (scripts/build-page.mjs resolves the facade's imports to this file): the
// calculator page has no Davenport angles or rotation groups, and its WASM
// build leaves the kernels out.
const absent = (name, what) => () => {
  throw new Error(`${name}: this build of rotcalc has no ${what} (the calculator page's build leaves them out)`);
};
export const fromDavenport = absent('Rotation.fromDavenport', 'Davenport angles');
export const toDavenport = absent('Rotation.toDavenport', 'Davenport angles');
export const createGroup = absent('Rotation.createGroup', 'rotation groups');
export const reduceQuaternions = absent('Rotation.reduce', 'rotation groups');
export function connectDavenport() {}
export function connectGroups() {}
