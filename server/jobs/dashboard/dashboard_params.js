// The compared jobs' resolved definitions side by side (GET /jobs/{id}/job): one row per field,
// nested fields as dotted paths, the rows whose values differ marked, so that a sweep shows
// which parameters it varied.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const { el } = LD;
  const shown = 60;  // characters of a long value (inline weights) shown; compared in full

  /// `value` as { "a.b": leaf } pairs; arrays are leaves, compared as their JSON.
  function flatten(value, prefix, out) {
    if (value && typeof value === 'object' && !Array.isArray(value)) {
      Object.keys(value).forEach((k) => flatten(value[k], prefix ? prefix + '.' + k : k, out));
      if (!Object.keys(value).length && prefix) out[prefix] = '{}';
    } else out[prefix] = JSON.stringify(value);
    return out;
  }

  /// A definition as { "a.b": leaf as JSON }.
  LD.flatDefinition = (definition) => flatten(definition, '', {});

  /// Rows of [field, value per job], and whether the values differ, for definitions in order
  /// (null: not loaded yet). A field a job lacks reads "–".
  LD.parameterRows = function (definitions) {
    const flat = definitions.map((d) => (d ? flatten(d, '', {}) : {}));
    const keys = Array.from(new Set(flat.flatMap((f) => Object.keys(f)))).sort();
    return keys.map((k) => {
      const values = flat.map((f) => (k in f ? f[k] : '–'));
      return { field: k, values: values, differ: new Set(values).size > 1 };
    });
  };

  /// Fills `box` (a <table>) with the rows, the differing ones marked (only those when `onlyDiffer`).
  LD.parameterTable = function (box, labels, definitions, onlyDiffer) {
    const rows = LD.parameterRows(definitions).filter((r) => r.differ || !onlyDiffer);
    const cut = (v) => (v.length > shown ? v.slice(0, shown) + '…' : v);
    box.replaceChildren(el('tr', {}, [el('th', { class: 'text', text: 'field' })].concat(labels.map((l) => el('th', { class: 'text', text: l })))),
      ...rows.map((r) => el('tr', { class: r.differ ? 'differs' : undefined, 'data-field': r.field },
        [el('td', { class: 'text', text: r.field })].concat(r.values.map((v) => el('td', { class: 'text', text: cut(v), title: v.length > shown ? v : undefined }))))));
    box.dataset.differing = String(rows.filter((r) => r.differ).length);
  };
})();
