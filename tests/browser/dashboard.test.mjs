// The dashboard of `locomod serve`, used as a person would: a real server with a token and a
// real (small) training job, the page in headless chromium. Checks that the page asks for the
// token, lists the running job, its curve gains points without a reload, two jobs overlay in
// one plot, a bad job file shows each problem beside its field (checked by the server as it is
// edited: an unknown scene is never "ok"), cancel works, and that nothing
// is fetched from anywhere but the server. LOCOMOD_FORM_SCREENSHOT=<file.png> saves the submit form
// with one field checked ok and the unknown scene named. LOCOMOD_DASHBOARD_SCREENSHOT=<file.png> also saves
// the picture used in docs/server.md.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';

import { check, env, skip, startServer, withBrowser, until, apiClient } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const token = randomBytes(12).toString('hex');
const data = mkdtempSync(join(tmpdir(), 'locomod-dashboard-'));
// Small real jobs: the first as long as a job may be, so that it is still running when the test
// cancels it on any machine, the second short enough to finish while the test runs.
const job = { behaviour: 'base', iterations: 10000, rollouts: 4, rollout_seconds: 2, seed: 1 };
const short = { behaviour: 'base', iterations: 30, rollouts: 4, rollout_seconds: 2, seed: 2 };
const started = Date.now();

const serverArgs = () => ['--data', data, '--token', token, '--workers', '2'];

