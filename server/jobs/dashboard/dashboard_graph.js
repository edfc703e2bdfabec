// A campaign as a graph (SVG): each step a box in the column of its dependency depth (right of
// every step it waits for), coloured and labelled by its state, a job step with its progress
// (iterations done of all, and a bar), an arrow per dependency.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const fill = { waiting: '#f2f2f2', queued: '#e6e6e6', running: '#d4e4fb', done: '#d6f0d6', failed: '#f8d3d8', cancelled: '#f6ecc8', skipped: '#ececec' };
  const w = 170, h = 46, gapX = 60, gapY = 18;

  function svg(tag, attrs, children) {
    const e = document.createElementNS('http://www.w3.org/2000/svg', tag);
    Object.entries(attrs).forEach(([k, v]) => e.setAttribute(k, v));
    (children || []).forEach((ch) => e.appendChild(ch));
    return e;
  }
  function text(x, y, t, extra) {
    const e = svg('text', Object.assign({ x: x, y: y }, extra || {}));
    e.textContent = t;
    return e;
  }

  /// Column of each step: 0 without dependencies, else one more than its deepest dependency.
  function depths(steps) {
    const byId = new Map(steps.map((s) => [s.id, s]));
    const depth = {};
    const depthOf = (s, seen) => {
      if (depth[s.id] !== undefined) return depth[s.id];
      if (seen.has(s.id)) return 0;  // a cycle, which the server refuses: drawn rather than hung on
      seen.add(s.id);
      const d = (s.after || []).filter((a) => byId.has(a)).reduce((m, a) => Math.max(m, 1 + depthOf(byId.get(a), seen)), 0);
      return (depth[s.id] = d);
    };
    steps.forEach((s) => depthOf(s, new Set()));
    return depth;
  }

  /// The graph of `campaign` (GET /campaigns/{id}); onStep(step) runs when a step is clicked;
  /// progress(jobId) gives a job step's { iteration, iterations } when known.
  LD.campaignGraph = function (campaign, onStep, progress) {
    const steps = campaign.steps;
    const depth = depths(steps);
    const columns = [];
    steps.forEach((s) => (columns[depth[s.id]] = columns[depth[s.id]] || []).push(s));
    const at = {};
    columns.forEach((col, x) => col.forEach((s, y) => { at[s.id] = { x: 10 + x * (w + gapX), y: 10 + y * (h + gapY) }; }));
    const width = 20 + columns.length * (w + gapX);
    const height = 20 + Math.max(0, ...columns.map((col) => col.length)) * (h + gapY);
    const edges = steps.flatMap((s) => (s.after || []).filter((a) => at[a]).map((a) => {
      const from = at[a], to = at[s.id];
      return svg('path', { class: 'edge', d: 'M' + (from.x + w) + ',' + (from.y + h / 2) + ' C' + (from.x + w + gapX / 2) + ',' +
        (from.y + h / 2) + ' ' + (to.x - gapX / 2) + ',' + (to.y + h / 2) + ' ' + to.x + ',' + (to.y + h / 2) });
    }));
    const nodes = steps.map((s) => {
      const g = svg('g', { class: 'node', 'data-step': s.id, 'data-state': s.state,
                           transform: 'translate(' + at[s.id].x + ',' + at[s.id].y + ')' }, [
        svg('rect', { width: w, height: h, fill: fill[s.state] || '#fff' }),
        text(8, 18, s.id, { 'font-weight': 'bold' }),
        text(8, 36, s.kind + ' · ' + s.state, { class: 'state-' + s.state }),
      ]);
      const p = s.job && progress ? progress(s.job) : null;
      if (p && p.iterations) {
        g.dataset.progress = p.iteration + '/' + p.iterations;
        g.appendChild(text(w - 8, 36, p.iteration + '/' + p.iterations, { 'text-anchor': 'end', class: 'progress' }));
        g.appendChild(svg('rect', { class: 'progress-bar', x: 0, y: h - 4, height: 4, width: Math.round(w * Math.min(1, p.iteration / p.iterations)) }));
      }
      const title = svg('title', {});
      title.textContent = s.id + ': ' + s.state + (s.job ? ', job ' + s.job : '') + (s.eval ? ', eval ' + s.eval : '') +
        (s.error ? ' — ' + s.error : '');
      g.appendChild(title);
      if (s.job || s.eval) {
        g.style.cursor = 'pointer';
        g.addEventListener('click', () => onStep(s));
      }
      return g;
    });
    const arrow = svg('marker', { id: 'arrow', viewBox: '0 0 10 10', refX: 10, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto' },
      [svg('path', { d: 'M0,0 L10,5 L0,10 z', fill: '#999' })]);
    return svg('svg', { width: width, height: height, viewBox: '0 0 ' + width + ' ' + height }, [svg('defs', {}, [arrow])].concat(edges, nodes));
  };
})();
