import type { HeadMesh } from '../geometry/head/HeadMesh';
import { deepFreeze } from '../model/deepFreeze';
import type { HairStyle } from '../model/HairStyle';
import { isPlainObject } from '../model/isPlainObject';
import { LIMITS } from '../model/limits';
import { IO_LIMITS } from './ioLimits';
import { checkRawStyle } from './readStyle';

/**
 * The work in progress as it is kept in the browser between visits: the
 * document, its undo and redo steps, and whether it has changes not saved to
 * a file. Documents share most of their parts (an op makes a new wisp and
 * keeps the rest), so each distinct wisp, hair and density object is written
 * once and documents refer to them by number.
 *
 * Reading it back treats it as outside input: sizes are checked, the current
 * document is validated like a file, and as many undo and redo steps as fit
 * a time budget are validated too (nearest first); the rest are dropped.
 */
/** One undo or redo step as kept: the document on its other side, and what the step was called. */
export interface SavedStep {
  readonly document: HairStyle;
  readonly label: string | undefined;
}

/** The committed undo history as kept: undo steps oldest first, the current document, redo steps with the next redo last. */
export interface SavedHistory {
  readonly undo: readonly SavedStep[];
  readonly current: HairStyle;
  readonly redo: readonly SavedStep[];
}

export interface SavedSession {
  readonly history: SavedHistory;
  /** The current document has changes not saved to a file nor opened as it is. */
  readonly unsaved: boolean;
  /** ms since 1970. */
  readonly savedAt: number;
}

const FORMAT = 'hair-studio-session';
const VERSION = 1;

/** Steps kept each way: undo beyond this is dropped when saving (the page keeps 500 while open). */
export const SAVED_STEPS = 100;
/** Characters in a step's label. */
const LABEL_LENGTH = 120;

interface Parts {
  wisps: unknown[];
  hair: unknown[];
  density: unknown[];
  meta: unknown[];
}

interface DocRefs {
  meta: number;
  hair: number;
  density: number;
  wisps: number[];
}

/** Numbers each distinct object (by identity) in the order first met. */
class Table {
  readonly items: unknown[] = [];
  private readonly index = new Map<unknown, number>();

  ref(item: unknown): number {
    let i = this.index.get(item);
    if (i === undefined) {
      i = this.items.length;
      this.index.set(item, i);
      this.items.push(item);
    }
    return i;
  }
}

export function encodeSession(session: SavedSession): string {
  const wisps = new Table();
  const hair = new Table();
  const density = new Table();
  const meta = new Table();
  const metaOf = new Map<HairStyle, unknown>();
  const docs = new Table();
  const docRefs: DocRefs[] = [];
  const refDoc = (style: HairStyle): number => {
    const before = docs.items.length;
    const i = docs.ref(style);
    if (i === before) {
      let m = metaOf.get(style);
      if (!m) metaOf.set(style, (m = { schemaVersion: style.schemaVersion, name: style.name, head: style.head, defaultModifiers: style.defaultModifiers }));
      docRefs.push({ meta: meta.ref(m), hair: hair.ref(style.hair), density: density.ref(style.density), wisps: style.wisps.map((w) => wisps.ref(w)) });
    }
    return i;
  };
  const { history } = session;
  const step = (s: SavedStep) => ({ doc: refDoc(s.document), label: s.label });
  const current = refDoc(history.current);
  const undo = history.undo.slice(-SAVED_STEPS).map(step);
  const redo = history.redo.slice(-SAVED_STEPS).map(step);
  const parts: Parts = { wisps: wisps.items, hair: hair.items, density: density.items, meta: meta.items };
  return JSON.stringify({ format: FORMAT, version: VERSION, savedAt: session.savedAt, unsaved: session.unsaved, parts, docs: docRefs, current, undo, redo });
}

export type SessionResult =
  | { ok: true; session: SavedSession; droppedSteps: number }
  | { ok: false; error: { path: string; message: string } };

const fail = (message: string): SessionResult => ({ ok: false, error: { path: '', message: `The last session could not be restored: ${message}.` } });

function isIndex(value: unknown, length: number): value is number {
  return typeof value === 'number' && Number.isInteger(value) && value >= 0 && value < length;
}

function list(value: unknown, max: number): unknown[] | null {
  return Array.isArray(value) && value.length <= max ? value : null;
}

