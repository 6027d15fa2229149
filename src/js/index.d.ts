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
  toJSON(): { quaternion: Quaternion };
  toString(): string;
}

/**
 * Many rotations at once, held as N canonical unit quaternions in one
 * Float64Array; the fast path next to Rotation (same core, so element i
 * agrees exactly with the Rotation built from the same input). Immutable;
 * nothing to free. Inputs are flat: Float64Array (or a plain array or another
 * numeric typed array, converted); outputs are new Float64Arrays, or written
 * into `out` (a Float64Array of exactly the output's length) and returned.
 * Wrong type, shape or lengths that do not fit together: TypeError. A bad
 * element: RangeError naming its index and values; constructors then return
 * nothing, and apply() may have written the elements of `out` before it.
 */
export declare class RotationArray {
  private constructor();
  /** q: 4 numbers per rotation; each normalised; zero or non-finite -> RangeError. */
  static fromQuaternions(q: NumberList, options?: QuaternionOrderOption): RotationArray;
  /** m: 9 numbers per rotation, row-major; accepted and rejected as Rotation.fromMatrix. */
  static fromMatrices(m: NumberList, options?: MatrixOptions): RotationArray;
  /** e: 3 numbers per rotation, the Euler vector theta * v. */
  static fromRotationVectors(e: NumberList, options?: DegreesOption): RotationArray;
  /** angles: 3 numbers per rotation in the order of seq. */
  static fromEuler(seq: EulerSequence, angles: NumberList, options?: DegreesOption): RotationArray;
  static fromRotations(rotations: readonly Rotation[]): RotationArray;

  readonly length: number;
  /** Rotation i; negative i counts from the end; outside the array -> RangeError. */
  at(i: number): Rotation;

  /** 4 per rotation, canonical; [w, x, y, z] unless { scalarFirst: false }. */
  toQuaternions(out?: Float64Array): Float64Array;
  toQuaternions(options?: QuaternionOrderOption, out?: Float64Array): Float64Array;
  /** 9 per rotation, row-major. */
  toMatrices(out?: Float64Array): Float64Array;
  /** 3 per rotation, norm in [0, pi] (or degrees). */
  toRotationVectors(out?: Float64Array): Float64Array;
  toRotationVectors(options?: DegreesOption, out?: Float64Array): Float64Array;
  /** 3 angles per rotation in the order of seq, ranges as Rotation.toEuler (no gimbal-lock flags). */
  toEuler(seq: EulerSequence, out?: Float64Array): Float64Array;
  toEuler(seq: EulerSequence, options?: DegreesOption, out?: Float64Array): Float64Array;

  /**
   * Rotated vectors, 3 numbers each: 3N numbers, rotation i applied to vector i;
   * 3 numbers (one vector), every rotation applied to it; on an array of
   * length 1, its rotation applied to every vector. out may be vectors itself.
   */
  apply(vectors: NumberList, out?: Float64Array): Float64Array;
  /** R_this[i] R_other[i] (other applied first); a Rotation or a length-1 array is used for every element. */
  multiply(other: RotationArray | Rotation): RotationArray;
  inverse(): RotationArray;
  /**
   * From this (t = 0) to other (t = 1) along the shorter arc. this, other and
   * t each have the common length or 1 (used for every element); any finite t.
   */
  slerp(other: RotationArray | Rotation, t: number | NumberList): RotationArray;
  /** Rotation angles in [0, pi] (radians): toAngleAxis().angle of each. */
  magnitudes(out?: Float64Array): Float64Array;
  /** The chordal L2 mean (top eigenvector of sum w_i q_i q_i^T); weights >= 0, one per rotation, not all 0. */
  mean(weights?: NumberList): Rotation;
  toString(): string;
}

export interface Rotcalc {
  Rotation: typeof Rotation;
  RotationArray: typeof RotationArray;
  version: string;
}

/** Load the WASM module once; later calls return the same promise. */
export declare function init(): Promise<Rotcalc>;
export declare const version: string;
