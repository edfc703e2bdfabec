// Submitting a job file (picked or pasted): POST /jobs, and a refused job's problems shown beside
// the fields they name, one row per field of the file (value, then its problem or "ok").
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const { $, el } = LD;

  /// The server's problems are "field 'name': what"; those name no field are listed apart.
  function showProblems(text, problems) {
    let file = null;
    try { file = JSON.parse(text); } catch (e) { /* not JSON: the server's answer says why */ }
    const fields = new Map();
    if (file && typeof file === 'object' && !Array.isArray(file)) Object.keys(file).forEach((k) => fields.set(k, []));
    const general = [];
    problems.forEach((p) => {
      const m = /^field '([^']*)': (.*)$/s.exec(p);
      if (!m) { general.push(p); return; }
      const top = m[1].split(/[.[]/)[0];  // "scene_params.x" belongs to the row of scene_params
      if (!fields.has(top)) fields.set(top, []);
      fields.get(top).push(m[1] === top ? m[2] : m[1] + ': ' + m[2]);
    });
    $('submit-general').replaceChildren(...general.map((p) => el('li', { text: p })));
    const table = $('submit-fields');
    table.hidden = problems.length === 0;
    table.tBodies[0].replaceChildren(...Array.from(fields.entries()).map(([name, why]) => el('tr', {
      'data-field': name, class: why.length ? 'bad' : undefined }, [
      el('td', { class: 'text' }, [el('code', { text: name })]),
      el('td', { class: 'text', text: file && name in file ? JSON.stringify(file[name]).slice(0, 60) : '(not in the file)' }),
      el('td', { class: why.length ? 'text problem' : 'text muted', text: why.length ? why.join('; ') : 'ok' }),
    ])));
  }

  /// Wires the form: onSubmitted(id) after a 201, fail(what, error) when the request fails.
  LD.submitForm = function (onSubmitted, fail) {
    $('job-file').addEventListener('change', async (e) => {
      const file = e.target.files[0];
      if (file) $('job-text').value = await file.text();
    });
    $('submit-job').addEventListener('click', async () => {
      const text = $('job-text').value;
      $('submit-message').textContent = 'submitting…';
      showProblems(text, []);
      try {
        const r = await LD.json('/jobs', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: text });
        if (r.ok) {
          $('submit-message').textContent = 'submitted as job ' + r.body.id;
          await onSubmitted(r.body.id);
        } else {
          $('submit-message').replaceChildren(el('span', { class: 'problem', text: r.body.error }));
          showProblems(text, r.body.problems || []);
        }
      } catch (e) { fail('submit', e); }
    });
  };
})();
