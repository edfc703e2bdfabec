// Benchmark of the dashboard's first render over a large store (not a test: its numbers depend
// on the machine and its load; docs/server.md, "Benchmark"): `locomod serve` on a data folder
// that bench_job_queries --data filled, the page opened in Debian's headless chromium, and the
// time from navigation to the first page of jobs listed and to the newest job's curve plotted,
// against the target of 1 s.
//   LOCOMOD_BIN=build/locomod node tests/bench/bench_dashboard.mjs DATA_DIR [--repeats 5]
import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';

const require = createRequire(new URL('../browser/package.json', import.meta.url));
const { chromium } = require('playwright-core');
const data = process.argv[2];
const repeats = Number(process.argv[process.argv.indexOf('--repeats') + 1]) || 5;
if (!data || !process.env.LOCOMOD_BIN) {
  console.error('usage: LOCOMOD_BIN=build/locomod node tests/bench/bench_dashboard.mjs DATA_DIR [--repeats 5]');
  process.exit(2);
}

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
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args: ['--no-sandbox'] });
try {
  const rows = [], plots = [];
  for (let i = 0; i < repeats; ++i) {
    const context = await browser.newContext({ viewport: { width: 1200, height: 900 } });
    const page = await context.newPage();
    await page.goto(base + '/');
    await page.waitForSelector('#jobs tbody tr', { timeout: 30000 });
    rows.push(await page.evaluate(() => performance.now()));
    await page.waitForFunction(() => Number((document.querySelector('[data-plot="reward-plot"]') || {}).dataset?.points) > 0, null, { timeout: 30000 });
    plots.push(await page.evaluate(() => performance.now()));
    console.log(`run ${i + 1}: ${(await page.textContent('#jobs-count'))}: rows at ${rows[i].toFixed(0)} ms, curve at ${plots[i].toFixed(0)} ms`);
    await context.close();
  }
  const median = (xs) => xs.slice().sort((a, b) => a - b)[Math.floor(xs.length / 2)];
  console.log(`median: first page of jobs ${median(rows).toFixed(0)} ms, newest job's curve ${median(plots).toFixed(0)} ms (target < 1000 ms)`);
} finally {
  await browser.close();
  server.kill('SIGTERM');
}
