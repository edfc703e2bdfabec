// Benchmark of the dashboard over a large store (not a test: its numbers depend on the machine
// and its load; docs/server.md, "Benchmark"): `locomod serve` on a data folder that
// bench_job_queries --data filled, the page opened in Debian's headless chromium.
// 1. First render: the time from navigation to the first frame with the first page of jobs
//    listed and with the newest job's curve plotted, against the target of 1 s.
// 2. Live updates: the page served through a proxy that passes every request to the server but
//    answers GET /events itself with the events of LIVE running jobs (the newest of the store,
//    each with a job and an iteration event every second, in the format event_routes.cpp
//    writes), five of them compared, the frames timed by requestAnimationFrame for 10 s, against
//    the target of 50 ms.
//    Synthetic events because LIVE real jobs would need LIVE trainings' CPU; the page cannot
//    tell them apart.
//   LOCOMOD_BIN=build/locomod node tests/bench/bench_dashboard.mjs DATA_DIR [--repeats 5] [--live 200]
import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';
import http from 'node:http';

const require = createRequire(new URL('../browser/package.json', import.meta.url));
const { chromium } = require('playwright-core');
const data = process.argv[2];
const option = (name, fallback) => {
  const at = process.argv.indexOf(name);
  return at > 0 ? Number(process.argv[at + 1]) : fallback;
};
const repeats = option('--repeats', 5), live = option('--live', 200);
if (!data || !process.env.LOCOMOD_BIN) {
  console.error('usage: LOCOMOD_BIN=build/locomod node tests/bench/bench_dashboard.mjs DATA_DIR [--repeats 5] [--live 200]');
  process.exit(2);
}
const median = (xs) => xs.slice().sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const server = spawn(process.env.LOCOMOD_BIN, ['serve', '--listen', '127.0.0.1:0', '--data', data], { stdio: ['ignore', 'pipe', 'pipe'] });
const base = await new Promise((resolve, reject) => {
  let log = '';
  const read = (chunk) => {
    log += chunk;
    const m = /listening on (http:\/\/127\.0\.0\.1:\d+)/.exec(log);
    if (m) resolve(m[1]);
  };
  server.stdout.on('data', read);
  server.stderr.on('data', read);
  server.on('exit', (code) => reject(new Error(`serve exited (${code}):\n${log}`)));
});

async function firstRender(browser) {
  const rows = [], plots = [];
  for (let i = 0; i < repeats; ++i) {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await context.newPage();
    // Timed in the page: the first frame after the rows, then the curve, are in the document (a
    // time read through playwright afterwards would add its polling, late on a busy page).
    await page.addInitScript(() => {
      const shown = { rows: 0, curve: 0 };
      window.benchShown = shown;
      const seen = new MutationObserver(() => {
        const when = (k) => requestAnimationFrame((t) => { shown[k] = shown[k] || t; });
        if (!shown.rows && document.querySelector('#jobs tbody tr')) when('rows');
        if (!shown.curve && Number(document.querySelector('[data-plot="reward-plot"]')?.dataset.points) > 0) when('curve');
      });
      seen.observe(document, { childList: true, subtree: true, attributes: true, attributeFilter: ['data-points'] });
    });
    await page.goto(base + '/');
    const shown = await (await page.waitForFunction(() => window.benchShown.rows && window.benchShown.curve && window.benchShown,
                                                    null, { timeout: 30000 })).jsonValue();
    rows.push(shown.rows);
    plots.push(shown.curve);
    console.log(`run ${i + 1}: ${(await page.textContent('#jobs-count'))}: rows at ${rows[i].toFixed(0)} ms, curve at ${plots[i].toFixed(0)} ms`);
    await context.close();
  }
  console.log(`median: first page of jobs ${median(rows).toFixed(0)} ms, newest job's curve ${median(plots).toFixed(0)} ms (target < 1000 ms)`);
}

