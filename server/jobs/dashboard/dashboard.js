// The dashboard of `locomod serve`: a page of jobs the server filters, sorts and pages, their live
// learning curves (pushed through GET /events), comparisons, definitions, weights, notes and
// tags, submission with the server's field-by-field problems, plugins, workers, and the
// campaigns and evaluations where the server has them; what it shows is in the address (the
// view). The parts it uses (requests with the token, the view, the list's query, plots, curves,
// the campaign graph) are the dashboard_*.js before it.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const { $, el, fmt, duration, localTime, table, stateCell, finalStates, api, json, AuthError } = LD;

  const state = {
    view: LD.readView(),  // what the address says is shown (dashboard_view.js)
    page: [],             // ids of the job list's page, in the server's order
    total: 0,             // jobs matching the list's filters, on every page
    jobs: new Map(),      // id -> summary (GET /jobs/{id}): the page's, the selected and compared jobs
    curves: new Map(),    // id -> Map iteration -> point, for jobs whose curve was loaded
    definitions: new Map(),  // id -> the resolved job (GET /jobs/{id}/job), once fetched
    submitted: new Map(),    // id -> the job file as submitted
    log: null,            // the selected job's log: { id, lines, seen: Set of time|text }
    selected: null,       // job id shown in the job section
    compared: new Set(),  // job ids overlaid in the compare plot
    campaigns: undefined, // Map id -> campaign (GET /campaigns/{id}), null without the route, undefined before it answered
    campaignList: [],
    campaign: null,       // id of the campaign drawn
    stepJobs: new Map(),  // id -> { iteration, iterations } of the drawn campaign's jobs
    evals: undefined,     // Map id -> eval, null without the route, undefined before it answered
    workers: null,
  };
  state.selected = state.view.job || null;
  state.compared = new Set(state.view.cmp);
  state.campaign = state.view.campaign || null;

  /// The address follows what is shown.
  function saveView() {
    const v = state.view;
    v.job = state.selected || '';
    v.cmp = Array.from(state.compared);
    v.campaign = state.campaign || '';
    if ($('compare-metric').options.length) v.metric = $('compare-metric').value === 'mean' ? '' : $('compare-metric').value;
    LD.writeView(v);
  }

  function fail(what, e) {
    if (e instanceof AuthError) return;
    $('failure').hidden = false;
    $('failure').textContent = what + ': ' + (e && e.message ? e.message : e);
  }

  // ---- Rendering: only the parts that changed (render('job') after the selected job's curve
  // came), the list in a task of its own before the plots, so that its rows show while the
  // curves are drawn; what events change at most every 100 ms however fast they come ----

  const parts = { jobs: () => renderJobs(), campaigns: () => renderCampaigns(), evals: () => renderEvals(),
    job: () => renderJob(), compare: () => renderCompare() };
  const plotted = ['job', 'compare'];
  const dirty = new Set();
  let renderTimer = null, renderAt = Infinity, lastRender = -Infinity;
  /// Renders `what` (every part without) in the next task.
  function render(...what) { schedule(what, 0); }
  /// Renders what an event changed: not sooner than 100 ms after the last render.
  function renderLive(...what) { schedule(what, Math.max(0, lastRender + 100 - performance.now())); }
  function schedule(what, delay) {
    (what.length ? what : Object.keys(parts)).forEach((p) => dirty.add(p));
    const at = performance.now() + delay;
    if (renderTimer !== null && renderAt <= at) return;
    clearTimeout(renderTimer);
    renderAt = at;
    renderTimer = setTimeout(() => {
      renderTimer = null;
      renderAt = Infinity;
      lastRender = performance.now();
      const now = Object.keys(parts).filter((p) => dirty.has(p));
      dirty.clear();
      saveView();
      drawParts(now.filter((p) => !plotted.includes(p)));
      const plots = now.filter((p) => plotted.includes(p));
      if (plots.length) setTimeout(() => drawParts(plots), 0);
    }, delay);
  }
  /// A part that throws does not keep the others from being drawn; its error is still thrown
  /// (the page's error, for its tests), after them.
  function drawParts(names) {
    names.forEach((p) => {
      try { parts[p](); } catch (e) { setTimeout(() => { throw e; }, 0); }
    });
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
  /// The campaign's name once the campaigns are loaded, its id until then ('' for none).
  function campaignName(id) {
    const c = id && state.campaignList.find((x) => x.id === id);
    return c ? c.name : id;
  }
  /// The name cell: the name, the campaign step that made the job, its tags.
  function nameCell(j) {
    const shown = [j.name];
    if (j.campaign) {
      shown.push(el('span', { class: 'campaign-step', title: 'campaign ' + j.campaign,
        text: 'step ' + j.step + ' of ' + campaignName(j.campaign) }));
    }
    (j.tags || []).forEach((t) => shown.push(el('span', { class: 'tag', text: t })));
    return el('span', {}, shown);
  }
  function renderJobs() {
    const body = $('jobs').tBodies[0];
    const jobs = state.page.map((id) => state.jobs.get(id)).filter(Boolean);
    const filtered = ['q', 'state', 'behaviour', 'robot', 'tag', 'of'].some((k) => state.view[k]);
    $('no-jobs').hidden = jobs.length > 0;
    $('no-jobs').textContent = filtered ? 'No job matches these filters.' : 'No jobs yet: submit one below.';
    LD.showPager(state.view, jobs.length, state.total);
    LD.showSort($('jobs'), state.view.sort);
    LD.showFilters(state.view);
    const onPage = new Set(state.page);
    Array.from(jobRows.keys()).filter((id) => !onPage.has(id)).forEach((id) => { jobRows.get(id).row.remove(); jobRows.delete(id); });
    jobs.forEach((j, i) => {
      const r = jobRow(j.id);
      r.row.dataset.state = j.state;
      r.row.classList.toggle('selected', j.id === state.selected);
      r.box.checked = state.compared.has(j.id);
      const share = j.iterations ? j.iteration / j.iterations : 0;
      const progress = j.iteration + '/' + j.iterations;
      // Cells of elements are made again only when what they show changed (keyed by it).
      const contents = [
        [() => nameCell(j), 'text', JSON.stringify([j.name, campaignName(j.campaign), j.step, j.tags])],
        [j.id, 'text muted'],
        [() => stateCell(j.state), 'text job-state', j.state],
        [j.behaviour, 'text'],
        [j.robot || '–', 'text'],
        [() => el('span', {}, [el('span', { class: 'bar-box' }, [el('span', { class: 'bar', style: 'width:' + Math.round(80 * share) + 'px' })]),
          progress]), '', progress],
        [j.state === 'queued' ? 'queued' : duration(j.time_left_s), ''],
        [fmt(j.best_mean_reward), ''],
        [fmt(j.mean_reward), ''],
        [localTime(j.updated), 'text muted'],
      ];
      contents.forEach(([c, cls, key], k) => {
        const td = r.cells[k];
        if (td.className !== cls) td.className = cls;
        if (typeof c === 'string') { if (td.textContent !== c || td.children.length) td.textContent = c; }
        else if (td.dataset.key !== key) { td.replaceChildren(c()); td.dataset.key = key; }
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

  function plot(name, title, yLabel, names, xs, ys) {
    LD.linePlot($(name) || document.querySelector('[data-plot="' + name + '"]'), title, yLabel, names, xs, ys);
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
    const w = state.view.smooth;
    const terms = termNames(points);
    // The plots are made once the job's curve is here: made before it, they would take the main
    // thread while the curve comes, and the curve would wait for them.
    if (state.curves.has(j.id)) {
      plot('reward-plot', 'reward per iteration (over its rollouts)', 'reward', ['mean', 'max', 'min'], xs,
        ['mean', 'max', 'min'].map((k) => LD.smooth(points.map((p) => p[k]), w)));
      plot('terms-plot', 'reward terms (mean over the rollouts)', 'term', terms, xs,
        terms.map((t) => LD.smooth(points.map((p) => (p.terms && p.terms[t] ? p.terms[t].mean : null)), w)));
    }
    renderLog();
    $('tags-shown').textContent = (j.tags || []).join(', ');
    $('curve-count').textContent = '(' + points.length + ' iterations so far)';
    const last = points.slice(-10).reverse();
    table($('curve-table'), ['iteration', 'mean', 'max', 'min', 'sigma', 'failures', 's'].concat(terms),
      last.map((p) => [p.iteration, fmt(p.mean), fmt(p.max), fmt(p.min), fmt(p.sigma, 3), p.failures, fmt(p.seconds, 3)]
        .concat(terms.map((t) => (p.terms && p.terms[t] ? fmt(p.terms[t].mean) : '–')))));
  }

  const logLines = 500;  // what the server keeps of a job's log (kJobLogLines, server/jobs/job_store.h)
  /// The selected job's log, its new lines appended (a line per iteration: not all drawn again).
  function renderLog() {
    const box = $('job-log'), log = state.log;
    if (!log || log.id !== state.selected) { box.replaceChildren(); delete box.dataset.job; return; }
    if (box.dataset.job !== log.id || log.redraw) { box.replaceChildren(); box.dataset.job = log.id; log.redraw = false; }
    const added = log.lines.length - box.childElementCount;
    // Read the box's layout only when lines come into an open log: a read after the page's
    // other changes makes the browser lay out the whole page there and then, at every render.
    const atEnd = added > 0 && $('log').open && box.scrollTop + box.clientHeight >= box.scrollHeight - 4;
    for (let i = box.childElementCount; i < log.lines.length; ++i) {
      const l = log.lines[i];
      box.appendChild(el('span', { class: 'log-' + l.level, text: new Date(l.time * 1000).toLocaleTimeString() + ' ' +
        (l.level === 'info' ? '' : l.level + ': ') + l.text + '\n' }));
    }
    if (atEnd) box.scrollTop = box.scrollHeight;
    $('log-count').textContent = '(' + log.lines.length + ' lines' + (log.lines.length >= logLines ? ', the last ones' : '') + ')';
  }
  function addLogLines(id, lines) {
    if (!state.log || state.log.id !== id) return;
    const log = state.log, last = log.lines.length ? log.lines[log.lines.length - 1].time : -Infinity;
    lines.forEach((l) => {
      const key = l.time + '|' + l.text;  // the same line from the snapshot and an event is one
      if (log.seen.has(key)) return;
      log.seen.add(key);
      log.lines.push(l);
      // A line older than the last drawn (a snapshot after events) puts every line in its place again.
      if (l.time < last) log.redraw = true;
    });
    if (log.redraw) log.lines.sort((a, b) => a.time - b.time);
    if (log.lines.length > logLines) { log.lines.splice(0, log.lines.length - logLines); log.redraw = true; }
  }
  /// GET /jobs/{id}/log, merged with the lines events brought meanwhile.
  async function loadLog(id) {
    if (!state.log || state.log.id !== id) state.log = { id: id, lines: [], seen: new Set() };
    const r = await json('/jobs/' + id + '/log');
    if (r.ok) addLogLines(id, r.body.lines);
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
      const wanted = was || state.view.metric;
      if (options.includes(wanted)) select.value = wanted;
    }
    const metric = select.value || 'mean';
    const value = (p) => (metric.startsWith('term ') ? (p.terms && p.terms[metric.slice(5)] ? p.terms[metric.slice(5)].mean : null) : p[metric]);
    const xs = Array.from(new Set(ids.flatMap((id) => curvePoints(id).map((p) => p.iteration)))).sort((a, b) => a - b);
    const ys = ids.map((id) => {
      const byIteration = new Map(curvePoints(id).map((p) => [p.iteration, value(p)]));
      return LD.smooth(xs.map((x) => (byIteration.has(x) ? byIteration.get(x) : null)), state.view.smooth);
    });
    const labels = ids.map((id) => state.jobs.get(id).name + ' ' + id.slice(0, 6));
    plot('compare-plot', metric + ' per iteration', metric, labels, xs, ys);
    renderGroups(ids, metric, value, xs);
    LD.parameterTable($('params-table'), labels, ids.map((id) => state.definitions.get(id) || null), $('params-differ').checked);
    table($('compare-table'), ['job', 'state', 'iterations', 'best mean', 'last ' + metric],
      ids.map((id) => {
        const j = state.jobs.get(id), pts = curvePoints(id);
        return [j.name + ' ' + id, j.state, j.iteration + '/' + j.iterations, fmt(j.best_mean_reward),
          pts.length ? fmt(value(pts[pts.length - 1])) : '–'];
      }));
  }
  $('compare-metric').addEventListener('change', () => render('compare'));
  $('scatter-field').addEventListener('change', () => { state.view.scatter = $('scatter-field').value; render('compare'); });
  $('params-differ').addEventListener('change', () => render('compare'));

  /// The compared jobs grouped by the ticked fields of their definitions (those that differ,
  /// short ones), each group's mean +- SD of `metric`; and the scatter of the field picked
  /// against their best mean rewards.
  function renderGroups(ids, metric, value, xs) {
    const defs = ids.map((id) => state.definitions.get(id) || null);
    const differing = LD.parameterRows(defs).filter((r) => r.differ && r.values.every((v) => v.length <= 60)).map((r) => r.field);
    LD.groupFields($('group-fields'), differing, state.view.group, (fields) => { state.view.group = fields; render('compare'); });
    const fields = state.view.group.filter((f) => differing.includes(f));
    $('group-plot').hidden = !fields.length;
    if (fields.length) {
      const groups = LD.groupJobs(ids, defs, fields).map((g) => {
        const rows = g.ids.map((id) => {
          const byIteration = new Map(curvePoints(id).map((p) => [p.iteration, value(p)]));
          return xs.map((x) => (byIteration.has(x) ? byIteration.get(x) : null));
        });
        return Object.assign(g, LD.meanSd(rows, xs.length));
      });
      LD.bandPlot($('group-plot'), metric + ' per iteration, mean ± SD by ' + fields.join(', '), metric, groups, xs);
    }
    const flat = defs.map((d) => (d ? LD.flatDefinition(d) : {}));
    const numeric = differing.filter((f) => flat.every((d) => f in d && isFinite(Number(d[f]))));
    LD.setOptions('scatter-field', numeric.map((f) => ({ value: f, text: f })));
    $('scatter-field').value = numeric.includes(state.view.scatter) ? state.view.scatter : '';
    const field = $('scatter-field').value;
    $('scatter-plot').hidden = !field;
    if (field) LD.scatterPlot($('scatter-plot'), field, ids.map((id, i) => ({ x: Number(flat[i][field]), y: state.jobs.get(id).best_mean_reward }))
      .filter((p) => p.y !== null && p.y !== undefined));
  }

  /// The job's stored definition ({job, submitted}), fetched once: it does not change.
  async function loadDefinition(id) {
    if (state.definitions.has(id)) return state.definitions.get(id);
    const d = await json('/jobs/' + id + '/job');
    if (!d.ok) return null;
    state.definitions.set(id, d.body.job);
    state.submitted.set(id, d.body.submitted);
    return d.body.job;
  }

  // ---- Campaigns: the list, and the graph of the one picked (dashboard_graph.js) ----

  function renderCampaigns() {
    if (!state.campaigns) return;
    $('campaigns-section').hidden = false;
    $('filter-campaign').hidden = state.campaignList.length === 0 && !state.view.of;
    LD.setOptions('filter-campaign', state.campaignList.map((c) => ({ value: c.id, text: c.name + ' (' + c.id.slice(-6) + ')' })));
    table($('campaigns'), ['campaign', 'id', 'state', 'steps done', 'updated', ''], state.campaignList.map((c) =>
      [el('a', { href: '#', text: c.name, onclick: (e) => { e.preventDefault(); showCampaign(c.id); } }), c.id, stateCell(c.state),
        c.steps_done + '/' + c.steps_total, localTime(c.updated), workButtons('/campaigns', 'campaign', c)]));
    const c = state.campaigns.get(state.campaign);
    const box = $('campaign-graph');
    if (!c || !c.steps) { box.replaceChildren(); return; }
    box.replaceChildren(el('h3', { text: c.name + ' — ' + c.state }),
      LD.campaignGraph(c, (step) => (step.job ? select(step.job) : openReport(step.eval, 'html')), (id) => state.stepJobs.get(id)));
  }

  /// Draws the campaign, its job steps with their progress (its jobs by the list's campaign
  /// filter; their events keep it up to date).
  async function showCampaign(id) {
    if (state.campaign !== id) state.stepJobs = new Map();
    state.campaign = id;
    try {
      const [r, jobs] = await Promise.all([json('/campaigns/' + id), json('/jobs?campaign=' + encodeURIComponent(id) + '&limit=1000')]);
      if (r.ok) state.campaigns.set(id, r.body);
      if (jobs.ok && state.campaign === id) jobs.body.jobs.forEach(stepProgress);
    } catch (e) { fail('campaign ' + id, e); }
    render();
  }
  /// A job of the drawn campaign: its progress for the graph.
  function stepProgress(j) {
    if (j.campaign !== state.campaign) return false;
    state.stepJobs.set(j.id, { iteration: j.iteration, iterations: j.iterations });
    return true;
  }

  // ---- Evaluations and their reports (fetched with the token, opened from memory) ----

  function renderEvals() {
    if (!state.evals) return;
    $('evals-section').hidden = false;
    table($('evals'), ['evaluation', 'id', 'state', 'done', 'error', 'report'], Array.from(state.evals.values()).map((v) =>
      [v.name, v.id, stateCell(v.state), v.done + '/' + v.total, v.error || '',
        v.state === 'done' ? el('span', {}, ['html', 'json', 'csv'].map((k) => el('button', { text: k, 'data-report': k,
          onclick: () => openReport(v.id, k) })).concat([el('a', { href: '#report=' + v.id, text: 'link', 'data-report-link': v.id })]))
          : '–', workButtons('/evals', 'evaluation', v)]));
  }

  /// The report the address names (#report=ID), shown in the page: a link to it works in any
  /// browser that has the token, which a report's own URL cannot carry. Its fragment names the
  /// evaluation, for the report's links to its replays (report.js).
  async function showReport(id) {
    if (!id) { $('report-section').hidden = true; LD.clearFrame($('report-frame')); return; }
    try {
      await LD.showInFrame($('report-frame'), '/evals/' + LD.reportId(id) + '/report.html', '#eval=' + id);
      $('report-title').textContent = id;
      $('report-section').hidden = false;
    } catch (e) { fail('report of evaluation ' + id, e); }
  }
  $('report-close').addEventListener('click', () => {
    state.view.report = '';
    saveView();
    showReport('');
  });

  /// The replay the address names (#replay=EVALID/recordings/NAME.html), opened at its time
  /// (&t=, seconds), shown in the page: the report's links lead here.
  const replay = { path: '', t: '' };  // what the frame shows: the replay, and its time as last said
  async function showReplay(path, t) {
    const frame = $('replay-frame');
    if (!path) { $('replay-section').hidden = true; LD.clearFrame(frame); replay.path = replay.t = ''; return; }
    try {
      const r = LD.replayOf(path);
      // The same replay at another time (the address edited): it seeks when its fragment changes.
      if (path === replay.path) { if (t !== replay.t) frame.src = frame.dataset.blob + '#t=' + (t || '0'); }
      else await LD.showInFrame(frame, '/evals/' + r.eval + '/' + r.file, t ? '#t=' + t : '');
      Object.assign(replay, { path: path, t: t });
      $('replay-title').textContent = r.file.slice('recordings/'.length) + ' of ' + r.eval;
      $('replay-report').href = '#report=' + r.eval;
      $('replay-section').hidden = false;
    } catch (e) { fail('replay', e); }
  }
  $('replay-close').addEventListener('click', () => {
    state.view.replay = state.view.t = '';
    saveView();
    showReplay('');
  });
  // The replay says its time as its cursor moves (replay.js, to its parent of the same origin):
  // the address keeps it, so that a copied link opens the replay at that moment.
  window.addEventListener('message', (e) => {
    const frame = $('replay-frame'), m = e.data;
    if (e.source !== frame.contentWindow || e.origin !== location.origin || !m || m.type !== 'locomod-replay-time') return;
    // A message of the page the frame showed before this one is not this replay's time.
    if (m.page !== frame.dataset.blob || !/^[0-9]+(\.[0-9]+)?$/.test(m.t)) return;
    replay.t = state.view.t = Number(m.t) ? m.t : '';
    saveView();
  });

  /// Cancel (while it runs) and Delete for a campaign or an evaluation; the server's events, or
  /// the list read again, show the outcome.
  function workButtons(base, what, w) {
    const act = async (method, path) => {
      try {
        const r = await json(base + '/' + w.id + path, { method: method });
        if (!r.ok) throw new Error(r.body.error);
        await loadOptional(base, base === '/evals' ? 'evals' : 'campaigns', base.slice(1));
        render();
      } catch (e) { fail(what + ' ' + w.id, e); }
    };
    const running = !finalStates.includes(w.state);
    return el('span', {}, [
      el('button', { text: 'cancel', 'data-cancel': w.id, disabled: !running, onclick: () => act('POST', '/cancel') }),
      el('button', { text: 'delete', 'data-delete': w.id, onclick: () => {
        if (confirm('Delete ' + what + ' ' + w.id + (base === '/campaigns' ? ' with its jobs?' : '?'))) act('DELETE', '');
      } })]);
  }

  async function openReport(id, kind) {
    try {
      const res = await api('/evals/' + id + '/report.' + kind);
      if (!res.ok) throw new Error('report.' + kind + ' answered ' + res.status);
      const type = { html: 'text/html', json: 'application/json', csv: 'text/csv' }[kind];
      const url = URL.createObjectURL(new Blob([await res.arrayBuffer()], { type: type }));
      if (kind === 'html') window.open(url + '#eval=' + id, '_blank');
      else LD.saveUrl(url, 'eval-' + id + '.' + kind);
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
    if (!state.jobs.has(id)) {
      // A job off the list's page (a link, a campaign step): fetched alone.
      const r = await json('/jobs/' + id).catch((e) => { fail('job ' + id, e); return null; });
      if (!r || !r.ok) { if (state.selected === id) state.selected = null; render(); return; }
      state.jobs.set(id, r.body);
    }
    $('job-message').textContent = '';
    showNotes(state.jobs.get(id));
    $('resolved-job').textContent = $('submitted-job').textContent = '…';
    render();
    try {
      // The curve first, alone: what is in view. The definition and the log are in closed boxes.
      await loadCurve(id);
      if (state.selected === id) render('job');
      const [job] = await Promise.all([loadDefinition(id), loadLog(id)]);
      if (state.selected !== id) return;
      $('resolved-job').textContent = job ? JSON.stringify(job, null, 2) : 'no definition';
      $('submitted-job').textContent = job ? JSON.stringify(state.submitted.get(id), null, 2) : '';
    } catch (e) { fail('job ' + id, e); }
    render('job');
  }

  async function toggleCompare(id, on) {
    if (on) {
      state.compared.add(id);
      try {
        if (!state.jobs.has(id)) await refreshJob(id);
        await Promise.all([loadCurve(id), loadDefinition(id)]);
      } catch (e) { fail('curve of ' + id, e); }
    } else state.compared.delete(id);
    render();
  }


  document.querySelectorAll('[data-weights]').forEach((b) => b.addEventListener('click', async () => {
    const id = state.selected, kind = b.dataset.weights;
    try {
      const res = await api('/jobs/' + id + '/weights/' + kind);
      if (!res.ok) { $('job-message').textContent = (await res.json()).error; return; }
      const url = URL.createObjectURL(await res.blob());
      LD.saveUrl(url, (state.jobs.get(id).name || 'job') + '-' + id + '-' + kind + '.json');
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

  // Retry: the same job file again, as a new job. Clone: that file in the form, to change first.
  $('retry-job').addEventListener('click', async () => {
    const id = state.selected;
    $('job-message').textContent = 'submitting…';
    try {
      if (!state.submitted.has(id)) await loadDefinition(id);
      const r = await json('/jobs', { method: 'POST', body: JSON.stringify(state.submitted.get(id)) });
      if (!r.ok) { $('job-message').textContent = r.body.error; return; }
      await refreshJob(r.body.id);
      await select(r.body.id);
      $('job-message').textContent = 'submitted again as ' + r.body.id + ' (from ' + id + ')';
    } catch (e) { fail('retry', e); }
  });
  $('clone-job').addEventListener('click', async () => {
    const id = state.selected;
    try {
      if (!state.submitted.has(id)) await loadDefinition(id);
      $('job-text').value = JSON.stringify(state.submitted.get(id), null, 2);
      $('submit-section').scrollIntoView();
      $('job-text').focus();
    } catch (e) { fail('clone', e); }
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

  // ---- The list's filters, sort and pages; the curves' smoothing and CSV; notes and tags ----

  const relist = () => { render(); loadList().catch((e) => fail('job list', e)); };
  LD.filterControls(() => state.view, relist);
  LD.sortableHeaders($('jobs'), () => state.view, (sort) => { state.view.sort = sort; state.view.page = 1; relist(); });
  $('page-prev').addEventListener('click', () => { state.view.page = Math.max(1, state.view.page - 1); relist(); });
  $('page-next').addEventListener('click', () => { state.view.page += 1; relist(); });
  $('smoothing').value = String(state.view.smooth);
  if (!$('smoothing').value) $('smoothing').value = '0';
  $('smoothing').addEventListener('change', () => { state.view.smooth = Number($('smoothing').value); render(); });

  $('reset-zoom').addEventListener('click', LD.resetZoom);
  $('export-csv').addEventListener('click', () => {
    const id = state.selected, j = state.jobs.get(id);
    if (!j) return;
    const url = URL.createObjectURL(new Blob([LD.curveCsv(curvePoints(id))], { type: 'text/csv' }));
    LD.saveUrl(url, (j.name || 'job') + '-' + id + '-curve.csv');
    setTimeout(() => URL.revokeObjectURL(url), 60000);
  });

  function showNotes(j) {
    $('job-notes').value = j ? j.notes || '' : '';
    $('job-tags').value = j ? (j.tags || []).join(', ') : '';
    $('notes-message').textContent = '';
  }
  $('save-notes').addEventListener('click', async () => {
    const id = state.selected;
    const tags = $('job-tags').value.split(',').map((t) => t.trim()).filter(Boolean);
    $('notes-message').textContent = 'saving…';
    try {
      const r = await json('/jobs/' + id, { method: 'PATCH', body: JSON.stringify({ notes: $('job-notes').value, tags: tags }) });
      $('notes-message').textContent = r.ok ? 'saved' : r.body.error + (r.body.problems ? ': ' + r.body.problems.join('; ') : '');
      if (r.ok) { state.jobs.set(id, r.body); upsertJob(r.body); }
    } catch (e) { fail('notes', e); }
  });

  LD.submitForm(async (id) => {
    await refreshJob(id);
    select(id);
  }, fail);

  // ---- Plugins and workers ----

  async function loadPlugins() {
    const r = await json('/plugins');
    if (!r.ok) return;
    LD.setOptions('filter-behaviour', r.body.plugins.map((p) => ({ value: p.name, text: p.name })));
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

  /// A job's new summary (from an event or an answer). A job new to the page, or one whose change
  /// may move it in or out of a filtered list, has the list asked for again (soon, once for many).
  function upsertJob(j) {
    const had = state.jobs.get(j.id);
    if (had && had.updated > j.updated) return;  // an event newer than this snapshot came first
    const onPage = state.page.includes(j.id);
    const filtered = ['q', 'state', 'behaviour', 'robot', 'tag', 'of'].some((k) => state.view[k]);
    if (onPage || j.id === state.selected || state.compared.has(j.id)) state.jobs.set(j.id, j);
    const before = seenStates.get(j.id);
    seenStates.set(j.id, j.state);
    // Iterations of a job on another page change nothing here; a new job or a new state may.
    if (before === undefined ? !onPage : filtered && before !== j.state) listSoon();
    // Only what shows the job: 200 jobs training elsewhere cost the page no drawing.
    const shownIn = [onPage && 'jobs', j.id === state.selected && 'job', state.compared.has(j.id) && 'compare',
      stepProgress(j) && 'campaigns'].filter(Boolean);
    if (shownIn.length) renderLive(...shownIn);
  }
  function removeJob(id) {
    state.jobs.delete(id);
    state.curves.delete(id);
    state.compared.delete(id);
    if (state.selected === id) state.selected = null;
    if (state.page.includes(id)) listSoon();
    render();
  }

  const seenStates = new Map();  // id -> the last state seen of every job the page heard of

  /// The list's page again, within a second, however many jobs changed meanwhile.
  let listTimer = null;
  function listSoon() {
    if (listTimer) return;
    listTimer = setTimeout(() => { listTimer = null; loadList().catch((e) => fail('job list', e)); }, 1000);
  }

  /// GET /jobs for the view's filters, sort and page; with nothing selected, its first job is.
  async function loadList() {
    const r = await json('/jobs?' + LD.listQuery(state.view));
    if (!r.ok) { fail('job list', new Error(r.body.error)); return; }
    // Past the last page (jobs deleted meanwhile, or an old link): the last page there is.
    if (!r.body.jobs.length && r.body.total && state.view.page > 1) {
      state.view.page = Math.ceil(r.body.total / LD.pageSize);
      return loadList();
    }
    state.page = r.body.jobs.map((j) => j.id);
    state.total = r.body.total;
    const keep = new Set(state.page.concat(Array.from(state.compared), state.selected ? [state.selected] : []));
    Array.from(state.jobs.keys()).filter((id) => !keep.has(id)).forEach((id) => { state.jobs.delete(id); state.curves.delete(id); });
    r.body.jobs.forEach((j) => {
      seenStates.set(j.id, j.state);
      const had = state.jobs.get(j.id);
      if (!had || had.updated <= j.updated) state.jobs.set(j.id, j);
    });
    render();
    if (!state.selected && state.page.length) await select(state.page[0]);
  }

  /// Shows what the address says (a link opened, or its hash changed by hand).
  async function applyView() {
    state.view = LD.readView();
    // The replay's time as the address said it: the replay may say another before it is asked to seek.
    const wanted = { replay: state.view.replay, t: state.view.t };
    state.selected = state.view.job || null;
    state.compared = new Set(state.view.cmp);
    state.campaign = state.view.campaign || state.campaign;
    $('smoothing').value = String(state.view.smooth);
    if (!$('smoothing').value) $('smoothing').value = '0';
    await Promise.all(Array.from(state.compared).filter((id) => !state.jobs.has(id)).map((id) => refreshJob(id).catch(() => null)));
    await Promise.all(Array.from(state.compared).map((id) => Promise.all([loadCurve(id), loadDefinition(id)]).catch(() => null)));
    await loadList();
    if (state.selected) await select(state.selected);
    if (state.campaign && state.campaigns) await showCampaign(state.campaign);
    await showReport(state.view.report);
    await showReplay(wanted.replay, wanted.t);
  }
  // The page writes the address with replaceState, which fires no hashchange: this is a person's edit.
  window.addEventListener('hashchange', () => { applyView().catch((e) => fail('view', e)); });
  async function refreshJob(id) {
    const r = await json('/jobs/' + id);
    if (r.ok) { state.jobs.set(id, r.body); upsertJob(r.body); }
  }

  async function loadOptional(path, key, list) {
    const r = await json(path);
    if (r.status === 404) { state[key] = null; return; }  // this server has no such service
    if (!r.ok) return;
    // Events that came before the answer are kept where they are newer than it; at the first
    // load (nothing known before it, so nothing stale) also those the answer did not have yet.
    const first = state[key] === undefined, had = state[key] || new Map();
    state[key] = new Map((r.body[list] || []).map((x) => {
      const old = had.get(x.id);
      return [x.id, old && old.updated > x.updated ? old : Object.assign({}, old || {}, x)];
    }));
    if (first) had.forEach((v, id) => { if (!state[key].has(id)) state[key].set(id, v); });
    if (key === 'campaigns') {
      const listed = new Set(r.body.campaigns.map((c) => c.id));
      state.campaignList = r.body.campaigns.concat(first ? state.campaignList.filter((c) => !listed.has(c.id)) : []);
    }
  }

  /// Everything again (at the start, and after the event stream was lost): the list's page, the
  /// selected and compared jobs with their curves, the campaigns and evaluations.
  /// The first screen's (the list's page, the selected job and its curve) before the compared
  /// jobs' curves, which would only slow them down on a busy machine. The campaigns and
  /// evaluations are asked for at once: their events are taken only once they are loaded.
  async function loadSnapshot() {
    const others = Promise.all([loadOptional('/campaigns', 'campaigns', 'campaigns'), loadOptional('/evals', 'evals', 'evals')]);
    const wanted = Array.from(state.compared).concat(state.selected ? [state.selected] : []);
    await Promise.all(wanted.map(async (id) => {
      const r = await json('/jobs/' + id);
      if (r.ok) state.jobs.set(id, r.body);
      else if (r.status === 404) removeJob(id);
    }));
    const selected = state.selected;
    await loadList();
    if (selected && selected === state.selected) await select(selected);
    await Promise.all([others].concat(Array.from(state.compared).map((id) => Promise.all([loadCurve(id), loadDefinition(id)]))));
    snapshotLoaded();
    if (state.campaigns && !state.campaign && state.campaignList.length) state.campaign = state.campaignList[state.campaignList.length - 1].id;
    if (state.campaign && state.campaigns) await showCampaign(state.campaign);
    render();
    if (state.view.report && !$('report-frame').dataset.blob) await showReport(state.view.report);
    if (state.view.replay && !replay.path) await showReplay(state.view.replay, state.view.t);
  }

  function onEvent(type, data) {
    if (type === 'job') {
      if (data.deleted) removeJob(data.id);
      else upsertJob(data);
    } else if (type === 'iteration') {
      const c = state.curves.get(data.job);
      if (c) {
        c.set(data.point.iteration, data.point);
        const shownIn = [data.job === state.selected && 'job', state.compared.has(data.job) && 'compare'].filter(Boolean);
        if (shownIn.length) renderLive(...shownIn);
      }
    } else if (type === 'log') {
      if (state.log && state.log.id === data.job) { addLogLines(data.job, [data.line]); renderLive('job'); }
    } else if (type === 'campaign' && state.campaigns !== null) {
      // An event before GET /campaigns answered is kept: the campaign's first steps are in it.
      if (state.campaigns === undefined) state.campaigns = new Map();
      if (data.deleted) {
        state.campaigns.delete(data.id);
        state.campaignList = state.campaignList.filter((c) => c.id !== data.id);
        if (state.campaign === data.id) state.campaign = null;
        render();
        return;
      }
      state.campaigns.set(data.id, data);
      const done = data.steps.filter((st) => st.state === 'done').length;
      const summary = { id: data.id, name: data.name, state: data.state, steps_done: done, steps_total: data.steps.length,
        created: data.created, updated: data.updated };
      const row = state.campaignList.find((c) => c.id === data.id);
      if (row) Object.assign(row, summary); else state.campaignList.push(summary);
      if (!state.campaign) state.campaign = data.id;
      renderLive('campaigns', 'jobs');
    } else if (type === 'eval' && state.evals !== null) {
      if (state.evals === undefined) state.evals = new Map();
      state.evals.set(data.id, data);
      renderLive('evals');
    } else if (type === 'worker') {
      loadWorkers().catch((e) => fail('workers', e));
    }
  }

  function setConnection(cls, text) {
    $('connection').className = 'status ' + cls;
    $('connection').textContent = text;
  }

  /// The page once the server answers (with the token, if it wants one).
  function showMain() {
    $('token-form').hidden = true;
    $('main').hidden = false;
    $('failure').hidden = true;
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
        showMain();
        // Subscribed first, then the snapshot: an event that lands in between is applied twice,
        // which changes nothing (points are keyed by iteration, jobs by their update time).
        await loadSnapshot();
        await LD.readEvents(res, (type, data) => {
          try { onEvent(type, data); } catch (e) { fail('event ' + type, e); }
        });
      } catch (e) {
        if (e instanceof AuthError) break;
      }
      // The server stopped, or dropped this client for falling behind: wait, then reload it all.
      setConnection('down', 'reconnecting…');
      await new Promise((r) => setTimeout(r, 2000));
    }
    listening = false;
  }

  let snapshotLoaded;
  const firstSnapshot = new Promise((resolve) => { snapshotLoaded = resolve; });

  let workerTimer = null;
  async function start() {
    // The event stream, and once it is open the jobs, asked for at once, beside /health: the
    // jobs are what the page shows first.
    listen();
    try {
      const health = await json('/health');
      if (!health.ok) throw new Error('GET /health answered ' + health.status);
      showMain();
      $('server').textContent = 'locomod ' + health.body.version + ' · ' + health.body.workers + ' workers';
      // Plugins and workers are at the page's end: after what the first screen shows.
      await firstSnapshot;
      await Promise.all([loadPlugins(), loadWorkers()]);
      // Workers send heartbeats to Redis, not to this page: their list is read again every few seconds.
      if (!workerTimer && state.workers && state.workers.executor === 'redis')
        workerTimer = setInterval(() => loadWorkers().catch((e) => fail('workers', e)), 5000);
    } catch (e) {
      fail('cannot reach the server', e);
    }
  }

  LD.onToken(start);
  if (!LD.havePlots) $('library-note').hidden = false;
  start();
})();
