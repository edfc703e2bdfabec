// What every browser test shares: Debian's chromium driven headless through playwright-core
// (no browser download), a clear skip where either is missing, and checks that fail loudly.
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';

/// ctest reads this exit code as "skipped" (SKIP_RETURN_CODE in tests/browser/CMakeLists.txt).
export const SKIPPED = 77;

export function skip(why) {
  console.log(`skipped: ${why}`);
  process.exit(SKIPPED);
}

export function check(condition, what) {
  if (!condition) throw new Error(`check failed: ${what}`);
  console.log(`ok: ${what}`);
}

/// The paths ctest passes: the locomod binary, the source tree and the build tree.
export const env = {
  locomod: process.env.LOCOMOD_BIN,
  source: process.env.LOCOMOD_SOURCE_DIR,
  build: process.env.LOCOMOD_BINARY_DIR,
};

const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

/// A headless chromium, or a skip naming what is missing (scripts/install-deps.sh installs both).
export async function launchBrowser() {
  if (!existsSync(chromiumPath)) skip(`no chromium at ${chromiumPath} (apt-get install chromium, or set CHROMIUM)`);
  let playwright;
  try {
    playwright = createRequire(import.meta.url)('playwright-core');
  } catch {
    skip('playwright-core is not installed (npm ci --prefix tests/browser)');
  }
  return playwright.chromium.launch({ executablePath: chromiumPath, headless: true,
                                      args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'] });
}

/// Runs one test body with a browser, closes it, and turns a thrown error into exit code 1.
export async function withBrowser(body) {
  const browser = await launchBrowser();
  try {
    await body(browser);
  } catch (e) {
    console.error(e.stack || String(e));
    process.exitCode = 1;
  } finally {
    await browser.close();
  }
}

/// `locomod serve --listen 127.0.0.1:0 ARGS...` with LOCOMOD_HOME the source tree: its process,
/// a promise of its base URL once it listens (rejected with its output if it exits first), and
/// what it printed so far.
export function startServer(args, extraEnv = {}) {
  const child = spawn(env.locomod, ['serve', '--listen', '127.0.0.1:0', ...args],
                      { env: Object.assign({}, process.env, { LOCOMOD_HOME: env.source }, extraEnv),
                        stdio: ['ignore', 'pipe', 'pipe'] });
  let log = '';
  const url = new Promise((resolve, reject) => {
    const read = (chunk) => {
      log += chunk;
      const m = /listening on (http:\/\/127\.0\.0\.1:\d+)/.exec(log);
      if (m) resolve(m[1]);
    };
    child.stdout.on('data', read);
    child.stderr.on('data', read);
    child.on('exit', (code) => reject(new Error(`locomod serve exited (${code}) before listening:\n${log}`)));
  });
  return { child, url, log: () => log };
}

/** A JSON client of the server at `base` that sends `token`: api(path, options) gives { status, body }. */
export function apiClient(base, token) {
  return async (path, options) => {
    const res = await fetch(base + path, Object.assign({}, options, { headers: { Authorization: `Bearer ${token}`, 'Content-Type': 'application/json' } }));
    return { status: res.status, body: await res.json() };
  };
}

/** Polls `test` every 200 ms until it returns something truthy, or fails naming `what` after `seconds`. */
export async function until(what, test, seconds) {
  const end = Date.now() + seconds * 1000;
  for (;;) {
    const value = await test();
    if (value) return value;
    if (Date.now() > end) throw new Error(`timed out after ${seconds} s waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 200));
  }
}

