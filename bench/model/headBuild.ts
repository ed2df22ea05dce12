import { buildMannequinHead } from '../../src/geometry/head/mannequin';
import { median, type BenchResults } from '../table';

/** Building the mannequin in Node: the first (cold) build, then the median of warm ones. */
export function benchHeadBuild(runs = 9): BenchResults {
  const times: number[] = [];
  for (let i = 0; i < runs; i++) {
    const start = performance.now();
    buildMannequinHead();
    times.push(performance.now() - start);
  }
  return {
    'head.build_cold_ms': times[0]!,
    'head.build_ms': median(times.slice(1)),
  };
}
