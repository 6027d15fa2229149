// Hand-written declarations for the rotcalc facade (Emscripten 3.1.6 has no
// --emit-tsd); tests/types/usage.ts type-checks every name below.

/** Four numbers: [w, x, y, z] by default, [x, y, z, w] with scalarFirst: false. */
export type Quaternion = [number, number, number, number];
export type Vector3 = [number, number, number];
/** Rows: m[row][col]; R v rotates column vectors v. */
export type Matrix3 = [Vector3, Vector3, Vector3];
export type NumberList = ArrayLike<number>;
export type BatchInput = NumberList | HeapArray;
export type BatchOut = Float64Array | HeapArray;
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

export interface TypedMatrixOptions extends MatrixOptions {
  /**
   * The matrix was written with this many significant digits (1 to 17): it is
   * accepted when rounding its entries to that many digits explains
   * ||m^T m - I||_F (an explicit tolerance still wins), and read as its
   * nearest rotation. Default 0: not given.
   */
  digits?: number;
}

export interface FrameAxes {
  x?: NumberList;
  y?: NumberList;
  z?: NumberList;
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

export interface EulerOptions extends DegreesOption {
  /**
   * Return the second solution (MATLAB's eulAlt): (a + pi, pi - b, c + pi) for
   * Tait-Bryan and (a + pi, -b, c + pi) for proper Euler sequences, wrapped into
   * [-pi, pi], so the middle angle is in [-pi, -pi/2] or [pi/2, pi] (Tait-Bryan)
   * or [-pi, 0] (proper Euler). At gimbal lock proper (middle angle exactly at its
   * singular value) there is a one-parameter family, not two solutions, and the
   * primary triple is returned. Default false.
   */
  alternative?: boolean;
}

/** Davenport angles: about fixed axes ('extrinsic') or moving ones ('intrinsic'). */
export type DavenportOrder = 'extrinsic' | 'intrinsic';

/** What Rotation.reduce returns: the reduced rotation and the indices of its factors. */
export interface Reduced {
  rotation: Rotation;
  left: number | null;
  right: number | null;
}

/** What RotationArray.reduce returns: one reduced rotation and index pair per rotation. */
export interface ReducedArray {
  rotation: RotationArray;
  left: Uint32Array | null;
  right: Uint32Array | null;
}

/** What RotationArray.eulerFamily returns: Rotation.eulerFamily's numbers, n of each. */
export interface EulerFamilies {
  gimbalLock: Uint8Array;
  coefficient: Float64Array;
  value: Float64Array;
  middle: Float64Array;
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

export interface LogMapOptions {
  /** Largest accepted ||R^T R - I||_F for a matrix argument. Default 1e-6. */
  tolerance?: number;
}

export interface NearestRotation {
  rotation: Rotation;
  /**
   * How far the input m was from the rotation R: the largest angle between m x and R x
   * over all directions x, atan2(s_max - s_min, 2 sqrt(s_max s_min)) for the singular
   * values s of m. 0 for a rotation or a positive multiple of one; always < pi/2 (90 deg).
   * Radians, or degrees with { degrees: true }.
   */
  angle: number;
  /** ||R - m||_F. */
  distance: number;
}

export interface VectorAlignment {
  /** R minimising sum_i w_i ||a_i - R b_i||^2: it maps the b onto the a. Never a reflection. */
  rotation: Rotation;
  /** sqrt(sum_i w_i ||a_i - R b_i||^2 / sum_i w_i), over the pairs of finite weight. */
  rmsd: number;
  /** SciPy's rssd: sqrt(sum_i w_i ||a_i - R b_i||^2), over the pairs of finite weight. */
  rssd: number;
  /**
   * SciPy's sensitivity matrix (align_vectors(..., return_sensitivity=True)), or null where it
   * does not exist: one pair, a primary pair (weight Infinity), or all b parallel.
   */
  sensitivity: Matrix3 | null;
  /** false when the vectors leave a turn about one direction free (the least-angle R is taken). */
  determined: boolean;
}

/** One rotation, immutable; holds its canonical unit quaternion. Nothing to free. */
export declare class Rotation {
  private constructor();
  static identity(): Rotation;
  /** Normalised; zero or non-finite -> RangeError. */
  static fromQuaternion(q: NumberList, options?: QuaternionOrderOption): Rotation;
  static fromMatrix(m: MatrixInput, options?: TypedMatrixOptions): Rotation;
  static fromAngleAxis(angle: number, axis: NumberList, options?: DegreesOption): Rotation;
  /** The Euler vector theta * v. */
  static fromRotationVector(e: NumberList, options?: DegreesOption): Rotation;
  /** seq: 1 to 3 axis letters (SciPy's rule); angles: one per letter (a number for one letter). */
  static fromEuler(seq: EulerSequence, angles: BatchInput | number, options?: DegreesOption): Rotation;
  /** Davenport angles: about axes[0], axes[1], axes[2] (consecutive ones orthogonal), fixed or moving. */
  static fromDavenport(axes: readonly NumberList[], order: DavenportOrder, angles: NumberList, options?: DegreesOption): Rotation;
  /** 'I' (60), 'O' (24), 'T' (12), 'Cn' (n), 'Dn' (2n) in SciPy's order; axis: the main axis of Cn and Dn. */
  static createGroup(group: string, axis?: 'X' | 'Y' | 'Z' | 'x' | 'y' | 'z'): RotationArray;
  /** Modified Rodrigues parameters p = axis * tan(angle/4); any finite p (|p| > 1 is the shadow of the same rotation). */
  static fromMRP(p: NumberList): Rotation;
  /** Rodrigues (Gibbs) vector g = axis * tan(angle/2); any finite g. */
  static fromRodrigues(g: NumberList): Rotation;
  /** Least-angle rotation taking the direction of from to the direction of to; anti-parallel: a half turn. Zero vector -> RangeError. */
  static fromTwoVectors(from: NumberList, to: NumberList): Rotation;
  /** fromMatrix(m, { orthonormalize: true }) plus how far m was from the result. */
  static nearest(m: MatrixInput, options?: DegreesOption): NearestRotation;
  /** From two of the rotated frame's axes (columns of R); the third by the right-hand rule; the nearest rotation and how far. */
  static fromFrameAxes(axes: FrameAxes, options?: DegreesOption): NearestRotation;
  /** Weighted chordal L2 mean (top eigenvector of sum w_i q_i q_i^T). Empty input, bad or all-zero weights -> error. */
  static mean(rotations: readonly Rotation[], weights?: NumberList | null): Rotation;
  /** The rotation best mapping the vectors b onto the vectors a (Kabsch/Wahba), as SciPy 1.15's align_vectors(a, b); one weight may be Infinity (a primary pair, aligned exactly). */
  static alignVectors(a: ArrayLike<NumberList>, b: ArrayLike<NumberList>, weights?: NumberList | null): VectorAlignment;
  /** One Haar-uniform random rotation; seed: an integer in [0, 2^53 - 1] for a reproducible result. */
  static random(count?: undefined | null, seed?: number): Rotation;
  /** count Haar-uniform random rotations; random(n, s) is the first n of random(n + k, s). */
  static random(count: number, seed?: number): Rotation[];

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
  toEuler(seq: EulerSequence, options?: EulerOptions): EulerAngles;
  /** Davenport angles about axes; ranges and gimbal lock as toEuler (middle angle from -lambda). */
  toDavenport(axes: readonly NumberList[], order: DavenportOrder, options?: DegreesOption): EulerAngles;
  /** The l * this * r of least angle, l from left and r from right (identity and index null when left out). */
  reduce(options?: { left?: RotationArray | Rotation; right?: RotationArray | Rotation }): Reduced;
  /** Modified Rodrigues parameters, the shorter of the two: |p| = tan(angle/4) <= 1. */
  toMRP(): Vector3;
  /** Rodrigues (Gibbs) vector axis * tan(angle/2); a half turn has none: RangeError. */
  toRodrigues(): Vector3;

