// The replay page (`locomod view`) of a 3 s recording, in chromium: the 3-D view draws a ground
// grid (found in the pixels, not in the DOM) that moves as the camera follows the body, and the
// plots' time cursor seeks the replay and follows it, by click and drag, the slider and play.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { check, env, withBrowser } from './browser.mjs';

const seconds = 3;

/// A recording of the primitive course's first seconds and its replay page, made with the tree
/// under test (LOCOMOD_HOME: its weights, scenes and web folder).
function makeReplay(dir) {
  const run = (args) => execFileSync(env.locomod, args, { env: { ...process.env, LOCOMOD_HOME: env.source } });
  run(['rollout', '--scene', 'primitive_course', '--controller', join(env.source, 'weights/morf/primitive.json'),
       '--seconds', String(seconds), '--seed', '101', '--record', join(dir, 'run.json')]);
  run(['view', join(dir, 'run.json'), '--out', join(dir, 'run.html')]);
  return join(dir, 'run.html');
}

/// The RGBA pixels of an element as drawn on screen (the browser decodes its own screenshot).
async function pixels(page, locator) {
  const png = (await locator.screenshot()).toString('base64');
  const im = await page.evaluate(async (data) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + data;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const rgba = g.getImageData(0, 0, img.width, img.height).data;
    let binary = '';
    for (let i = 0; i < rgba.length; i += 0x8000) binary += String.fromCharCode(...rgba.subarray(i, i + 0x8000));
    return { width: img.width, height: img.height, rgba: btoa(binary) };
  }, png);
  return { width: im.width, height: im.height, rgba: Buffer.from(im.rgba, 'base64') };
}

/// Where the pointer goes for `fraction` of the way across a plot (scrolled into view first:
/// screenshots scroll the page).
async function pointAt(locator, fraction, dy) {
  await locator.scrollIntoViewIfNeeded();
  const box = await locator.boundingBox();
  return [box.x + fraction * box.width, box.y + (dy === undefined ? box.height / 2 : dy)];
}

const luminance = (im, x, y) => {
  const i = 4 * (y * im.width + x);
  return 0.3 * im.rgba[i] + 0.59 * im.rgba[i + 1] + 0.11 * im.rgba[i + 2];
};

/// Runs of pixels along row y darker than the row's median by `contrast`: the grid lines it crosses.
function darkRuns(im, y, contrast) {
  const row = Array.from({ length: im.width }, (_, x) => luminance(im, x, y));
  const median = [...row].sort((a, b) => a - b)[Math.floor(row.length / 2)];
  let runs = 0;
  row.forEach((v, x) => { if (v < median - contrast && !(x > 0 && row[x - 1] < median - contrast)) ++runs; });
  return runs;
}

/// The x (as a fraction of the width) of the time cursor in a plot: the columns dark from top to bottom.
function cursorAt(im) {
  const columns = [];
  for (let x = 0; x < im.width; ++x) {
    let dark = 0;
    for (let y = 0; y < im.height; ++y) if (luminance(im, x, y) < 80) ++dark;
    if (dark > 0.9 * im.height) columns.push(x);
  }
  return columns.length ? columns.reduce((a, b) => a + b) / columns.length / im.width : null;
}

const shownTime = async (page) => Number((await page.textContent('#clock')).split(' ')[0]);

/// Moves the time slider (one step a frame) to the frame `fraction` of the way through.
async function slide(page, fraction) {
  const frames = Number(await page.getAttribute('#time', 'max'));
  await page.fill('#time', String(Math.round(fraction * frames)));
}

