import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { History } from '../../src/editor/History';
import { decodeSession, encodeSession, SAVED_STEPS, type SavedSession } from '../../src/io/savedSession';
import { IO_LIMITS } from '../../src/io/ioLimits';
import { CURRENT_SCHEMA_VERSION, type HairStyle } from '../../src/model/HairStyle';
import { moveControlPoint, setHairParams } from '../../src/model/ops';
import { runs, scaledTimeout } from '../fuzzSettings';
import { defaultModifier } from '../../src/model/modifiers';
import { freezeAll, styleWithWisps } from '../model/styleFixtures';

let head: HeadMesh;
let base: HairStyle;
beforeAll(() => {
  head = buildMannequinHead();
  // Modifier stacks ride along in the session: a full stack on one wisp, a default stack for new wisps.
  const plain = styleWithWisps(head, 4);
  base = freezeAll({
    ...plain,
    wisps: plain.wisps.map((w, i) => (i === 1 ? { ...w, modifiers: [defaultModifier('curl'), defaultModifier('cut'), defaultModifier('taper')] } : w)),
    defaultModifiers: [defaultModifier('clump')],
  });
});

/** A history of `steps` edits (each moves one control point of one wisp), with `undone` of them undone. */
function sessionOf(steps: number, undone = 0): { history: History<HairStyle>; session: SavedSession } {
  const history = new History(base, 500);
  let doc = base;
  for (let i = 0; i < steps; i++) {
    const wisp = doc.wisps[i % doc.wisps.length]!;
    const p = wisp.keyStrand[1]!;
    doc = moveControlPoint(doc, { wispId: wisp.id, index: 1, position: [p[0], p[1], p[2] + 0.001] });
    history.push(doc, `Move ${i}`);
  }
  for (let i = 0; i < undone; i++) history.undo();
  return { history, session: { history: history.snapshot(), unsaved: true, savedAt: 1_700_000_000_000 } };
}

const json = (s: unknown): string => JSON.stringify(s);

