// Type-checked (never run) by the types and package tests: the CommonJS face,
// `require('rotcalc')`, whose types come from index.d.cts.
import rotcalc = require('rotcalc');
import type { Rotation, Rotcalc, Quaternion, Matrix3, SO3 } from 'rotcalc';

async function main(): Promise<void> {
  const lib: Rotcalc = await rotcalc.init();
  const r: Rotation = lib.Rotation.fromEuler('ZYX', [90, 0, 0], { degrees: true });
  const q: Quaternion = r.toQuaternion();
  const v: string = rotcalc.version + lib.version;
  const lie: SO3 = lib.so3;
  const many: Float64Array = lib.RotationArray.fromQuaternions([1, 0, 0, 0]).toMatrices();
  console.log(many);
  const H: Matrix3 = lie.hat([1, 2, 3]);
  console.log(q, v, H);
  // @ts-expect-error a string is not a quaternion
  lib.Rotation.fromQuaternion('x');
  // @ts-expect-error the CommonJS entry exports init and version; Rotation comes from init()
  void rotcalc.Rotation;
}
void main;
