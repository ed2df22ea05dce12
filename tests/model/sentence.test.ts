import { describe, expect, it } from 'vitest';
import { OpError } from '../../src/model/ops';
import { sentence } from '../../src/model/sentence';

describe('messages as sentences', () => {
  it('begin with a capital and end with a full stop, once', () => {
    expect(sentence('The text is not a style the studio can open: schemaVersion is missing: this does not look like a hair style')).toBe(
      'The text is not a style the studio can open: schemaVersion is missing: this does not look like a hair style.',
    );
    expect(sentence('the wisp is gone.')).toBe('The wisp is gone.');
    expect(sentence('  done?  ')).toBe('Done?');
    expect(sentence('')).toBe('');
  });

  it('an op\'s refusal tells the person its reason as a sentence, without the op\'s name', () => {
    const error = new OpError('moveControlPoint', 'the root cannot move');
    expect(error.message).toBe('moveControlPoint: the root cannot move');
    expect(error.says).toBe('The root cannot move.');
  });
});
