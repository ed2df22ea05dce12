import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { buildImportedHead } from '../../src/geometry/head/importedHead';
import { readHeadFile } from '../../src/io/head/readHeadFile';
import { median, type BenchResults } from '../table';

const SCAN = resolve(process.cwd(), '../shared/data/heads/LeePerrySmith.glb');

/**
 * `head.import_scan_ms`: a real scanned head (LeePerrySmith.glb, 17,684
 * triangles) read and built into a head to style on — weld, orientation,
 * placement, mirror map, distance grid, scalp guess — median of 3. Left out
 * where the test material is absent.
 */
export async function benchHeadImport(): Promise<BenchResults> {
  if (!existsSync(SCAN)) {
    console.log(`head.import_scan_ms left out: ${SCAN} is absent`);
    return {};
  }
  const bytes = new Uint8Array(readFileSync(SCAN));
  const times: number[] = [];
  for (let i = 0; i < 3; i++) {
    const start = performance.now();
    const raw = await readHeadFile(bytes, 'LeePerrySmith.glb');
    buildImportedHead(raw, { id: 'imported-bench' });
    times.push(performance.now() - start);
  }
  return { 'head.import_scan_ms': median(times) };
}
