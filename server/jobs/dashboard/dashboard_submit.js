// Submitting a job file (picked or pasted): checked by the server as it is edited (POST
// /jobs/check, every field in one pass), then POST /jobs. One row per field of the file: its
// value, then its problem, or "ok" only once the server has checked that very text.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const { $, el } = LD;

  /// Shows the rows of `text`'s fields. `checked`: the server's answer for this text ({problems,
  /// unchecked}), or null while it is being checked. The server's problems are "field 'name':
  /// what"; those that name no field are listed apart.
  function showFields(text, checked) {
    let file = null;
    try { file = JSON.parse(text); } catch (e) { /* not JSON: the server's answer says why */ }
    const fields = new Map();
    if (file && typeof file === 'object' && !Array.isArray(file)) Object.keys(file).forEach((k) => fields.set(k, []));
    const general = [];
    const problems = checked ? checked.problems || [] : [];
    problems.forEach((p) => {
      const m = /^field '([^']*)': (.*)$/s.exec(p);
      if (!m) { general.push(p); return; }
      const top = m[1].split(/[.[]/)[0];  // "scene_params.x" belongs to the row of scene_params
      if (!fields.has(top)) fields.set(top, []);
      fields.get(top).push(m[1] === top ? m[2] : m[1] + ': ' + m[2]);
    });
    const unchecked = new Set(checked ? checked.unchecked || [] : []);
    $('submit-general').replaceChildren(...general.map((p) => el('li', { text: p })));
    const table = $('submit-fields');
    table.hidden = fields.size === 0;
    table.tBodies[0].replaceChildren(...Array.from(fields.entries()).map(([name, why]) => {
      const verdict = !checked ? ['checking…', 'pending'] : why.length ? [why.join('; '), 'bad']
        : unchecked.has(name) ? ['checked once the other fields are right', 'pending'] : ['ok', 'ok'];
      return el('tr', { 'data-field': name, 'data-verdict': verdict[1], class: why.length ? 'bad' : undefined }, [
        el('td', { class: 'text' }, [el('code', { text: name })]),
        el('td', { class: 'text', text: file && name in file ? JSON.stringify(file[name]).slice(0, 60) : '(not in the file)' }),
        el('td', { class: verdict[1] === 'bad' ? 'text problem' : 'text muted', text: verdict[0] }),
      ]);
    }));
  }

  /// Wires the form: onSubmitted(id) after a 201, fail(what, error) when the request fails.
  LD.submitForm = function (onSubmitted, fail) {
    let asked = 0;  // the newest check: an older answer arriving late is dropped
    let timer = null;
    async function checkText() {
      const text = $('job-text').value, n = ++asked;
      if (!text.trim()) { showFields('', null); $('submit-message').textContent = ''; return; }
      showFields(text, null);
      try {
        const r = await LD.json('/jobs/check', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: text });
        if (n !== asked) return;
        const checked = r.ok ? r.body : { problems: [r.body.error], unchecked: [] };
        showFields(text, checked);
        $('submit-message').replaceChildren(checked.problems.length
          ? el('span', { class: 'problem', text: checked.problems.length + ' problem' + (checked.problems.length > 1 ? 's' : '') })
          : el('span', { class: 'muted', text: 'checked: ready to submit' }));
      } catch (e) { fail('check', e); }
    }
    const checkSoon = () => { clearTimeout(timer); showFields($('job-text').value, null); timer = setTimeout(checkText, 400); };
    $('job-text').addEventListener('input', checkSoon);
    $('job-file').addEventListener('change', async (e) => {
      const file = e.target.files[0];
      if (file) { $('job-text').value = await file.text(); checkText(); }
    });
    $('submit-job').addEventListener('click', async () => {
      const text = $('job-text').value;
      clearTimeout(timer);
      ++asked;
      $('submit-message').textContent = 'submitting…';
      showFields(text, null);
      try {
        const r = await LD.json('/jobs', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: text });
        if (r.ok) {
          $('submit-message').textContent = 'submitted as job ' + r.body.id;
          showFields('', null);
          await onSubmitted(r.body.id);
        } else {
          // The rows from a check of the same text: it also says which fields wait for the others.
          await checkText();
          $('submit-message').replaceChildren(el('span', { class: 'problem', text: r.body.error }));
        }
      } catch (e) { fail('submit', e); }
    });
  };
})();