describe('saved session', () => {
  it('comes back exactly: current document, undo and redo steps with labels, the unsaved flag', () => {
    const { session } = sessionOf(6, 2);
    const back = decodeSession(encodeSession(session), head);
    expect(back.ok).toBe(true);
    if (!back.ok) return;
    expect(back.droppedSteps).toBe(0);
    expect(json(back.session.history.current)).toBe(json(session.history.current));
    expect(back.session.history.undo.map((s) => [json(s.document), s.label])).toEqual(session.history.undo.map((s) => [json(s.document), s.label]));
    expect(back.session.history.redo.map((s) => [json(s.document), s.label])).toEqual(session.history.redo.map((s) => [json(s.document), s.label]));
    expect(back.session.unsaved).toBe(true);
    expect(back.session.savedAt).toBe(1_700_000_000_000);
  });

  it('writes each shared wisp once and gives equal parts back as one object, so undo regenerates only what changed', () => {
    const { session } = sessionOf(8);
    const text = encodeSession(session);
    // 4 wisps to start with, one new wisp per step.
    expect((JSON.parse(text) as { parts: { wisps: unknown[] } }).parts.wisps).toHaveLength(4 + 8);
    const back = decodeSession(text, head);
    if (!back.ok) throw new Error(back.error.message);
    const [a, b] = [back.session.history.undo.at(-1)!.document, back.session.history.current];
    expect(a.wisps.filter((w, i) => w === b.wisps[i])).toHaveLength(3);
    expect(a.hair).toBe(b.hair);
    expect(a.density).toBe(b.density);
    expect(Object.isFrozen(b) && Object.isFrozen(b.wisps[0])).toBe(true);
  });

  it(`keeps at most ${SAVED_STEPS} undo steps`, () => {
    const { session } = sessionOf(SAVED_STEPS + 20);
    const back = decodeSession(encodeSession(session), head);
    if (!back.ok) throw new Error(back.error.message);
    expect(back.session.history.undo).toHaveLength(SAVED_STEPS);
  });

  it('drops the steps beyond one that no longer validates, keeps the rest', () => {
    const { session } = sessionOf(5);
    const raw = JSON.parse(encodeSession(session));
    // The document two steps back names a triangle off the head.
    const doc = raw.docs[raw.undo[raw.undo.length - 2].doc];
    raw.parts.wisps.push({ ...raw.parts.wisps[doc.wisps[0]], triangles: [10_000_000] });
    doc.wisps[0] = raw.parts.wisps.length - 1;
    const back = decodeSession(JSON.stringify(raw), head);
    if (!back.ok) throw new Error(back.error.message);
    expect(back.session.history.undo).toHaveLength(1);
    expect(back.droppedSteps).toBe(4);
  });

  it('stops validating steps when the time budget runs out', () => {
    const { session } = sessionOf(10);
    let t = 0;
    const back = decodeSession(encodeSession(session), head, 5, () => (t += 4));
    if (!back.ok) throw new Error(back.error.message);
    expect(back.session.history.undo.length).toBeLessThan(10);
    expect(back.droppedSteps).toBe(10 - back.session.history.undo.length);
  });

  it('a current document the head refuses means no session, with the reason', () => {
    const style = setHairParams(base, { params: { pointsPerStrand: 24 } });
    const text = encodeSession({ history: { undo: [], current: { ...style, head: { id: 'other', version: 1 } }, redo: [] }, unsaved: false, savedAt: 0 });
    const back = decodeSession(text, head);
    expect(back.ok).toBe(false);
    if (!back.ok) expect(back.error.message).toMatch(/^The last session could not be restored: head: this style was made on head "other"/);
  });

  it.each([
    ['not JSON', '{', /not valid JSON/],
    ['another format', '{"format":"x"}', /not a saved session/],
    ['a newer version', '{"format":"hair-studio-session","version":2}', /version 2/],
    ['no parts', '{"format":"hair-studio-session","version":1}', /parts are missing/],
    ['bad references', '{"format":"hair-studio-session","version":1,"parts":{"wisps":[],"hair":[],"density":[],"meta":[]},"docs":[{"meta":3,"hair":0,"density":0,"wisps":[]}]}', /refers to parts/],
    ['no current', '{"format":"hair-studio-session","version":1,"parts":{"wisps":[],"hair":[],"density":[],"meta":[]},"docs":[],"undo":[],"redo":[]}', /no current document/],
  ])('%s is refused with a message', (_what, text, message) => {
    const back = decodeSession(text, head);
    expect(back.ok).toBe(false);
    if (!back.ok) expect(back.error.message).toMatch(message);
  });

  it('refuses a record larger than the limit before parsing it', () => {
    const huge = { length: IO_LIMITS.autosaveChars + 1 } as unknown as string;
    const back = decodeSession(huge, head);
    expect(back.ok).toBe(false);
  });

  it('fuzz: mutated and generated records give a session or a message, never a throw', () => {
    const good = encodeSession(sessionOf(3, 1).session);
    const raw = JSON.parse(good);
    const check = (text: string): void => {
      const back = decodeSession(text, head);
      if (back.ok) expect(back.session.history.current.schemaVersion).toBe(CURRENT_SCHEMA_VERSION);
      else expect(back.error.message.length).toBeGreaterThan(0);
    };
    // Paths to every leaf of the good record, to replace one at a time.
    const leaves: (string | number)[][] = [];
    const walk = (v: unknown, path: (string | number)[]): void => {
      if (typeof v === 'object' && v !== null) for (const [k, c] of Object.entries(v)) walk(c, [...path, Array.isArray(v) ? Number(k) : k]);
      else leaves.push(path);
    };
    walk(raw, []);
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string().map((s) => s),
          fc.jsonValue().map((v) => JSON.stringify(v)),
          fc.tuple(fc.integer({ min: 0, max: good.length }), fc.string({ maxLength: 8 })).map(([at, s]) => good.slice(0, at) + s + good.slice(at + s.length)),
          fc.integer({ min: 0, max: good.length }).map((at) => good.slice(0, at)),
          fc.tuple(fc.integer({ min: 0, max: leaves.length - 1 }), fc.jsonValue()).map(([i, value]) => {
            const copy = JSON.parse(good);
            const path = leaves[i]!;
            let o = copy;
            for (const k of path.slice(0, -1)) o = o[k];
            o[path.at(-1)!] = value;
            return JSON.stringify(copy);
          }),
        ),
        check,
      ),
      { numRuns: runs(10_000) },
    );
  }, scaledTimeout(120_000));
});
