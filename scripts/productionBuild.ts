// Builds the studio as it ships (or in another mode) into a folder of its
// own and reads back the JavaScript it wrote: for the test that keeps test
// code out of the product, and for the bench's bundle sizes.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { gzipSync } from 'node:zlib';
import { build } from 'vite';

const root = new URL('..', import.meta.url).pathname;

export interface BuiltScript {
  /** Path under the output folder. */
  readonly name: string;
  readonly text: string;
  readonly bytes: number;
  /** Bytes gzipped at level 9, as a server would send it. */
  readonly gzipBytes: number;
}

function filesUnder(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? filesUnder(path) : [path];
  });
}

/** Builds into `outDir` (emptied first) in `mode` and returns every script written (the app's chunks and its workers). */
export async function buildStudio(outDir: string, mode = 'production'): Promise<BuiltScript[]> {
  // As `vite build` does from a shell: under a test runner NODE_ENV is 'test', which Vite would take for a development build.
  const nodeEnv = process.env.NODE_ENV;
  process.env.NODE_ENV = 'production';
  try {
    await build({ root, mode, logLevel: 'warn', configFile: join(root, 'vite.config.ts'), build: { outDir, emptyOutDir: true } });
  } finally {
    if (nodeEnv === undefined) delete process.env.NODE_ENV;
    else process.env.NODE_ENV = nodeEnv;
  }
  return filesUnder(outDir)
    .filter((path) => path.endsWith('.js'))
    .map((path) => {
      const bytes = readFileSync(path);
      return { name: relative(outDir, path), text: bytes.toString('utf8'), bytes: bytes.length, gzipBytes: gzipSync(bytes, { level: 9 }).length };
    });
}
