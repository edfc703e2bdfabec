// A replay at a stable address in the dashboard: a real `locomod serve` with a token and an
// evaluation that records one 2 s rollout. Its report, opened in the page (#report=ID), links the
// replay to the page's own address (#replay=ID/recordings/NAME.html); a click there shows the
// replay in the page, its 3-D view drawn; the time its cursor is moved to comes into the
// page's address (&t=), and that address opened in a new browser (a new context: the token
// given anew) shows the same replay at the same time. No page errors, no Content-Security-Policy
// refusals, nothing fetched from outside the server; close takes the replay out of the address.
// LOCOMOD_REPLAY_SCREENSHOT=<file.png> also saves the replay in the page there.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { randomBytes } from 'node:crypto';

import { check, env, skip, startServer, withBrowser, until, apiClient } from './browser.mjs';

if (!env.locomod) skip('LOCOMOD_BIN is not set (run through ctest)');

const token = randomBytes(12).toString('hex');
const data = mkdtempSync(join(tmpdir(), 'locomod-dashboard-replay-'));
const plan = { format: 'locomod.eval', version: 1, name: 'replay check', controller: 'weights/morf/base.json',
               cases: [{ name: 'flat', scene: 'obstacle', seconds: 2, seeds: [101], record: [101] }] };

/// A page that keeps its script errors and CSP refusals (said on its console, cut short: a
/// refused data: URL is megabytes), and every URL its frames asked for.
function watched(page) {
  const seen = { errors: [], requests: [] };
  page.on('pageerror', (e) => seen.errors.push(String(e).slice(0, 300)));
  page.on('console', (m) => { if (/Content Security Policy/.test(m.text())) seen.errors.push(m.text().slice(0, 300)); });
  page.on('request', (r) => seen.requests.push(r.url()));
  return seen;
}

/// Gives the token to a page that asks for it.
async function login(page) {
  await page.fill('#token', token);
  await page.click('#token-form button');
}

/// The replay frame's document once its 3-D view is drawn (or an error with what the page said).
async function replayFrame(page, seen) {
  const frame = await (await page.waitForSelector('#replay-frame[src^="blob:"]')).contentFrame();
  await frame.waitForSelector('#viewport canvas', { timeout: 60000 }).catch(async (e) => {
    const note = (await frame.textContent('#three-note')).trim().slice(0, 300);
    throw new Error(`no 3-D view in the replay frame (${note}; ${seen.errors.join('; ')}): ${e.message}`);
  });
  return frame;
}
const clock = async (frame) => Number((await frame.textContent('#clock')).split(' ')[0]);
/// The time the replay shows once it is `t` (s), polled for up to 20 s.
const clockAt = (frame, t) => until(`the replay at ${t} s`, async () => {
  const shown = await clock(frame);
  return Math.abs(shown - t) < 0.02 && String(shown);
}, 20);