const server = startServer(serverArgs());
try {
  const base = await server.url;
  const host = new URL(base).host;
  const apiCall = apiClient(base, token);

  await withBrowser(async (browser) => {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 }, acceptDownloads: true });
    const foreign = [];
    await context.route('**/*', (route) => {
      const url = new URL(route.request().url());
      if (url.host === host) return route.continue();
      foreign.push(url.href);
      return route.abort();
    });
    const page = await context.newPage();
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(String(e)));

    // The page itself loads without the token, then asks for it.
    const response = await page.goto(base + '/');
    check(response.status() === 200, 'GET / answers the page without a token');
    await page.waitForSelector('#token-form:not([hidden])');
    check(await page.isHidden('#main'), 'the page shows no data before it has the token');
    await page.fill('#token', 'wrong');
    await page.click('#token-form button');
    await page.waitForFunction(() => document.getElementById('token-problem').textContent.includes('refused'));
    check(true, 'a wrong token is refused and asked for again');
    await page.fill('#token', token);
    await page.click('#token-form button');
    await page.waitForSelector('#main:not([hidden])');
    await page.waitForSelector('#connection.live');
    check(true, 'with the token the dashboard opens and its event stream is live');
    check(await page.evaluate(() => document.cookie === '' && !location.href.includes('?')),
          'the token is in no cookie and no URL');
    await page.evaluate(() => { window.notReloaded = true; });
    for (const [path, panel] of [['/campaigns', '#campaigns-section'], ['/evals', '#evals-section']]) {
      const status = (await fetch(base + path, { headers: { Authorization: `Bearer ${token}` } })).status;
      await page.waitForFunction(([sel, shown]) => document.querySelector(sel).hidden === !shown, [panel, status !== 404]);
      check(true, `the ${panel.slice(1)} panel is ${status === 404 ? 'hidden: the server has no ' + path : 'shown'}`);
    }

    // A job submitted through the page, as a person would paste it.
    await page.fill('#job-text', JSON.stringify(job));
    await page.click('#submit-job');
    const id = await until('the submitted job id', async () => {
      const m = /job (job-[0-9a-f]{16})/.exec(await page.textContent('#submit-message'));
      return m && m[1];
    }, 10);
    const row = `#jobs tr[data-job="${id}"]`;
    await page.waitForSelector(`${row}[data-state="running"]`, { timeout: 20000 });
    const rowText = await page.textContent(row);
    check(rowText.includes('running') && rowText.includes('base') && rowText.includes('morf'),
          'the job list shows the running job with its behaviour and robot');

    // Its curve gains points pushed by the server: no reload, no polling.
    const points = () => page.$eval('[data-plot="reward-plot"]', (e) => Number(e.dataset.points || 0));
    const first = await until('a first plotted point', async () => (await points()) >= 2 && points(), 30);
    const later = await until('more plotted points', async () => { const n = await points(); return n >= first + 3 && n; }, 30);
    check(later > first && await page.evaluate(() => window.notReloaded === true),
          `the curve grew from ${first} to ${later} points without a reload`);
    const progress = await page.textContent(`${row} td:nth-child(7)`);
    check(/\b([1-9]\d*)\/10000\b/.test(progress), `the job's progress shows in the list (${progress.trim()})`);
    const curve = (await apiCall(`/jobs/${id}/curve`)).body.curve;
    const terms = Object.keys(curve[0].terms).sort();
    const legend = await page.$$eval('[data-plot="terms-plot"] .u-legend .u-series th', (ths) => ths.map((t) => t.textContent.trim()));
    check(terms.length > 0 && terms.every((t) => legend.includes(t)),
          `the terms plot has every reward term of the curve (${terms.join(', ')})`);
    const resolved = await until('the resolved job', async () => {
      const text = await page.textContent('#resolved-job');
      return text.startsWith('{') && JSON.parse(text);
    }, 10);
    check(resolved.iterations === 10000 && resolved.robot === 'morf', 'the job\'s resolved definition is shown');

    // A second job overlaid on the first in one plot.
    const second = (await apiCall('/jobs', { method: 'POST', body: JSON.stringify(short) })).body.id;
    await page.waitForSelector(`#jobs tr[data-job="${second}"]`);
    await page.check(`${row} input[type=checkbox]`);
    await page.check(`#jobs tr[data-job="${second}"] input[type=checkbox]`);
    await until('two curves in the compare plot', async () => {
      const series = await page.$$eval('#compare-plot .u-legend .u-series th', (ths) => ths.map((t) => t.textContent));
      return series.filter((s) => s.includes(id.slice(0, 6)) || s.includes(second.slice(0, 6))).length === 2 &&
             Number(await page.$eval('#compare-plot', (e) => e.dataset.points)) > 0;
    }, 20);
    check(true, 'two jobs ticked are overlaid in one compare plot');

    if (process.env.LOCOMOD_DASHBOARD_SCREENSHOT) {
      await until('the second job done', async () => (await apiCall(`/jobs/${second}`)).body.state === 'done', 30);
      await page.waitForTimeout(300);
      // The job list and the selected job's two plots: what the README shows.
      await page.screenshot({ path: process.env.LOCOMOD_DASHBOARD_SCREENSHOT, fullPage: true, clip: { x: 0, y: 0, width: 1200, height: 1180 } });
      console.log(`saved ${process.env.LOCOMOD_DASHBOARD_SCREENSHOT}`);
    }

    // A bad job file: each of the server's problems beside the field it names.
    const bad = { behaviour: 'base', iterations: -3, rollouts: 'many', colour: 'blue' };
    const refused = await apiCall('/jobs', { method: 'POST', body: JSON.stringify(bad) });
    check(refused.status === 400 && refused.body.problems.length >= 3, 'the server refuses the bad job with its problems');
    await page.fill('#job-text', JSON.stringify(bad, null, 2));
    await page.click('#submit-job');
    await page.waitForSelector('#submit-fields:not([hidden]) tr.bad');
    for (const field of ['iterations', 'rollouts', 'colour']) {
      const problem = refused.body.problems.find((p) => p.startsWith(`field '${field}'`));
      const cell = await page.textContent(`#submit-fields tr.bad[data-field="${field}"] td.problem`);
      check(problem && cell.includes(problem.slice(`field '${field}': `.length)),
            `the problem of '${field}' shows beside it: ${cell}`);
    }
    check(await page.textContent('#submit-fields tr[data-field="behaviour"]:not(.bad) td:last-child') === 'ok',
          'a good field is not marked');

    // The form is checked by the server as it is edited (POST /jobs/check): a field reads "ok"
    // only once the server has checked that text, and an unknown scene is named beside the other
    // problems, never "ok", not even after they are fixed.
    await page.evaluate(() => {
      window.sceneVerdicts = [];
      new MutationObserver(() => {
        const cell = document.querySelector('#submit-fields tr[data-field="scene"] td:last-child');
        const v = cell && cell.textContent;
        if (v && window.sceneVerdicts[window.sceneVerdicts.length - 1] !== v) window.sceneVerdicts.push(v);
      }).observe(document.getElementById('submit-fields'), { childList: true, subtree: true, characterData: true });
    });
    const verdict = (field) => page.getAttribute(`#submit-fields tr[data-field="${field}"]`, 'data-verdict').catch(() => null);
    await page.fill('#job-text', JSON.stringify({ behaviour: 'base', iterations: -3, scene: 'no_such_scene' }));
    await until('both problems shown', async () => (await verdict('scene')) === 'bad' && (await verdict('iterations')) === 'bad', 10);
    check((await page.textContent('#submit-fields tr[data-field="scene"] td.problem')).includes('no_such_scene'),
          'an unknown scene is named beside the other field\'s problem, before any submit');
    await page.fill('#job-text', JSON.stringify({ behaviour: 'base', iterations: 3, scene: 'no_such_scene' }));
    await until('the fixed field ok', async () => (await verdict('iterations')) === 'ok', 10);
    check(await verdict('scene') === 'bad', 'with the other field fixed the scene is still the problem');
    if (process.env.LOCOMOD_FORM_SCREENSHOT) {
      await (await page.$('#submit-section')).screenshot({ path: process.env.LOCOMOD_FORM_SCREENSHOT });
      console.log(`saved ${process.env.LOCOMOD_FORM_SCREENSHOT}`);
    }
    await page.click('#submit-job');
    await page.waitForFunction(() => document.getElementById('submit-message').textContent.includes('invalid job'));
    await until('the refused file checked', async () => (await verdict('scene')) === 'bad', 10);
    const seen = await page.evaluate(() => window.sceneVerdicts);
    check(seen.length > 0 && !seen.includes('ok'), `the unknown scene was never shown "ok" (${seen.join(' → ')})`);
    await page.fill('#job-text', JSON.stringify({ behaviour: 'base', iterations: 3, scene: 'obstacle' }));
    await until('a known scene checked', async () => (await verdict('scene')) === 'ok', 10);
    const known = await page.evaluate(() => window.sceneVerdicts);
    check(known[known.length - 2] === 'checking…', `a known scene reads "ok" once the server checked it (${known.slice(-2).join(' → ')})`);
    await page.fill('#job-text', '');

    // Cancel from the job's panel.
    await page.click(`${row} td:nth-child(2)`);
    await page.waitForFunction((jobId) => document.getElementById('job-title').textContent.includes(jobId), id);
    await page.click('#cancel-job');
    await page.waitForSelector(`${row}[data-state="cancelled"]`, { timeout: 15000 });
    check((await apiCall(`/jobs/${id}`)).body.state === 'cancelled', 'cancel works: the job is cancelled, on the page and the server');
    await page.waitForSelector(`#jobs tr[data-job="${second}"][data-state="done"]`, { timeout: 30000 });
    check(true, 'the short job turns done on the page by itself');

    // Its weights download as the server has them, then it is deleted.
    await page.click(`#jobs tr[data-job="${second}"] td:nth-child(2)`);
    await page.waitForFunction((jobId) => document.getElementById('job-title').textContent.includes(jobId), second);
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-weights="best_mean"]')]);
    const saved = JSON.parse(await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString()));
    const served = await (await fetch(`${base}/jobs/${second}/weights/best_mean`, { headers: { Authorization: `Bearer ${token}` } })).json();
    check(JSON.stringify(saved) === JSON.stringify(served) && saved.weights.length === 60,
          `"best mean" downloads the job's best_mean weights (${download.suggestedFilename()})`);
    page.once('dialog', (d) => d.accept());
    await page.click('#delete-job');
    await page.waitForSelector(`#jobs tr[data-job="${second}"]`, { state: 'detached' });
    check((await apiCall(`/jobs/${second}`)).status === 404, 'Delete removes the job, from the page and the server');

    // The token is asked for once per tab: a reload keeps it (sessionStorage), a new tab asks again.
    await page.reload();
    await page.waitForSelector('#main:not([hidden])');
    check(await page.isHidden('#token-form'), 'after a reload the tab still has its token');
    const other = await context.newPage();
    await other.goto(base + '/');
    await other.waitForSelector('#token-form:not([hidden])');
    check(true, 'a new tab asks for the token again');

    check(pageErrors.length === 0, `no script errors on the page${pageErrors.length ? ': ' + pageErrors.join('; ') : ''}`);
    check(foreign.length === 0, `nothing was requested from another host${foreign.length ? ': ' + foreign.join(', ') : ''}`);
    await context.close();
  });
} finally {
  const stopping = Date.now();
  server.child.kill('SIGTERM');
  await new Promise((r) => (server.child.exitCode !== null ? r() : server.child.on('exit', r)));
  console.log(`server stopped in ${Date.now() - stopping} ms; test took ${((Date.now() - started) / 1000).toFixed(1)} s`);
  rmSync(data, { recursive: true, force: true });
}
