// What every part of the dashboard's script shares: its namespace (window.LocomodDashboard, one
// object the parts fill in, in the order cmake/embed_dashboard.cmake inlines them), element
// building, number, time and duration formats, and saving a file.
(function () {
  'use strict';
  const LD = (window.LocomodDashboard = {});

  LD.$ = (id) => document.getElementById(id);
  LD.finalStates = ['done', 'failed', 'cancelled'];

  /// An element with attributes ("text" sets its text, "on<event>" adds a listener) and children.
  LD.el = function (tag, attrs, children) {
    const e = document.createElement(tag);
    Object.entries(attrs || {}).forEach(([k, v]) => {
      if (k === 'text') e.textContent = v;
      else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
      else if (v !== undefined && v !== null && v !== false) e.setAttribute(k, v === true ? '' : v);
    });
    (children || []).forEach((c) => e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c));
    return e;
  };
  LD.fmt = (x, digits) => (x === null || x === undefined || !isFinite(x) ? '–' : Number(x).toPrecision(digits || 4));
  /// Seconds in words, as `locomod jobs` prints them.
  LD.duration = function (s) {
    if (s === null || s === undefined || !isFinite(s)) return '–';
    s = Math.round(s);
    if (s < 60) return s + ' s';
    if (s < 3600) return Math.floor(s / 60) + ' min ' + (s % 60) + ' s';
    return Math.floor(s / 3600) + ' h ' + Math.floor((s % 3600) / 60) + ' min';
  };
  LD.localTime = (unix) => (unix ? new Date(unix * 1000).toLocaleString() : '–');
  /// Fills `box` (a <table>) with a header row and rows of text or elements.
  LD.table = function (box, head, rows) {
    const el = LD.el;
    box.replaceChildren(el('tr', {}, head.map((h, i) => el('th', { text: h, class: i ? undefined : 'text' }))),
      ...rows.map((r) => el('tr', {}, r.map((c) => (c instanceof Node ? el('td', { class: 'text' }, [c]) : el('td', { text: String(c) }))))));
  };
  LD.stateCell = (s) => LD.el('span', { class: 'state-' + s, text: s });
  /// Saves what `url` holds (a blob: URL) as the file `name`.
  LD.saveUrl = function (url, name) {
    const a = LD.el('a', { href: url, download: name });
    document.body.appendChild(a);
    a.click();
    a.remove();
  };
})();