await withBrowser(async (browser) => {
  const dir = mkdtempSync(join(tmpdir(), 'locomod-replay-'));
  try {
    const page = await browser.newPage({ viewport: { width: 1100, height: 900 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto('file://' + makeReplay(dir) + '#t=0.5');
    await page.waitForSelector('#viewport canvas');
    await page.waitForTimeout(500);  // a frame or two for the first render
    const canvas = page.locator('#viewport canvas');

    // The lower third of the view is ground in front of the robot: every row of it crosses lines.
    const view = await pixels(page, canvas);
    const rows = [];
    for (let y = Math.floor((2 * view.height) / 3); y < view.height - 2; y += 4) rows.push(darkRuns(view, y, 15));
    const crossed = rows.filter((n) => n >= 3).length;
    check(crossed >= 0.9 * rows.length,
          `ground grid drawn: ${crossed} of ${rows.length} rows of the lower view cross 3 or more lines (${Math.min(...rows)}-${Math.max(...rows)})`);

    // The camera follows the body: 2 s later the ground under it has moved on screen.
    await slide(page, 2.5 / seconds);
    await page.waitForTimeout(300);
    const later = await pixels(page, canvas);
    let changed = 0;
    for (let y = Math.floor((2 * view.height) / 3); y < view.height; ++y)
      for (let x = 0; x < view.width; ++x) if (Math.abs(luminance(view, x, y) - luminance(later, x, y)) > 15) ++changed;
    check(changed > 0.02 * view.width * (view.height / 3), `the ground moves with the body (${changed} pixels of the lower view changed)`);

    // Seeking from a plot: a click at 25 % of the first plot's width shows 25 % of the run.
    const plotArea = page.locator('#plots .u-over').first();
    const maxT = Number((await page.textContent('#clock')).split('/ ')[1].split(' ')[0]);
    await page.mouse.click(...(await pointAt(plotArea, 0.25)));
    check(Math.abs((await shownTime(page)) - 0.25 * maxT) < 0.05, `a click in a plot seeks to ${(0.25 * maxT).toFixed(2)} s (shows ${await shownTime(page)} s)`);
    check(Math.abs(cursorAt(await pixels(page, plotArea)) - 0.25) < 0.01, 'the cursor line is where the plot was clicked');
    const contributions = await pixels(page, page.locator('#plots .u-over').last());
    check(Math.abs(cursorAt(contributions) - 0.25) < 0.01, 'the other plots show the same time');

    // A drag seeks all the way: the replay ends where the pointer was let go.
    await page.mouse.move(...(await pointAt(plotArea, 0.2, 20)));
    await page.mouse.down();
    await page.mouse.move(...(await pointAt(plotArea, 0.9, 20)), { steps: 6 });
    await page.mouse.up();
    check(Math.abs((await shownTime(page)) - 0.9 * maxT) < 0.05, `a drag seeks to where it ends (${await shownTime(page)} s)`);
    check(Math.abs(cursorAt(await pixels(page, plotArea)) - 0.9) < 0.01, 'and the cursor line went with it');
    // The time is in the address: the same link opened anew shows the same moment.
    await page.waitForFunction((t) => location.hash === '#t=' + t, (await shownTime(page)).toFixed(2));
    const linked = await browser.newPage({ viewport: { width: 1100, height: 900 } });
    await linked.goto(page.url());
    check(Math.abs((await shownTime(linked)) - (await shownTime(page))) < 0.02,
          `the replay's time is in its URL (${page.url().split('#')[1]}) and a link opens there`);
    await linked.close();
    await page.selectOption('#plots select', '2');
    check(Math.abs(cursorAt(await pixels(page, plotArea)) - 0.9) < 0.01, "another leg's plots show the cursor where it was");

    // The slider and play move the cursor too.
    await slide(page, 0.5);
    check(Math.abs(cursorAt(await pixels(page, plotArea)) - 0.5) < 0.01, 'the time slider moves the cursor line');
    // At a quarter of real time the rest of the run lasts longer than the clicks take.
    await page.selectOption('#speed', '0.25');
    await page.click('#play');
    await page.waitForFunction((t0) => Number(document.getElementById('clock').textContent.split(' ')[0]) > t0 + 0.1,
                               0.5 * maxT);
    await page.click('#play');
    const paused = await shownTime(page);
    check(paused > 0.5 * maxT + 0.1 && cursorAt(await pixels(page, plotArea)) > 0.5 + 0.1 / maxT - 0.01,
          `play moves the cursor line (paused at ${paused} s)`);
    await page.waitForTimeout(300);
    check((await shownTime(page)) === paused, 'pause stops the replay');
    check(errors.length === 0, `no page errors (${errors.join('; ')})`);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
