// The compared jobs grouped by chosen fields of their definitions (a sweep's repeats by seed):
// each group's mean +- SD of a quantity per iteration as a line in a band; and one field of the
// definitions against each job's best mean reward as a scatter. uPlot draws both.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const { el } = LD;
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const plots = new Map();  // box -> { u, key }

  /// The jobs `ids` in groups of equal values of `fields` (flattened definitions, in the order of
  /// `ids`): [{ label: "decay=0.99", ids }], in order of first appearance.
  LD.groupJobs = function (ids, definitions, fields) {
    const groups = new Map();
    ids.forEach((id, i) => {
      const flat = definitions[i] ? LD.flatDefinition(definitions[i]) : {};
      const label = fields.map((f) => f + '=' + (f in flat ? flat[f] : '–')).join(', ');
      if (!groups.has(label)) groups.set(label, { label: label, ids: [] });
      groups.get(label).ids.push(id);
    });
    return Array.from(groups.values());
  };

  /// Mean and sample SD of each column of `rows` (one row per job, null where it has no value);
  /// SD 0 for a single value, null where no job has one.
  LD.meanSd = function (rows, length) {
    const mean = [], sd = [];
    for (let x = 0; x < length; ++x) {
      const v = rows.map((r) => r[x]).filter((y) => y !== null && y !== undefined && isFinite(y));
      if (!v.length) { mean.push(null); sd.push(null); continue; }
      const m = v.reduce((a, b) => a + b, 0) / v.length;
      mean.push(m);
      sd.push(v.length > 1 ? Math.sqrt(v.reduce((a, b) => a + (b - m) * (b - m), 0) / (v.length - 1)) : 0);
    }
    return { mean: mean, sd: sd };
  };

  /// Keeps the plot of `box` when `key` is the same (only its data replaced), else makes it anew.
  function keep(box, key, data, make) {
    const p = plots.get(box);
    if (p && p.key === key) { p.u.setData(data); return; }
    if (p) p.u.destroy();
    box.replaceChildren();
    plots.set(box, { u: make(Math.max(280, Math.min(1060, box.clientWidth || 900))), key: key });
  }

  /// Each group's mean over the iterations `xs`, in a band of +- one SD. box.dataset.groups: how
  /// many; box.dataset.means and .sds: each group's mean and SD at the first iteration.
  LD.bandPlot = function (box, title, yLabel, groups, xs) {
    box.dataset.groups = String(groups.length);
    box.dataset.means = groups.map((g) => (g.mean[0] === null ? '' : g.mean[0])).join(' ');
    box.dataset.sds = groups.map((g) => (g.sd[0] === null ? '' : g.sd[0])).join(' ');
    if (!LD.havePlots) return;
    const series = [{ label: 'iteration' }], bands = [], data = [xs];
    groups.forEach((g, i) => {
      const c = colours[i % colours.length], at = series.length;
      series.push({ label: g.label + ' (' + g.ids.length + ')', stroke: c, spanGaps: true });
      series.push({ label: '-SD', stroke: 'transparent', spanGaps: true }, { label: '+SD', stroke: 'transparent', spanGaps: true });
      bands.push({ series: [at + 2, at + 1], fill: c + '33' });
      data.push(g.mean, g.mean.map((m, k) => (m === null ? null : m - g.sd[k])), g.mean.map((m, k) => (m === null ? null : m + g.sd[k])));
    });
    keep(box, title + '|' + series.map((s) => s.label).join('|'), data, (width) => {
      const u = new uPlot({ title: title, width: width, height: 280, series: series, bands: bands,
        scales: { x: { time: false } }, axes: [LD.iterationAxis(), { label: yLabel }] }, data, box);
      // The band edges are series only to carry the band: not in the legend.
      u.root.querySelectorAll('.u-legend .u-series').forEach((row, i) => { if (series[i].stroke === 'transparent') row.style.display = 'none'; });
      return u;
    });
  };

  /// One point per job: `field` of its definition against its best mean reward. box.dataset.points:
  /// "x:y" per point, by x.
  LD.scatterPlot = function (box, field, points) {
    const sorted = points.slice().sort((a, b) => a.x - b.x);
    box.dataset.points = sorted.map((p) => p.x + ':' + p.y).join(' ');
    if (!LD.havePlots) return;
    const data = [sorted.map((p) => p.x), sorted.map((p) => p.y)];
    keep(box, field, data, (width) => new uPlot({ title: 'best mean reward against ' + field, width: width, height: 280,
      scales: { x: { time: false } }, axes: [{ label: field }, { label: 'best mean reward' }],
      series: [{ label: field }, { label: 'best mean reward', stroke: colours[0], paths: () => null,
        points: { show: true, size: 8, fill: colours[0] } }] }, data, box));
  };

  /// A tick box per field a grouping may use; onChange(fields) with the ticked ones.
  LD.groupFields = function (box, fields, ticked, onChange) {
    const want = fields.join('|');
    if (box.dataset.fields !== want) {
      box.dataset.fields = want;
      box.replaceChildren(...fields.map((f) => el('label', {}, [el('input', { type: 'checkbox', value: f,
        onchange: () => onChange(Array.from(box.querySelectorAll('input:checked')).map((i) => i.value)) }), ' ' + f])));
    }
    box.querySelectorAll('input').forEach((i) => { i.checked = ticked.includes(i.value); });
  };
})();
