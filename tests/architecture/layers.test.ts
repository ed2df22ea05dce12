import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

/**
 * The direction of the house (ARCHITECTURE.md): app → ui / editor / render /
 * worker → io → model → geometry. A folder imports only from folders below
 * it; the four in the middle do not import each other (the app wires them
 * through the small interfaces each declares). Test handles and in-page
 * benchmarks (src/testing) sit above everything, and only main.ts may load
 * them.
 */
const LAYER: Record<string, number> = { testing: 6, app: 5, ui: 4, editor: 4, render: 4, worker: 4, io: 3, model: 2, geometry: 1 };

const SRC = resolve(__dirname, '../../src');

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return path.endsWith('.ts') ? [path] : [];
  });
}

/** Every relative module a file imports, statically, by `export … from`, or by `import()`. */
function importsOf(text: string): string[] {
  const found: string[] = [];
  const pattern = /(?:\bfrom\s*|\bimport\s*\(\s*|^\s*import\s+)['"](\.[^'"]+)['"]/gm;
  for (const match of text.matchAll(pattern)) found.push(match[1]!);
  return found;
}

/** The top folder under src a path lies in ('main' for src/main.ts). */
function folderOf(path: string): string {
  const parts = relative(SRC, path).split(/[\\/]/);
  return parts.length === 1 ? 'main' : parts[0]!;
}

interface Edge {
  readonly from: string;
  readonly to: string;
}

function edges(): Edge[] {
  const out: Edge[] = [];
  for (const file of sourceFiles(SRC)) {
    for (const spec of importsOf(readFileSync(file, 'utf8'))) {
      const target = resolve(dirname(file), spec);
      if (!target.startsWith(SRC)) continue; // shaders/, package files
      out.push({ from: relative(SRC, file), to: relative(SRC, target) });
    }
  }
  return out;
}

describe('layers', () => {
  const all = edges();

  it('reads the imports (the check would pass vacuously otherwise)', () => {
    expect(all.length).toBeGreaterThan(300);
    expect(all).toContainEqual({ from: 'app/Studio.ts', to: 'editor/Editor' });
  });

  it('every folder imports only from the folders below it', () => {
    const wrong = all.filter(({ from, to }) => {
      const a = folderOf(join(SRC, from));
      const b = folderOf(join(SRC, to));
      if (a === 'main' || a === b) return false;
      return !(LAYER[a]! > LAYER[b]!);
    });
    expect(wrong.map(({ from, to }) => `${from} → ${to}`)).toEqual([]);
  });

  it('only main.ts loads the test handles and benchmarks', () => {
    const wrong = all.filter(({ from, to }) => folderOf(join(SRC, to)) === 'testing' && folderOf(join(SRC, from)) !== 'testing' && from !== 'main.ts');
    expect(wrong.map(({ from, to }) => `${from} → ${to}`)).toEqual([]);
  });

  it('knows every folder under src', () => {
    const folders = readdirSync(SRC).filter((name) => statSync(join(SRC, name)).isDirectory());
    expect(folders.filter((f) => !(f in LAYER))).toEqual([]);
  });
});
