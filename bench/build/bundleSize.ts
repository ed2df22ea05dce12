import { rmSync } from 'node:fs';
import { buildStudio } from '../../scripts/productionBuild';
import type { BenchResults } from '../table';

const OUT = 'dist-bench-bundle';

/**
 * `build.*`: the JavaScript a production build ships, all of it and gzipped
 * (app chunks and workers), and what the page needs before its first frame:
 * the entry chunk and the hair worker (the rest loads when used).
 */
export async function benchBundle(): Promise<BenchResults> {
  const scripts = await buildStudio(OUT);
  rmSync(OUT, { recursive: true, force: true });
  const firstPaint = scripts.filter((s) => /^assets\/(index|hair\.worker)-/.test(s.name));
  return {
    'build.bundle_bytes': scripts.reduce((n, s) => n + s.bytes, 0),
    'build.bundle_gzip_bytes': scripts.reduce((n, s) => n + s.gzipBytes, 0),
    'build.first_paint_bytes': firstPaint.reduce((n, s) => n + s.bytes, 0),
  };
}
