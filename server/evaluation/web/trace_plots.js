// Plots of recorded rollouts ("traces", made by server/evaluation_recordings.cpp): joint targets
// vs measured positions of a chosen leg, and each module's contribution over time. Shared by
// report.html (controller and baseline of one case and seed on one plot) and the replay page.
(function () {
  'use strict';
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const groups = ['BC', 'CF', 'FT'];
  const smoothSeconds = 1;

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    Object.entries(attrs || {}).forEach(([k, v]) => { if (k === 'text') e.textContent = v; else e.setAttribute(k, v); });
    (children || []).forEach((c) => e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c));
    return e;
  }

  // Traces of one rollout pair may differ in length (a blow-up ends one early): one time axis,
  // the shorter padded with nulls.
  function commonTime(traces) {
    return traces.reduce((longest, tr) => (tr.t.length > longest.length ? tr.t : longest), []);
  }
  function pad(values, n) { return values.concat(Array(Math.max(0, n - values.length)).fill(null)); }

  // Mean over a window of about one second (the gait's period is about two): the paper's curves
  // show how much a module acts, not the ripple within a step.
  function smooth(values, t) {
    const dt = t.length > 1 ? t[1] - t[0] : 1;
    const half = Math.max(0, Math.round(smoothSeconds / dt / 2));
    return values.map((v, i) => {
      if (v === null) return null;
      let sum = 0, n = 0;
      for (let k = Math.max(0, i - half); k <= Math.min(values.length - 1, i + half); ++k)
        if (values[k] !== null) { sum += values[k]; ++n; }
      return sum / n;
    });
  }

  function plot(box, title, yLabel, series, data, plugins) {
    return new uPlot({ title: title, width: 900, height: 260, series: series, plugins: plugins,
      scales: { x: { time: false } }, axes: [{ label: 't (s)' }, { label: yLabel }] }, data, box);
  }

  /// The plots of one leg's joints, in place of `before` (destroyed, so that plugins let go of them).
  function drawJoints(box, traces, leg, plugins, before) {
    before.forEach((u) => u.destroy());
    const t = commonTime(traces);
    return groups.map((g, gi) => {
      const joint = leg * groups.length + gi;
      const data = [t], series = [{ label: 't' }];
      traces.forEach((tr, k) => {
        const colour = colours[k % colours.length];
        data.push(pad(tr.targets[joint], t.length));
        series.push({ label: tr.label + ' target', stroke: colour, width: 1, dash: [6, 4] });
        data.push(pad(tr.positions[joint], t.length));
        series.push({ label: tr.label + ' position', stroke: colour, width: 2 });
      });
      const name = traces[0].joints[joint];
      return plot(box, name + ': target (dashed) vs measured position', 'rad (controller convention)', series, data, plugins);
    });
  }

  function drawContributions(box, traces, plugins) {
    const t = commonTime(traces);
    const data = [t], series = [{ label: 't' }];
    let k = 0;
    traces.forEach((tr) => tr.modules.forEach((m, mi) => {
      data.push(pad(smooth(tr.contribution[mi], tr.t), t.length));
      series.push({ label: (traces.length > 1 ? tr.label + ' · ' : '') + m, stroke: colours[k++ % colours.length], width: 2 });
    }));
    if (series.length === 1) {
      box.appendChild(el('p', { class: 'muted', text: 'No modules besides the base: no contributions to plot.' }));
      return;
    }
    plot(box, 'contribution to the base controller: Σ|module| / Σ|base| over the 18 joints (' + smoothSeconds +
      ' s mean)', 'share of base', series, data, plugins);
  }

  /// Draws the plots of `traces` (one rollout, or the same case and seed under several
  /// controllers) into `container`; a menu picks the leg. `plugins` (uPlot's) go to every plot.
  window.locomodTracePlots = function (container, traces, plugins) {
    const select = el('select', {}, [0, 1, 2, 3, 4, 5].map((leg) => el('option', { value: String(leg), text: 'leg ' + leg })));
    const joints = el('div', { class: 'plot' }), contributions = el('div', { class: 'plot' });
    container.appendChild(el('p', {}, ['joint trajectories of', select]));
    container.appendChild(joints);
    container.appendChild(contributions);
    let legPlots = drawJoints(joints, traces, 0, plugins, []);
    select.addEventListener('change', () => { legPlots = drawJoints(joints, traces, Number(select.value), plugins, legPlots); });
    drawContributions(contributions, traces, plugins);
  };
})();
