// The replay's current time in its plots: a uPlot plugin that draws a vertical line at that time
// in every plot it is given to, and turns a click or a drag in any of them into a seek.
(function () {
  'use strict';

  /// `seek(t)` is called with the time (s) under the pointer; `show(t)` moves the line.
  window.locomodTimeCursor = function (seek) {
    const lines = new Map();  // uPlot instance -> its line
    let time = 0;

    function place(u) { lines.get(u).style.left = u.valToPos(time, 'x') + 'px'; }
    function timeUnder(u, e) { return u.posToVal(e.clientX - u.over.getBoundingClientRect().left, 'x'); }

    const plugin = {
      // A drag seeks, so it must not also zoom.
      opts: (u, opts) => Object.assign(opts, { cursor: Object.assign({}, opts.cursor, { drag: { x: false, y: false } }) }),
      hooks: {
        init: (u) => {
          const line = document.createElement('div');
          line.className = 'time-cursor';
          u.over.appendChild(line);
          lines.set(u, line);
          u.over.addEventListener('pointerdown', (e) => {
            u.over.setPointerCapture(e.pointerId);
            seek(timeUnder(u, e));
          });
          u.over.addEventListener('pointermove', (e) => {
            if (u.over.hasPointerCapture(e.pointerId)) seek(timeUnder(u, e));
          });
        },
        draw: place,
        destroy: (u) => lines.delete(u),
      },
    };

    return {
      plugin: plugin,
      show(t) {
        time = t;
        lines.forEach((line, u) => place(u));
      },
    };
  };
})();
