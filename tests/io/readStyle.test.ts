import { beforeAll, describe, expect, it, vi } from 'vitest';
import { fullScalpStyle } from '../../bench/share/fullScalpStyle';
import type { HeadMesh } from '../../src/geometry/head/HeadMesh';
import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { IO_LIMITS } from '../../src/io/ioLimits';
import { checkRawStyle, readStyleFile, readStyleText, styleFileName, styleToText } from '../../src/io/readStyle';
import { emptyStyle, type HairStyle } from '../../src/model/HairStyle';
import { PRESETS } from '../../src/model/presets/presetStyles';
import { styleWithWisps } from '../model/styleFixtures';
import { countingArray } from '../workCount';
import { longFormStyle } from './ioFixtures';

let head: HeadMesh;
let style: HairStyle;
beforeAll(() => {
  head = buildMannequinHead();
  style = styleWithWisps(head, 3);
});

/** A document being broken on purpose: any field, any value. */
type Doc = Record<string, any>;

/** The fixture as a plain JSON object, changed by `edit`. */
function edited(edit: (doc: Doc) => void): string {
  const doc = JSON.parse(JSON.stringify(style)) as Doc;
  edit(doc);
  return JSON.stringify(doc);
}

function refusal(text: string, source?: string): { path: string; message: string } {
  const result = readStyleText(text, head, source);
  if (result.ok) throw new Error('the text was read');
  expect(result.error.message).not.toBe('');
  return result.error;
}

describe('readStyleText', () => {
  it('reads a style back exactly from the text styleToText writes', () => {
    for (const s of [style, emptyStyle(head, ''), fullScalpStyle(head), PRESETS['long-straight'].build(head)]) {
      const text = styleToText(s);
      expect(text.endsWith('}\n')).toBe(true);
      const result = readStyleText(text, head);
      expect(result.ok && result.style).toEqual(s);
      expect(result.ok && Object.isFrozen(result.style.wisps)).toBe(true);
    }
  });

  it('reads −0, which JSON cannot hold, back as 0', () => {
    const s = longFormStyle(head);
    const result = readStyleText(styleToText(s), head);
    expect(result.ok && JSON.stringify(result.style)).toBe(JSON.stringify(s));
  });

  it('refuses empty text and text that is not a JSON object', () => {
    expect(refusal('')).toEqual({ path: '', message: 'The text is empty.' });
    expect(refusal(' \n\t ').message).toBe('The text is empty.');
    for (const text of ['[1, 2]', '"style"', 'hello', '42', 'null']) {
      expect(refusal(text).message).toBe('The text is not a hair style: a style is a JSON object, starting with "{".');
    }
    expect(refusal(42 as unknown as string).message).toBe('The text is not text.');
  });

  it('refuses JSON that does not parse, naming JSON', () => {
    for (const text of ['{', '{"a": }', "{'a': 1}", '{"a": NaN}', `${styleToText(style)}}`]) {
      expect(refusal(text, 'The pasted text').message).toMatch(/^The pasted text is not valid JSON \(.+\)\.$/);
    }
    expect(refusal('{' + '"x'.repeat(1000)).message.length).toBeLessThan(260);
  });

  it('refuses text beyond the size limit before parsing it, and takes text right at it', () => {
    const huge = `{${' '.repeat(IO_LIMITS.styleFileBytes)}`;
    const parse = vi.spyOn(JSON, 'parse');
    expect(refusal(huge).message).toBe(`The text is larger than ${IO_LIMITS.styleFileBytes / 1048576} MB, more than any style holds.`);
    expect(parse).not.toHaveBeenCalled();
    parse.mockRestore();
    const text = styleToText(style);
    const padded = text + ' '.repeat(IO_LIMITS.styleFileBytes - text.length);
    expect(padded.length).toBe(IO_LIMITS.styleFileBytes);
    expect(readStyleText(padded, head).ok).toBe(true);
  });

  it('refuses more density overrides than a style may hold by their count, not item by item', () => {
    const text = edited((d) => (d['density'].overrides = new Array(500_001).fill([0, 0])));
    // The parsed overrides count the reads of their items.
    const parse = JSON.parse;
    let overrides: ReturnType<typeof countingArray> | undefined;
    const spy = vi.spyOn(JSON, 'parse').mockImplementationOnce((json: string) => {
      const doc = parse(json) as Doc;
      overrides = countingArray(doc['density'].overrides as unknown[]);
      doc['density'].overrides = overrides.array;
      return doc;
    });
    expect(refusal(text)).toEqual({
      path: 'density.overrides',
      message: 'The text is not a style the studio can open: density.overrides must hold 0 to 500000 overrides (got an array of 500001 items)',
    });
    spy.mockRestore();
    expect(overrides?.reads()).toBe(0);
  });

  it('refuses a missing, malformed or newer schemaVersion', () => {
    expect(refusal(edited((d) => delete d['schemaVersion']))).toEqual({
      path: 'schemaVersion',
      message: 'The text is not a style the studio can open: schemaVersion is missing: this does not look like a hair style',
    });
    expect(refusal(edited((d) => (d['schemaVersion'] = 3))).message).toMatch(/schemaVersion is 3: this style was made by a newer version of the studio .*update the studio/);
    expect(refusal(edited((d) => (d['schemaVersion'] = '1'))).message).toMatch(/schemaVersion must be a whole number from 0 up \(got string\)/);
    expect(refusal(edited((d) => (d['schemaVersion'] = 1.5))).message).toMatch(/got 1\.5/);
  });

  it('passes every validator error through, with its path and the source named', () => {
    const full = JSON.parse(JSON.stringify(fullScalpStyle(head))) as Doc;
    let offScalp = 0;
    while (head.scalpMask[offScalp] === 1) offScalp++;
    const broken: string[] = [
      edited((d) => (d['hair'].colour = 'red')),
      edited((d) => (d['hair'].strandWidth = 1)),
      edited((d) => (d['hair'].pointsPerStrand = 2.5)),
      edited((d) => (d['name'] = 'x'.repeat(201))),
      edited((d) => delete d['name']),
      edited((d) => (d['extra'] = true)),
      edited((d) => (d['head'] = { id: 'other', version: 1 })),
      edited((d) => (d['density'].default = -1)),
      edited((d) => (d['density'].overrides = [[5, 1], [4, 1]])),
      edited((d) => (d['density'].overrides = [[offScalp, 1]])),
      edited((d) => (d['wisps'][1].id = 'w1')),
      edited((d) => (d['wisps'][1].id = 'bad id')),
      edited((d) => (d['wisps'][0].triangles = [])),
      edited((d) => d['wisps'][0].triangles.push(offScalp)),
      edited((d) => d['wisps'][0].triangles.push(d['wisps'][2].triangles[4])),
      edited((d) => d['wisps'][0].triangles.push(head.indices.length)),
      edited((d) => (d['wisps'][1].keyStrand[0][0] += 0.01)),
      edited((d) => (d['wisps'][1].keyStrand[2] = d['wisps'][1].keyStrand[1])),
      edited((d) => (d['wisps'][1].keyStrand[2][1] = '0.1')),
      edited((d) => (d['wisps'][1].keyStrand[2][1] = 1e999)),
      edited((d) => (d['wisps'][1].keyStrand = d['wisps'][1].keyStrand.slice(0, 1))),
      edited((d) => (d['wisps'][2].params.distribution = 'random')),
      JSON.stringify({ ...full, hair: { ...full['hair'], densityScale: 4 }, density: { default: 1000, overrides: [] } }),
    ];
    const paths = new Set<string>();
    for (const text of broken) {
      const expected = checkRawStyle(JSON.parse(text), head);
      if (expected.ok) throw new Error(`the case should be invalid: ${text.slice(0, 200)}`);
      const source = '“my style.json”';
      expect(refusal(text, source)).toEqual({ path: expected.error.path, message: `${source} is not a style the studio can open: ${expected.error.message}` });
      paths.add(expected.error.path);
    }
    // Every case broke something different.
    expect(paths.size).toBeGreaterThan(15);
  });
});

