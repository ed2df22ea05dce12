/** Benchmark results: flat keys (`area.what_unit`), numbers in ms or bytes. */
export type BenchResults = Record<string, number>;

export function median(values: readonly number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** Prints results as an aligned two-column table. */
export function printTable(results: BenchResults, notes: Readonly<Record<string, string>> = {}): void {
  const keys = Object.keys(results);
  const width = Math.max(...keys.map((k) => k.length), 3);
  console.log(`${'key'.padEnd(width)}  ${'value'.padStart(12)}  note`);
  console.log(`${'-'.repeat(width)}  ${'-'.repeat(12)}  ----`);
  for (const key of keys) {
    const value = results[key]!;
    const shown = Number.isInteger(value) ? value.toLocaleString('en') : value.toFixed(2);
    console.log(`${key.padEnd(width)}  ${shown.padStart(12)}  ${notes[key] ?? ''}`);
  }
}
