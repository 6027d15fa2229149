// More of the parser's shapes, each where a looser or stricter pattern would
// read the text otherwise: brackets nested between numbers, spacing around
// keys, labels and units, MATLAB told apart by its semicolons and spaces,
// parentheses inside a token. Values written by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseExpression, parseNumbers, parseRotationText as read } from '../../src/js/parse.mjs';

test('nesting counts only brackets: 65 "[" with numbers between them are still too deep', () => {
  assert.throws(() => parseNumbers('[1, '.repeat(65)), {
    name: 'SyntaxError', message: 'the text nests brackets more than 64 levels deep (at character 257); a rotation needs at most 4',
  });
  assert.deepEqual(parseNumbers(`${'[1, '.repeat(64)}2${']'.repeat(64)}`).values.length, 65);
});

test('a unit symbol where a number belongs is "a number, pi or (" expected', () => {
  assert.throws(() => parseExpression('°+1'), { name: 'SyntaxError', message: 'cannot read "°+1" at character 1 of "°+1": expected a number, pi or (' });
});

test('keys with spaces before the separator; "orientation :" with a space', () => {
  assert.deepEqual(read('x = 1 , y = 2 , z = 3 , w = 4').values, [4, 1, 2, 3]);
  const pose = 'position:\n  x: 1\n  y: 2\n  z: 3\norientation :\n  x: 0\n  y: 0\n  z: 0\n  w: 1';
  assert.deepEqual(read(pose).values, [1, 0, 0, 0]);
});

test('a unit after the brackets: with or without a space, "degree" spelt out, and only at the very end', () => {
  assert.equal(read('[30, 20, 10]deg').degrees, true);
  assert.deepEqual([read('[1, 2, 3] degree').degrees, read('[1, 2, 3] degree').values], [true, [1, 2, 3]]);
  assert.throws(() => read('[1, 2, 3] deg x'), { name: 'SyntaxError', message: 'cannot read "deg" in the text' });
  assert.deepEqual(read('q =[1, 0, 0, 0]').values, [1, 0, 0, 0]); // a label with no space after "="
  const pi = parseNumbers('pi/2 deg, 0, 0'); // the unit typed wins over pi's radians
  assert.deepEqual([pi.values, pi.degrees], [[Math.PI / 2, 0, 0], true]);
});

test('MATLAB: semicolons inside the first brackets, or numbers apart by spaces alone (signed too)', () => {
  assert.deepEqual([parseNumbers('[1, 0, 0; 0, 1, 0; 0, 0, 1]').format, parseNumbers('[1, 0, 0; 0, 1, 0; 0, 0, 1]').rows], ['matlab', 3]);
  assert.equal(parseNumbers('[1  0  0  0]').format, 'matlab');
  assert.equal(parseNumbers('[0.5 -0.5 -0.5 -0.5]').format, 'matlab');
  // Not MATLAB: the brackets are not first.
  assert.equal(parseNumbers('([1 0 0; 0 1 0; 0 0 1])').format, 'brackets');
  assert.equal(parseNumbers('(1 2 [3])').format, 'brackets');
  assert.equal(parseNumbers('1, 2, [3]').format, 'plain');
});

test('parentheses inside a token are part of it when balanced, even right before a closing one', () => {
  assert.deepEqual(parseNumbers('(1, sqrt(2))').values, [1, Math.SQRT2]);
  assert.deepEqual(parseNumbers('[sqrt(2), (sqrt(2))]').values, [Math.SQRT2, Math.SQRT2]);
});
