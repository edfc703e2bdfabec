// The dashboard as built where the plotting library was not installed: the build step
// (cmake/embed_dashboard_step.cmake) is run here without uPlot, and the browser gets that page
// instead of the binary's. It must say that plots are unavailable and still show a running
// job's iterations as they come.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { check, env, skip, startServer, withBrowser } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const dir = mkdtempSync(join(tmpdir(), 'locomod-noplots-'));
try {
  execFileSync('cmake', [`-DPAGE=${env.source}/server/jobs/dashboard`, `-DUPLOT=${dir}/no-uplot`, `-DOUTPUT=${dir}/page.cpp`,
                         '-P', `${env.source}/cmake/embed_dashboard_step.cmake`]);
} catch (e) {
  skip(`cannot run cmake to build the page: ${e.message}`);
}
const page = readFileSync(`${dir}/page.cpp.html`, 'utf8');
check(!page.includes('uPlot.prototype') && page.includes('No plots:'), 'the page built without uPlot carries the note instead');

const { child, url } = startServer(['--data', `${dir}/data`, '--workers', '1']);
try {
  const base = await url;
  await withBrowser(async (browser) => {
    const context = await browser.newContext();
    await context.route(`${base}/`, (route) => route.fulfill({ status: 200, contentType: 'text/html', body: page }));
    const tab = await context.newPage();
    const errors = [];
    tab.on('pageerror', (e) => errors.push(String(e)));
    await tab.goto(base + '/');
    await tab.waitForSelector('#library-note:not([hidden])');
    check((await tab.textContent('#library-note')).includes('No plots'), 'the page says that plots are unavailable');
    const { id } = await fetch(base + '/jobs', { method: 'POST', headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ behaviour: 'base', iterations: 400, rollouts: 4, rollout_seconds: 2, seed: 3 }) }).then((r) => r.json());
    await tab.waitForSelector(`#jobs tr[data-job="${id}"][data-state="running"]`, { timeout: 20000 });
    const count = async () => Number(((await tab.textContent('#curve-count')).match(/\d+/) || [0])[0]);
    await tab.waitForFunction(() => /\((\d+) iterations/.test(document.getElementById('curve-count').textContent) &&
      Number(/\((\d+)/.exec(document.getElementById('curve-count').textContent)[1]) >= 2, null, { timeout: 30000 });
    const first = await count();
    await tab.waitForFunction((n) => Number(/\((\d+)/.exec(document.getElementById('curve-count').textContent)[1]) >= n + 3,
                              first, { timeout: 30000 });
    const rows = await tab.$$eval('#curve-table tr', (trs) => trs.length - 1);
    check(rows >= 3 && await tab.$$eval('canvas', (c) => c.length) === 0,
          `without plots the iterations still come in, as table rows (${first} then ${await count()} iterations, ${rows} rows)`);
    await fetch(`${base}/jobs/${id}/cancel`, { method: 'POST', headers: { 'Content-Type': 'application/json' } });
    check(errors.length === 0, `no script errors${errors.length ? ': ' + errors.join('; ') : ''}`);
    await context.close();
  });
} finally {
  child.kill('SIGTERM');
  await new Promise((r) => (child.exitCode !== null ? r() : child.on('exit', r)));
  rmSync(dir, { recursive: true, force: true });
}
