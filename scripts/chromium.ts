import { existsSync } from 'node:fs';

/**
 * Which Chromium the browser tests, benchmarks and screenshot scripts drive:
 * the system's (Debian's /usr/bin/chromium, or CHROMIUM_PATH) where there is
 * one, otherwise Playwright's own download.
 */
export function chromiumExecutable(): string | undefined {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv && existsSync(fromEnv)) return fromEnv;
  return existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined;
}

/**
 * WebGL2 on SwiftShader (software Vulkan) in headless Chromium, without the
 * background traffic that a closed network refuses.
 */
export const CHROMIUM_ARGS: readonly string[] = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--ignore-gpu-blocklist',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
];
