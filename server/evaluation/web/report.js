// Renders a locomod evaluation report (report.json inlined as #report-data): tables per case,
// success-rate bars, metric-vs-sweep plots, learning curves and the plots of recorded rollouts
// (trace_plots.js, their data added to "recordings" as "trace"). Plots use uPlot when the page
// carries it; the tables need nothing.
(function () {
  'use strict';
  const report = JSON.parse(document.getElementById('report-data').textContent);
  const root = document.getElementById('report');
  const havePlots = typeof uPlot !== 'undefined';
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const metricNames = ['success_rate'].concat(
    report.summary.length ? Object.keys(report.summary[0].metrics) : []);

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    Object.entries(attrs || {}).forEach(([k, v]) => { if (k === 'text') e.textContent = v; else e.setAttribute(k, v); });
    (children || []).forEach((c) => e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c));
    return e;
  }
  function fmt(x, digits) { return x === null || x === undefined || !isFinite(x) ? '–' : Number(x).toPrecision(digits || 4); }
  function pointLabel(p, skip) {
    const parts = Object.keys(p).filter((k) => k !== skip).map((k) => k + '=' + p[k]);
    return parts.length ? parts.join(', ') : '';
  }
  // " [77–96%]": the 95 % Wilson interval of the success rate (reports made before it have none);
  // " exact" for a case that ran every start phase with nothing else drawn: no sample, no interval.
  function ciLabel(group, exact) {
    if (exact) return ' exact';
    const ci = group.success_ci95;
    return ci ? ' [' + Math.round(100 * ci[0]) + '–' + Math.round(100 * ci[1]) + '%]' : '';
  }
  function stat(group, metric) {
    if (metric === 'success_rate') return { mean: group.success_rate, sd: null };
    return group.metrics[metric] || { mean: null, sd: null };
  }
  function table(head, rows) {
    return el('table', {}, [el('tr', {}, head.map((h) => el('th', { text: h })))].concat(
      rows.map((r) => el('tr', {}, r.map((c) => (c instanceof Node ? el('td', {}, [c]) : el('td', { text: String(c) })))))));
  }

  // The +-SD edges are series of their own only to carry a band; keep them out of the legend.
  function plotWithBands(title, xLabel, yLabel, series, bands, data, box) {
    const u = new uPlot({ title: title, width: 900, height: 320, series: series, bands: bands,
      scales: { x: { time: false } }, axes: [{ label: xLabel }, { label: yLabel }] }, data, box);
    const rows = u.root.querySelectorAll('.u-legend .u-series');
    series.forEach((s, i) => { if (s.band && rows[i]) rows[i].style.display = 'none'; });
    return u;
  }

  // Header: what ran.
  root.appendChild(el('p', { class: 'muted', text:
    'plan ' + report.plan.path + ', robot ' + report.plan.robot + ', ' + report.rollouts.length + ' rollouts' }));
  // Whose weights ran: a job of the server that ran the evaluation, by name, id and a link to it
  // in the dashboard (this page may be a blob: of that server's, whose origin the link needs).
  const server = location.protocol === 'blob:' ? new URL(location.href.slice(5)).origin : '';
  const weightsOf = (c) => (c.jobs || []).length ? el('span', {}, c.jobs.flatMap((j, i) => (i ? [', '] : []).concat([
    (j.as === 'replace' ? 'replaced by ' : '') + 'job ' + (j.name ? j.name + ' ' : ''),
    el('a', { href: server + '/#job=' + j.id, target: '_blank', 'data-job': j.id, text: j.id })]))) : '–';
  const fromJobs = report.controllers.some((c) => (c.jobs || []).length);
  root.appendChild(table(['controller', 'file', 'extra modules'].concat(fromJobs ? ['weights of'] : []), report.controllers.map(
    (c) => [c.label, c.path, c.modules.length ? c.modules.join(', ') : '–'].concat(fromJobs ? [weightsOf(c)] : []))));

  // Per case: summary table with success bars.
  root.appendChild(el('h2', { text: 'Cases' }));
  report.cases.forEach((c) => {
    const metrics = c.plot.filter((m) => m !== 'success_rate');
    if (!metrics.includes('distance_m')) metrics.push('distance_m');
    const groups = report.summary.filter((g) => g.case === c.name);
    const extra = [];
    if (c.without.length) extra.push('without ' + c.without.join(', '));
    Object.entries(c.remove_at).forEach(([m, t]) => extra.push(m + ' removed at ' + t + ' s'));
    const seeds = c.seeds.length + (c.exact ? ' seeds: every start phase' : ' seeds');
    root.appendChild(el('h3', { text: c.name + ' (' + c.scene + ', ' + c.seconds + ' s, ' + seeds +
      (extra.length ? '; ' + extra.join('; ') : '') + ')' }));
    root.appendChild(table(['point', 'controller', c.exact ? 'success (exact)' : 'success [95% CI]', ''].concat(
      metrics.map((m) => m + ' (mean ± SD)')),
      groups.map((g) => [pointLabel(g.point) || '–', g.controller, g.successes + '/' + g.rollouts + ciLabel(g, c.exact),
        el('span', { class: 'bar', style: 'width:' + Math.round(80 * g.success_rate) + 'px' })].concat(
        metrics.map((m) => fmt(stat(g, m).mean) + ' ± ' + fmt(stat(g, m).sd, 2))))));
  });

  // Metric vs sweep value: cases of one scene that sweep the same parameter share a plot, one
  // line per case, controller and value of any other swept parameter.
  function sweptParameter(c) { return Object.keys(c.sweep).find((k) => c.sweep[k].length > 1); }
  const sweepPlots = {};
  report.cases.forEach((c) => {
    const x = sweptParameter(c);
    if (!x) return;
    const key = c.scene + ' / ' + x;
    (sweepPlots[key] = sweepPlots[key] || { scene: c.scene, x: x, cases: [] }).cases.push(c);
  });

  function drawSweep(box, spec, metric) {
    box.innerHTML = '';
    const xs = Array.from(new Set(spec.cases.flatMap((c) => c.sweep[spec.x]))).sort((a, b) => a - b);
    const lines = {};
    spec.cases.forEach((c) => report.summary.filter((g) => g.case === c.name).forEach((g) => {
      const others = pointLabel(g.point, spec.x);
      const name = c.name + ' · ' + g.controller + (others ? ' · ' + others : '');
      const line = (lines[name] = lines[name] || { mean: xs.map(() => null), sd: xs.map(() => null) });
      const s = stat(g, metric), i = xs.indexOf(g.point[spec.x]);
      line.mean[i] = s.mean;
      line.sd[i] = s.sd;
    }));
    const data = [xs], series = [{ label: spec.x }], bands = [];
    Object.entries(lines).forEach(([name, line], k) => {
      const colour = colours[k % colours.length];
      data.push(line.mean);
      series.push({ label: name, stroke: colour, width: 2, points: { show: true, size: 6 }, spanGaps: true });
      if (line.sd.some((v) => v !== null)) {
        const mean = data.length - 1;
        data.push(line.mean.map((m, i) => (m === null || line.sd[i] === null ? null : m + line.sd[i])));
        data.push(line.mean.map((m, i) => (m === null || line.sd[i] === null ? null : m - line.sd[i])));
        series.push({ label: name + ' +SD', stroke: colour + '55', width: 1, spanGaps: true, band: true });
        series.push({ label: name + ' −SD', stroke: colour + '55', width: 1, spanGaps: true, band: true });
        bands.push({ series: [mean + 1, mean + 2], fill: colour + '22' });
      }
    });
    plotWithBands(metric + ' vs ' + spec.x + ' (' + spec.scene + ')', spec.x, metric, series, bands, data, box);
  }

  function drawLearning(box, curves) {
    const n = Math.max.apply(null, curves.map((c) => c.reward_mean.length));
    const data = [Array.from({ length: n }, (_, i) => i)], series = [{ label: 'iteration' }], bands = [];
    curves.forEach((c, k) => {
      const colour = colours[k % colours.length];
      const pad = (a) => a.concat(Array(n - a.length).fill(null));
      data.push(pad(c.reward_mean));
      data.push(pad(c.reward_mean.map((m, i) => m + c.reward_sd[i])));
      data.push(pad(c.reward_mean.map((m, i) => m - c.reward_sd[i])));
      series.push({ label: c.label + ' (mean of ' + c.runs.length + ')', stroke: colour, width: 2 });
      series.push({ label: c.label + ' +SD', stroke: colour + '55', width: 1, band: true });
      series.push({ label: c.label + ' −SD', stroke: colour + '55', width: 1, band: true });
      bands.push({ series: [data.length - 2, data.length - 1], fill: colour + '22' });
    });
    plotWithBands('mean reward per iteration (± SD over runs)', 'iteration', 'reward', series, bands, data, box);
  }

  if (Object.keys(sweepPlots).length) {
    root.appendChild(el('h2', { text: 'Metrics vs sweep' }));
    Object.values(sweepPlots).forEach((spec) => {
      const initial = spec.cases.map((c) => c.plot[0]).find((m) => m) || 'success_rate';
      const box = el('div', { class: 'plot' });
      const select = el('select', {}, metricNames.map((m) => el('option', { value: m, text: m })));
      select.value = initial;
      root.appendChild(el('p', {}, ['metric', select]));
      root.appendChild(box);
      if (havePlots) {
        drawSweep(box, spec, initial);
        select.addEventListener('change', () => drawSweep(box, spec, select.value));
      }
    });
  }

  if (report.learning.length) {
    root.appendChild(el('h2', { text: 'Learning curves' }));
    root.appendChild(table(['label', 'runs', 'iterations to 90 % (per run)', 'median'], report.learning.map(
      (c) => [c.label, c.runs.length, c.runs.map((r) => r.iterations_to_90pct).join(', '), c.median_iterations_to_90pct])));
    const box = el('div', { class: 'plot' });
    root.appendChild(box);
    if (havePlots) drawLearning(box, report.learning);
  }

  // Recorded rollouts: controller and baseline of one case, point and seed share the plots
  // ("with and without a module"). A replay is beside this page (on disk, or at the server's
  // /evals/ID/), where a relative link finds it; but from a blob: of the dashboard's (its
  // fragment names the evaluation: "#eval=ID") a relative link leads nowhere, so there the link
  // is the replay's address in the dashboard, opened in its place (the frame's top).
  const shownFor = server && /^#eval=([A-Za-z0-9_-]+)$/.exec(location.hash);
  const replayLink = (r) => (shownFor ? { href: server + '/#replay=' + shownFor[1] + '/' + r.replay, target: '_top' } : { href: r.replay });
  const recordings = report.recordings || [];
  if (recordings.length) {
    root.appendChild(el('h2', { text: 'Recorded rollouts' }));
    const pairs = {};
    recordings.forEach((r) => {
      const key = r.case + ' · ' + (pointLabel(r.point) || '–') + ' · seed ' + r.seed;
      (pairs[key] = pairs[key] || []).push(r);
    });
    Object.entries(pairs).forEach(([key, recs]) => {
      root.appendChild(el('h3', { text: key }));
      root.appendChild(el('p', {}, ['3-D replay: '].concat(recs.flatMap((r, i) =>
        (i ? [', '] : []).concat([el('a', Object.assign({ 'data-replay': r.replay, text: r.controller }, replayLink(r)))])))));
      const box = el('div');
      root.appendChild(box);
      if (havePlots) locomodTracePlots(box, recs.map((r) => r.trace));
    });
  }

  // Every rollout, folded away.
  const details = el('details', {}, [el('summary', { text: 'all ' + report.rollouts.length + ' rollouts' })]);
  details.appendChild(table(['controller', 'case', 'point', 'seed', 'success', 'distance_m', 'failure'],
    report.rollouts.map((r) => [r.controller, r.case, pointLabel(r.point) || '–', r.seed, r.success ? 'yes' : 'no',
      fmt(r.metrics.distance_m), r.failure || ''])));
  root.appendChild(details);

  if (!havePlots) document.getElementById('library-note').hidden = false;
})();
