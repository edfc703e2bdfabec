// Replays a locomod recording (inlined as #replay-data: {recording, trace}): the robot's link
// shapes and the scene's bodies on a ground grid in 3-D (three.js and ground_grid.js, loaded
// through the page's import map) with play/pause and a time slider, and the trace plots
// (trace_plots.js) with the current time as a cursor that a click or drag moves
// (time_cursor.js). Without three.js the plots still work and the page's note says how to get
// the 3-D view.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('replay-data').textContent);
  const rec = data.recording, frames = rec.frames;
  const slider = document.getElementById('time'), clock = document.getElementById('clock');
  const playButton = document.getElementById('play'), speed = document.getElementById('speed');
  const follow = document.getElementById('follow');
  const last = frames.length - 1;
  const dt = frames.length > 1 ? frames[1].t - frames[0].t : 1 / 60;
  slider.max = String(Math.max(0, last));

  let view = null;  // set once three.js has loaded
  let playing = false, at = 0, wallBefore = null;
  const cursor = locomodTimeCursor((t) => { setPlaying(false); show(indexAt(t)); });

  function indexAt(t) { return Math.round((t - frames[0].t) / dt); }
  function show(index) {
    at = Math.min(Math.max(0, index), last);
    slider.value = String(Math.floor(at));
    const f = frames[Math.floor(at)];
    clock.textContent = f.t.toFixed(2) + ' s / ' + frames[last].t.toFixed(2) + ' s';
    cursor.show(f.t);
    if (view) view.pose(f);
    writeTime();
  }
  // The time shown is in the address ("#t=12.50", read as the page opens and when it changes), so
  // that a copied link opens at that moment; written at most every 0.25 s while it plays, and
  // where it stops. In a frame of a page of its own origin (the dashboard's blob: of it) it is
  // said to that page too, which keeps it in its own address: a blob:'s is no link to copy.
  let timeTimer = null;
  function writeTime() {
    if (timeTimer) return;
    timeTimer = setTimeout(() => {
      timeTimer = null;
      const t = frames[Math.floor(at)].t.toFixed(2);
      history.replaceState(null, '', '#t=' + t);
      if (window.parent !== window)
        window.parent.postMessage({ type: 'locomod-replay-time', t: t, page: location.href.split('#')[0] }, '/');
    }, 250);
  }
  const hashTime = () => /t=([0-9.]+)/.exec(location.hash);
  function tick(wall) {
    if (!playing) return;
    if (wallBefore !== null) at += ((wall - wallBefore) / 1000) * Number(speed.value) / dt;
    wallBefore = wall;
    if (at >= last) { at = last; setPlaying(false); }
    show(at);
    requestAnimationFrame(tick);
  }
  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? 'pause' : 'play';
    wallBefore = null;
    if (on) {
      if (at >= last) at = 0;
      requestAnimationFrame(tick);
    }
  }
  playButton.addEventListener('click', () => setPlaying(!playing));
  slider.addEventListener('input', () => { setPlaying(false); show(Number(slider.value)); });

  function buildView(THREE, OrbitControls, groundGrid) {
    const box = document.getElementById('viewport');
    box.hidden = false;
    const renderer = new THREE.WebGLRenderer({ antialias: true });
    renderer.setSize(box.clientWidth, 480);
    box.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xf2f2f2);
    const camera = new THREE.PerspectiveCamera(45, box.clientWidth / 480, 0.01, 200);
    camera.up.set(0, 0, 1);  // the simulation's world is z-up
    camera.position.set(-1.2, -1.4, 0.9);
    const controls = new OrbitControls(camera, renderer.domElement);
    scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(2, -3, 5);
    scene.add(sun);

    const quat = (q) => new THREE.Quaternion(q[1], q[2], q[3], q[0]);  // recording: w, x, y, z
    function mesh(shape, colour) {
      let geometry;
      if (shape.type === 'box') geometry = new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
      else if (shape.type === 'sphere') geometry = new THREE.SphereGeometry(shape.size[0], 20, 14);
      else geometry = new THREE.CylinderGeometry(shape.size[0], shape.size[0], shape.size[1], 24).rotateX(Math.PI / 2);
      const m = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: colour, roughness: 0.7 }));
      m.position.set(shape.xyz[0], shape.xyz[1], shape.xyz[2]);
      m.quaternion.copy(quat(shape.quat));
      return m;
    }
    // Twice the far plane: the ground reaches the horizon wherever the camera follows the body.
    if (rec.scene.ground) scene.add(groundGrid(renderer, 2 * camera.far));
    rec.scene.bodies.forEach((b) => scene.add(mesh(b, 0x8a9bb0)));
    const links = rec.links.map((l, i) => {
      const g = new THREE.Group();
      l.shapes.forEach((s) => g.add(mesh(s, i === 0 ? 0x3b6fb6 : 0xd08a3a)));
      scene.add(g);
      return g;
    });
    // The controls announce every change they make themselves (update() included).
    const render = () => renderer.render(scene, camera);
    controls.addEventListener('change', render);
    return {
      pose(f) {
        f.poses.forEach((p, i) => {
          links[i].position.set(p[0], p[1], p[2]);
          links[i].quaternion.copy(quat(p.slice(3)));
        });
        if (follow.checked) {
          const body = links[0].position, shift = body.clone().sub(controls.target);
          controls.target.copy(body);
          camera.position.add(shift);
        }
        controls.update();
        render();
      },
    };
  }

  Promise.all([import('three'), import('three/addons/controls/OrbitControls.js'), import('locomod/ground_grid.js')])
    .then(([THREE, addons, ground]) => { view = buildView(THREE, addons.OrbitControls, ground.groundGrid); show(at); })
    .catch((e) => {
      const note = document.getElementById('three-note');
      if (!note.textContent.trim()) note.textContent = 'No 3-D view: three.js failed to load (' + e + ').';
      note.hidden = false;
    });

  if (typeof uPlot !== 'undefined') locomodTracePlots(document.getElementById('plots'), [data.trace], [cursor.plugin]);
  else document.getElementById('library-note').hidden = false;
  // "replay.html#t=12.5" opens at 12.5 s, so that a moment can be linked.
  const start = hashTime();
  show(start ? indexAt(Number(start[1])) : 0);
  window.addEventListener('hashchange', () => {
    const t = hashTime();
    if (t) { setPlaying(false); show(indexAt(Number(t[1]))); }
  });
})();