  inverse(): Rotation;
  /** R_this * R_other: other is applied first. */
  multiply(other: Rotation): Rotation;
  /** R v for one vector. */
  apply(v: NumberList): Vector3;
  /** R v for each of many vectors. */
  apply(v: ArrayLike<NumberList>): Vector3[];
  /** R^T v (the inverse rotation) for one vector. */
  applyInverse(v: NumberList): Vector3;
  /** R^T v for each of many vectors. */
  applyInverse(v: ArrayLike<NumberList>): Vector3[];
  /** The rotation angle in [0, pi] (or [0, 180]). */
  magnitude(options?: DegreesOption): number;
  /** exp(t log R) for any real t: t times the angle about the same axis. */
  power(t: number): Rotation;
  /** Shortest-arc spherical interpolation: this at t = 0, other at t = 1; t outside [0, 1] extrapolates. */
  slerp(other: Rotation, t: number): Rotation;
  /** Angle of R_this^T R_other in [0, pi] (or degrees). */
  angleTo(other: Rotation, options?: DegreesOption): number;
  /** angleTo(other) <= tolerance (radians, default 1e-12). */
  equals(other: Rotation, tolerance?: number): boolean;
  /** The chapter's steps with this rotation's numbers (the page's explain view). */
  explain(options?: DegreesOption): RotationExplanation;
  /** The one-parameter family of Euler triples at gimbal lock. */
  eulerFamily(seq: EulerSequence, options?: DegreesOption): EulerFamily;
  /** The same orientation in other coordinate conventions: R' = P R Q^T (world and body both change). */
  changeBasis(from: Convention, to: Convention): Rotation;
  /** World and body each from one convention to another; a side left out does not change. */
  changeBasis(change: ConventionChange): Rotation;
  toJSON(): { quaternion: Quaternion };
  toString(): string;
}

/**
 * Many rotations, held as N canonical unit quaternions in WASM memory (free()
 * or garbage collection gives it back); element i agrees exactly with the
 * Rotation built from the same input. Inputs are flat (a HeapArray is read in
 * place); outputs are new Float64Arrays, or written into `out` and returned.
 * Wrong type, shape or lengths that do not fit together: TypeError. A bad
 * element: RangeError naming its index and values; constructors then return
 * nothing, and apply() may have written the elements of `out` before it.
 */
export declare class RotationArray {
  private constructor();
  /** q: 4 numbers per rotation; each normalised; zero or non-finite -> RangeError. */
  static fromQuaternions(q: BatchInput, options?: QuaternionOrderOption): RotationArray;
  /** m: 9 numbers per rotation, row-major; accepted and rejected as Rotation.fromMatrix. */
  static fromMatrices(m: BatchInput, options?: MatrixOptions): RotationArray;
  /** e: 3 numbers per rotation, the Euler vector theta * v. */
  static fromRotationVectors(e: BatchInput, options?: DegreesOption): RotationArray;
  /** angles: one number per letter of seq (1 to 3) per rotation, in its order. */
  static fromEuler(seq: EulerSequence, angles: BatchInput, options?: DegreesOption): RotationArray;
  /** 3 Davenport angles per rotation about the same axes, as Rotation.fromDavenport. */
  static fromDavenport(axes: readonly NumberList[], order: DavenportOrder, angles: BatchInput, options?: DegreesOption): RotationArray;
  static fromRotations(rotations: readonly Rotation[]): RotationArray;
  /** angle, x, y, z per rotation (the axis any non-zero length), as Rotation.fromAngleAxis. */
  static fromAngleAxis(angleAxis: BatchInput, options?: DegreesOption): RotationArray;
  /** 3 modified Rodrigues parameters per rotation. */
  static fromMRP(p: BatchInput): RotationArray;
  /** 3 Rodrigues (Gibbs) parameters per rotation. */
  static fromRodrigues(g: BatchInput): RotationArray;
  /** n identity rotations. */
  static identity(n: number): RotationArray;
  /** Rotations and RotationArrays, in order, as one array. */
  static concat(list: readonly (Rotation | RotationArray)[]): RotationArray;