/// A proxy to `base` whose GET /events sends a job and an iteration event of each job of `jobs`
/// every second, spread evenly over the second.
function liveProxy(jobs, curveLength) {
  const streams = new Set();
  const proxy = http.createServer((req, res) => {
    if (req.url === '/events') {
      res.writeHead(200, { 'Content-Type': 'text/event-stream', 'Cache-Control': 'no-store' });
      res.write(': locomod events\nretry: 2000\n\n');
      streams.add(res);
      req.on('close', () => streams.delete(res));
      return;
    }
    const upstream = http.request(base + req.url, { method: req.method, headers: req.headers }, (answer) => {
      res.writeHead(answer.statusCode, answer.headers);
      answer.pipe(res);
    });
    req.pipe(upstream);
  });
  let id = 0, next = 0;
  const iteration = jobs.map((j) => (j.id === jobs[0].id ? curveLength : j.iteration));
  const tick = 20;  // ms
  const timer = setInterval(() => {
    const now = Date.now() / 1000;
    let text = '';
    for (let n = 0; n < Math.ceil(jobs.length * tick / 1000); ++n, next = (next + 1) % jobs.length) {
      const j = jobs[next], k = iteration[next]++;
      const point = { iteration: k, sigma: 0.01, mean: Math.sin(k / 10), max: 1 + Math.sin(k / 10), min: -1, failures: 0,
        terms: { distance: { mean: k * 0.01, max: k * 0.02, min: 0 } }, seconds: 1 };
      const summary = Object.assign({}, j, { state: 'running', iteration: k + 1, iterations: k + 100, mean_reward: point.mean,
        time_left_s: 100, seconds_per_iteration: 1, updated: now });
      text += `id: ${++id}\nevent: iteration\ndata: ${JSON.stringify({ job: j.id, point })}\n\n`;
      text += `id: ${++id}\nevent: job\ndata: ${JSON.stringify(summary)}\n\n`;
    }
    streams.forEach((s) => s.write(text));
  }, tick);
  return new Promise((resolve) => proxy.listen(0, '127.0.0.1', () =>
    resolve({ url: `http://127.0.0.1:${proxy.address().port}`, close: () => { clearInterval(timer); streams.forEach((s) => s.end()); proxy.close(); } })));
}

async function liveUpdates(browser) {
  const jobs = (await (await fetch(`${base}/jobs?sort=-created&limit=${live}`)).json()).jobs;
  const curve = (await (await fetch(`${base}/jobs/${jobs[0].id}/curve`)).json()).curve;
  const proxy = await liveProxy(jobs, curve.length);
  try {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await context.newPage();
    // Five of them compared too: their curves are drawn again as their points arrive.
    await page.goto(proxy.url + '/#cmp=' + jobs.slice(1, 6).map((j) => j.id).join(','));
    await page.waitForSelector('#connection.live', { timeout: 30000 });
    // Every job on the page running, the selected job's curve past what the store holds: the events arrive.
    await page.waitForFunction((n) => Number(document.querySelector('[data-plot="reward-plot"]')?.dataset.points) > n + 5, curve.length, { timeout: 30000 });
    const frames = await page.evaluate(() => new Promise((resolve) => {
      const deltas = [], long = [];
      new PerformanceObserver((list) => list.getEntries().forEach((e) => long.push(e.duration))).observe({ type: 'longtask' });
      let last = performance.now();
      const end = last + 10000;
      const frame = (t) => {
        deltas.push(t - last);
        last = t;
        if (t < end) requestAnimationFrame(frame);
        else resolve({ deltas, long, points: Number(document.querySelector('[data-plot="reward-plot"]').dataset.points) });
      };
      requestAnimationFrame(frame);
    }));
    const sorted = frames.deltas.slice().sort((a, b) => a - b);
    const p99 = sorted[Math.floor(sorted.length * 0.99)], worst = sorted[sorted.length - 1];
    const over = frames.deltas.filter((d) => d > 50).length;
    console.log(`live: ${jobs.length} running jobs, ${2 * jobs.length} events/s for 10 s: ${frames.deltas.length} frames, ` +
                `median ${median(frames.deltas).toFixed(1)} ms, p99 ${p99.toFixed(1)} ms, worst ${worst.toFixed(1)} ms, ` +
                `${over} over 50 ms; long tasks ${frames.long.length} (longest ${Math.max(0, ...frames.long).toFixed(0)} ms); ` +
                `selected curve at ${frames.points} points (target: every frame < 50 ms)`);
    await context.close();
  } finally {
    proxy.close();
  }
}

const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args: ['--no-sandbox'] });
try {
  if (repeats > 0) await firstRender(browser);
  if (live > 0) await liveUpdates(browser);
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
