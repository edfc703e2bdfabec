// The job list's query (GET /jobs with filters, search, sort and a page: docs/server.md,
// "Queries"), its sortable headers and its pager. The server does the work, so the page holds
// one page of jobs however many the server keeps.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const { $, el } = LD;
  LD.pageSize = 15;  // with the filters, a page leaves the selected job's curves on the first screen
  /// Columns a click sorts first by their largest value (numbers and times) rather than A to Z.
  const largestFirst = ['iteration', 'best_mean_reward', 'mean_reward', 'updated', 'created'];

  /// The query string of GET /jobs for the view's filters, sort and page.
  LD.listQuery = function (view) {
    const p = new URLSearchParams();
    ['q', 'state', 'behaviour', 'robot', 'tag'].forEach((k) => { if (view[k]) p.set(k, view[k]); });
    if (view.of) p.set('campaign', view.of);
    p.set('sort', view.sort);
    p.set('limit', String(LD.pageSize));
    p.set('offset', String((view.page - 1) * LD.pageSize));
    // The server reads '+' as itself, as httplib does: a space goes as %20 (a '+' is %2B already).
    return p.toString().replace(/\+/g, '%20');
  };

  /// Marks the header of the view's sort key and makes every th[data-sort] of `table` sort on a
  /// click: a second click on the same header turns the order round.
  LD.sortableHeaders = function (table, view, onSort) {
    table.querySelectorAll('th[data-sort]').forEach((th) => {
      const key = th.dataset.sort;
      th.classList.add('sortable');
      th.addEventListener('click', () => {
        const now = view().sort;
        const next = now === key ? '-' + key : now === '-' + key ? key : (largestFirst.includes(key) ? '-' : '') + key;
        onSort(next);
      });
    });
  };
  LD.showSort = function (table, sort) {
    const key = sort.replace(/^-/, '');
    table.querySelectorAll('th[data-sort]').forEach((th) => {
      const on = th.dataset.sort === key;
      th.setAttribute('aria-sort', on ? (sort.startsWith('-') ? 'descending' : 'ascending') : 'none');
    });
  };

  /// "21–40 of 155" and the pager's buttons for the page shown.
  LD.showPager = function (view, shown, total) {
    const first = (view.page - 1) * LD.pageSize;
    $('jobs-count').textContent = total ? (first + 1) + '–' + (first + shown) + ' of ' + total : '';
    $('page-prev').disabled = view.page <= 1;
    $('page-next').disabled = first + shown >= total;
  };

  /// The filter controls' values into the view, and the view's into them.
  const controls = { q: 'job-search', state: 'filter-state', behaviour: 'filter-behaviour', robot: 'filter-robot',
    tag: 'filter-tag', of: 'filter-campaign' };
  LD.filterControls = function (view, onChange) {
    Object.entries(controls).forEach(([k, id]) => {
      const input = $(id);
      let timer = null;
      input.addEventListener('input', () => {
        clearTimeout(timer);
        // Typing waits for a pause; a pick applies at once.
        timer = setTimeout(() => { const v = view(); v[k] = input.value.trim(); v.page = 1; onChange(); },
          input.tagName === 'SELECT' ? 0 : 250);
      });
    });
  };
  LD.showFilters = function (view) {
    Object.entries(controls).forEach(([k, id]) => {
      const input = $(id);
      if (input.tagName === 'SELECT' && view[k] && !Array.from(input.options).some((o) => o.value === view[k]))
        input.appendChild(el('option', { value: view[k], text: view[k] }));
      if (document.activeElement !== input) input.value = view[k];
    });
  };
  /// Replaces the options of a filter's select after its first ("any"), keeping its value.
  LD.setOptions = function (id, options) {
    const select = $(id), was = select.value;
    const want = options.map((o) => o.value + '|' + o.text).join();
    if (Array.from(select.options).slice(1).map((o) => o.value + '|' + o.text).join() === want) return;
    select.replaceChildren(select.options[0], ...options.map((o) => el('option', { value: o.value, text: o.text })));
    if (was && !options.some((o) => o.value === was)) select.appendChild(el('option', { value: was, text: was }));
    select.value = was;
  };
})();
