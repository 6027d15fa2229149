// Type-checked (never run) by tests/node/types.test.mjs: touches every public
// name of index.d.ts; the @ts-expect-error lines must fail to type-check.
import { init, version, Rotation, type AngleAxisPairs, type EulerAngles, type EulerFamily, type Matrix3, type MatrixInspection, type RotationExplanation } from 'rotcalc';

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