  readonly length: number;
  /** Whether free() was called. */
  readonly freed: boolean;
  /** Give the WASM memory of the quaternions back now; any later use is a TypeError. */
  free(): void;
  /** Rotation i; negative i counts from the end; outside the array -> RangeError. */
  at(i: number): Rotation;

  /** 4 per rotation, canonical; [w, x, y, z] unless { scalarFirst: false }. */
  toQuaternions<O extends BatchOut = Float64Array>(out?: O): O;
  toQuaternions<O extends BatchOut = Float64Array>(options?: QuaternionOrderOption, out?: O): O;
  /** 9 per rotation, row-major. */
  toMatrices<O extends BatchOut = Float64Array>(out?: O): O;
  /** 3 per rotation, norm in [0, pi] (or degrees). */
  toRotationVectors<O extends BatchOut = Float64Array>(out?: O): O;
  toRotationVectors<O extends BatchOut = Float64Array>(options?: DegreesOption, out?: O): O;
  /** 3 angles per rotation in the order of seq, ranges as Rotation.toEuler (no gimbal-lock flags). */
  toEuler<O extends BatchOut = Float64Array>(seq: EulerSequence, out?: O): O;
  toEuler<O extends BatchOut = Float64Array>(seq: EulerSequence, options?: DegreesOption, out?: O): O;
  /** 3 Davenport angles per rotation, ranges as Rotation.toDavenport (no gimbal-lock flags). */
  toDavenport<O extends BatchOut = Float64Array>(axes: readonly NumberList[], order: DavenportOrder, out?: O): O;
  toDavenport<O extends BatchOut = Float64Array>(axes: readonly NumberList[], order: DavenportOrder, options?: DegreesOption, out?: O): O;
  /** Rotation.eulerFamily per rotation; fixed is 'sum' where coefficient > 0. */
  eulerFamily(seq: EulerSequence, options?: DegreesOption): EulerFamilies;
  /** Rotation.reduce per rotation: indices into left and right (null for a side left out). */
  reduce(options?: { left?: RotationArray | Rotation; right?: RotationArray | Rotation }): ReducedArray;

