// The dashboard's campaign graph and evaluation panel, against the API contract of the
// campaign and evaluation services (docs/server.md, Dashboard): a real `locomod serve` with a
// token serves the page and the jobs, and the browser answers /campaigns, /evals and their
// events with contract-shaped JSON, so the page is checked before (and apart from) the
// services themselves. Each answer checks that the page sent the token.
// LOCOMOD_PANELS_SCREENSHOT=<file.png> also saves a picture of the two panels.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';

import { check, env, skip, startServer, withBrowser } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const token = randomBytes(12).toString('hex');
const data = mkdtempSync(join(tmpdir(), 'locomod-panels-'));
const { child, url } = startServer(['--data', data, '--token', token, '--workers', '1']);
const base = await url;

const now = Date.now() / 1000;
const step = (id, kind, state, after, extra) => Object.assign({ id, kind, state, after, job: null, eval: null, error: '' }, extra);
const campaign = {
  id: 'c0ffee00c0ffee00', name: 'tiny chain', state: 'running', created: now, updated: now,
  steps: [
    step('base', 'job', 'done', [], { job: '00000000000000b1' }),
    step('obstacle', 'job', 'running', ['base'], { job: '00000000000000b2' }),
    step('wall-initial', 'derive', 'waiting', ['base']),
    step('check', 'eval', 'waiting', ['obstacle', 'wall-initial'], { eval: 'e0e0e0e0e0e0e0e0' }),
  ],
};
const evaluation = { id: 'e0e0e0e0e0e0e0e0', name: 'obstacle course', state: 'done', done: 6, total: 6, error: '',
                     created: now, updated: now, report: { html: '/evals/e0e0e0e0e0e0e0e0/report.html' } };
let unauthorised = 0;
let evaluateBody = null;

try {
  await withBrowser(async (browser) => {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const host = new URL(base).host;
    const answer = (route, body, type) => {
      if (route.request().headers().authorization !== `Bearer ${token}`) unauthorised++;
      return route.fulfill({ status: 200, contentType: type || 'application/json', body: typeof body === 'string' ? body : JSON.stringify(body) });
    };
    await context.route((url) => url.host !== host, (route) => route.abort());
    await context.route(`${base}/campaigns`, (route) => answer(route, { campaigns: [{ id: campaign.id, name: campaign.name,
      state: campaign.state, steps_done: 1, steps_total: 4, created: now, updated: now }] }));
    await context.route(`${base}/campaigns/${campaign.id}`, (route) => answer(route, streams >= 3 ? moved : campaign));
    await context.route(`${base}/evals`, (route) => answer(route, { evals: [evaluation] }));
    await context.route(`${base}/evals/${evaluation.id}/report.html`, (route) =>
      answer(route, '<!DOCTYPE html><title>report</title><h1>obstacle course report</h1>', 'text/html'));
    await context.route(`${base}/jobs/*/evaluate`, (route) => {
      evaluateBody = JSON.parse(route.request().postData());
      return answer(route, { id: 'e1e1e1e1e1e1e1e1' });
    });
    // The first stream ends at once; the second carries one campaign event (the obstacle step
    // done, the check running) and ends; from the third on the server's own stream, and the
    // snapshot shows the new state too, as a real service would by then.
    const moved = JSON.parse(JSON.stringify(campaign));
    moved.steps[1].state = 'done';
    moved.steps[3].state = 'running';
    let streams = 0, thirdStream = null;
    await context.route(`${base}/events`, (route) => {
      // As the server does: no stream without the token.
      if (route.request().headers().authorization !== `Bearer ${token}`) return route.fulfill({ status: 401, body: '{"error": "token"}' });
      ++streams;
      if (streams === 1) return answer(route, ': test\n\n', 'text/event-stream');
      if (streams === 2) return answer(route, `: test\n\nevent: campaign\ndata: ${JSON.stringify(moved)}\n\n`, 'text/event-stream');
      thirdStream = thirdStream || Date.now();
      return route.continue();
    });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    await page.goto(base + '/');
    await page.fill('#token', token);
    await page.click('#token-form button');
    await page.waitForSelector('#campaigns-section:not([hidden]) svg .node');

    const nodes = await page.$$eval('#campaign-graph .node', (gs) => gs.map((g) => [g.dataset.step, g.dataset.state, g.textContent]));
    check(nodes.length === 4, 'the campaign graph has a node per step');
    // Read before the second stream (2 s after the first ends) can bring the event.
    for (const s of campaign.steps) {
      const node = nodes.find((n) => n[0] === s.id);
      check(node && node[1] === s.state && node[2].includes(s.state), `step ${s.id} shows its state (${s.state})`);
    }
    check(nodes.find((n) => n[0] === 'wall-initial')[2].includes('derive'), 'a derived step shows its kind');
    const edges = await page.$$eval('#campaign-graph .edge', (es) => es.length);
    check(edges === 4, `one arrow per dependency (${edges})`);
    const x = async (id) => page.$eval(`#campaign-graph .node[data-step="${id}"]`, (g) => g.getBoundingClientRect().x);
    check(await x('base') < await x('obstacle') && await x('obstacle') < await x('check'),
          'steps stand right of the steps they wait for');

    // The campaign event from the next stream moves the graph on, with no reload.
    await page.waitForSelector('#campaign-graph .node[data-step="check"][data-state="running"]', { timeout: 10000 });
    const seen = Date.now();
    check(await page.$eval('#campaign-graph .node[data-step="obstacle"]', (g) => g.dataset.state) === 'done' &&
          (thirdStream === null || seen < thirdStream),
          'a campaign event updates each step\'s state on the graph (before any reload of the campaign)');

    if (process.env.LOCOMOD_PANELS_SCREENSHOT) {
      await page.waitForSelector('#evals-section:not([hidden])');
      await (await page.$('#campaigns-section')).screenshot({ path: process.env.LOCOMOD_PANELS_SCREENSHOT });
    }

    // The evaluation panel, its report opened with the token, and "evaluate this job".
    await page.waitForSelector('#evals-section:not([hidden]) button[data-report="html"]');
    const [report] = await Promise.all([context.waitForEvent('page'), page.click('#evals button[data-report="html"]')]);
    await report.waitForLoadState();
    check((await report.textContent('h1')) === 'obstacle course report', 'a done evaluation\'s report opens from the panel');
    await report.close();

    const submitted = await fetch(base + '/jobs', { method: 'POST', headers: { Authorization: `Bearer ${token}`, 'Content-Type': 'application/json' },
      body: JSON.stringify({ behaviour: 'base', iterations: 2, rollouts: 2, rollout_seconds: 1 }) }).then((r) => r.json());
    await page.click(`#jobs tr[data-job="${submitted.id}"] td:nth-child(2)`);
    await page.waitForSelector('#evaluate:not([hidden])');
    await page.fill('#eval-plan', 'plans/primitive_course.json');
    await page.click('#evaluate-job');
    await page.waitForFunction(() => document.getElementById('evaluate-message').textContent.includes('e1e1e1e1e1e1e1e1'));
    check(evaluateBody && evaluateBody.plan === 'plans/primitive_course.json', 'evaluate sends the plan named');

    check(unauthorised === 0, 'the page sent the token with every campaign and evaluation request');
    check(errors.length === 0, `no script errors${errors.length ? ': ' + errors.join('; ') : ''}`);
    await context.close();
  });
} finally {
  child.kill('SIGTERM');
  await new Promise((r) => (child.exitCode !== null ? r() : child.on('exit', r)));
  rmSync(data, { recursive: true, force: true });
}
