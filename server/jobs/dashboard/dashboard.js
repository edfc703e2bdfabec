// The dashboard of `locomod serve`: jobs, their live learning curves (pushed through GET /events),
// comparisons, definitions, weights, submission with the server's field-by-field problems,
// plugins, workers, and the campaigns and evaluations where the server has them. Every request
// carries the bearer token the user entered, which lives in this tab's sessionStorage only.
(function () {
  'use strict';
  const havePlots = typeof uPlot !== 'undefined';
  const colours = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf'];
  const tokenKey = 'locomod.token';
  const finalStates = ['done', 'failed', 'cancelled'];
  const $ = (id) => document.getElementById(id);

  const state = {
    jobs: new Map(),      // id -> summary (GET /jobs/{id})
    curves: new Map(),    // id -> Map iteration -> point, for jobs whose curve was loaded
    selected: null,       // job id shown in the job section
    compared: new Set(),  // job ids overlaid in the compare plot
    campaigns: null,      // Map id -> campaign (GET /campaigns/{id}), null without the route
    campaignList: [],
    campaign: null,       // id of the campaign drawn
    evals: null,          // Map id -> eval, null without the route
    workers: null,
  };
  const plots = {};       // box id -> { u: uPlot, key: series names }

  function el(tag, attrs, children) {
    const e = document.createElement(tag);
    Object.entries(attrs || {}).forEach(([k, v]) => {
      if (k === 'text') e.textContent = v;
      else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
      else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? '' : v);
    });
    (children || []).forEach((c) => e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c));
    return e;
  }
  function fmt(x, digits) { return x === null || x === undefined || !isFinite(x) ? '–' : Number(x).toPrecision(digits || 4); }
  function duration(s) {
    if (s === null || s === undefined || !isFinite(s)) return '–';
    s = Math.round(s);
    if (s < 60) return s + ' s';
    if (s < 3600) return Math.floor(s / 60) + ' min ' + (s % 60) + ' s';
    return Math.floor(s / 3600) + ' h ' + Math.floor((s % 3600) / 60) + ' min';
  }
  function localTime(unix) { return unix ? new Date(unix * 1000).toLocaleString() : '–'; }
  function table(box, head, rows) {
    box.replaceChildren(el('tr', {}, head.map((h, i) => el('th', { text: h, class: i ? undefined : 'text' }))),
      ...rows.map((r) => el('tr', {}, r.map((c) => (c instanceof Node ? el('td', { class: 'text' }, [c]) : el('td', { text: String(c) }))))));
  }
  function stateCell(s) { return el('span', { class: 'state-' + s, text: s }); }

  // ---- The API, with the token ----

  class AuthError extends Error {}
  let token = sessionStorage.getItem(tokenKey) || '';

  async function api(path, options) {
    const o = Object.assign({}, options);
    o.headers = Object.assign({}, o.headers);
    if (token) o.headers.Authorization = 'Bearer ' + token;
    const res = await fetch(path, o);
    if (res.status === 401) {
      askForToken(token ? 'The server refused this token.' : '');
      throw new AuthError('token needed');
    }
    return res;
  }
  async function json(path, options) {
    const res = await api(path, options);
    const body = await res.json().catch(() => ({ error: 'the answer is not JSON' }));
    return { status: res.status, ok: res.ok, body: body };
  }
  function askForToken(problem) {
    sessionStorage.removeItem(tokenKey);
    token = '';
    $('main').hidden = true;
    $('token-form').hidden = false;
    $('token-problem').textContent = problem;
    $('token').focus();
  }
  $('token-form').addEventListener('submit', (e) => {
    e.preventDefault();
    token = $('token').value.trim();
    sessionStorage.setItem(tokenKey, token);
    $('token').value = '';
    start();
  });

  function fail(what, e) {
    if (e instanceof AuthError) return;
    $('failure').hidden = false;
    $('failure').textContent = what + ': ' + (e && e.message ? e.message : e);
  }

  // ---- Rendering, at most a few times a second however fast events come ----

  let renderTimer = null;
  function render() {
    if (renderTimer) return;
    renderTimer = setTimeout(() => {
      renderTimer = null;
      renderJobs();
      renderJob();
      renderCompare();
      renderCampaigns();
      renderEvals();
    }, 100);
  }

  // Rows stay in place and only their cells change, so that a click or a tick in progress is
  // never lost to an update.
  const jobRows = new Map();  // id -> { row, cells }
  function jobRow(id) {
    if (jobRows.has(id)) return jobRows.get(id);
    const box = el('input', { type: 'checkbox', title: 'compare', onchange: (e) => { toggleCompare(id, e.target.checked); } });
    const cells = Array.from({ length: 10 }, () => el('td'));
    const row = el('tr', { 'data-job': id, onclick: (e) => { if (e.target !== box) select(id); } }, [el('td', {}, [box])].concat(cells));
    const r = { row: row, box: box, cells: cells };
    jobRows.set(id, r);
    return r;
  }
  function renderJobs() {
    const body = $('jobs').tBodies[0];
    const jobs = Array.from(state.jobs.values());
    $('no-jobs').hidden = jobs.length > 0;
    Array.from(jobRows.keys()).filter((id) => !state.jobs.has(id)).forEach((id) => { jobRows.get(id).row.remove(); jobRows.delete(id); });
    jobs.forEach((j, i) => {
      const r = jobRow(j.id);
      r.row.dataset.state = j.state;
      r.row.classList.toggle('selected', j.id === state.selected);
      r.box.checked = state.compared.has(j.id);
      const share = j.iterations ? j.iteration / j.iterations : 0;
      const contents = [
        [j.name + (j.step ? ' (step ' + j.step + ')' : ''), 'text'],
        [j.id, 'text muted'],
        [stateCell(j.state), 'text job-state'],
        [j.behaviour, 'text'],
        [j.robot || '–', 'text'],
        [el('span', {}, [el('span', { class: 'bar-box' }, [el('span', { class: 'bar', style: 'width:' + Math.round(80 * share) + 'px' })]),
          j.iteration + '/' + j.iterations]), ''],
        [j.state === 'queued' ? 'queued' : duration(j.time_left_s), ''],
        [fmt(j.best_mean_reward), ''],
        [fmt(j.mean_reward), ''],
        [localTime(j.updated), 'text muted'],
      ];
      contents.forEach(([c, cls], k) => {
        const td = r.cells[k];
        td.className = cls;
        if (typeof c === 'string') { if (td.textContent !== c || td.children.length) td.textContent = c; }
        else td.replaceChildren(c);
      });
      if (body.children[i] !== r.row) body.insertBefore(r.row, body.children[i] || null);
    });
  }

  function curvePoints(id) {
    const c = state.curves.get(id);
    return c ? Array.from(c.values()).sort((a, b) => a.iteration - b.iteration) : [];
  }
  function termNames(points) {
    const names = new Set();
    points.forEach((p) => Object.keys(p.terms || {}).forEach((t) => names.add(t)));
    return Array.from(names).sort();
  }

  // One uPlot per box, made again only when its series change; otherwise only its data.
  function linePlot(boxId, title, yLabel, names, xs, ys) {
    const box = $(boxId) || document.querySelector('[data-plot="' + boxId + '"]');
    box.dataset.points = String(xs.length);
    if (!havePlots) return;
    const key = title + '|' + names.join('|');
    const data = [xs].concat(ys);
    const p = plots[boxId];
    if (p && p.key === key && box.contains(p.u.root)) { p.u.setData(data); return; }
    if (p) p.u.destroy();
    box.replaceChildren();
    const width = Math.max(400, Math.min(1060, (box.clientWidth || 900)));
    const u = new uPlot({ title: title, width: width, height: 280, scales: { x: { time: false } },
      axes: [{ label: 'iteration' }, { label: yLabel }],
      series: [{ label: 'iteration' }].concat(names.map((n, i) => ({ label: n, stroke: colours[i % colours.length], spanGaps: true }))) }, data, box);
    plots[boxId] = { u: u, key: key };
  }

  function renderJob() {
    const j = state.jobs.get(state.selected);
    $('job-section').hidden = !j;
    if (!j) return;
    $('job-title').textContent = j.name + ' (' + j.id + ')';
    $('job-line').replaceChildren(stateCell(j.state), ' · ' + j.behaviour + ' on ' + (j.robot || '–') + ' · iteration ' +
      j.iteration + '/' + j.iterations + ' · best mean ' + fmt(j.best_mean_reward) + ' · best max ' + fmt(j.best_max_reward) +
      ' · sigma ' + fmt(j.sigma, 3) + ' · ' + fmt(j.seconds_per_iteration, 3) + ' s per iteration · left ' +
      (j.state === 'queued' ? 'queued' : duration(j.time_left_s)));
    $('job-error').textContent = j.error || '';
    document.querySelectorAll('[data-weights]').forEach((b) => { b.disabled = j.iteration === 0; });
    $('cancel-job').disabled = finalStates.includes(j.state);
    $('evaluate').hidden = !state.evals;

    const points = curvePoints(j.id);
    const xs = points.map((p) => p.iteration);
    const box = $('curve-plots');
    if (!box.querySelector('[data-plot="reward-plot"]')) {
      box.replaceChildren(el('div', { class: 'plot', 'data-plot': 'reward-plot' }),
        el('div', { class: 'plot', 'data-plot': 'terms-plot' }));
    }
    linePlot('reward-plot', 'reward per iteration (over its rollouts)', 'reward', ['mean', 'max', 'min'], xs,
      ['mean', 'max', 'min'].map((k) => points.map((p) => p[k])));
    const terms = termNames(points);
    linePlot('terms-plot', 'reward terms (mean over the rollouts)', 'term', terms, xs,
      terms.map((t) => points.map((p) => (p.terms && p.terms[t] ? p.terms[t].mean : null))));
    $('curve-count').textContent = '(' + points.length + ' iterations so far)';
    const last = points.slice(-10).reverse();
    table($('curve-table'), ['iteration', 'mean', 'max', 'min', 'sigma', 'failures', 's'].concat(terms),
      last.map((p) => [p.iteration, fmt(p.mean), fmt(p.max), fmt(p.min), fmt(p.sigma, 3), p.failures, fmt(p.seconds, 3)]
        .concat(terms.map((t) => (p.terms && p.terms[t] ? fmt(p.terms[t].mean) : '–')))));
  }

  function renderCompare() {
    const ids = Array.from(state.compared).filter((id) => state.jobs.has(id));
    $('compare-section').hidden = ids.length === 0;
    if (!ids.length) return;
    const select = $('compare-metric');
    const terms = new Set();
    ids.forEach((id) => termNames(curvePoints(id)).forEach((t) => terms.add(t)));
    const options = ['mean', 'max', 'min', 'sigma'].concat(Array.from(terms).sort().map((t) => 'term ' + t));
    if (Array.from(select.options).map((o) => o.value).join() !== options.join()) {
      const was = select.value;
      select.replaceChildren(...options.map((o) => el('option', { value: o, text: o })));
      if (options.includes(was)) select.value = was;
    }
    const metric = select.value || 'mean';
    const value = (p) => (metric.startsWith('term ') ? (p.terms && p.terms[metric.slice(5)] ? p.terms[metric.slice(5)].mean : null) : p[metric]);
    const xs = Array.from(new Set(ids.flatMap((id) => curvePoints(id).map((p) => p.iteration)))).sort((a, b) => a - b);
    const ys = ids.map((id) => {
      const byIteration = new Map(curvePoints(id).map((p) => [p.iteration, value(p)]));
      return xs.map((x) => (byIteration.has(x) ? byIteration.get(x) : null));
    });
    const labels = ids.map((id) => state.jobs.get(id).name + ' ' + id.slice(0, 6));
    linePlot('compare-plot', metric + ' per iteration', metric, labels, xs, ys);
    table($('compare-table'), ['job', 'state', 'iterations', 'best mean', 'last ' + metric],
      ids.map((id) => {
        const j = state.jobs.get(id), pts = curvePoints(id);
        return [j.name + ' ' + id, j.state, j.iteration + '/' + j.iterations, fmt(j.best_mean_reward),
          pts.length ? fmt(value(pts[pts.length - 1])) : '–'];
      }));
  }
  $('compare-metric').addEventListener('change', render);

  // ---- Campaigns: a graph of steps by dependency depth, each coloured by its state ----

  const stateFill = { waiting: '#f2f2f2', queued: '#e6e6e6', running: '#d4e4fb', done: '#d6f0d6', failed: '#f8d3d8', cancelled: '#f6ecc8' };

  function renderCampaigns() {
    if (!state.campaigns) return;
    $('campaigns-section').hidden = false;
    table($('campaigns'), ['campaign', 'id', 'state', 'steps done', 'updated'], state.campaignList.map((c) =>
      [el('a', { href: '#', text: c.name, onclick: (e) => { e.preventDefault(); showCampaign(c.id); } }), c.id, stateCell(c.state),
        c.steps_done + '/' + c.steps_total, localTime(c.updated)]));
    const c = state.campaigns.get(state.campaign);
    const box = $('campaign-graph');
    if (!c) { box.replaceChildren(); return; }
    const depth = {};
    const byId = new Map(c.steps.map((s) => [s.id, s]));
    const depthOf = (s, seen) => {
      if (depth[s.id] !== undefined) return depth[s.id];
      if (seen.has(s.id)) return 0;  // a cycle the server would have refused
      seen.add(s.id);
      const d = (s.after || []).filter((a) => byId.has(a)).reduce((m, a) => Math.max(m, 1 + depthOf(byId.get(a), seen)), 0);
      return (depth[s.id] = d);
    };
    c.steps.forEach((s) => depthOf(s, new Set()));
    const columns = [];
    c.steps.forEach((s) => (columns[depth[s.id]] = columns[depth[s.id]] || []).push(s));
    const w = 170, h = 46, gapX = 60, gapY = 18;
    const at = {};
    columns.forEach((col, x) => col.forEach((s, y) => { at[s.id] = { x: 10 + x * (w + gapX), y: 10 + y * (h + gapY) }; }));
    const width = 20 + columns.length * (w + gapX), height = 20 + Math.max(...columns.map((col) => col.length)) * (h + gapY);
    const ns = 'http://www.w3.org/2000/svg';
    const svg = (tag, attrs, children) => {
      const e = document.createElementNS(ns, tag);
      Object.entries(attrs).forEach(([k, v]) => e.setAttribute(k, v));
      (children || []).forEach((ch) => e.appendChild(ch));
      return e;
    };
    const text = (x, y, t, extra) => { const e = svg('text', Object.assign({ x: x, y: y }, extra || {})); e.textContent = t; return e; };
    const edges = c.steps.flatMap((s) => (s.after || []).filter((a) => at[a]).map((a) => svg('path', { class: 'edge',
      d: 'M' + (at[a].x + w) + ',' + (at[a].y + h / 2) + ' C' + (at[a].x + w + gapX / 2) + ',' + (at[a].y + h / 2) + ' ' +
        (at[s.id].x - gapX / 2) + ',' + (at[s.id].y + h / 2) + ' ' + at[s.id].x + ',' + (at[s.id].y + h / 2) })));
    const nodes = c.steps.map((s) => {
      const g = svg('g', { class: 'node', 'data-step': s.id, 'data-state': s.state, transform: 'translate(' + at[s.id].x + ',' + at[s.id].y + ')' }, [
        svg('rect', { width: w, height: h, fill: stateFill[s.state] || '#fff' }),
        text(8, 18, s.id, { 'font-weight': 'bold' }),
        text(8, 36, s.kind + ' · ' + s.state, { class: 'state-' + s.state }),
      ]);
      const title = svg('title', {});
      title.textContent = s.id + ': ' + s.state + (s.job ? ', job ' + s.job : '') + (s.eval ? ', eval ' + s.eval : '') + (s.error ? ' — ' + s.error : '');
      g.appendChild(title);
      if (s.job) { g.style.cursor = 'pointer'; g.addEventListener('click', () => select(s.job)); }
      else if (s.eval) { g.style.cursor = 'pointer'; g.addEventListener('click', () => openReport(s.eval, 'html')); }
      return g;
    });
    const defs = svg('defs', {}, [svg('marker', { id: 'arrow', viewBox: '0 0 10 10', refX: 10, refY: 5, markerWidth: 6, markerHeight: 6, orient: 'auto' },
      [svg('path', { d: 'M0,0 L10,5 L0,10 z', fill: '#999' })])]);
    box.replaceChildren(el('h3', { text: c.name + ' — ' + c.state }),
      svg('svg', { width: width, height: height, viewBox: '0 0 ' + width + ' ' + height }, [defs].concat(edges, nodes)));
  }

  async function showCampaign(id) {
    state.campaign = id;
    try {
      const r = await json('/campaigns/' + id);
      if (r.ok) state.campaigns.set(id, r.body);
    } catch (e) { fail('campaign ' + id, e); }
    render();
  }

  // ---- Evaluations and their reports (fetched with the token, opened from memory) ----

  function renderEvals() {
    if (!state.evals) return;
    $('evals-section').hidden = false;
    table($('evals'), ['evaluation', 'id', 'state', 'done', 'error', 'report'], Array.from(state.evals.values()).map((v) =>
      [v.name, v.id, stateCell(v.state), v.done + '/' + v.total, v.error || '',
        v.state === 'done' ? el('span', {}, ['html', 'json', 'csv'].map((k) => el('button', { text: k, 'data-report': k,
          onclick: () => openReport(v.id, k) }))) : '–']));
  }

  async function openReport(id, kind) {
    try {
      const res = await api('/evals/' + id + '/report.' + kind);
      if (!res.ok) throw new Error('report.' + kind + ' answered ' + res.status);
      const type = { html: 'text/html', json: 'application/json', csv: 'text/csv' }[kind];
      const url = URL.createObjectURL(new Blob([await res.arrayBuffer()], { type: type }));
      if (kind === 'html') window.open(url, '_blank');
      else saveUrl(url, 'eval-' + id + '.' + kind);
      setTimeout(() => URL.revokeObjectURL(url), 60000);
    } catch (e) { fail('report of evaluation ' + id, e); }
  }

  // ---- The selected job: curve, definition, weights, cancel, delete ----

  async function loadCurve(id) {
    const r = await json('/jobs/' + id + '/curve');
    if (!r.ok) return;
    const c = state.curves.get(id) || new Map();
    r.body.curve.forEach((p) => c.set(p.iteration, p));
    state.curves.set(id, c);
  }

  async function select(id) {
    state.selected = id;
    $('job-message').textContent = '';
    $('resolved-job').textContent = $('submitted-job').textContent = '…';
    render();
    try {
      await loadCurve(id);
      const d = await json('/jobs/' + id + '/job');
      if (state.selected !== id) return;
      $('resolved-job').textContent = d.ok ? JSON.stringify(d.body.job, null, 2) : d.body.error;
      $('submitted-job').textContent = d.ok ? JSON.stringify(d.body.submitted, null, 2) : '';
    } catch (e) { fail('job ' + id, e); }
    render();
  }

  async function toggleCompare(id, on) {
    if (on) {
      state.compared.add(id);
      try { await loadCurve(id); } catch (e) { fail('curve of ' + id, e); }
    } else state.compared.delete(id);
    render();
  }

  function saveUrl(url, name) {
    const a = el('a', { href: url, download: name });
    document.body.appendChild(a);
    a.click();
    a.remove();
  }

  document.querySelectorAll('[data-weights]').forEach((b) => b.addEventListener('click', async () => {
    const id = state.selected, kind = b.dataset.weights;
    try {
      const res = await api('/jobs/' + id + '/weights/' + kind);
      if (!res.ok) { $('job-message').textContent = (await res.json()).error; return; }
      const url = URL.createObjectURL(await res.blob());
      saveUrl(url, (state.jobs.get(id).name || 'job') + '-' + id + '-' + kind + '.json');
      setTimeout(() => URL.revokeObjectURL(url), 60000);
    } catch (e) { fail('weights', e); }
  }));

  $('cancel-job').addEventListener('click', async () => {
    const id = state.selected;
    $('job-message').textContent = 'cancelling…';
    try {
      const r = await json('/jobs/' + id + '/cancel', { method: 'POST' });
      $('job-message').textContent = r.ok ? 'cancelled' : r.body.error;
      if (r.ok) upsertJob(r.body);
    } catch (e) { fail('cancel', e); }
  });

  $('delete-job').addEventListener('click', async () => {
    const id = state.selected;
    if (!confirm('Delete job ' + id + ' with its iterations and weight files?')) return;
    try {
      const r = await json('/jobs/' + id, { method: 'DELETE' });
      if (r.ok) removeJob(id);
      else $('job-message').textContent = r.body.error;
    } catch (e) { fail('delete', e); }
  });

  // "Evaluate this job's best weights with plan X": a plan path under the server's tree, or a plan's JSON.
  $('evaluate-job').addEventListener('click', async () => {
    const id = state.selected, text = $('eval-plan').value.trim();
    let plan = text;
    if (text.startsWith('{')) {
      try { plan = JSON.parse(text); } catch (e) { $('evaluate-message').textContent = 'the plan is not JSON: ' + e.message; return; }
    }
    $('evaluate-message').textContent = 'submitting…';
    try {
      const r = await json('/jobs/' + id + '/evaluate', { method: 'POST', headers: { 'Content-Type': 'application/json' },
        body: JSON.stringify({ plan: plan }) });
      $('evaluate-message').textContent = r.ok ? 'evaluation ' + r.body.id + ' submitted' : r.body.error;
      $('evaluate-problems').replaceChildren(...(r.body.problems || []).map((p) => el('li', { text: p })));
      if (r.ok) { await loadOptional('/evals', 'evals', 'evals'); render(); }
    } catch (e) { fail('evaluate', e); }
  });

  // ---- Submitting a job file: the server's problems beside the fields they name ----

  $('job-file').addEventListener('change', async (e) => {
    const file = e.target.files[0];
    if (file) $('job-text').value = await file.text();
  });

  $('submit-job').addEventListener('click', async () => {
    const text = $('job-text').value;
    $('submit-message').textContent = 'submitting…';
    showProblems(text, []);
    try {
      const r = await json('/jobs', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: text });
      if (r.ok) {
        $('submit-message').textContent = 'submitted as job ' + r.body.id;
        await refreshJob(r.body.id);
        select(r.body.id);
      } else {
        $('submit-message').textContent = r.body.error;
        showProblems(text, r.body.problems || []);
      }
    } catch (e) { fail('submit', e); }
  });

  function showProblems(text, problems) {
    let file = null;
    try { file = JSON.parse(text); } catch (e) { /* the server said why */ }
    const fields = new Map();
    if (file && typeof file === 'object' && !Array.isArray(file)) Object.keys(file).forEach((k) => fields.set(k, []));
    const general = [];
    problems.forEach((p) => {
      const m = /^field '([^']*)': (.*)$/s.exec(p);
      if (!m) { general.push(p); return; }
      const top = m[1].split(/[.[]/)[0];
      if (!fields.has(top)) fields.set(top, []);
      fields.get(top).push(m[1] === top ? m[2] : m[1] + ': ' + m[2]);
    });
    $('submit-general').replaceChildren(...general.map((p) => el('li', { text: p })));
    const tableBox = $('submit-fields');
    tableBox.hidden = problems.length === 0;
    tableBox.tBodies[0].replaceChildren(...Array.from(fields.entries()).map(([name, why]) => el('tr', {
      'data-field': name, class: why.length ? 'bad' : undefined }, [
      el('td', { class: 'text' }, [el('code', { text: name })]),
      el('td', { class: 'text', text: file && name in file ? JSON.stringify(file[name]).slice(0, 60) : '(not in the file)' }),
      el('td', { class: 'text problem', text: why.length ? why.join('; ') : 'ok' }),
    ])));
  }

  // ---- Plugins and workers ----

  async function loadPlugins() {
    const r = await json('/plugins');
    if (!r.ok) return;
    table($('plugins'), ['behaviour', 'kind', 'rollout s', 'reward terms', 'parameters', 'description'],
      r.body.plugins.map((p) => [p.name, p.kind, fmt(p.rollout_seconds, 3), p.reward.map((t) => t.term).join(', ') || '–',
        p.params.length, el('span', { class: 'muted', text: p.description })]));
  }

  async function loadWorkers() {
    const r = await json('/workers');
    const box = $('workers');
    if (!r.ok) { box.replaceChildren(el('p', { class: 'problem', text: r.body.error })); return; }
    state.workers = r.body;
    if (r.body.executor === 'local') {
      box.replaceChildren(el('p', { text: 'Local pool: ' + r.body.threads + ' worker threads in the server process. ' +
        'Workers on other machines, with their heartbeats, appear here when the server runs with --redis.' }));
      return;
    }
    const now = Date.now() / 1000;
    box.replaceChildren(el('table', { id: 'worker-table' }));
    table($('worker-table'), ['worker', 'last heartbeat', 'ago', 'alive'], r.body.workers.map((w) =>
      [w.name, localTime(w.last_seen), duration(now - w.last_seen), w.alive ? 'yes' : 'no']));
    if (!r.body.workers.length) box.appendChild(el('p', { class: 'muted', text: 'No worker has sent a heartbeat yet (locomod worker --redis URL).' }));
  }

  // ---- State from snapshots and events ----

  function upsertJob(j) {
    const had = state.jobs.get(j.id);
    if (had && had.updated > j.updated) return;  // an event newer than this snapshot came first
    state.jobs.set(j.id, j);
    if (!state.selected) select(j.id);  // the first job to appear is shown without a click
    render();
  }
  function removeJob(id) {
    state.jobs.delete(id);
    state.curves.delete(id);
    state.compared.delete(id);
    if (state.selected === id) state.selected = null;
    render();
  }
  async function refreshJob(id) {
    const r = await json('/jobs/' + id);
    if (r.ok) upsertJob(r.body);
  }

  async function loadOptional(path, key, list) {
    const r = await json(path);
    if (r.status === 404) { state[key] = null; return; }  // this server has no such service
    if (!r.ok) return;
    state[key] = new Map((r.body[list] || []).map((x) => [x.id, Object.assign({}, (state[key] && state[key].get(x.id)) || {}, x)]));
    if (key === 'campaigns') state.campaignList = r.body.campaigns;
  }

  async function loadSnapshot() {
    const r = await json('/jobs');
    const seen = new Set(r.body.jobs.map((j) => j.id));
    Array.from(state.jobs.keys()).filter((id) => !seen.has(id)).forEach(removeJob);
    // Nothing shown yet: the newest job, curve and definition, once the list is in.
    const pick = !state.selected && r.body.jobs.length ? r.body.jobs[r.body.jobs.length - 1].id : null;
    if (pick) state.selected = pick;
    r.body.jobs.forEach(upsertJob);
    const curves = new Set(state.compared);
    if (state.selected && !pick) curves.add(state.selected);
    await Promise.all(Array.from(curves).map(loadCurve));
    await Promise.all([loadOptional('/campaigns', 'campaigns', 'campaigns'), loadOptional('/evals', 'evals', 'evals')]);
    if (state.campaigns && !state.campaign && state.campaignList.length) state.campaign = state.campaignList[state.campaignList.length - 1].id;
    if (state.campaign && state.campaigns) await showCampaign(state.campaign);
    if (pick) await select(pick);
    render();
  }

  function onEvent(type, data) {
    if (type === 'job') {
      if (data.deleted) removeJob(data.id);
      else upsertJob(data);
    } else if (type === 'iteration') {
      const c = state.curves.get(data.job);
      if (c) { c.set(data.point.iteration, data.point); render(); }
    } else if (type === 'campaign' && state.campaigns) {
      state.campaigns.set(data.id, data);
      const row = state.campaignList.find((c) => c.id === data.id);
      const done = data.steps.filter((s) => s.state === 'done').length;
      const summary = { id: data.id, name: data.name, state: data.state, steps_done: done, steps_total: data.steps.length,
        created: data.created, updated: data.updated };
      if (row) Object.assign(row, summary); else state.campaignList.push(summary);
      if (!state.campaign) state.campaign = data.id;
      render();
    } else if (type === 'eval' && state.evals) {
      state.evals.set(data.id, data);
      render();
    } else if (type === 'worker') {
      loadWorkers().catch((e) => fail('workers', e));
    }
  }

  // EventSource cannot send an Authorization header, so the stream is read with fetch() and
  // parsed here: blocks separated by a blank line, "event:" and "data:" lines, ":" comments.
  function dispatchBlock(block) {
    let type = 'message';
    const data = [];
    block.split('\n').forEach((line) => {
      if (line.startsWith(':')) return;
      const colon = line.indexOf(':');
      const field = colon < 0 ? line : line.slice(0, colon);
      const value = colon < 0 ? '' : line.slice(colon + 1).replace(/^ /, '');
      if (field === 'event') type = value;
      else if (field === 'data') data.push(value);
    });
    if (!data.length) return;
    try { onEvent(type, JSON.parse(data.join('\n'))); } catch (e) { fail('event ' + type, e); }
  }

  function setConnection(cls, text) {
    $('connection').className = 'status ' + cls;
    $('connection').textContent = text;
  }

  let listening = false;
  async function listen() {
    if (listening) return;
    listening = true;
    for (;;) {
      try {
        const res = await api('/events', { cache: 'no-store' });
        if (res.status === 404) { setConnection('down', 'no live events on this server'); await loadSnapshot(); break; }
        if (!res.ok || !res.body) throw new Error('GET /events answered ' + res.status);
        setConnection('live', 'live');
        // Subscribed first, then the snapshot: an event that lands in between is applied twice,
        // which changes nothing (points are keyed by iteration, jobs by their update time).
        await loadSnapshot();
        const reader = res.body.getReader();
        const decoder = new TextDecoder();
        let buffer = '';
        for (;;) {
          const { value, done } = await reader.read();
          if (done) break;
          buffer += decoder.decode(value, { stream: true }).replace(/\r\n?/g, '\n');
          let at;
          while ((at = buffer.indexOf('\n\n')) >= 0) {
            dispatchBlock(buffer.slice(0, at));
            buffer = buffer.slice(at + 2);
          }
        }
      } catch (e) {
        if (e instanceof AuthError) break;
      }
      // The server stopped, or dropped this client for falling behind: wait, then reload it all.
      setConnection('down', 'reconnecting…');
      await new Promise((r) => setTimeout(r, 2000));
    }
    listening = false;
  }

  let workerTimer = null;
  async function start() {
    try {
      const health = await json('/health');
      if (!health.ok) throw new Error('GET /health answered ' + health.status);
      $('token-form').hidden = true;
      $('main').hidden = false;
      $('failure').hidden = true;
      $('server').textContent = 'locomod ' + health.body.version + ' · ' + health.body.workers + ' workers';
      await Promise.all([loadPlugins(), loadWorkers()]);
      // Workers send heartbeats to Redis, not to this page: their list is read again every few seconds.
      if (!workerTimer && state.workers && state.workers.executor === 'redis')
        workerTimer = setInterval(() => loadWorkers().catch((e) => fail('workers', e)), 5000);
      listen();
    } catch (e) {
      fail('cannot reach the server', e);
    }
  }

  if (!havePlots) $('library-note').hidden = false;
  start();
})();