const server = startServer(['--data', data, '--token', token, '--workers', '2']);
try {
  const base = await server.url;
  const api = apiClient(base, token);
  if ((await api('/evals')).status === 404) skip('this server has no evaluations (GET /evals answers 404)');
  const submitted = await api('/evals', { method: 'POST', body: JSON.stringify(plan) });
  check(submitted.status === 201, `the evaluation is submitted (${submitted.status} ${JSON.stringify(submitted.body)})`);
  const id = submitted.body.id;
  await until('the evaluation done', async () => (await api('/evals/' + id)).body.state === 'done', 120);
  const recording = (await api('/evals/' + id + '/report.json')).body.recordings[0];

  await withBrowser(async (browser) => {
    const context = await browser.newContext({ viewport: { width: 1200, height: 1000 } });
    const page = await context.newPage();
    const seen = watched(page);
    await page.goto(base + '/#report=' + id);
    await login(page);
    const report = await (await page.waitForSelector('#report-frame[src^="blob:"]')).contentFrame();
    const link = await report.waitForSelector(`a[data-replay="${recording.replay}"]`);
    const address = base + '/#replay=' + id + '/' + recording.replay;
    check((await link.getAttribute('href')) === address && (await link.getAttribute('target')) === '_top',
          `the report in the page links its replay to the page's address (${await link.getAttribute('href')})`);

    await link.click();
    await page.waitForFunction((a) => location.href === a, address);
    let frame = await replayFrame(page, seen);
    check(await page.isHidden('#report-section'), 'a click opens the replay in the page, in place of the report');
    check((await page.textContent('#replay-title')).includes(recording.replay.slice('recordings/'.length)),
          'the replay section names the recording');

    // The time cursor moved (a click at 60 % of the first plot): the page's address follows.
    const plotArea = frame.locator('#plots .u-over').first();
    const box = await plotArea.boundingBox();
    await plotArea.click({ position: { x: 0.6 * box.width, y: box.height / 2 } });
    const t = await clock(frame);
    check(t > 0.5, `the replay's cursor moved (to ${t} s)`);
    await page.waitForFunction((s) => location.hash.endsWith('&t=' + s), t.toFixed(2));
    const copied = page.url();
    check(copied === address + '&t=' + t.toFixed(2), `the replay's time is in the page's address (${copied.split('#')[1]})`);
    const shots = process.env.LOCOMOD_REPLAY_SCREENSHOT;
    if (shots) {
      await frame.evaluate(() => window.scrollTo(0, 0));  // the click scrolled the plot into view
      await page.locator('#replay-section').screenshot({ path: shots });
    }

    check((await page.getAttribute('#replay-report', 'href')) === '#report=' + id, 'the replay links its report in the page');

    // The copied address in a new browser: the same replay at the same time.
    const other = await (await browser.newContext({ viewport: { width: 1200, height: 1000 } })).newPage();
    const otherSeen = watched(other);
    await other.goto(copied);
    await login(other);
    frame = await replayFrame(other, otherSeen);
    // Polled: the replay opens at its time once its data is read, which a slow machine takes a while for.
    check(Math.abs((await clockAt(frame, t)) - t) < 0.02, `a copied replay link opened in a new browser shows the replay at ${await clock(frame)} s`);
    check((await frame.textContent('#clock')) === (await (await replayFrame(page, seen)).textContent('#clock')),
          'at the same frame as where it was copied');

    // An edited time in the address seeks the replay shown, the same page (no second fetch of it).
    const blob = await other.getAttribute('#replay-frame', 'data-blob');
    await other.evaluate(() => { location.hash = location.hash.replace(/&t=[0-9.]+/, '&t=1.00'); });
    check(Number(await clockAt(frame, 1)) === 1 && (await other.getAttribute('#replay-frame', 'data-blob')) === blob,
          'a time edited in the address seeks the replay shown (to 1 s), without fetching it again');
    await other.waitForFunction(() => location.hash.endsWith('&t=1.00'));

    await other.click('#replay-close');
    await other.waitForFunction(() => !location.hash.includes('replay=') && !location.hash.includes('t='));
    check(await other.isHidden('#replay-section'), 'closing the replay takes it and its time out of the address');

    // An address naming something else of the server is refused, naming the field, and not fetched.
    const asked = otherSeen.requests.length;
    await other.evaluate(() => { location.hash = '#replay=x/../../jobs'; });
    await other.waitForFunction(() => document.getElementById('failure').textContent.includes('#replay=x/../../jobs: not EVALID/recordings/NAME.html'));
    check(!otherSeen.requests.slice(asked).some((u) => u.endsWith('/jobs') || u.includes('recordings')) && await other.isHidden('#replay-section'),
          `a #replay= that is no recording is refused (${await other.textContent('#failure')})`);

    // The same report on its own (as `locomod eval` writes it, no server): its link is beside it.
    const alone = join(data, 'report.html');
    writeFileSync(alone, Buffer.from(await (await fetch(base + '/evals/' + id + '/report.html', { headers: { Authorization: `Bearer ${token}` } })).arrayBuffer()));
    const onDisk = await context.newPage();
    await onDisk.goto('file://' + alone);
    const relative = await onDisk.waitForSelector(`a[data-replay="${recording.replay}"]`);
    check((await relative.getAttribute('href')) === recording.replay && (await relative.getAttribute('target')) === null,
          `the report opened on its own links its replay beside it (${await relative.getAttribute('href')})`);

    // Back to the report from the replay: the report in place of the replay.
    await page.click('#replay-report');
    await (await page.waitForSelector('#report-frame[src^="blob:"]')).contentFrame().then((f) => f.waitForSelector('a[data-replay]'));
    check(await page.isHidden('#replay-section') && page.url() === base + '/#report=' + id, '"its report" shows the report in place of the replay');

    const errors = seen.errors.concat(otherSeen.errors);
    check(errors.length === 0, `no script errors or CSP refusals${errors.length ? ': ' + errors.join('; ') : ''}`);
    const outside = seen.requests.concat(otherSeen.requests).filter((u) => !/^(blob:|data:|about:)/.test(u) && !u.startsWith(base + '/'));
    check(outside.length === 0, `nothing fetched from outside the server${outside.length ? ': ' + outside.join(', ') : ''}`);
  });
} finally {
  server.child.kill('SIGTERM');
  rmSync(data, { recursive: true, force: true });
}