  /**
   * Rotated vectors, 3 numbers each: 3N numbers, rotation i applied to vector i;
   * 3 numbers (one vector), every rotation applied to it; on an array of
   * length 1, its rotation applied to every vector. out may be vectors itself.
   */
  apply<O extends BatchOut = Float64Array>(vectors: BatchInput, out?: O): O;
  /** R_this[i] R_other[i] (other applied first); a Rotation or a length-1 array is used for every element. */
  multiply(other: RotationArray | Rotation): RotationArray;
  inverse(): RotationArray;
  /**
   * From this (t = 0) to other (t = 1) along the shorter arc. this, other and
   * t each have the common length or 1 (used for every element); any finite t.
   */
  slerp(other: RotationArray | Rotation, t: number | BatchInput): RotationArray;
  /** Rotation angles in [0, pi] (radians): toAngleAxis().angle of each. */
  magnitudes<O extends BatchOut = Float64Array>(out?: O): O;
  /** angle, x, y, z per rotation, angle in [0, pi] (or degrees). */
  toAngleAxis<O extends BatchOut = Float64Array>(out?: O): O;
  toAngleAxis<O extends BatchOut = Float64Array>(options?: DegreesOption, out?: O): O;
  /** 3 per rotation, |p| <= 1. */
  toMRP<O extends BatchOut = Float64Array>(out?: O): O;
  /** 3 per rotation; a half turn among them -> RangeError naming its index. */
  toRodrigues<O extends BatchOut = Float64Array>(out?: O): O;
  /** The angle between this[i] and other[i] (other may be one rotation), in [0, pi] or degrees. */
  angleTo(other: RotationArray | Rotation, options?: DegreesOption): Float64Array;
  /** 1 where angleTo(other) <= tolerance (radians, default 1e-12), else 0. */
  equals(other: RotationArray | Rotation, tolerance?: number): Uint8Array;
  /** Rotations start..end-1, as Array.prototype.slice. */
  slice(start?: number, end?: number): RotationArray;
  /** The rotations at these indices, in order. */
  take(indices: NumberList): RotationArray;
  /** A new array with rotation i replaced (RotationArray is immutable). */
  set(i: number, rotation: Rotation): RotationArray;
  [Symbol.iterator](): IterableIterator<Rotation>;
  /** this[i]^t (t one number or one per element), as Rotation.power. */
  power(t: number | BatchInput): RotationArray;
  /** As apply, with the inverse rotations. */
  applyInverse<O extends BatchOut = Float64Array>(vectors: BatchInput, out?: O): O;
  /** The chordal L2 mean (top eigenvector of sum w_i q_i q_i^T); weights >= 0, one per rotation, not all 0. */
  mean(weights?: BatchInput): Rotation;
  /** Each orientation in other coordinate conventions (as Rotation.changeBasis), in one core pass. */
  changeBasis(from: Convention, to: Convention): RotationArray;
  changeBasis(change: ConventionChange): RotationArray;
  toString(): string;
}

/**
 * SO(3) tools on plain arrays: rotation vectors e = angle * axis (radians) and 3x3
 * matrices as rows. Jacobians of exp:
 *   exp([e + d]x) = exp([J_l(e) d]x) exp([e]x) = exp([e]x) exp([J_r(e) d]x) to first order in d,
 *   J_l(e) = exp([e]x) J_r(e), J_l(-e) = J_r(e) = J_l(e)^T.
 * Small |e| (< 0.1) is evaluated by Taylor series, exact to an ulp down to e = 0.
 */
export interface SO3 {
  /** [e]x, with [e]x w = e x w. */
  hat(e: NumberList): Matrix3;
  /** (M21 - M12, M02 - M20, M10 - M01) / 2: the inverse of hat on M's skew-symmetric part. */
  vee(M: MatrixInput): Vector3;
  /** exp([e]x) as a rotation matrix. */
  expMap(e: NumberList): Matrix3;
  /** The rotation vector of R, norm in [0, pi]; a matrix is checked as fromMatrix does (tolerance default 1e-6). */
  logMap(R: Rotation | MatrixInput, options?: LogMapOptions): Vector3;
  /** J_l(e) = I + (1 - cos t)/t^2 [e]x + (t - sin t)/t^3 [e]x^2, t = |e|. */
  leftJacobian(e: NumberList): Matrix3;
  /** J_r(e) = J_l(-e). */
  rightJacobian(e: NumberList): Matrix3;
  /** J_l(e)^-1 = I - [e]x/2 + (1 - (t/2) cot(t/2))/t^2 [e]x^2; singular at |e| = 2 pi k, k >= 1. */
  leftJacobianInverse(e: NumberList): Matrix3;
  /** J_r(e)^-1 = J_l(-e)^-1. */
  rightJacobianInverse(e: NumberList): Matrix3;
}

export declare const so3: SO3;

/** The named coordinate conventions (frames.list()). */
export type ConventionName = 'ros' | 'ned' | 'enu' | 'opencv' | 'opengl' | 'unity' | 'unreal' | 'blender';
/**
 * A coordinate convention: a preset name; three signed axes of ros's
 * (x forward, y left, z up) such as '-y+z+x'; three letters of F, B, L, R, U,
 * D such as 'RUF'; or a 3x3 orthogonal matrix (det +-1) whose columns are its
 * axes in ros's. A custom convention has one basis for world and body.
 */
export type Convention = ConventionName | (string & {}) | MatrixInput;
/** World and body changes on their own: each [from, to]. */
export interface ConventionChange {
  world?: readonly [Convention, Convention];
  body?: readonly [Convention, Convention];
}
export type Direction = 'forward' | 'back' | 'left' | 'right' | 'up' | 'down' | 'east' | 'west' | 'north' | 'south';
export interface ConventionAxes {
  /** Signed axes of ros's, e.g. '-y+z+x'. */
  axes: string;
  /** The physical directions of x, y and z. */
  directions: [Direction, Direction, Direction];
}
export interface ConventionInfo {
  name: ConventionName;
  handedness: 'right' | 'left';
  world: ConventionAxes;
  body: ConventionAxes;
  description: string;
  /** Where the convention is defined (a standard, an engine's manual, a bridge's code). */
  source: string;
}
export interface BasisChange {
  /** The world's change of coordinates (rows): v_to = P v_from. */
  P: Matrix3;
  /** The body's. */
  Q: Matrix3;
  /** -1 when the handedness changes; always equal to determinantQ. */
  determinantP: number;
  determinantQ: number;
  /** P = Q: R' = P R P^T. */
  conjugation: boolean;
  /** The conventions, as text ('ros -> ned'). */
  world: string;
  body: string;
}
export interface Frames {
  /** P (rows), v_to = P v_from, for the world's axes, or the body's with { of: 'body' } (they differ for ned only). */
  basis(from: Convention, to: Convention, options?: { of?: 'world' | 'body' }): Matrix3;
  /** The whole change R' = P R Q^T; a world and body of opposite handedness -> RangeError. */
  change(from: Convention, to: Convention): BasisChange;
  change(change: ConventionChange): BasisChange;
  /** The presets, a fresh copy each call. */
  list(): ConventionInfo[];
}
export declare const frames: Frames;

/** Piecewise slerp through key rotations at key times (SciPy's Slerp). */
export declare class Slerp {
  /** times: strictly increasing, finite, one per key rotation; rotations: at least 2. */
  constructor(times: NumberList, rotations: RotationArray);
  readonly times: Float64Array;
  /** The rotation at t, within [times[0], times[last]]. */
  at(t: number): Rotation;
  at(t: NumberList): RotationArray;
}

/** The cubic rotation spline with continuous angular rate and acceleration (SciPy's RotationSpline). */
export declare class RotationSpline {
  constructor(times: NumberList, rotations: RotationArray);
  readonly times: Float64Array;
  /** Order 0: the rotation at t. */
  at(t: number, order?: 0): Rotation;
  at(t: NumberList, order?: 0): RotationArray;
  /** Order 1: angular rate, 2: angular acceleration, in the body frame, per unit of the times. */
  at(t: number, order: 1 | 2): Vector3;
  at(t: NumberList, order: 1 | 2): Float64Array;
}
/** `length` doubles in WASM memory; `array` is live (read it again after memory grows). */
export declare class HeapArray {
  private constructor();
  readonly length: number;
  readonly freed: boolean;
  readonly array: Float64Array;
  free(): void;
  toString(): string;
}

export interface Memory {
  alloc(length: number): HeapArray;
  readonly byteLength: number;
}
export declare const memory: Memory;

export type RepresentationKind = 'quaternion' | 'matrix' | 'angleAxis' | 'rotationVector' | 'mrp' | 'rodrigues' | `euler:${string}`;
export interface ConvertOptions {
  degrees?: boolean;
  scalarFirst?: boolean;
  tolerance?: number;
  orthonormalize?: boolean;
}
/** Many rotations from one representation to another in one core pass. */
export declare function convert(from: RepresentationKind, input: BatchInput, to: RepresentationKind, options?: ConvertOptions): Float64Array;
export declare function convert<O extends BatchOut>(from: RepresentationKind, input: BatchInput, to: RepresentationKind, out: O, options?: ConvertOptions): O;

export interface Rotcalc {
  Rotation: typeof Rotation;
  RotationArray: typeof RotationArray;
  Slerp: typeof Slerp;
  RotationSpline: typeof RotationSpline;
  HeapArray: typeof HeapArray;
  memory: Memory;
  convert: typeof convert;
  so3: SO3;
  frames: Frames;
  version: string;
}

/** Load the WASM module once; later calls return the same promise. */
export declare function init(): Promise<Rotcalc>;
export declare const version: string;
