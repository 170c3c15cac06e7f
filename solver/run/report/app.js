// report.html's front explorer: the front plot (hover for a design's numbers,
// click to select it, wheel to zoom, drag to pan, filters by DOF and family),
// the selected design's numbers and a 3-D view of it in every target pose
// (in its workcell, if the problem has one).
// Reads the JSON in #rdopt-data (solver/run/report_data.cpp); draws with three.js
// (THREE, THREE.OrbitControls), inlined before this script. No network.
// Every point drawn is one rdopt computed; the page has no kinematics.
(function () {
  'use strict';
  const D = JSON.parse(document.getElementById('rdopt-data').textContent);
  const SVG = 'http://www.w3.org/2000/svg';
  const $ = (id) => document.getElementById(id);
  const DOF_COLOURS = ['#7f7f7f', '#1f77b4', '#2ca02c', '#ff7f0e', '#9467bd', '#d62728', '#17becf', '#8c564b',
                       '#e377c2', '#bcbd22'];
  const dofColour = (n) => DOF_COLOURS[n % DOF_COLOURS.length];
  const names = D.catalog.map((m) => m.name);
  const modules = (d) => d.t.map((t) => names[t]).join(' ');
  const fmt = (x, n) => Number(x).toFixed(n);
  const mm = (m) => (m === null || m === undefined ? '-' : fmt(1000 * m, 1) + ' mm');
  // Names come from the user's catalog and problem: they reach the page as text, never as markup.
  const lines = (parent, texts) => {
    parent.replaceChildren();
    texts.forEach((t, k) => {
      if (k > 0) parent.appendChild(document.createElement('br'));
      parent.appendChild(document.createTextNode(t));
    });
  };
  const family = (d) => d.dof + (d.prismatic ? ' with prismatic' : ' revolute only');
  const MAX_LISTED = 50;  // targets listed (errors, buttons) in the detail panel

  // The design's links (segments) and joints in one pose: x holds the root,
  // then each module's joint centre and distal end (rdopt computed them:
  // model::module_frames, as the pictures draw the design).
  function chain(d, x) {
    const point = (k) => [x[3 * k], x[3 * k + 1], x[3 * k + 2]];
    const segments = [], joints = [];
    d.t.forEach((type, m) => {
      const mod = D.catalog[type], a = point(2 * m), j = point(2 * m + 1), b = point(2 * m + 2);
      segments.push({a: a, b: j, colour: mod.colour, slider: false});
      segments.push({a: j, b: b, colour: mod.colour, slider: mod.joint === 'P'});
      if (mod.joint) joints.push({p: j, kind: mod.joint, colour: mod.colour});
    });
    return {segments: segments, joints: joints, p: point(2 * d.t.length)};
  }

  // ---- the front plot -------------------------------------------------------
  const plot = $('front-plot'), tip = $('front-tip');
  const W = 640, H = 420, M = {l: 62, r: 16, t: 14, b: 46};
  const inBox = D.designs.filter((d) => d.et < D.reference_point[0] && d.ed < D.reference_point[1]);
  const shown = inBox.length ? inBox : D.designs;
  const full = {x0: 0, x1: Math.max(1e-9, ...shown.map((d) => d.et)) * 1.04,
                y0: Math.min(...shown.map((d) => d.ed)) * 0.96, y1: Math.max(...shown.map((d) => d.ed)) * 1.02};
  let view = Object.assign({}, full), selected = -1;
  const hidden = new Set();  // filter keys switched off: "dof:N", "prismatic", "revolute"
  const X = (x) => M.l + (x - view.x0) / (view.x1 - view.x0) * (W - M.l - M.r);
  const Y = (y) => H - M.b - (y - view.y0) / (view.y1 - view.y0) * (H - M.t - M.b);
  const el = (tag, attrs, parent) => {
    const e = document.createElementNS(SVG, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  };
  plot.setAttribute('viewBox', `0 0 ${W} ${H}`);
  const axes = el('g', {}, plot);
  el('clipPath', {id: 'front-clip'}, plot).appendChild(
      el('rect', {x: M.l, y: M.t, width: W - M.l - M.r, height: H - M.t - M.b}));
  const dots = el('g', {'clip-path': 'url(#front-clip)'}, plot);
  const ring = el('circle', {r: 7, fill: 'none', stroke: '#000', 'stroke-width': 2, visibility: 'hidden'}, plot);
  // With torque limits a point may be coloured by its largest load (|torque| / effort, at most 1):
  // green at 0, through yellow, red at 1; grey where no joint is limited.
  const loadColour = (v) => v === null || v === undefined ? '#888888'
      : `hsl(${Math.round(120 * (1 - Math.min(1, Math.max(0, v))))}, 75%, 42%)`;
  let byLoad = !!D.loads;
  const fillOf = (d) => byLoad ? loadColour(d.load) : dofColour(d.dof);
  const circles = D.designs.map((d) => el('circle', {r: d.rep ? 4.5 : 3, fill: fillOf(d),
      stroke: d.rep ? '#000' : 'none', 'data-i': d.i, class: 'pt'}, dots));
  // The representatives on top: a click on a ringed dot opens that design, not a neighbour drawn later.
  circles.forEach((c, k) => { if (D.designs[k].rep) dots.appendChild(c); });

  function ticks(a, b) {
    const step = Math.pow(10, Math.floor(Math.log10((b - a) / 5))), n = (b - a) / step;
    const s = n > 10 ? step * 2 : n < 4 ? step / 2 : step, out = [];
    for (let v = Math.ceil(a / s) * s; v <= b + 1e-12; v += s) out.push(v);
    return out;
  }
  function drawAxes() {
    axes.replaceChildren();
    el('rect', {x: M.l, y: M.t, width: W - M.l - M.r, height: H - M.t - M.b, fill: '#fafafa', stroke: '#999'}, axes);
    for (const v of ticks(view.x0, view.x1)) {
      el('line', {x1: X(v), x2: X(v), y1: M.t, y2: H - M.b, stroke: '#e6e6e6'}, axes);
      el('text', {x: X(v), y: H - M.b + 16, 'text-anchor': 'middle', 'font-size': 11}, axes).textContent = +v.toFixed(6);
    }
    for (const v of ticks(view.y0, view.y1)) {
      el('line', {x1: M.l, x2: W - M.r, y1: Y(v), y2: Y(v), stroke: '#e6e6e6'}, axes);
      el('text', {x: M.l - 6, y: Y(v) + 4, 'text-anchor': 'end', 'font-size': 11}, axes).textContent = +v.toFixed(6);
    }
    el('text', {x: (M.l + W - M.r) / 2, y: H - 8, 'text-anchor': 'middle', 'font-size': 13}, axes).textContent =
        'E_task (sum of pose errors)';
    el('text', {x: 16, y: (M.t + H - M.b) / 2, 'text-anchor': 'middle', 'font-size': 13,
                transform: `rotate(-90 16 ${(M.t + H - M.b) / 2})`}, axes).textContent = 'E_design (DOF + length)';
  }
  const visible = (d) => !hidden.has('dof:' + d.dof) && !hidden.has(d.prismatic ? 'prismatic' : 'revolute');
  function draw() {
    drawAxes();
    D.designs.forEach((d, k) => {
      const c = circles[k];
      c.setAttribute('cx', X(d.et));
      c.setAttribute('cy', Y(d.ed));
      c.style.display = visible(d) ? '' : 'none';
    });
    if (selected >= 0) {
      const d = D.designs[selected];
      ring.setAttribute('cx', X(d.et));
      ring.setAttribute('cy', Y(d.ed));
      ring.setAttribute('visibility', visible(d) ? 'visible' : 'hidden');
    }
    $('front-count').textContent = D.designs.filter(visible).length + ' of ' + D.designs.length + ' designs shown';
  }

  // Filters: one box per DOF on the front, one per family kind.
  const filters = $('front-filters');
  const box = (key, text) => {
    const label = document.createElement('label'), input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = true;
    input.setAttribute('data-key', key);
    label.append(input, ' ' + text);
    input.addEventListener('change', (e) => {
      if (e.target.checked) hidden.delete(key); else hidden.add(key);
      draw();
    });
    filters.appendChild(label);
  };
  [...new Set(D.designs.map((d) => d.dof))].sort((a, b) => a - b).forEach((n) => box('dof:' + n, n + ' DOF'));
  box('revolute', 'revolute only');
  box('prismatic', 'with a prismatic joint');
  if (D.loads) {  // colour by the largest actuator load instead of by DOF
    const label = document.createElement('label'), input = document.createElement('input');
    input.type = 'checkbox';
    input.checked = byLoad;
    input.id = 'colour-by-load';
    label.append(input, ' colour by load (green 0, red 1 = at a limit)');
    input.addEventListener('change', (e) => {
      byLoad = e.target.checked;
      circles.forEach((c, k) => c.setAttribute('fill', fillOf(D.designs[k])));
    });
    filters.appendChild(label);
  }

  // Hover, click, wheel zoom about the cursor, drag to pan, double-click resets.
  const plotPoint = (e) => {
    const r = plot.getBoundingClientRect();
    return [(e.clientX - r.left) * W / r.width, (e.clientY - r.top) * H / r.height];
  };
  plot.addEventListener('mousemove', (e) => {
    const i = e.target.getAttribute && e.target.getAttribute('data-i');
    if (i === null || i === undefined) { tip.style.display = 'none'; return; }
    const d = D.designs[+i];
    lines(tip, [`#${d.i}${d.rep ? ' (' + d.rep + ')' : ''} ${modules(d)}`, `E_task ${fmt(d.et, 6)}`,
                `E_design ${fmt(d.ed, 6)}`, `${d.dof} DOF`]
        .concat(D.loads ? [`largest load ${d.load === null ? '-' : fmt(d.load, 3)}`] : [])
        .concat(D.workcell ? [`least clearance ${mm(d.cl)}`] : []));
    tip.style.display = 'block';
    tip.style.left = (e.pageX + 12) + 'px';
    tip.style.top = (e.pageY + 12) + 'px';
  });
  plot.addEventListener('mouseleave', () => { tip.style.display = 'none'; });
  let drag = null;
  plot.addEventListener('mousedown', (e) => { drag = {at: plotPoint(e), view: Object.assign({}, view), moved: false}; });
  window.addEventListener('mouseup', () => { setTimeout(() => { drag = null; }, 0); });
  plot.addEventListener('mousemove', (e) => {
    if (!drag || !(e.buttons & 1)) return;
    const [px, py] = plotPoint(e), dx = px - drag.at[0], dy = py - drag.at[1];
    if (Math.abs(dx) + Math.abs(dy) < 3 && !drag.moved) return;
    drag.moved = true;
    const sx = (drag.view.x1 - drag.view.x0) / (W - M.l - M.r), sy = (drag.view.y1 - drag.view.y0) / (H - M.t - M.b);
    view = {x0: drag.view.x0 - dx * sx, x1: drag.view.x1 - dx * sx, y0: drag.view.y0 + dy * sy, y1: drag.view.y1 + dy * sy};
    draw();
  });
  plot.addEventListener('click', (e) => {
    if (drag && drag.moved) return;
    const i = e.target.getAttribute && e.target.getAttribute('data-i');
    if (i !== null && i !== undefined) select(+i);
  });
  plot.addEventListener('wheel', (e) => {
    e.preventDefault();
    const [px, py] = plotPoint(e), f = e.deltaY > 0 ? 1.25 : 0.8;
    const cx = view.x0 + (px - M.l) / (W - M.l - M.r) * (view.x1 - view.x0);
    const cy = view.y0 + (H - M.b - py) / (H - M.t - M.b) * (view.y1 - view.y0);
    view = {x0: cx - (cx - view.x0) * f, x1: cx + (view.x1 - cx) * f, y0: cy - (cy - view.y0) * f, y1: cy + (view.y1 - cy) * f};
    draw();
  }, {passive: false});
  plot.addEventListener('dblclick', () => { view = Object.assign({}, full); draw(); });
  $('front-reset').addEventListener('click', () => { view = Object.assign({}, full); draw(); });

  // ---- the selected design ------------------------------------------------
  // A pose's closest pair (where the report carries it): "link_3 - shelf 12.4 mm".
  const closestText = (d, t) => {
    const c = d.cp && d.cp[t];
    return c ? `   (closest: ${c[1]} - ${c[2]} ${mm(c[0])})` : '';
  };
  let target = -1;  // -1: every target pose at once
  function select(i) {
    selected = i;
    const d = D.designs[i];
    $('detail').style.display = 'block';
    $('detail-title').textContent = `Design #${d.i}${d.rep ? ' (' + d.rep + ')' : ''}: ${modules(d)}`;
    $('detail-etask').textContent = fmt(d.et, 6);
    $('detail-edesign').textContent = fmt(d.ed, 6);
    $('detail-dof').textContent = d.dof + ' (' + family(d) + ')';
    $('detail-lengths').textContent = d.L.map((l) => fmt(l, 4)).join(' ');
    $('detail-load-row').style.display = D.loads ? '' : 'none';
    $('detail-load').textContent = d.load === null || d.load === undefined ? '-' : fmt(d.load, 3);
    $('detail-clear-row').style.display = D.workcell ? '' : 'none';
    $('detail-clear').textContent = D.workcell ? mm(d.cl) + ' (the problem asks ' + mm(D.workcell.clearance) + ')' : '';
    // A large target set: the first of its errors, and where the rest are.
    // D.problem.targets are the ones the report carries (each's index .i).
    const T = D.problem.target_count, listed = Math.min(D.problem.targets.length, MAX_LISTED);
    lines($('detail-errors'), !d.err ? ['in front.json (this report holds the representatives\' per-target errors)']
        : d.err.slice(0, listed).map((e, t) => `${D.problem.targets[t].name}: ${fmt(e, 6)}` + closestText(d, t))
            .concat(T > listed ? [`... and ${T - listed} more targets (front.json has them all)`] : []));
    const dir = 'rdopt export . --index ' + d.i + ' -o robot.urdf   (or robot.xml for MuJoCo, robot.srdf for MoveIt)';
    const link = document.createElement(d.urdf ? 'a' : 'code');
    if (d.urdf) link.setAttribute('href', d.urdf);
    link.textContent = d.urdf || dir;
    $('detail-urdf').replaceChildren(link);
    const buttons = $('detail-targets');
    buttons.replaceChildren();
    [-1, ...D.problem.targets.keys()].slice(0, MAX_LISTED + 1).forEach((t) => {
      const b = document.createElement('button');
      b.textContent = t < 0 ? (D.problem.drawn.length < D.problem.targets.length
                                   ? `${D.problem.drawn.length} of the targets` : 'all targets')
                            : 'target ' + D.problem.targets[t].name;
      b.addEventListener('click', () => { target = t; scene3d(); });
      buttons.appendChild(b);
    });
    if (T > MAX_LISTED) {  // any target the report carries, by its number
      const pick = document.createElement('input');
      Object.assign(pick, {type: 'number', min: 1, max: T, title: 'target number, 1 to ' + T});
      pick.addEventListener('change', () => {
        const k = D.problem.targets.findIndex((x) => x.i === Math.round(+pick.value) - 1);
        if (k >= 0) {
          target = k;
          scene3d();
        } else {
          $('detail-3d-note').textContent = `Target ${pick.value} is not in this report (it holds ` +
              `${D.problem.targets.length} of the ${T} targets); rdopt export gives every pose.`;
        }
      });
      buttons.append(' target number ', pick);
    }
    draw();
    scene3d();
    if (history.replaceState) history.replaceState(null, '', '#design-' + d.i);
  }

  // ---- 3-D view (three.js) -------------------------------------------------
  let three = null;
  function initThree() {
    const host = $('detail-3d');
    try {
      const renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
      renderer.setSize(host.clientWidth || 560, 420);
      renderer.setClearColor(0xf4f4f0);
      host.appendChild(renderer.domElement);
      const camera = new THREE.PerspectiveCamera(40, (host.clientWidth || 560) / 420, 0.001, 100);
      camera.up.set(0, 0, 1);
      const controls = new THREE.OrbitControls(camera, renderer.domElement);
      const scene = new THREE.Scene();
      scene.add(new THREE.AmbientLight(0xffffff, 0.55));
      const sun = new THREE.DirectionalLight(0xffffff, 0.6);
      sun.position.set(1, -1, 2);
      scene.add(sun);
      three = {renderer: renderer, camera: camera, controls: controls, scene: scene, robot: null, frames: 0,
               obstacles: workcell(scene)};
      controls.addEventListener('change', render);
    } catch (err) {
      host.textContent = '3-D view unavailable: ' + err.message;
      three = {failed: true};
    }
  }
  // The workcell's obstacles, as rdopt faceted them: translucent slate
  // faces and their feature edges (faces meeting at more than 25 degrees).
  function workcell(scene) {
    const group = new THREE.Group();
    for (const o of (D.workcell ? D.workcell.obstacles : [])) {
      const positions = new Float32Array(3 * o.f.length);
      o.f.forEach((v, k) => { positions.set(o.v.slice(3 * v, 3 * v + 3), 3 * k); });
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
      geometry.computeVertexNormals();
      const faces = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial(
          {color: 0x7080a0, transparent: true, opacity: 0.28, side: THREE.DoubleSide, depthWrite: false}));
      faces.name = o.name;
      group.add(faces);
      group.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 25),
                                       new THREE.LineBasicMaterial({color: 0x46506a, transparent: true, opacity: 0.6})));
    }
    scene.add(group);
    return group;
  }
  function render() {
    three.renderer.render(three.scene, three.camera);
    three.frames += 1;
  }
  const vec = (p) => new THREE.Vector3(p[0], p[1], p[2]);
  function rod(a, b, radius, colour, group) {
    const A = vec(a), B = vec(b), len = A.distanceTo(B);
    if (len < 1e-9) return;
    const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, len, 12),
                                new THREE.MeshLambertMaterial({color: colour}));
    mesh.position.copy(A.clone().add(B).multiplyScalar(0.5));
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), B.clone().sub(A).normalize());
    group.add(mesh);
  }
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  function frame(p, R, size, group) {  // a target or end-effector frame: x red, y green, z blue
    ['#d62728', '#2ca02c', '#1f77b4'].forEach((c, k) => {
      rod(p, add(p, [R[k] * size, R[3 + k] * size, R[6 + k] * size]), size / 14, c, group);
    });
  }
  function scene3d() {
    if (!three) initThree();
    if (three.failed) return;
    const d = D.designs[selected];
    if (three.robot) three.scene.remove(three.robot);
    const group = new THREE.Group(), pts = [];
    const note = $('detail-3d-note');
    // Every pose at once (or the evenly spaced ones rdopt chose of a large
    // target set), or the one target picked.
    const ts = target < 0 ? D.problem.drawn : [target];
    if (!d.x || !d.x[ts[0]]) {
      note.textContent = 'The report holds the poses of ' +
                         (D.listed_poses ? 'the designs its table lists' : 'the representatives at some targets') +
                         ': "rdopt export . --index ' + d.i + ' -o robot.xml" gives this design with its target poses.';
    } else {
      note.textContent = 'Drag to turn, wheel to zoom, right-drag to pan. Links in their module type\'s colour; ' +
                         'target frames (x red, y green, z blue) where the end effector should be.' +
                         (D.workcell && D.workcell.obstacles.length ? ' Translucent slate: the obstacles.' : '');
      for (const t of ts) {
        const c = chain(d, d.x[t]);
        for (const s of c.segments) { rod(s.a, s.b, s.slider ? 0.007 : 0.011, s.colour, group); pts.push(s.a, s.b); }
        for (const j of c.joints) {
          const m = new THREE.Mesh(j.kind === 'R' ? new THREE.SphereGeometry(0.018, 14, 10)
                                                  : new THREE.BoxGeometry(0.03, 0.03, 0.03),
                                   new THREE.MeshLambertMaterial({color: j.colour}));
          m.position.copy(vec(j.p));
          group.add(m);
        }
        const T = D.problem.targets[t];
        frame(T.p, T.R || [1, 0, 0, 0, 1, 0, 0, 0, 1], 0.05, group);  // R: a pose target's only
        pts.push(T.p);
      }
    }
    pts.push(D.problem.p_WB);
    three.robot = group;
    three.scene.add(group);
    const bb = new THREE.Box3().setFromPoints(pts.map(vec)), centre = bb.getCenter(new THREE.Vector3());
    // The bounding sphere in view: at distance r / sin(fov / 2) it just fits.
    const radius = Math.max(0.1, bb.getSize(new THREE.Vector3()).length() / 2);
    const distance = 0.8 * radius / Math.sin(three.camera.fov * Math.PI / 360);
    three.controls.target.copy(centre);
    three.camera.position.copy(centre.clone().add(new THREE.Vector3(0.55, -0.75, 0.38).normalize().multiplyScalar(distance)));
    three.controls.update();
    render();
  }

  // Rows of the designs table select too; a #design-N address opens that design.
  document.querySelectorAll('#designs tbody tr').forEach((tr) => {
    tr.addEventListener('click', () => { select(+tr.cells[0].textContent); $('explorer').scrollIntoView(); });
  });
  draw();
  const m = /^#design-(\d+)$/.exec(location.hash);
  if (m && +m[1] < D.designs.length) select(+m[1]);
  window.rdoptReport = {data: D, select: select, chain: chain, view: () => Object.assign({}, view),
                        frames: () => (three && !three.failed ? three.frames : 0),
                        obstacles: () => (three && !three.failed ? three.obstacles.children.filter((c) => c.isMesh).map((c) => c.name) : [])};
  document.body.setAttribute('data-app-ready', '1');
})();
