// Type-checked (never run) by tests/node/types.test.mjs: touches every public
// name of index.d.ts; the @ts-expect-error lines must fail to type-check.
import { init, version, so3, Rotation, RotationArray, HeapArray, type AngleAxisPairs, type EulerAngles, type EulerFamily, type Matrix3,
  type MatrixInspection, type NearestRotation, type RotationExplanation, type VectorAlignment, type SO3, type Vector3,
  frames, type Frames, type BasisChange, type ConventionInfo, type Convention, type DavenportOrder, type Reduced } from 'rotcalc';

async function main(): Promise<void> {
  const lib = await init();
  const R: typeof Rotation = lib.Rotation;
  const v: string = lib.version + version;
  const a = R.identity();
  const b = R.fromQuaternion([1, 0, 0, 0], { scalarFirst: true });
  const c = R.fromQuaternion(new Float64Array([0, 0, 0, 1]), { scalarFirst: false });
  const d = R.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { orthonormalize: true, tolerance: 1e-6 });
  const e = R.fromMatrix([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  const f = R.fromAngleAxis(90, [0, 0, 1], { degrees: true });
  const g = R.fromRotationVector([0, 0, 1]);
  const h = R.fromEuler('ZYX', [1, 2, 3], { degrees: false });
  const q: [number, number, number, number] = a.toQuaternion({ scalarFirst: false });
  const m: Matrix3 = b.toMatrix();
  const aa: { angle: number; axis: [number, number, number] } = c.toAngleAxis({ degrees: true });
  const pairs: AngleAxisPairs = d.angleAxisPairs();
  const kind: 'identity' | 'half-turn' | 'general' = pairs.kind;
  const rv: [number, number, number] = e.toRotationVector();
  const eu: EulerAngles = f.toEuler('xyz', { degrees: true });
  const lock: boolean = eu.gimbalLock;
  const composed: Rotation = g.multiply(h).inverse();
  const moved: [number, number, number] = composed.apply([1, 2, 3]);
  const angle: number = a.angleTo(b, { degrees: true });
  const same: boolean = a.equals(b, 1e-9) && a.equals(b);
  const json = a.toJSON().quaternion;
  const inspected: MatrixInspection = R.inspectMatrix([1, 0, 0, 0, 1, 0, 0, 0, -1]);
  const det: number = inspected.determinant + inspected.orthogonalityError;
  const qn: number = R.inspectQuaternion([2, 0, 0, 0]).norm;
  const ex: RotationExplanation = a.explain({ degrees: true });
  const branch: 'identity' | 'half-turn' | 'general' = ex.kind;
  const parts: Matrix3[] = [ex.parallel, ex.perpendicular, ex.cross, ex.rodrigues, ex.exponential];
  const fam: EulerFamily = a.eulerFamily('ZYX', { degrees: true });
  const fixed: 'sum' | 'difference' = fam.fixed;
  console.log(det, qn, branch, parts, fixed, ex.trace, ex.sinAxis, fam.value);
  console.log(v, q, m, aa, kind, rv, lock, moved, angle, same, json, a.toString());

  // Short Euler sequences, Davenport angles, groups and reduce.
  const short: Rotation = R.fromEuler('zx', [1, 2]).multiply(R.fromEuler('z', 1));
  const order: DavenportOrder = 'intrinsic';
  const axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const dav: EulerAngles = R.fromDavenport(axes, order, [1, 2, 3], { degrees: true }).toDavenport(axes, 'extrinsic');
  const group: RotationArray = R.createGroup('D3', 'x');
  const red: Reduced = short.reduce({ left: group, right: R.identity() });
  const li: number | null = red.left;
  console.log(dav.gimbalLock, red.rotation, li, red.right);
  // @ts-expect-error order is 'extrinsic' or 'intrinsic'
  R.fromDavenport(axes, 'fixed', [1, 2, 3]);

  // MRP and Gibbs vectors, and the operations.
  const p: Vector3 = R.fromMRP([0, 0, 0.4]).toMRP();
  const gibbs: Vector3 = R.fromRodrigues(new Float64Array([0, 0, 1])).toRodrigues();
  const alt: EulerAngles = f.toEuler('ZYX', { alternative: true, degrees: true });
  const pw: Rotation = f.power(0.5).slerp(g, 0.25);
  const mag: number = f.magnitude() + f.magnitude({ degrees: true });
  const mean: Rotation = R.mean([a, b, c], [1, 2, 3]).multiply(R.mean([a]));
  const fit: VectorAlignment = R.alignVectors([[1, 0, 0]], [[0, 1, 0]], [1]);
  const sens: Matrix3 | null = fit.sensitivity;
  const rssd: number = fit.rssd + R.alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [1, 0, 0]], [Infinity, 1]).rssd;
  const determined: boolean = fit.determined;
  const rmsd: number = fit.rmsd + R.alignVectors([[1, 0, 0], [0, 1, 0]], [[0, 1, 0], [1, 0, 0]]).rmsd;
  const two: Rotation = R.fromTwoVectors([1, 0, 0], [0, 0, 1]);
  const one: Rotation = R.random();
  const seeded: Rotation = R.random(undefined, 42);
  const many: Rotation[] = R.random(10, 42);
  const near: NearestRotation = R.nearest([[2, 0, 0], [0, 1, 0], [0, 0, 1]], { degrees: true });
  const nearAngle: number = near.angle + near.distance;
  const oneV: Vector3 = f.apply([1, 2, 3]);
  const manyV: Vector3[] = f.apply([[1, 2, 3], [4, 5, 6]]);
  const inv1: Vector3 = f.applyInverse([1, 2, 3]);
  const invN: Vector3[] = f.applyInverse([new Float64Array([1, 2, 3])]);
  const lie: SO3 = lib.so3;
  const H: Matrix3 = lie.hat([1, 2, 3]);
  const e3: Vector3 = so3.vee(H);
  const E: Matrix3 = so3.expMap(e3);
  const l1: Vector3 = so3.logMap(E, { tolerance: 1e-9 });
  const l2: Vector3 = so3.logMap(two);
  const J: Matrix3[] = [so3.leftJacobian(e3), so3.rightJacobian(e3), so3.leftJacobianInverse(e3), so3.rightJacobianInverse(e3)];
  console.log(p, gibbs, alt, pw, mag, mean, sens, rmsd, one, seeded, many, nearAngle, oneV, manyV, inv1, invN, l1, l2, J, near.rotation);

  const fr: Frames = lib.frames;
  const P: Matrix3 = fr.basis('unity', 'ros');
  const Qb: Matrix3 = frames.basis('ros', 'ned', { of: 'body' });
  const change: BasisChange = fr.change({ world: ['ros', 'ned'], body: ['ros', '-y-z+x'] });
  const presets: ConventionInfo[] = fr.list();
  const turned: Rotation = f.changeBasis('unity', 'ros').changeBasis('RUF', [[0, 0, 1], [-1, 0, 0], [0, 1, 0]]);
  const camera: Rotation = f.changeBasis({ body: ['ros', 'opencv'] });
  const batch: RotationArray = RotationArray.fromRotations([f]).changeBasis('ros', 'ned');
  const conv: Convention = 'blender';
  console.log(P, Qb, change.determinantP, change.conjugation, presets[0].world.directions, turned, camera, batch, conv);
  // @ts-expect-error only world and body
  f.changeBasis({ wrld: ['ros', 'ned'] });
  // @ts-expect-error of is 'world' or 'body'
  fr.basis('ros', 'ned', { of: 'camera' });

  // @ts-expect-error misspelt option
  f.toEuler('ZYX', { alternate: true });
  // @ts-expect-error many vectors give an array, not one vector
  const wrong: Vector3 = f.apply([[1, 2, 3]]);
  // @ts-expect-error a count gives an array
  const notOne: Rotation = R.random(3);
  // @ts-expect-error slerp needs t
  f.slerp(g);
  console.log(wrong, notOne);
  const RA: typeof RotationArray = lib.RotationArray;
  const rs: RotationArray = RA.fromQuaternions(new Float64Array([1, 0, 0, 0]), { scalarFirst: true });
  const rm = RA.fromMatrices([1, 0, 0, 0, 1, 0, 0, 0, 1], { orthonormalize: false, tolerance: 1e-6 });
  const re = RA.fromRotationVectors(new Float64Array(3), { degrees: true });
  const reu = RA.fromEuler('ZYX', [0, 0, 0], { degrees: false });
  const rd: RotationArray = RA.fromDavenport([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'intrinsic', new Float64Array(3), { degrees: true });
  const rdAngles: Float64Array = rd.toDavenport([[1, 0, 0], [0, 1, 0], [0, 0, 1]], 'extrinsic', { degrees: true });
  const families = rd.eulerFamily('xyz');
  const locked: Uint8Array = families.gimbalLock;
  const famValue: Float64Array = families.value;
  const reducedArray = rd.reduce({ left: R.createGroup('O') });
  const reducedIdx: Uint32Array | null = reducedArray.left;
  const reducedRs: RotationArray = reducedArray.rotation;
  console.log(rdAngles, locked, famValue, reducedIdx, reducedRs, RA.fromEuler('z', lib.memory.alloc(1)));
  const rr = RA.fromRotations([a, b]);
  const n: number = rs.length + rr.at(-1).angleTo(a);
  const out: Float64Array = rs.toQuaternions(new Float64Array(4));
  const outs: Float64Array[] = [
    rs.toQuaternions({ scalarFirst: false }), rs.toQuaternions({ scalarFirst: true }, out), rm.toMatrices(),
    rm.toMatrices(new Float64Array(9)), re.toRotationVectors(), re.toRotationVectors({ degrees: true }, new Float64Array(3)),
    re.toRotationVectors(new Float64Array(3)), reu.toEuler('xyz'), reu.toEuler('XYZ', { degrees: true }),
    reu.toEuler('zyz', new Float64Array(3)), rs.apply([1, 2, 3]), rs.apply(new Float64Array(3), new Float64Array(3)),
    rs.magnitudes(), rs.magnitudes(new Float64Array(1)),
  ];
  const ops: RotationArray[] = [rs.multiply(rm), rs.multiply(a), rs.inverse(), rs.slerp(rm, 0.5), rs.slerp(a, new Float64Array([0.5]))];
  const avg: Rotation = rr.mean();
  const weighted: Rotation = rr.mean(new Float64Array([1, 2]));
  console.log(n, outs, ops, avg, weighted, rs.toString());

  const hm: HeapArray = lib.memory.alloc(9);
  const view: Float64Array = hm.array;
  const inPlace: HeapArray = rs.toMatrices(hm);
  const converted: Float64Array = lib.convert('quaternion', new Float64Array(4), 'euler:ZYX', { degrees: true });
  const intoHeap: HeapArray = lib.convert('quaternion', hm, 'matrix', lib.memory.alloc(9 * 9), { scalarFirst: false });
  const fromHeap: RotationArray = RA.fromMatrices(hm);
  const bytes: number = lib.memory.byteLength + hm.length + (hm.freed ? 1 : 0) + (fromHeap.freed ? 1 : 0);
  console.log(view, inPlace, converted, intoHeap, bytes, rs.apply(hm, lib.memory.alloc(3)).array);
  fromHeap.free();
  hm.free();
  // @ts-expect-error an unknown kind
  lib.convert('quat', hm, 'matrix');
  // @ts-expect-error misspelt option
  lib.convert('matrix', hm, 'quaternion', { orthonormalise: true });
  // @ts-expect-error HeapArray has no public constructor
  new HeapArray();

  // @ts-expect-error RotationArray has no public constructor
  new RotationArray();
  // @ts-expect-error multiply takes a Rotation or a RotationArray
  rs.multiply([1, 0, 0, 0]);
  // @ts-expect-error misspelt option
  RA.fromRotationVectors([0, 0, 1], { degree: true });

  // @ts-expect-error a string is not a quaternion
  R.fromQuaternion('x');
  // @ts-expect-error misspelt option
  R.fromAngleAxis(1, [0, 0, 1], { degree: true });
  // @ts-expect-error Rotation has no public constructor
  new Rotation();
  // @ts-expect-error multiply takes a Rotation
  a.multiply([1, 0, 0, 0]);
  // @ts-expect-error inspectMatrix takes numbers
  R.inspectMatrix('I');
}
void main;
