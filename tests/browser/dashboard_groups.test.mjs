// Grouping of compared runs in the dashboard, as a sweep with repeats is read: a real `locomod
// serve` and six tiny real jobs, two rollout lengths times three seeds, all compared. Checks that
// grouping by the swept field draws one mean +- SD line per group whose means are those of the
// jobs' curves (GET /jobs/{id}/curve), that ticking a second field splits the groups, that the
// scatter of the field against best mean reward has a point per job with the server's numbers,
// and that grouping and scatter are in the address, so a link opens them.
// LOCOMOD_GROUPS_SCREENSHOT=<file.png> also saves a picture of the two plots.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { check, env, skip, startServer, withBrowser, until } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const data = mkdtempSync(join(tmpdir(), 'locomod-groups-'));
const lengths = [2, 3], seeds = [1, 2, 3];
const server = startServer(['--data', data, '--workers', '2']);
try {
  const base = await server.url;
  const api = async (path, options) => (await fetch(base + path, Object.assign({ headers: { 'Content-Type': 'application/json' } }, options))).json();
  const jobs = [];
  for (const rollout_seconds of lengths)
    for (const seed of seeds) {
      const file = { behaviour: 'base', iterations: 3, rollouts: 2, rollout_seconds, seed, name: 'sweep' };
      jobs.push({ rollout_seconds, seed, id: (await api('/jobs', { method: 'POST', body: JSON.stringify(file) })).id });
    }
  await until('every job done', async () => (await api('/jobs?state=done&limit=1')).total === jobs.length, 120);
  for (const j of jobs) {
    j.curve = (await api(`/jobs/${j.id}/curve`)).curve;
    j.best = (await api(`/jobs/${j.id}`)).best_mean_reward;
  }
  // The mean and sample SD of the mean reward at the first iteration of each length, over its
  // seeds: what the plot must say.
  const expected = lengths.map((l) => {
    const firsts = jobs.filter((j) => j.rollout_seconds === l).map((j) => j.curve[0].mean);
    const mean = firsts.reduce((a, b) => a + b, 0) / firsts.length;
    return { mean, sd: Math.sqrt(firsts.reduce((a, b) => a + (b - mean) ** 2, 0) / (firsts.length - 1)) };
  });

  await withBrowser(async (browser) => {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(base + '/#cmp=' + jobs.map((j) => j.id).join(','));
    await page.waitForSelector('#compare-section:not([hidden]) #group-fields input[value="rollout_seconds"]');
    const fields = await page.$$eval('#group-fields input', (is) => is.map((i) => i.value));
    check(fields.includes('rollout_seconds') && fields.includes('seed') && !fields.includes('behaviour'),
          `the fields to group by are those the compared jobs differ in (${fields.join(', ')})`);
    check(await page.isHidden('#group-plot'), 'no grouping until a field is ticked');

    await page.check('#group-fields input[value="rollout_seconds"]');
    await page.waitForFunction(() => document.getElementById('group-plot').dataset.groups === '2');
    const means = (await page.getAttribute('#group-plot', 'data-means')).split(' ').map(Number);
    const sds = (await page.getAttribute('#group-plot', 'data-sds')).split(' ').map(Number);
    check(means.length === 2 && means[0] !== means[1] && sds.every((s) => s > 0) &&
          expected.every((e, i) => Math.abs(means[i] - e.mean) < 1e-9 && Math.abs(sds[i] - e.sd) < 1e-9),
          `grouped by rollout_seconds: two groups, their mean +- SD at iteration 0 those of the jobs' curves (${means.map((m, i) => m.toFixed(4) + ' +- ' + sds[i].toFixed(4)).join(', ')})`);
    const legend = await page.$$eval('#group-plot .u-legend .u-series', (rows) => rows.filter((r) => r.style.display !== 'none').map((r) => r.textContent));
    check(legend.some((t) => t.includes('rollout_seconds=2 (3)')) && legend.some((t) => t.includes('rollout_seconds=3 (3)')),
          'each group is named by its value and how many jobs it holds');
    await page.check('#group-fields input[value="seed"]');
    await page.waitForFunction(() => document.getElementById('group-plot').dataset.groups === '6');
    check(true, 'ticking seed too splits them into six');
    await page.uncheck('#group-fields input[value="seed"]');
    await page.waitForFunction(() => document.getElementById('group-plot').dataset.groups === '2');

    await page.selectOption('#scatter-field', 'rollout_seconds');
    await page.waitForFunction(() => !document.getElementById('scatter-plot').hidden);
    const points = (await page.getAttribute('#scatter-plot', 'data-points')).split(' ').map((p) => p.split(':').map(Number));
    const want = jobs.map((j) => [j.rollout_seconds, j.best]).sort((a, b) => a[0] - b[0]);
    check(points.length === 6 && want.every(([x, y]) => points.some(([px, py]) => px === x && Math.abs(py - y) < 1e-12)),
          'the scatter has a point per job: its rollout_seconds against its best mean reward, as the server has them');
    if (process.env.LOCOMOD_GROUPS_SCREENSHOT) {
      const box = await page.$('#group-plot');
      await box.evaluate((e) => e.scrollIntoView());
      await page.screenshot({ path: process.env.LOCOMOD_GROUPS_SCREENSHOT, fullPage: false });
    }

    const link = page.url();
    check(link.includes('group=rollout_seconds') && link.includes('scatter=rollout_seconds'), 'the grouping and scatter are in the address');
    const other = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const again = await other.newPage();
    await again.goto(link);
    await again.waitForFunction(() => document.getElementById('group-plot').dataset.groups === '2' &&
                                      (document.getElementById('scatter-plot').dataset.points || '').split(' ').length === 6);
    check(true, 'the link opens the same groups and scatter in a new browser');
    await other.close();
    check(errors.length === 0, `no script errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  });
} finally {
  server.child.kill('SIGTERM');
  rmSync(data, { recursive: true, force: true });
}
