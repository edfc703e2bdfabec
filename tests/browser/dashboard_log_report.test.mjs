// A job's log and the report of its evaluation, in the dashboard: a real `locomod serve` with a
// token, one tiny real job and a tiny evaluation of its weights ("Evaluate" through the API, as
// the page's button sends it). Checks that the job's Log shows what the server said about it
// (submitted, training, each iteration, done) as GET /jobs/{id}/log has it, that a line the
// server adds while the log is shown appears without a reload, and that the report opened from
// the Evaluations panel names the job whose weights it evaluated, with a link to it.
// A report also has a stable address, #report=ID, that opens it in the page of any browser with the token.
// LOCOMOD_LOG_REPORT_SCREENSHOTS=<folder> also saves job-log.png and report-weights.png there.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';

import { check, env, skip, startServer, withBrowser, until, apiClient } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const token = randomBytes(12).toString('hex');
const data = mkdtempSync(join(tmpdir(), 'locomod-log-report-'));
const job = { behaviour: 'base', iterations: 3, rollouts: 2, rollout_seconds: 0.5, seed: 5, name: 'tiny-for-report' };
const shots = process.env.LOCOMOD_LOG_REPORT_SCREENSHOTS;
const plan = { format: 'locomod.eval', version: 1, name: 'tiny check', controller: 'weights/morf/base.json',
               cases: [{ name: 'flat', scene: 'obstacle', seconds: 0.5, seeds: [101] }] };

const server = startServer(['--data', data, '--token', token, '--workers', '2']);
try {
  const base = await server.url;
  const api = apiClient(base, token);
  if ((await api('/evals')).status === 404) skip('this server has no evaluations (GET /evals answers 404)');
  const id = (await api('/jobs', { method: 'POST', body: JSON.stringify(job) })).body.id;
  await until('the job done', async () => (await api('/jobs/' + id)).body.state === 'done', 60);
  const evaluation = await api('/jobs/' + id + '/evaluate', { method: 'POST', body: JSON.stringify({ plan }) });
  check(evaluation.status === 201, `the job's weights are evaluated (${evaluation.status} ${JSON.stringify(evaluation.body)})`);
  await until('the evaluation done', async () => (await api('/evals/' + evaluation.body.id)).body.state === 'done', 60);

  await withBrowser(async (browser) => {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(base + '/#job=' + id);
    await page.fill('#token', token);
    await page.click('#token-form button');
    await page.waitForSelector('#connection.live');

    // The log: the server's lines, in order.
    await page.click('#log summary');
    const logText = () => page.textContent('#job-log');
    await until('the log shown', async () => (await logText()).includes('done after 3 iterations'), 20);
    const served = (await api('/jobs/' + id + '/log')).body.lines;
    const shown = await page.$$eval('#job-log span', (spans) => spans.map((s) => s.textContent));
    check(shown.length === served.length && served.every((l, i) => shown[i].endsWith(l.text + '\n')),
          `the log shows the server's ${served.length} lines in order (${served.map((l) => l.text.split(':')[0]).join(', ')})`);
    check(served[0].text.startsWith('submitted: base on morf, 3 iterations of 2 rollouts') &&
          served.some((l) => l.text.startsWith('iteration 3/3: reward mean')), 'it says how the job was submitted and each iteration');
    check((await page.textContent('#log-count')).includes(`${served.length} lines`), 'the summary counts the lines');
    if (shots) await (await page.$('#log')).screenshot({ path: join(shots, 'job-log.png') });
    // A line added now (a cancel asked of a finished job adds none, so another run: Retry).
    await page.click('#retry-job');
    const again = await until('the retried job selected', async () => {
      const m = /submitted again as (job-[0-9a-f]{16})/.exec(await page.textContent('#job-message'));
      return m && m[1];
    }, 20);
    await until('the new job\'s lines arriving live', async () => (await logText()).includes('done after 3 iterations') &&
                (await page.$$eval('#job-log span', (s) => s.length)) >= 6, 60);
    check(await page.evaluate((j) => location.hash.includes('job=' + j), again), 'the retried job\'s log fills in as it trains');

    // The report, opened from the panel, names the job whose weights it ran.
    await page.waitForSelector(`#evals button[data-report="html"]`);
    const [report] = await Promise.all([context.waitForEvent('page'), page.click('#evals button[data-report="html"]')]);
    await report.waitForLoadState();
    const link = await report.waitForSelector(`#report table a[data-job="${id}"]`);
    const row = await link.evaluate((a) => a.closest('tr').textContent);
    check(row.includes('replaced by job tiny-for-report ' + id), `the report's controller row names the job (${row})`);
    const href = await link.getAttribute('href');
    check(href === base + '/#job=' + id, `and links to it in the dashboard (${href})`);
    if (shots) await (await link.evaluateHandle((a) => a.closest('table'))).screenshot({ path: join(shots, 'report-weights.png') });
    await report.close();

    // The report at a stable address: the panel's link is the page's own (#report=ID), and
    // opened in a new browser (a new context: no token yet) it asks for the token and shows it.
    const reportHref = await page.getAttribute(`#evals a[data-report-link="${evaluation.body.id}"]`, 'href');
    check(reportHref === "#report=" + evaluation.body.id, `the panel links the report at a stable address (${reportHref})`);
    const other = await (await browser.newContext({ viewport: { width: 1200, height: 900 } })).newPage();
    await other.goto(base + "/" + reportHref);
    await other.fill('#token', token);
    await other.click('#token-form button');
    const frame = await (await other.waitForSelector('#report-frame[src^="blob:"]')).contentFrame();
    await frame.waitForSelector(`#report table a[data-job="${id}"]`);
    check(await other.isVisible('#report-section'), 'a copied report link opened in a new browser shows the report');
    await other.click('#report-close');
    check(await other.isHidden('#report-section') && !(await other.evaluate(() => location.hash.includes('report='))),
          'closing it takes it out of the address');
    check(errors.length === 0, `no script errors${errors.length ? ': ' + errors.join('; ') : ''}`);
  });
} finally {
  server.child.kill('SIGTERM');
  rmSync(data, { recursive: true, force: true });
}
