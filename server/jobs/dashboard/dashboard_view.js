// The view in the page's address: the selected job, the compared jobs, the job list's filters,
// sort and page, the campaign drawn, the compare quantity, its grouping and scatter, the
// smoothing, the evaluation report and the replay shown (with its time), kept in
// location.hash so that a copied link opens the same view. The hash, not the query: it never
// reaches the server, and no URL ever carries the token.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;

  /// What a view holds when the address says nothing: the newest jobs first, page 1.
  LD.defaultView = () => ({ job: '', cmp: [], q: '', state: '', behaviour: '', robot: '', tag: '', of: '',
    sort: '-created', page: 1, campaign: '', metric: '', smooth: 0, group: [], scatter: '', report: '', replay: '', t: '' });

  /// The view the address holds (unknown keys are ignored, bad numbers read as their default).
  LD.readView = function () {
    const p = new URLSearchParams(location.hash.slice(1));
    const v = LD.defaultView();
    Object.keys(v).forEach((k) => {
      if (!p.has(k)) return;
      const text = p.get(k);
      if (Array.isArray(v[k])) v[k] = text.split(',').filter(Boolean);
      else if (k === 'page') v.page = Math.max(1, parseInt(text, 10) || 1);
      else if (k === 'smooth') v.smooth = Math.min(0.99, Math.max(0, Number(text) || 0));
      else v[k] = text;
    });
    return v;
  };

  /// Writes `view` into the address, leaving out what is the default; replaces the history entry
  /// (a click in the list is not a page to go back to).
  LD.writeView = function (view) {
    const d = LD.defaultView(), p = new URLSearchParams();
    Object.keys(d).forEach((k) => {
      const value = Array.isArray(d[k]) ? view[k].join(',') : String(view[k]);
      if (value !== (Array.isArray(d[k]) ? '' : String(d[k]))) p.set(k, value);
    });
    // A slash needs no escape in a hash: "replay=eval-…/recordings/x.html" reads as the file it is.
    const hash = p.toString().replace(/%2F/g, '/');
    if (hash !== location.hash.slice(1)) history.replaceState(null, '', hash ? '#' + hash : location.pathname);
  };
})();
