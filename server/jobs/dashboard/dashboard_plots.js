// Line plots over iterations (uPlot, when the page carries it). Each box keeps its plot, which
// is made again only when its series change; otherwise only its data is replaced.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  LD.havePlots = typeof uPlot !== 'undefined';
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const plots = new WeakMap();  // box -> { u: uPlot, key: title and series names }

  /// Plots the series `ys` (one per name, null for a gap) over the iterations `xs` in `box`, and
  /// records the number of points in box.dataset.points (also without uPlot).
  LD.linePlot = function (box, title, yLabel, names, xs, ys) {
    box.dataset.points = String(xs.length);
    if (!LD.havePlots) return;
    const key = title + '|' + names.join('|');
    const data = [xs].concat(ys);
    const p = plots.get(box);
    if (p && p.key === key) { p.u.setData(data); return; }
    if (p) p.u.destroy();
    box.replaceChildren();
    const width = Math.max(400, Math.min(1060, box.clientWidth || 900));
    const u = new uPlot({ title: title, width: width, height: 280, scales: { x: { time: false } },
      axes: [{ label: 'iteration' }, { label: yLabel }],
      series: [{ label: 'iteration' }].concat(names.map((n, i) => ({ label: n, stroke: colours[i % colours.length], spanGaps: true }))) },
    data, box);
    plots.set(box, { u: u, key: key });
  };
})();
