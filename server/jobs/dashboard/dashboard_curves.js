// What the page does with a learning curve besides plotting it: smoothing for the eye, and the
// CSV file a user takes away, which holds the curve exactly as GET /jobs/{id}/curve gives it.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;

  /// An exponential moving average with weight `w` (0: the series as it is), debiased so that
  /// its start is not pulled towards 0 (as TensorBoard and W&B smooth); gaps stay gaps.
  LD.smooth = function (ys, w) {
    if (!w) return ys;
    let last = 0, n = 0;
    return ys.map((y) => {
      if (y === null || y === undefined || !isFinite(y)) return null;
      last = last * w + (1 - w) * y;
      n++;
      return last / (1 - Math.pow(w, n));
    });
  };

  /// The curve's points as CSV: a row per iteration, the columns of GET /jobs/{id}/curve with
  /// each reward term's mean, max and min as "<term>.mean" and so on; a null value is empty.
  /// Numbers are written as JavaScript prints them, which reads back to the same double.
  LD.curveCsv = function (points) {
    const fields = ['iteration', 'sigma', 'mean', 'max', 'min', 'failures', 'seconds'];
    const terms = Array.from(new Set(points.flatMap((p) => Object.keys(p.terms || {})))).sort();
    const cell = (x) => (x === null || x === undefined ? '' : String(x));
    const quoted = (s) => (/[",\n]/.test(s) ? '"' + s.replace(/"/g, '""') + '"' : s);
    const head = fields.concat(terms.flatMap((t) => ['mean', 'max', 'min'].map((k) => t + '.' + k)));
    const rows = points.map((p) => fields.map((f) => cell(p[f])).concat(terms.flatMap((t) =>
      ['mean', 'max', 'min'].map((k) => cell(p.terms && p.terms[t] ? p.terms[t][k] : null)))));
    return [head.map(quoted).join(',')].concat(rows.map((r) => r.join(','))).join('\n') + '\n';
  };
})();
