// The dashboard with many jobs, used as a researcher would: a real `locomod serve` with a token
// and 45 tiny real jobs. Checks that the list is one page (15) of the newest jobs with their
// count, that a click on a header sorts it (on the server), that the search and filters narrow
// it and the pager moves through it, that the selected job's curves are near the top, that a
// link copied from the address opens the same view (job, comparison, filters, sort, smoothing)
// in a new browser, that the curve's CSV equals GET /jobs/{id}/curve, that the iteration axis
// has whole ticks and the reward axis no two labels alike, that a drag zooms every plot alike
// until Reset and a plot saves as a PNG, that the parameters table marks the fields two jobs
// differ in, that notes and tags are saved and filter the list, that Clone and Retry reuse a
// job's file, that no request 404s (the favicon), and that at a phone's width (390 px) nothing
// is wider than the screen.
// LOCOMOD_WORKBENCH_SCREENSHOTS=<folder> also saves workbench.png and workbench-phone.png there.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';

import { check, env, skip, startServer, withBrowser, until, apiClient } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const token = randomBytes(12).toString('hex');
const data = mkdtempSync(join(tmpdir(), 'locomod-workbench-'));
const jobCount = 45;
const tiny = (i) => ({ behaviour: 'base', iterations: 3, rollouts: 2, rollout_seconds: 0.5, seed: i,
                       name: (i % 3 === 0 ? 'other-' : 'sweep-') + String(i).padStart(2, '0') });
const shots = process.env.LOCOMOD_WORKBENCH_SCREENSHOTS;