describe('readStyleFile', () => {
  it('refuses an oversize file before reading a byte of it', async () => {
    const text = vi.fn(() => {
      throw new Error('read the file');
    });
    const huge = { size: 2 ** 40, name: 'huge.json', text, type: '' } as unknown as Blob & { name: string };
    const result = await readStyleFile(huge, head);
    expect(result).toEqual({ ok: false, error: { path: '', message: '“huge.json” is 1048576.0 MB, larger than the 16 MB a style may be.' } });
    expect(text).not.toHaveBeenCalled();
  });

  it('reads a good file, named or not', async () => {
    const named = await readStyleFile(new File([styleToText(style)], 'mine.json', { type: 'application/json' }), head);
    expect(named.ok && named.style).toEqual(style);
    const blob = await readStyleFile(new Blob([styleToText(style)]), head);
    expect(blob.ok && blob.style).toEqual(style);
  });

  it('names the file in what it refuses, and reports a read that fails', async () => {
    const bad = await readStyleFile(new File(['{"schemaVersion": 1}'], 'broken.json'), head);
    expect(!bad.ok && bad.error.message).toMatch(/^“broken\.json” is not a style the studio can open: /);
    const empty = await readStyleFile(new Blob([]), head);
    expect(!empty.ok && empty.error.message).toBe('The file is empty.');
    const failing = { size: 10, name: 'x'.repeat(200), text: () => Promise.reject(new Error('permission denied')) } as unknown as Blob;
    const failed = await readStyleFile(failing, head);
    expect(!failed.ok && failed.error.message).toBe(`“${'x'.repeat(80)}” could not be read (permission denied).`);
  });
});

describe('styleFileName', () => {
  const named = (name: string) => styleFileName({ ...style, name });

  it('keeps letters, digits, spaces as dashes, "-" and "_", in lower case', () => {
    expect(named('Smooth medium length')).toBe('smooth-medium-length.json');
    expect(named('  Bob_2  --  fringe ')).toBe('bob_2----fringe.json');
  });

  it('strips markup, paths and punctuation', () => {
    for (const name of ['<script>alert(1)</script>', '../../etc/passwd', 'a/b\\c:d*e?f"g<h>i|j', 'C:\\Users\\me']) {
      const file = named(name);
      expect(file).toMatch(/^[a-z0-9_-]+\.json$/);
    }
    expect(named('<b>Bold</b> & "quoted"')).toBe('bboldb-quoted.json');
  });

  it('folds accents to letters and drops what has no Latin form', () => {
    expect(named('Café Crème')).toBe('cafe-creme.json');
    expect(named('ﬁne ①')).toBe('fine-1.json');
    expect(named('髪型 💇')).toBe('hair-style.json');
  });

  it('falls back to hair-style for an empty name, and cuts long ones', () => {
    expect(named('')).toBe('hair-style.json');
    expect(named('   ')).toBe('hair-style.json');
    expect(named('...')).toBe('hair-style.json');
    expect(named('a'.repeat(200))).toBe(`${'a'.repeat(60)}.json`);
  });
});
