// The dashboard's workers panel with Redis: `locomod serve --redis` and one `locomod worker`,
// whose heartbeat the page must list (name, last heartbeat, alive), and a job they train.
// Needs LOCOMOD_TEST_REDIS_URL (as the Redis tests of tests/server); skipped without it.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { check, env, skip, startServer, withBrowser } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');
if (!process.env.LOCOMOD_TEST_REDIS_URL) skip('LOCOMOD_TEST_REDIS_URL is not set (a Redis server for tests)');

// Database 12: the tests of tests/server use 1 to 10.
const redis = process.env.LOCOMOD_TEST_REDIS_URL.replace(/\/\d+$/, '') + '/12';
const dir = mkdtempSync(join(tmpdir(), 'locomod-workers-'));
const name = `dashboard-worker-${process.pid}`;
const childEnv = Object.assign({}, process.env, { LOCOMOD_HOME: env.source });
const { child: server, url } = startServer(['--data', dir, '--redis', redis]);
let worker = null;
try {
  const base = await url;
  worker = spawn(env.locomod, ['worker', '--redis', redis, '--name', name], { env: childEnv, stdio: 'ignore' });
  await withBrowser(async (browser) => {
    const page = await browser.newPage();
    await page.goto(base + '/');
    // Read every 5 s: the worker shows within one round once it has sent its first heartbeat.
    const row = await page.waitForSelector(`#worker-table tr:has-text("${name}")`, { timeout: 15000 });
    const cells = await row.$$eval('td', (tds) => tds.map((t) => t.textContent));
    check(cells[0] === name && cells[3] === 'yes' && /\d+ s/.test(cells[2]),
          `the worker is listed with its last heartbeat and alive (${cells.join(' | ')})`);
    const { id } = await fetch(base + '/jobs', { method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ behaviour: 'base', iterations: 3, rollouts: 2, rollout_seconds: 1, seed: 5 }) }).then((r) => r.json());
    await page.waitForSelector(`#jobs tr[data-job="${id}"][data-state="done"]`, { timeout: 30000 });
    check(true, 'a job trained by the Redis worker turns done on the page');
  });
} finally {
  if (worker) {
    worker.kill('SIGTERM');
    await new Promise((r) => (worker.exitCode !== null ? r() : worker.on('exit', r)));
  }
  server.kill('SIGTERM');
  await new Promise((r) => (server.exitCode !== null ? r() : server.on('exit', r)));
  rmSync(dir, { recursive: true, force: true });
}
