// Hand-written declarations for the rotcalc facade (Emscripten 3.1.6 has no
// --emit-tsd); tests/types/usage.ts type-checks every name below.

/** Four numbers: [w, x, y, z] by default, [x, y, z, w] with scalarFirst: false. */
export type Quaternion = [number, number, number, number];
export type Vector3 = [number, number, number];
/** Rows: m[row][col]; R v rotates column vectors v. */
export type Matrix3 = [Vector3, Vector3, Vector3];
export type NumberList = ArrayLike<number>;
/** A 3x3 nested array of rows, or 9 numbers in row-major order. */
export type MatrixInput = ArrayLike<ArrayLike<number>> | NumberList;

/** Three letters of x, y, z: lower case = extrinsic (fixed axes), upper case = intrinsic (moving axes). */
export type EulerSequence = string;

export interface DegreesOption {
  /** Angles in degrees instead of radians. Default false. */
  degrees?: boolean;
}
export interface QuaternionOrderOption {
  /** true: [w, x, y, z] (default); false: [x, y, z, w] (ROS, SciPy's default, three.js). */
  scalarFirst?: boolean;
}
export interface MatrixOptions {
  /** Return the nearest rotation (SVD Procrustes) instead of rejecting a non-orthogonal matrix. Default false. */
  orthonormalize?: boolean;
  /** Largest accepted ||R^T R - I||_F without orthonormalize. Default 1e-6. */
  tolerance?: number;
}

export interface AngleAxis {
  /** [0, pi] (or [0, 180] degrees) from toAngleAxis; (-pi, pi] in angleAxisPairs. */
  angle: number;
  /** Unit vector. */
  axis: Vector3;
}

export type AngleAxisKind = 'identity' | 'half-turn' | 'general';

export interface AngleAxisPairs {
  /** identity: one representative pair, any axis is valid; half-turn: [pi, v] and [pi, -v]; general: [t, v] and [-t, -v]. */
  kind: AngleAxisKind;
  pairs: AngleAxis[];
}

export interface EulerAngles {
  /** First and third in [-pi, pi]; middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler). */
  angles: Vector3;
  /** The middle angle is within 1e-7 rad of its singular value. */
  gimbalLock: boolean;
}

export interface MatrixInspection {
  /** ||M^T M - I||_F. */
  orthogonalityError: number;
  /** det M: 1 for a rotation, negative for a reflection. */
  determinant: number;
}

/** The chapter's steps (sections 1.1.2 and 1.2) with one rotation's numbers. */
export interface RotationExplanation {
  /** R. */
  matrix: Matrix3;
  /** trace R = 1 + 2 cos(theta). */
  trace: number;
  /** (trace R - 1) / 2, eq. 1.40 (shown; the angle is computed by a robust route). */
  cosFromTrace: number;
  /** R - R^T = 2 sin(theta) [v]x, eq. 1.35. */
  antisymmetric: Matrix3;
  /** sin(theta) v = vee(R - R^T) / 2, eq. 1.38. */
  sinAxis: Vector3;
  /** |sin(theta)|. */
  sinNorm: number;
  /** (R + I) / 2, equal to v v^T at theta = pi (eq. 1.30). */
  symmetricHalf: Matrix3;
  /** Which branch applies. */
  kind: AngleAxisKind;
  /** theta in [0, pi] (or degrees). */
  angle: number;
  axis: Vector3;
  cosAngle: number;
  sinAngle: number;
  /** [v]|| = v v^T. */
  parallel: Matrix3;
  /** [v]_|_ = I - v v^T. */
  perpendicular: Matrix3;
  /** [v]x. */
  cross: Matrix3;
  /** [v]|| + cos(theta) [v]_|_ + sin(theta) [v]x, eq. 1.18. */
  rodrigues: Matrix3;
  /** e = theta v (or degrees), eq. 1.42. */
  rotationVector: Vector3;
  /** [e]x, radians. */
  rotationVectorHat: Matrix3;
  /** exp([e]x), eq. 1.54. */
  exponential: Matrix3;
}

/** At gimbal lock the rotation depends on angles[0] + coefficient * angles[2] only. */
export interface EulerFamily {
  gimbalLock: boolean;
  fixed: 'sum' | 'difference';
  coefficient: 1 | -1;
  /** The fixed combination, in (-pi, pi] (or degrees). */
  value: number;
  /** The singular middle angle: 0 or pi (proper Euler), -pi/2 or pi/2 (Tait-Bryan). */
  middle: number;
}

/** One rotation, immutable; holds its canonical unit quaternion. Nothing to free. */
export declare class Rotation {
  private constructor();
  static identity(): Rotation;
  /** Normalised; zero or non-finite -> RangeError. */
  static fromQuaternion(q: NumberList, options?: QuaternionOrderOption): Rotation;
  static fromMatrix(m: MatrixInput, options?: MatrixOptions): Rotation;
  static fromAngleAxis(angle: number, axis: NumberList, options?: DegreesOption): Rotation;
  /** The Euler vector theta * v. */
  static fromRotationVector(e: NumberList, options?: DegreesOption): Rotation;
  static fromEuler(seq: EulerSequence, angles: NumberList, options?: DegreesOption): Rotation;

  /** ||M^T M - I||_F and det M of any finite 3x3 matrix; never rejects. */
  static inspectMatrix(m: MatrixInput): MatrixInspection;
  /** |q| of four finite numbers before normalisation (either order). */
  static inspectQuaternion(q: NumberList): { norm: number };

  /** Canonical sign: w > 0, or w == 0 and the first non-zero of x, y, z positive. */
  toQuaternion(options?: QuaternionOrderOption): Quaternion;
  toMatrix(): Matrix3;
  toAngleAxis(options?: DegreesOption): AngleAxis;
  angleAxisPairs(options?: DegreesOption): AngleAxisPairs;
  /** Norm in [0, pi] (or [0, 180]). */
  toRotationVector(options?: DegreesOption): Vector3;
  toEuler(seq: EulerSequence, options?: DegreesOption): EulerAngles;

  inverse(): Rotation;
  /** R_this * R_other: other is applied first. */
  multiply(other: Rotation): Rotation;
  apply(v: NumberList): Vector3;
  /** Angle of R_this^T R_other in [0, pi] (or degrees). */
  angleTo(other: Rotation, options?: DegreesOption): number;
  /** angleTo(other) <= tolerance (radians, default 1e-12). */
  equals(other: Rotation, tolerance?: number): boolean;
  /** The chapter's steps with this rotation's numbers (the page's explain view). */
  explain(options?: DegreesOption): RotationExplanation;
  /** The one-parameter family of Euler triples at gimbal lock. */
  eulerFamily(seq: EulerSequence, options?: DegreesOption): EulerFamily;
  toJSON(): { quaternion: Quaternion };
  toString(): string;
}

export interface Rotcalc {
  Rotation: typeof Rotation;
  version: string;
}

/** Load the WASM module once; later calls return the same promise. */
export declare function init(): Promise<Rotcalc>;
export declare const version: string;