const server = startServer(['--data', data, '--token', token, '--workers', '2']);
try {
  const base = await server.url;
  const api = apiClient(base, token);
  const ids = [];
  for (let i = 0; i < jobCount; ++i) ids.push((await api('/jobs', { method: 'POST', body: JSON.stringify(tiny(i)) })).body.id);
  await until('every job done', async () => (await api('/jobs?state=done&limit=1')).body.total === jobCount, 120);
  check(true, `${jobCount} jobs trained`);

  await withBrowser(async (browser) => {
    const missing = [];
    const open = async (url, viewport) => {
      const context = await browser.newContext({ viewport, acceptDownloads: true });
      const page = await context.newPage();
      page.errors = [];
      page.on('pageerror', (e) => page.errors.push(String(e)));
      page.on('response', (r) => { if (r.status() === 404) missing.push(r.url()); });
      page.on('request', (r) => { if (new URL(r.url()).pathname === '/favicon.ico') missing.push(r.url()); });
      await page.goto(url);
      await page.fill('#token', token);
      await page.click('#token-form button');
      await page.waitForSelector('#connection.live');
      return { context, page };
    };
    const rowIds = (page) => page.$$eval('#jobs tbody tr', (trs) => trs.map((t) => t.dataset.job));
    const rowNames = (page) => page.$$eval('#jobs tbody tr td:nth-child(2)', (tds) => tds.map((t) => t.textContent));
    const settled = (page, count) => page.waitForFunction((c) => document.getElementById('jobs-count').textContent.endsWith('of ' + c), count);

    const { context, page } = await open(base + '/', { width: 1200, height: 900 });
    await settled(page, jobCount);
    const first = await rowIds(page);
    check(first.length === 15 && first[0] === ids[jobCount - 1] && first[14] === ids[jobCount - 15],
          'the list is a page of 15, newest first');
    check(await page.textContent('#jobs-count') === `1–15 of ${jobCount}`, 'the list says which of how many it shows');
    await page.waitForFunction((id) => document.getElementById('job-title').textContent.includes(id), ids[jobCount - 1]);
    const plotTop = await page.$eval('[data-plot="reward-plot"]', (e) => e.getBoundingClientRect().top + window.scrollY);
    check(plotTop < 900, `the newest job is selected and its curves start ${Math.round(plotTop)} px down the page, on the first screen`);

    // Sort by a click on a header; a second click turns it round.
    await page.click('#jobs th[data-sort="name"]');
    await page.waitForFunction(() => location.hash.includes('sort=name'));
    await until('the list sorted by name', async () => {
      const names = await rowNames(page);
      return names.length === 15 && names[0] === 'other-00' && names.every((n, i) => !i || names[i - 1] <= n);
    }, 10);
    check(true, 'a click on "name" sorts the list A to Z on the server');
    await page.click('#jobs th[data-sort="name"]');
    await until('the list sorted by name, Z to A', async () => (await rowNames(page))[0] === 'sweep-44', 10);
    check(await page.getAttribute('#jobs th[data-sort="name"]', 'aria-sort') === 'descending', 'a second click sorts Z to A');

    // Search, the pager, a state filter.
    await page.fill('#job-search', 'other');
    await settled(page, 15);
    check((await rowNames(page)).every((n) => n.startsWith('other-')), 'the search keeps the matching jobs (15 of them)');
    await page.fill('#job-search', 'sweep');
    await settled(page, 30);
    await page.click('#page-next');
    await page.waitForFunction(() => document.getElementById('jobs-count').textContent === '16–30 of 30');
    check((await rowIds(page)).length === 15, 'the next page holds the other 15 of 30');
    await page.selectOption('#filter-state', 'failed');
    await page.waitForSelector('#no-jobs:not([hidden])');
    check((await page.textContent('#no-jobs')).includes('No job matches'), 'a filter with no match says so');
    await page.selectOption('#filter-state', 'done');
    await settled(page, 30);

    // Select a job, compare two, smooth: all in the address.
    const shownIds = await rowIds(page);
    const [pick, other] = [shownIds[0], shownIds[1]];
    await page.click(`#jobs tr[data-job="${pick}"] td:nth-child(2)`);
    await page.check(`#jobs tr[data-job="${pick}"] input[type=checkbox]`);
    await page.check(`#jobs tr[data-job="${other}"] input[type=checkbox]`);
    await page.selectOption('#smoothing', '0.9');
    await page.waitForFunction(([a, b]) => location.hash.includes('job=' + a) && location.hash.includes(b) && location.hash.includes('smooth=0.9'),
                               [pick, other]);
    await page.waitForSelector('#params-table tr.differs[data-field="seed"]');
    const differing = await page.$$eval('#params-table tr[data-field]', (trs) => trs.map((t) => t.dataset.field));
    check(differing.includes('seed') && differing.includes('name') && !differing.includes('rollouts'),
          `the parameters table shows the fields the two jobs differ in (${differing.join(', ')})`);
    await page.uncheck('#params-differ');
    await page.waitForSelector('#params-table tr[data-field="rollouts"]:not(.differs)');
    check(true, 'all fields on request, the same ones unmarked');
    await page.check('#params-differ');
    const link = page.url();
    check(!link.includes('?') && !link.includes(token), `the view is in the address, without the token (${link.slice(base.length)})`);

    // The curve as CSV, as the server has it.
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
    const csv = (await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString())).trim().split('\n');
    const curve = (await api(`/jobs/${pick}/curve`)).body.curve;
    const head = csv[0].split(',');
    const value = (p, column) => (column.includes('.') ? p.terms[column.split('.')[0]][column.split('.')[1]] : p[column]);
    const same = csv.length === curve.length + 1 && curve.every((p, i) => csv[i + 1].split(',').every((cell, k) =>
      (value(p, head[k]) === null ? cell === '' : Number(cell) === value(p, head[k]))));
    check(same && head.length > 7, `the curve's CSV equals GET /jobs/{id}/curve (${curve.length} rows, ${head.length} columns)`);
    const ticks = (await page.$eval('[data-plot="reward-plot"]', (e) => e.dataset.ticks || '')).split(' ').filter(Boolean);
    check(ticks.length > 0 && ticks.every((t) => /^\d+$/.test(t)), `the iteration axis has whole ticks only (${ticks.join(' ')})`);
    const labels = (await page.$eval('[data-plot="reward-plot"]', (e) => e.dataset.valueLabels || '')).split(' ').filter(Boolean);
    check(labels.length > 1 && new Set(labels).size === labels.length, `no two reward labels read the same (${labels.join(' ')})`);
    // A drag across one plot zooms both of the job's plots to those iterations; Reset shows all.
    const over = await page.$('[data-plot="reward-plot"] .u-over');
    const area = await over.boundingBox();
    await page.mouse.move(area.x + area.width * 0.1, area.y + area.height / 2);
    await page.mouse.down();
    await page.mouse.move(area.x + area.width * 0.6, area.y + area.height / 2, { steps: 5 });
    await page.mouse.up();
    const zoom = (plot) => page.$eval(`[data-plot="${plot}"]`, (e) => e.dataset.zoom || '');
    await page.waitForFunction(() => document.querySelector('[data-plot="terms-plot"]').dataset.zoom);
    const [rz, tz] = [await zoom('reward-plot'), await zoom('terms-plot')];
    check(rz && rz === tz && Number(rz.split(' ')[1]) < 2, `a drag on the reward plot zooms the terms plot the same (${rz})`);
    await page.click('#reset-zoom');
    check(!(await zoom('reward-plot')) && !(await zoom('terms-plot')), 'Reset zoom shows every iteration again');
    const [png] = await Promise.all([page.waitForEvent('download'), page.click('[data-plot="reward-plot"] button.png')]);
    const bytes = Buffer.concat(await (await png.createReadStream()).toArray());
    check(bytes.subarray(1, 4).toString() === 'PNG' && bytes.length > 1000, `a plot saves itself as a PNG (${png.suggestedFilename()}, ${bytes.length} bytes)`);
    if (shots) await page.screenshot({ path: join(shots, 'workbench.png'), clip: { x: 0, y: 0, width: 1200, height: 1300 }, fullPage: true });

    // The copied link in a new browser (its own storage): the same view.
    const second = await open(link, { width: 1200, height: 900 });
    const view = second.page;
    await view.waitForFunction((id) => document.getElementById('job-title').textContent.includes(id), pick);
    await settled(view, 30);
    check(JSON.stringify(await rowIds(view)) === JSON.stringify(await rowIds(page)), 'the link shows the same page of jobs');
    check(await view.inputValue('#job-search') === 'sweep' && await view.inputValue('#filter-state') === 'done' &&
          await view.inputValue('#smoothing') === '0.9', 'the link keeps the search, the filter and the smoothing');
    check(await view.getAttribute('#jobs th[data-sort="name"]', 'aria-sort') === 'descending', 'the link keeps the sort');
    await until('both jobs in the compare plot', async () => {
      const series = await view.$$eval('#compare-plot .u-legend .u-series th', (ths) => ths.map((t) => t.textContent));
      return series.filter((s) => s.includes(pick.slice(0, 6)) || s.includes(other.slice(0, 6))).length === 2;
    }, 10);
    check(true, 'the link keeps the comparison');
    await second.context.close();

    // Notes and tags: saved on the server, shown in the list, a filter.
    await page.click('#notes summary');
    await page.fill('#job-notes', 'noise too high?');
    await page.fill('#job-tags', 'baseline, keep');
    await page.click('#save-notes');
    await page.waitForFunction(() => document.getElementById('notes-message').textContent === 'saved');
    const saved = (await api(`/jobs/${pick}`)).body;
    check(saved.notes === 'noise too high?' && JSON.stringify(saved.tags) === '["baseline","keep"]', 'notes and tags are saved on the server');
    await page.waitForFunction((id) => document.querySelector(`#jobs tr[data-job="${id}"] .tag`), pick);
    await page.fill('#filter-tag', 'keep');
    await settled(page, 1);
    check(JSON.stringify(await rowIds(page)) === JSON.stringify([pick]), 'the tag filter finds the tagged job');
    // Clone puts its file in the form; Retry submits it again as a new job.
    await page.click('#clone-job');
    const cloned = JSON.parse(await page.inputValue('#job-text'));
    check(JSON.stringify(cloned) === JSON.stringify((await api(`/jobs/${pick}/job`)).body.submitted), 'Clone puts the job file, as submitted, in the form');
    await page.click('#retry-job');
    const again = await until('the retried job', async () => {
      const m = /submitted again as (job-[0-9a-f]{16})/.exec(await page.textContent('#job-message'));
      return m && m[1];
    }, 10);
    check(JSON.stringify((await api(`/jobs/${again}/job`)).body.submitted) === JSON.stringify(cloned), `Retry submits the same file as a new job (${again})`);
    check(page.errors.length === 0 && view.errors.length === 0, `no script errors${page.errors.concat(view.errors).map((e) => ": " + e).join(";")}`);
    await context.close();

    // A phone: nothing wider than the screen (tables scroll inside their box).
    const phone = await open(base + '/#job=' + pick, { width: 390, height: 844 });
    await phone.page.waitForFunction((id) => document.getElementById('job-title').textContent.includes(id), pick);
    await phone.page.waitForSelector('[data-plot="reward-plot"] canvas');
    const wide = await phone.page.evaluate(() => {
      const inScroller = (e) => {
        for (let p = e.parentElement; p; p = p.parentElement)
          if (['auto', 'scroll'].includes(getComputedStyle(p).overflowX) && p !== document.documentElement) return true;
        return false;
      };
      return Array.from(document.querySelectorAll('body *')).filter((e) => {
        const r = e.getBoundingClientRect();
        return r.width > 0 && (r.right > innerWidth + 0.5 || r.left < -0.5) && !inScroller(e);
      }).map((e) => e.tagName + (e.id ? '#' + e.id : '') + ' ' + Math.round(e.getBoundingClientRect().right));
    });
    const scroll = await phone.page.evaluate(() => document.documentElement.scrollWidth);
    check(wide.length === 0 && scroll <= 390, `at 390 px nothing is wider than the screen (page ${scroll} px${wide.length ? '; ' + wide.slice(0, 8).join(', ') : ''})`);
    check(await phone.page.$eval('meta[name=viewport]', (m) => m.content).then((c) => c.includes('width=device-width')), 'the page has a viewport meta');
    if (shots) await phone.page.screenshot({ path: join(shots, 'workbench-phone.png') });
    await phone.context.close();
    check(missing.length === 0, `no request answered 404, no favicon.ico asked for${missing.length ? ': ' + missing.join(', ') : ''}`);
  });
} finally {
  server.child.kill('SIGTERM');
  await new Promise((r) => (server.child.exitCode !== null ? r() : server.child.on('exit', r)));
  rmSync(data, { recursive: true, force: true });
}
