// The report page of `locomod eval` (report.html), in chromium: a case run on every start phase
// shows its rates as exact, with no interval, and a case run on a few seeds keeps its 95 % one.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { check, env, withBrowser } from './browser.mjs';

/// report.html of a two-case plan on the flat scene, 0.2 s rollouts, made with the tree under test.
function makeReport(dir) {
  const plan = {
    format: 'locomod.eval', version: 1, name: 'exact', controller: 'weights/morf/base.json',
    cases: [{ name: 'every phase', scene: 'base', seconds: 0.2, seeds: { every_start_phase: true } },
            { name: 'sampled', scene: 'base', seconds: 0.2, seeds: { from: 1, count: 5 } }],
  };
  writeFileSync(join(dir, 'plan.json'), JSON.stringify(plan));
  execFileSync(env.locomod, ['eval', join(dir, 'plan.json'), '--out', join(dir, 'out'), '--workers', '1'],
               { env: { ...process.env, LOCOMOD_HOME: env.source }, stdio: 'ignore' });
  return join(dir, 'out', 'report.html');
}

await withBrowser(async (browser) => {
  const dir = mkdtempSync(join(tmpdir(), 'locomod-report-exact-'));
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto('file://' + makeReport(dir));
    await page.waitForSelector('h3');
    const headings = await page.locator('h3').allTextContents();
    const tables = page.locator('h3 + table');
    check(headings.some((h) => h.startsWith('every phase (base, 0.2 s, 300 seeds: every start phase')),
          `the exact case says it ran every start phase (${headings[0]})`);
    const exact = await tables.nth(0).textContent();
    check(exact.includes('success (exact)') && /0\/300 exact/.test(exact) && !exact.includes('%]'),
          'its count is exact, with no interval');
    const sampled = await tables.nth(1).textContent();
    check(sampled.includes('success [95% CI]') && /0\/5 \[0–43%\]/.test(sampled),
          'the 5-seed case keeps its Wilson interval');
    check(errors.length === 0, `no page errors (${errors.join('; ')})`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
