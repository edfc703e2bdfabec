// Pages of the server shown inside the dashboard (an evaluation's report, a recorded rollout's
// replay): fetched with the token, which no URL can carry, and shown in a frame from a blob: of
// the answer. A blob: is of this page's origin, so its document runs under this page's
// Content-Security-Policy and may post messages to it (the replay's time, in dashboard.js).
(function () {
  'use strict';
  const LD = window.LocomodDashboard;

  // The address names only what the server makes (an evaluation's id; a recording's page is
  // "recordings/" and letters, digits, '.', '_' and '-'): a crafted link cannot have a frame show
  // another of the server's answers (a job's log, say) as a page of this origin.
  const evalId = /^[A-Za-z0-9_-]+$/;
  const replayPath = /^([A-Za-z0-9_-]+)\/(recordings\/[A-Za-z0-9._-]+\.html)$/;

  /// The evaluation's id, or an error naming the address's field.
  LD.reportId = function (id) {
    if (!evalId.test(id)) throw new Error('#report=' + id + ': not an evaluation id');
    return id;
  };
  /// "EVALID/recordings/NAME.html" as { eval, file }, or an error naming the address's field.
  LD.replayOf = function (path) {
    const m = replayPath.exec(path);
    if (!m) throw new Error('#replay=' + path + ': not EVALID/recordings/NAME.html');
    return { eval: m[1], file: m[2] };
  };

  /// Shows the server's page at `path` in `frame`, opened at `hash` (its blob's URL in
  /// data-blob); the frame's blob before it is freed.
  LD.showInFrame = async function (frame, path, hash) {
    const res = await LD.api(path);
    if (!res.ok) throw new Error(path + ' answered ' + res.status);
    const url = URL.createObjectURL(new Blob([await res.arrayBuffer()], { type: 'text/html' }));
    const old = frame.dataset.blob;
    frame.dataset.blob = url;
    frame.src = url + hash;
    if (old) URL.revokeObjectURL(old);
  };

  /// Empties `frame` and frees its blob. Its page is unloaded, not only hidden: a replay left
  /// playing would take the main thread from the dashboard.
  LD.clearFrame = function (frame) {
    if (!frame.dataset.blob) return;
    URL.revokeObjectURL(frame.dataset.blob);
    delete frame.dataset.blob;
    frame.src = 'about:blank';
  };
})();