/** Reads a saved session for `head`. `budgetMs`: time allowed for validating undo and redo steps. */
export function decodeSession(text: string, head: HeadMesh, budgetMs = 1500, now: () => number = () => performance.now()): SessionResult {
  try {
    if (typeof text !== 'string') return fail('it is not text');
    if (text.length > IO_LIMITS.autosaveChars) return fail(`it is larger than ${IO_LIMITS.autosaveChars} characters`);
    let raw: unknown;
    try {
      raw = JSON.parse(text);
    } catch {
      return fail('it is not valid JSON');
    }
    if (!isPlainObject(raw) || raw['format'] !== FORMAT) return fail('it is not a saved session');
    if (raw['version'] !== VERSION) return fail(`it has version ${String(raw['version']).slice(0, 20)}, which this studio does not read`);
    const partsRaw = raw['parts'];
    if (!isPlainObject(partsRaw)) return fail('its parts are missing');
    const maxDocs = 2 * SAVED_STEPS + 1;
    const parts = {
      wisps: list(partsRaw['wisps'], LIMITS.wisps * maxDocs),
      hair: list(partsRaw['hair'], maxDocs),
      density: list(partsRaw['density'], maxDocs),
      meta: list(partsRaw['meta'], maxDocs),
    };
    if (!parts.wisps || !parts.hair || !parts.density || !parts.meta) return fail('its parts are not lists within limits');
    const docsRaw = list(raw['docs'], maxDocs);
    if (!docsRaw) return fail('its documents are not a list within limits');
    const docs: DocRefs[] = [];
    for (const d of docsRaw) {
      if (!isPlainObject(d)) return fail('a document is not an object');
      const w = list(d['wisps'], LIMITS.wisps);
      if (!isIndex(d['meta'], parts.meta.length) || !isIndex(d['hair'], parts.hair.length) || !isIndex(d['density'], parts.density.length) || !w) {
        return fail('a document refers to parts it does not hold');
      }
      if (!w.every((i) => isIndex(i, parts.wisps!.length))) return fail('a document refers to wisps it does not hold');
      docs.push({ meta: d['meta'], hair: d['hair'], density: d['density'], wisps: w as number[] });
    }
    const steps = (value: unknown): Array<{ doc: number; label: string | undefined }> | null => {
      const l = list(value, SAVED_STEPS);
      if (!l) return null;
      const out: Array<{ doc: number; label: string | undefined }> = [];
      for (const s of l) {
        if (!isPlainObject(s) || !isIndex(s['doc'], docs.length)) return null;
        const label = typeof s['label'] === 'string' ? s['label'].slice(0, LABEL_LENGTH) : undefined;
        out.push({ doc: s['doc'], label });
      }
      return out;
    };
    const undo = steps(raw['undo']);
    const redo = steps(raw['redo']);
    if (!undo || !redo) return fail('its undo steps are not readable');
    if (!isIndex(raw['current'], docs.length)) return fail('it has no current document');

    const built = new Map<number, HairStyle | string>();
    const canonical = { wisps: new Map<number, unknown>(), hair: new Map<number, unknown>(), density: new Map<number, unknown>() };
    const intern = <T>(map: Map<number, unknown>, i: number, value: T): T => {
      if (!map.has(i)) map.set(i, value);
      return map.get(i) as T;
    };
    // A document rebuilt from its parts and validated like a file (or why not); equal parts become one object again, so undo regenerates only what differs.
    const build = (i: number): HairStyle | string => {
      const known = built.get(i);
      if (known !== undefined) return known;
      const refs = docs[i]!;
      const meta = parts.meta![refs.meta];
      let result: HairStyle | string = 'a document has no name and head';
      if (isPlainObject(meta)) {
        const checked = checkRawStyle({ ...meta, hair: parts.hair![refs.hair], density: parts.density![refs.density], wisps: refs.wisps.map((w) => parts.wisps![w]) }, head);
        if (checked.ok) {
          const v = checked.style;
          result = deepFreeze({
            ...v,
            hair: intern(canonical.hair, refs.hair, v.hair),
            density: intern(canonical.density, refs.density, v.density),
            wisps: v.wisps.map((w, k) => intern(canonical.wisps, refs.wisps[k]!, w)),
          });
        } else result = checked.error.message;
      }
      built.set(i, result);
      return result;
    };
    const current = build(raw['current']);
    if (typeof current === 'string') return fail(current);

    // Nearest steps first, alternating undo and redo, until one fails or the budget runs out.
    const started = now();
    const keptUndo: SavedStep[] = [];
    const keptRedo: SavedStep[] = [];
    let u = undo.length - 1;
    let r = redo.length - 1;
    let undoOpen = true;
    let redoOpen = true;
    while ((undoOpen && u >= 0) || (redoOpen && r >= 0)) {
      if (now() - started > budgetMs) break;
      if (undoOpen && u >= 0) {
        const doc = build(undo[u]!.doc);
        if (typeof doc !== 'string') keptUndo.unshift({ document: doc, label: undo[u]!.label });
        else undoOpen = false;
        u--;
      }
      if (redoOpen && r >= 0) {
        const doc = build(redo[r]!.doc);
        if (typeof doc !== 'string') keptRedo.unshift({ document: doc, label: redo[r]!.label });
        else redoOpen = false;
        r--;
      }
    }
    const droppedSteps = undo.length + redo.length - keptUndo.length - keptRedo.length;
    const savedAt = typeof raw['savedAt'] === 'number' && Number.isFinite(raw['savedAt']) ? raw['savedAt'] : 0;
    return {
      ok: true,
      session: { history: { undo: keptUndo, current, redo: keptRedo }, unsaved: raw['unsaved'] === true, savedAt },
      droppedSteps,
    };
  } catch (error) {
    return fail(`it could not be read (${error instanceof Error ? error.message : String(error)})`.slice(0, 300));
  }
}

/**
 * The head the kept session's current document was made on, read without
 * validating anything else (the studio needs the head before it can check
 * the session against it); null when it cannot be told.
 */
export function sessionHead(text: unknown): { id: string; version: number } | null {
  if (typeof text !== 'string' || text.length > IO_LIMITS.autosaveChars) return null;
  try {
    const raw = JSON.parse(text) as { parts?: { meta?: unknown[] }; docs?: Array<{ meta?: number }>; current?: number };
    const doc = Array.isArray(raw.docs) && typeof raw.current === 'number' ? raw.docs[raw.current] : undefined;
    const meta = doc && Array.isArray(raw.parts?.meta) && typeof doc.meta === 'number' ? raw.parts.meta[doc.meta] : undefined;
    const head = (meta as { head?: { id?: unknown; version?: unknown } } | undefined)?.head;
    if (head && typeof head.id === 'string' && head.id.length <= 200 && typeof head.version === 'number') return { id: head.id, version: head.version };
  } catch {
    // Not JSON: the session's own reading will say so.
  }
  return null;
}
