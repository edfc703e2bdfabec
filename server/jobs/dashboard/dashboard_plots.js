// Line plots over iterations (uPlot, when the page carries it). Each box keeps its plot, which
// is made again only when its series change; otherwise only its data is replaced. A drag zooms
// every plot to the same iterations, until LD.resetZoom(); each plot saves itself as a PNG.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  LD.havePlots = typeof uPlot !== 'undefined';
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const plots = new Map();  // box -> { u: uPlot, key: title and series names }
  const iterationSteps = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000];
  let zoom = null;  // { min, max } iterations every plot shows, null: all of each
  /// The axis of whole iterations: ticks only at whole steps, printed without decimals.
  LD.iterationAxis = () => ({ label: 'iteration', incrs: iterationSteps, values: (self, ticks) => ticks.map((t) => String(Math.round(t))) });

  /// The iterations a drag selected on one plot, shown by all of them (box.dataset.zoom says
  /// which). A selection of width 0 is uPlot clearing it after the zoom.
  function selected(u) {
    if (!u.select.width) return;
    zoom = { min: u.posToVal(u.select.left, 'x'), max: u.posToVal(u.select.left + u.select.width, 'x') };
    plots.forEach((p, b) => {
      if (!b.isConnected) { p.u.destroy(); plots.delete(b); return; }
      p.u.setScale('x', zoom);
      b.dataset.zoom = zoom.min + ' ' + zoom.max;
    });
  }

  /// Every plot back to all its iterations.
  LD.resetZoom = function () {
    zoom = null;
    plots.forEach((p, b) => { p.u.setData(p.u.data, true); delete b.dataset.zoom; });
  };

  /// The plot's canvas as a PNG file named after its title.
  function savePng(u, title) {
    u.ctx.canvas.toBlob((blob) => {
      const url = URL.createObjectURL(blob);
      LD.saveUrl(url, title.replace(/[^a-z0-9]+/gi, '-').replace(/^-|-$/g, '') + '.png');
      setTimeout(() => URL.revokeObjectURL(url), 60000);
    }, 'image/png');
  }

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
    if (p && p.key === key) {
      p.u.setData(data, !zoom);
      if (zoom) p.u.setScale('x', zoom);
      return;
    }
    if (p) p.u.destroy();
    box.replaceChildren();
    // As wide as its box, down to a phone's width: a fixed 400 px would overflow one.
    const width = Math.max(280, Math.min(1060, box.clientWidth || 900));
    const u = new uPlot({ title: title, width: width, height: 280, scales: { x: { time: false } },
      hooks: { setSelect: [selected] },
      // Iterations are whole: ticks only at whole steps, printed without decimals.
      // box.dataset.ticks: the ticks as uPlot placed them, before printing.
      axes: [{ label: 'iteration', incrs: iterationSteps, values: (self, ticks) => {
        box.dataset.ticks = ticks.join(' ');
        return ticks.map((t) => String(Math.round(t)));
      } },
        // As wide as its longest label needs (uPlot's default fits about six characters).
        { label: yLabel, size: (self, values) => Math.max(50, 24 + 7 * Math.max(0, ...(values || []).map((v) => String(v).length))),
          values: (self, ticks) => {
          const labels = distinctLabels(ticks);
          box.dataset.valueLabels = labels.join(' ');
          return labels;
        } }],
      series: [{ label: 'iteration' }].concat(names.map((n, i) => ({ label: n, stroke: colours[i % colours.length], spanGaps: true }))) },
    data, box);
    if (zoom) u.setScale('x', zoom);
    box.appendChild(LD.el('button', { class: 'png', text: 'PNG', title: 'this plot as a PNG file', onclick: () => savePng(u, title) }));
    plots.set(box, { u: u, key: key });
  };
})();
