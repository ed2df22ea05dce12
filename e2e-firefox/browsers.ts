import { createWriteStream, mkdtempSync, rmSync, type WriteStream } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import puppeteer, { type Browser } from 'puppeteer-core';
import { CHROMIUM_ARGS, chromiumExecutable } from '../scripts/chromium';

/**
 * Firefox preferences on top of the ones Puppeteer and Firefox's remote agent
 * already set for automation: nothing in the background reaches for a
 * network that is not there (updates, telemetry, experiments, remote
 * settings, safe browsing lists, captive portal and connectivity checks,
 * DNS over HTTPS, prefetching, push, geolocation, add-on discovery).
 */
export const FIREFOX_PREFS: Record<string, string | number | boolean> = {
  'app.update.auto': false,
  'app.update.service.enabled': false,
  'app.update.staging.enabled': false,
  'app.normandy.enabled': false,
  'app.shield.optoutstudies.enabled': false,
  'messaging-system.rsexperimentloader.enabled': false,
  'nimbus.rsexperimentloader.enabled': false,
  'services.settings.poll_interval': 86400 * 365,
  'extensions.blocklist.enabled': false,
  'extensions.systemAddon.update.enabled': false,
  'extensions.getAddons.showPane': false,
  'browser.discovery.enabled': false,
  'datareporting.usage.uploadEnabled': false,
  'toolkit.telemetry.enabled': false,
  'toolkit.telemetry.unified': false,
  'toolkit.telemetry.archive.enabled': false,
  'toolkit.telemetry.server': '',
  'toolkit.telemetry.updatePing.enabled': false,
  'toolkit.telemetry.shutdownPingSender.enabled': false,
  'toolkit.telemetry.firstShutdownPing.enabled': false,
  'toolkit.telemetry.newProfilePing.enabled': false,
  'toolkit.telemetry.bhrPing.enabled': false,
  'browser.ping-centre.telemetry': false,
  'browser.newtabpage.activity-stream.feeds.telemetry': false,
  'browser.newtabpage.activity-stream.telemetry': false,
  'browser.newtabpage.activity-stream.feeds.snippets': false,
  'browser.newtabpage.activity-stream.feeds.section.topstories': false,
  'browser.newtabpage.activity-stream.showSponsored': false,
  'browser.newtabpage.activity-stream.showSponsoredTopSites': false,
  'browser.topsites.contile.enabled': false,
  'browser.safebrowsing.provider.google.updateURL': '',
  'browser.safebrowsing.provider.google4.updateURL': '',
  'browser.safebrowsing.provider.mozilla.updateURL': '',
  'browser.safebrowsing.update.enabled': false,
  'browser.region.network.url': '',
  'browser.region.update.enabled': false,
  'browser.search.geoip.url': '',
  'geo.provider.network.url': '',
  'network.captive-portal-service.enabled': false,
  'network.connectivity-service.enabled': false,
  'network.trr.mode': 5,
  'network.dns.disablePrefetch': true,
  'network.prefetch-next': false,
  'network.predictor.enabled': false,
  'network.http.speculative-parallel-limit': 0,
  'dom.push.connection.enabled': false,
  'dom.push.serverURL': '',
  'media.gmp-manager.updateEnabled': false,
  'media.gmp-gmpopenh264.enabled': false,
  'media.gmp-widevinecdm.enabled': false,
  'browser.backup.enabled': false,
  'browser.backup.scheduled.enabled': false,
  'browser.shopping.experience2023.enabled': false,
  'identity.fxaccounts.enabled': false,
};

export interface Launched {
  readonly browser: Browser;
  /** What the browser wrote to its log (stderr) so far; Firefox only, else ''. */
  log(): string;
  /** Kills the browser outright (a hung one does not answer close()) and removes its profile. */
  kill(): void;
  /** Closes the browser, killing it where it does not close within `ms`, and removes its profile. */
  close(ms?: number): Promise<void>;
}

function manage(browser: Browser, profile: string, log: WriteStream | null): Launched {
  let gone = false;
  let text = '';
  // Firefox prints the page's JavaScript errors and warnings (WebGL's too) there, which WebDriver BiDi's console events do not carry.
  browser.process()?.stderr?.on('data', (chunk: Buffer) => {
    log?.write(chunk);
    if (log) text += chunk.toString('utf8');
  });
  const cleanUp = (): void => {
    if (gone) return;
    gone = true;
    rmSync(profile, { recursive: true, force: true });
    log?.end();
  };
  const kill = (): void => {
    try {
      browser.process()?.kill('SIGKILL');
    } catch {
      // already gone
    }
    cleanUp();
  };
  return {
    browser,
    log: () => text,
    kill,
    async close(ms = 15_000) {
      let timer: NodeJS.Timeout | undefined;
      const closed = await Promise.race([
        browser.close().then(() => true, () => false),
        new Promise<boolean>((resolve) => (timer = setTimeout(() => resolve(false), ms))),
      ]);
      clearTimeout(timer);
      if (!closed) console.log('  (the browser did not close in time: killed)');
      kill();
    },
  };
}

/** Milliseconds a single protocol command may take before it fails (a hung browser must fail the test, not the clock). */
const PROTOCOL_TIMEOUT = 60_000;

/**
 * Firefox, headful (headless Firefox gives no WebGL2, so the suite runs under
 * xvfb-run), in a fresh temporary profile, driven over WebDriver BiDi.
 * Its own log (stderr) goes to `logFile`.
 */
export async function launchFirefox(executablePath: string, logFile: string): Promise<Launched> {
  const profile = mkdtempSync(join(tmpdir(), 'hair-firefox-profile-'));
  try {
    const browser = await puppeteer.launch({
      browser: 'firefox',
      executablePath,
      headless: false,
      userDataDir: profile,
      extraPrefsFirefox: FIREFOX_PREFS,
      defaultViewport: { width: 400, height: 400 },
      protocolTimeout: PROTOCOL_TIMEOUT,
      timeout: 60_000,
      // Firefox's output is chatty (GLib, remote agent): keep it in the log file, not in the test output.
      dumpio: false,
    });
    return manage(browser, profile, createWriteStream(logFile));
  } catch (error) {
    rmSync(profile, { recursive: true, force: true });
    throw error;
  }
}

/** The Chromium the Playwright suite drives, with the same flags (WebGL2 on SwiftShader), headless. */
export async function launchChromium(): Promise<Launched> {
  let executablePath = chromiumExecutable();
  if (!executablePath) {
    // No system Chromium: the Playwright download `npm test` installed instead.
    const { chromium } = await import('@playwright/test');
    executablePath = chromium.executablePath();
  }
  const profile = mkdtempSync(join(tmpdir(), 'hair-chromium-profile-'));
  try {
    const browser = await puppeteer.launch({
      browser: 'chrome',
      executablePath,
      headless: true,
      userDataDir: profile,
      // Playwright runs Chromium without its sandbox too (it cannot start as root with one).
      args: [...CHROMIUM_ARGS, '--no-sandbox'],
      defaultViewport: { width: 400, height: 400 },
      protocolTimeout: PROTOCOL_TIMEOUT,
      timeout: 60_000,
    });
    return manage(browser, profile, null);
  } catch (error) {
    rmSync(profile, { recursive: true, force: true });
    throw error;
  }
}
