// Line plots over iterations (uPlot, when the page carries it). Each box keeps its plot, which
// is made again only when its series change; otherwise only its data is replaced.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  LD.havePlots = typeof uPlot !== 'undefined';
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const plots = new WeakMap();
  const iterationSteps = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000];  // box -> { u: uPlot, key: title and series names }

  /// Tick labels with as many decimals as their spacing needs, so that no two read the same
  /// (rewards of -3.0012 and -3.0008 are not both "-3").
  function distinctLabels(ticks) {
    const step = ticks.length > 1 ? Math.abs(ticks[1] - ticks[0]) : 1;
    let decimals = 0;
    while (decimals < 12 && !ticks.every((t) => Math.abs(Number(t.toFixed(decimals)) - t) < step * 1e-6)) decimals++;
    return ticks.map((t) => t.toFixed(decimals));
  }

  /// Plots the series `ys` (one per name, null for a gap) over the iterations `xs` in `box`, and
  /// records the number of points in box.dataset.points (also without uPlot), the iteration
  /// ticks drawn in box.dataset.ticks and the value axis's labels in box.dataset.valueLabels.
  LD.linePlot = function (box, title, yLabel, names, xs, ys) {
    box.dataset.points = String(xs.length);
    if (!LD.havePlots) return;
    const key = title + '|' + names.join('|');
    const data = [xs].concat(ys);
    const p = plots.get(box);
    if (p && p.key === key) { p.u.setData(data); return; }
    if (p) p.u.destroy();
    box.replaceChildren();
    // As wide as its box, down to a phone's width: a fixed 400 px would overflow one.
    const width = Math.max(280, Math.min(1060, box.clientWidth || 900));
    const u = new uPlot({ title: title, width: width, height: 280, scales: { x: { time: false } },
      // Iterations are whole: ticks only at whole steps, printed without decimals.
      // box.dataset.ticks: the ticks as uPlot placed them, before printing.
      axes: [{ label: 'iteration', incrs: iterationSteps, values: (self, ticks) => {
        box.dataset.ticks = ticks.join(' ');
        return ticks.map((t) => String(Math.round(t)));
      } },
        { label: yLabel, values: (self, ticks) => {
          const labels = distinctLabels(ticks);
          box.dataset.valueLabels = labels.join(' ');
          return labels;
        } }],
      series: [{ label: 'iteration' }].concat(names.map((n, i) => ({ label: n, stroke: colours[i % colours.length], spanGaps: true }))) },
    data, box);
    plots.set(box, { u: u, key: key });
  };
})();
