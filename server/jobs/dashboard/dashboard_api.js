// The dashboard's requests: every one carries the bearer token the user entered, kept in this
// tab's sessionStorage only (never a cookie, never a URL); a 401 asks for it again. And the
// event stream, read with fetch() because an EventSource cannot send the token.
(function () {
  'use strict';
  const LD = window.LocomodDashboard;
  const $ = LD.$;
  const tokenKey = 'locomod.token';
  let token = sessionStorage.getItem(tokenKey) || '';

  /// What a request throws once it has asked for the token; callers give up quietly.
  class AuthError extends Error {}
  LD.AuthError = AuthError;

  function askForToken(problem) {
    sessionStorage.removeItem(tokenKey);
    token = '';
    $('main').hidden = true;
    $('token-form').hidden = false;
    $('token-problem').textContent = problem;
    $('token').focus();
  }

  /// fetch() with the token; a 401 shows the token form and throws AuthError.
  LD.api = async function (path, options) {
    const o = Object.assign({}, options);
    o.headers = Object.assign({}, o.headers);
    if (token) o.headers.Authorization = 'Bearer ' + token;
    // The server takes a request that changes something only as JSON (a form or text/plain
    // POST from another site is refused), with a body or without.
    if (o.method && o.method !== 'GET' && o.method !== 'HEAD' && !o.headers['Content-Type'])
      o.headers['Content-Type'] = 'application/json';
    const sent = token;
    const res = await fetch(path, o);
    if (res.status === 401) {
      // Requests in flight with the same token all come back 401: the first asks for another.
      if (token === sent) askForToken(sent ? 'The server refused this token.' : '');
      throw new AuthError('token needed');
    }
    return res;
  };
  /// LD.api() with the answer parsed: { status, ok, body }.
  LD.json = async function (path, options) {
    const res = await LD.api(path, options);
    const body = await res.json().catch(() => ({ error: 'the answer is not JSON' }));
    return { status: res.status, ok: res.ok, body: body };
  };
  /// Calls `start` with the token once the user has entered one.
  LD.onToken = function (start) {
    $('token-form').addEventListener('submit', (e) => {
      e.preventDefault();
      token = $('token').value.trim();
      sessionStorage.setItem(tokenKey, token);
      $('token').value = '';
      start();
    });
  };

  // One Server-Sent Events block: "event:" and "data:" lines; ":" starts a comment.
  function dispatch(block, onEvent) {
    let type = 'message';
    const data = [];
    block.split('\n').forEach((line) => {
      if (line.startsWith(':')) return;
      const colon = line.indexOf(':');
      const field = colon < 0 ? line : line.slice(0, colon);
      const value = colon < 0 ? '' : line.slice(colon + 1).replace(/^ /, '');
      if (field === 'event') type = value;
      else if (field === 'data') data.push(value);
    });
    if (data.length) onEvent(type, JSON.parse(data.join('\n')));
  }

  /// Reads the text/event-stream answer `res` to its end, calling onEvent(type, data) per event.
  LD.readEvents = async function (res, onEvent) {
    const reader = res.body.getReader();
    const decoder = new TextDecoder();
    let buffer = '';
    for (;;) {
      const { value, done } = await reader.read();
      if (done) return;
      buffer += decoder.decode(value, { stream: true }).replace(/\r\n?/g, '\n');
      // Split once: a chunk of a thousand events is not copied a thousand times.
      const blocks = buffer.split('\n\n');
      buffer = blocks.pop();
      blocks.forEach((b) => dispatch(b, onEvent));
    }
  };
})();
