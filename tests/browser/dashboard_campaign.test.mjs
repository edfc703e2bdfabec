// The dashboard's campaign graph with a real campaign: `locomod serve` runs a campaign of two
// short jobs, the second starting from the first one's weights, and the page must draw both
// steps and follow their states (and a job step's iterations) to done without a reload, and mark the two jobs in the job list
// as the campaign's; then deletes it from the page. Skipped on a server without campaigns (POST /campaigns answering 404).
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { check, env, skip, startServer, withBrowser } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const dir = mkdtempSync(join(tmpdir(), 'locomod-campaign-'));
const job = (iterations, seed) => ({ behaviour: 'base', iterations, rollouts: 4, rollout_seconds: 2, seed });
const campaign = {
  format: 'locomod.campaign', version: 1, name: 'dashboard chain',
  steps: [
    { id: 'first', job: job(80, 1) },  // long enough to be seen running on a loaded machine
    { id: 'second', job: job(10, 2), with: { initial: '@first' }, after: ['first'] },
  ],
};
const { child: server, url } = startServer(['--data', dir, '--workers', '2']);
try {
  const base = await url;
  if ((await fetch(base + '/campaigns')).status === 404) skip('this server has no campaigns (GET /campaigns answers 404)');

  await withBrowser(async (browser) => {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(base + '/');
    await page.waitForSelector('#connection.live');
    await page.evaluate(() => { window.notReloaded = true; });
    const answer = await fetch(base + '/campaigns', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(campaign) });
    const body = await answer.json();
    check(answer.status === 201, `the campaign is accepted (${answer.status} ${JSON.stringify(body)})`);

    const node = (id) => `#campaign-graph .node[data-step="${id}"]`;
    await page.waitForSelector(node('first'), { timeout: 10000 });
    check(await page.$$eval('#campaign-graph .node', (n) => n.length) === 2 &&
          await page.$$eval('#campaign-graph .edge', (e) => e.length) === 1, 'the graph has both steps and the arrow between them');
    // Every state and progress the two nodes showed, in order, recorded by the page as it draws
    // them: a loaded machine may let the test read the page only a few times while the steps run.
    await page.evaluate(() => {
      window.seen = { first: [], second: [] };
      const record = () => {
        for (const id of ['first', 'second']) {
          const g = document.querySelector(`#campaign-graph .node[data-step="${id}"]`);
          const s = g && g.dataset.state + ' ' + (g.dataset.progress || '');
          const list = window.seen[id];
          if (s && list[list.length - 1] !== s) list.push(s);
        }
      };
      record();
      new MutationObserver(record).observe(document.getElementById('campaign-graph'), { childList: true, subtree: true, attributes: true });
    });
    // Both done, not only the second: the two nodes' events may reach the page in either order.
    await page.waitForFunction(() => ['first', 'second'].every((id) => (window.seen[id].slice(-1)[0] || '').startsWith('done')),
                               null, { timeout: 45000 });
    const shown = await page.evaluate(() => window.seen);
    const states = (id) => shown[id].map((s) => s.split(' ')[0]).filter((s, i, a) => a[i - 1] !== s);
    const seen = { first: states('first'), second: states('second') }, progress = shown.first;
    check(seen.first.includes('running') && seen.first[seen.first.length - 1] === 'done',
          `the first step is shown running, then done (${seen.first.join(' → ')})`);
    check(['waiting', 'queued'].includes(seen.second[0]) && seen.second[seen.second.length - 1] === 'done',
          `the second step waits for the first, then is done (${seen.second.join(' → ')})`);
    // Every drawing while it ran showed a progress, and the last all 80.
    const running = progress.filter((p) => p.startsWith('running '));
    check(running.length > 0 && running.every((p) => /^running \d+\/80$/.test(p)) && progress[progress.length - 1] === 'done 80/80',
          `the first step's node shows its progress while it trains, then 80/80 (${progress.join(', ')})`);
    await page.waitForFunction(() => document.querySelector('#campaign-graph h3').textContent === 'dashboard chain — done',
                               null, { timeout: 10000 });
    check(true, 'the campaign is shown done');
    await page.waitForFunction(() => document.querySelectorAll('#jobs .campaign-step').length === 2, null, { timeout: 10000 });
    const steps = await page.$$eval('#jobs .campaign-step', (s) => s.map((x) => x.textContent).sort());
    check(JSON.stringify(steps) === JSON.stringify(['step first of dashboard chain', 'step second of dashboard chain']),
          `the job list marks each job with its campaign step (${steps.join(', ')})`);
    await page.selectOption('#filter-campaign', body.id);
    await page.waitForFunction(() => document.getElementById('jobs-count').textContent === '1–2 of 2');
    check(true, 'the campaign filter lists the campaign\'s jobs');
    page.once('dialog', (d) => d.accept());
    await page.click(`#campaigns button[data-delete="${body.id}"]`);
    await page.waitForFunction((id) => !document.querySelector(`#campaigns button[data-delete="${id}"]`), body.id, { timeout: 10000 });
    check((await fetch(`${base}/campaigns/${body.id}`)).status === 404, 'Delete removes the campaign, from the page and the server');
    check(await page.evaluate(() => window.notReloaded === true), 'all without a reload');
    check(errors.length === 0, `no script errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  });
} finally {
  server.kill('SIGTERM');
  await new Promise((r) => (server.exitCode !== null ? r() : server.on('exit', r)));
  rmSync(dir, { recursive: true, force: true });
}
