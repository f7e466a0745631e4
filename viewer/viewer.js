// map.html's script: draws the data odam wrote into the page (host/viewer/viewer_data.h) with
// three.js, and publishes what it drew as window.odamViewerState (docs/viewer.md) for tests.
'use strict';
(function () {
  const data = JSON.parse(document.getElementById('odam-data').textContent);
  const $ = (id) => document.getElementById(id);
  const thresholds = data.evaluation ? Object.keys(data.evaluation.thresholds) : [];
  const frustumDepth = 0.2;  // metres from a camera to its drawn image plane

  // The world is odam's: metres, z up.
  THREE.Object3D.DefaultUp.set(0, 0, 1);

  function rgb(c) { return new THREE.Color(c[0] / 255, c[1] / 255, c[2] / 255); }
  function fixed(v, digits) { return Number(v).toFixed(digits); }
  function element(tag, attributes, text) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attributes || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  $('title').textContent = data.title;
  const meta = data.meta || {};
  $('summary').textContent = data.objects.length + ' objects' +
    (data.ground_truth.length ? ', ' + data.ground_truth.length + ' ground-truth boxes' : '') +
    (data.frames.length ? ', ' + data.frames.length + ' frames' : '') +
    (meta.representation ? ' · ' + meta.representation : '') + (meta.association ? ', ' + meta.association + ' association' : '');

  // Without WebGL the page still says what it holds, and the state says why nothing is drawn.
  if (!document.createElement('canvas').getContext('webgl')) {
    $('message').hidden = false;
    $('message').textContent = 'This browser gives no WebGL context, so the map cannot be drawn.';
    window.odamViewerState = Object.freeze({ ready: true, webgl: false, objects: 0 });
    return;
  }

  const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  $('viewport').appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x1b1d23);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.02, 500);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);

  // Ambient plus a light from straight above sum to 1, so an upward face shows its class colour
  // exactly; a level light from the side tells the other faces apart.
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const above = new THREE.DirectionalLight(0xffffff, 0.45);
  above.position.set(0, 0, 1);
  scene.add(above);
  const level = new THREE.DirectionalLight(0xffffff, 0.25);
  level.position.set(0.6, -0.8, 0);
  scene.add(level);

  const bounds = new THREE.Box3();
  const pickable = [];
  const objectMeshes = new Map();  // map id -> mesh
  const labels = [];
  const classVisible = new Map();  // class name -> shown

  // --- objects: their surfaces as odam's mesh (host/backend/mesh.h), flat-shaded ---
  for (const o of data.objects) {
    const indexed = new THREE.BufferGeometry();
    indexed.setAttribute('position', new THREE.Float32BufferAttribute(o.positions, 3));
    indexed.setIndex(data.triangles);
    const geometry = indexed.toNonIndexed();
    geometry.computeVertexNormals();
    const mesh = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ color: rgb(o.color) }));
    mesh.userData = { kind: 'object', object: o };
    scene.add(mesh);
    pickable.push(mesh);
    objectMeshes.set(o.id, mesh);
    geometry.computeBoundingBox();
    bounds.union(geometry.boundingBox);
    classVisible.set(o.class, true);
    const top = new THREE.Vector3(o.box.center[0], o.box.center[1], o.box.center[2] + o.box.size[2] / 2 + 0.08);
    labels.push(label(o.class + ' ' + o.id, top, o.class));
  }

  function label(text, position, cls) {
    const canvas = document.createElement('canvas');
    canvas.width = 256;
    canvas.height = 48;
    const g = canvas.getContext('2d');
    g.font = '600 28px system-ui, sans-serif';
    const w = Math.min(256, g.measureText(text).width + 16);
    g.fillStyle = 'rgba(16, 17, 21, 0.8)';
    g.fillRect((256 - w) / 2, 4, w, 40);
    g.fillStyle = '#ffffff';
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(text, 128, 25);
    const texture = new THREE.CanvasTexture(canvas);
    texture.minFilter = THREE.LinearFilter;
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, sizeAttenuation: false }));
    sprite.scale.set(0.16, 0.03, 1);
    sprite.position.copy(position);
    sprite.renderOrder = 10;
    sprite.userData = { kind: 'label', cls: cls };
    scene.add(sprite);
    return sprite;
  }

  // --- ground truth: wireframe boxes, solid white when an object took them, dashed red when not ---
  const takenMaterial = new THREE.LineBasicMaterial({ color: 0xffffff });
  const missedMaterial = new THREE.LineDashedMaterial({ color: 0xff0000, dashSize: 0.08, gapSize: 0.05 });
  const gtLines = [];
  for (const g of data.ground_truth) {
    const points = [];
    for (const [a, b] of data.box_edges) {
      points.push(new THREE.Vector3(...g.corners[a]), new THREE.Vector3(...g.corners[b]));
      bounds.expandByPoint(points[points.length - 1]);
    }
    const lines = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points), missedMaterial);
    lines.computeLineDistances();
    lines.userData = { kind: 'gt', gt: g };
    scene.add(lines);
    gtLines.push(lines);
    if (!classVisible.has(g.class)) classVisible.set(g.class, true);
  }
  function matchAt(threshold) {
    for (const lines of gtLines) lines.material = lines.userData.gt.matched_by[threshold] !== null ? takenMaterial : missedMaterial;
  }

  // --- the camera path, and a frustum for each frame the page can show ---
  const framesById = new Map(data.frames.map((f) => [f.id, f]));
  const path = [];
  const frustumPoints = [];
  const frustumQuads = [];
  for (const f of data.frames) {
    const pose = new THREE.Matrix4().set(...f.t_wc);
    const centre = new THREE.Vector3().setFromMatrixPosition(pose);
    path.push(centre);
    bounds.expandByPoint(centre);
    if (!f.frustum || !data.camera) continue;
    const c = data.camera;
    const rim = [[0, 0], [c.width, 0], [c.width, c.height], [0, c.height]].map(([u, v]) =>
      new THREE.Vector3((u - c.cx) / c.fx * frustumDepth, (v - c.cy) / c.fy * frustumDepth, frustumDepth).applyMatrix4(pose));
    for (let k = 0; k < 4; ++k) frustumPoints.push(centre, rim[k], rim[k], rim[(k + 1) % 4]);
    const quad = new THREE.BufferGeometry().setFromPoints([rim[0], rim[1], rim[2], rim[0], rim[2], rim[3]]);
    const mesh = new THREE.Mesh(quad, new THREE.MeshBasicMaterial({
      color: 0xffd24a, transparent: true, opacity: 0.15, side: THREE.DoubleSide, depthWrite: false }));
    mesh.userData = { kind: 'frame', frame: f };
    frustumQuads.push(mesh);
    pickable.push(mesh);
  }
  const pathLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints(path), new THREE.LineBasicMaterial({ color: 0xc8c8c8 }));
  scene.add(pathLine);
  const frustums = new THREE.Group();
  frustums.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(frustumPoints),
    new THREE.LineBasicMaterial({ color: 0xffd24a })));
  for (const q of frustumQuads) frustums.add(q);
  scene.add(frustums);
  const chosenFrustum = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x00ffff }));
  scene.add(chosenFrustum);

  // --- views ---
  if (bounds.isEmpty()) bounds.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
  const centre = bounds.getCenter(new THREE.Vector3());
  const radius = Math.max(0.5, bounds.getSize(new THREE.Vector3()).length() / 2);
  let view = 'perspective';
  function setView(name) {
    view = name;
    const fit = radius / Math.sin(THREE.Math.degToRad(camera.fov / 2)) * Math.max(1, 1 / camera.aspect);
    const offsets = {
      top: new THREE.Vector3(0, -1e-3, 1),     // a hair off vertical, so that "up" stays defined
      side: new THREE.Vector3(0, -1, 0.05),
      perspective: new THREE.Vector3(0.55, -0.65, 0.52),
    };
    camera.position.copy(centre).addScaledVector(offsets[name].normalize(), fit);
    camera.near = fit / 200;
    camera.far = fit * 4;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
    render();
  }
  for (const b of document.querySelectorAll('#views button')) b.addEventListener('click', () => setView(b.dataset.view));

  // --- layer and class toggles ---
  function applyVisibility() {
    const shown = (cls) => classVisible.get(cls) !== false;
    for (const m of objectMeshes.values()) m.visible = shown(m.userData.object.class);
    for (const l of labels) l.visible = $('show-labels').checked && shown(l.userData.cls);
    for (const g of gtLines) g.visible = $('show-gt').checked && shown(g.userData.gt.class);
    pathLine.visible = $('show-path').checked;
    frustums.visible = $('show-frustums').checked;
    chosenFrustum.visible = frustums.visible;
    render();
  }
  for (const id of ['show-labels', 'show-gt', 'show-path', 'show-frustums']) $(id).addEventListener('change', applyVisibility);
  const classColor = new Map(data.classes.map((c) => [c.name, c.color]));
  for (const cls of classVisible.keys()) {
    const count = data.objects.filter((o) => o.class === cls).length;
    const gt = data.ground_truth.filter((g) => g.class === cls).length;
    const box = element('input', { type: 'checkbox', 'data-class': cls });
    box.checked = true;
    box.addEventListener('change', () => { classVisible.set(cls, box.checked); applyVisibility(); });
    const swatch = element('span', { class: 'swatch' });
    const c = classColor.get(cls) || [160, 160, 160];
    swatch.style.background = 'rgb(' + c.join(',') + ')';
    const row = element('label');
    row.append(box, ' ', swatch, cls + ' (' + count + (data.ground_truth.length ? ' of ' + gt : '') + ')');
    $('classes').appendChild(row);
  }
  if (!data.ground_truth.length) {
    $('matching').hidden = true;
    $('show-gt').parentElement.hidden = true;
  }
  for (const t of thresholds) $('threshold').appendChild(element('option', { value: t }, t));
  $('threshold').addEventListener('change', () => { matchAt($('threshold').value); render(); });
  if (thresholds.length) matchAt(thresholds[0]);

  // --- the evaluation table ---
  if (data.evaluation) {
    for (const t of thresholds) {
      const e = data.evaluation.thresholds[t];
      const table = element('table');
      table.appendChild(element('caption', {}, 'IoU > ' + t));
      const head = element('tr');
      for (const h of ['class', 'P %', 'R %', 'F1 %', 'TP', 'pred', 'GT']) head.appendChild(element('th', {}, h));
      table.appendChild(head);
      const rows = Object.entries(e.classes).filter(([, c]) => c.n_pred || c.n_gt);
      rows.push(['average', e.average]);
      for (const [name, c] of rows) {
        const tr = element('tr', name === 'average' ? { class: 'average' } : {});
        for (const v of [name, fixed(100 * c.precision, 1), fixed(100 * c.recall, 1), fixed(100 * c.f1, 1), c.tp, c.n_pred, c.n_gt])
          tr.appendChild(element('td', {}, String(v)));
        table.appendChild(tr);
      }
      $('evaluation-tables').appendChild(table);
    }
    $('evaluation').hidden = false;
    $('toggle-evaluation').addEventListener('click', () => {
      const tables = $('evaluation-tables');
      tables.hidden = !tables.hidden;
      $('toggle-evaluation').textContent = tables.hidden ? 'show' : 'hide';
    });
  }

  // --- selection: an object lists its views and scores, a frame shows its picture ---
  let selection = null;
  function highlight(mesh) {
    for (const m of objectMeshes.values()) m.material.emissive.setHex(m === mesh ? 0x303030 : 0x000000);
  }
  function frameButton(id) {
    const b = element('button', { type: 'button', 'data-frame': id }, String(id));
    b.addEventListener('click', () => showFrame(id));
    return b;
  }
  function showObject(o) {
    selection = { kind: 'object', id: o.id };
    highlight(objectMeshes.get(o.id));
    chosenFrustum.geometry.setFromPoints([]);
    const d = $('details');
    d.replaceChildren();
    d.appendChild(element('h2', {}, o.class + ' ' + o.id));
    const facts = [
      'score ' + (o.score === undefined ? 'unknown' : fixed(o.score, 3)),
      o.n_views + ' usable views, ' + (o.optimised ? 'optimised' : 'not optimised (kept its start)'),
      'box ' + o.box.size.map((s) => fixed(s, 2)).join(' × ') + ' m, yaw ' + fixed(THREE.Math.radToDeg(o.box.yaw), 1) + '°',
      'ε ' + o.epsilon.map((e) => fixed(e, 2)).join(', '),
    ];
    for (const t of thresholds) {
      const taken = o.matches[t].map((m) => data.ground_truth[m.gt].class + ' box ' + m.gt + ' (IoU ' + fixed(m.iou, 3) + ')');
      facts.push('IoU > ' + t + ': ' + (taken.length ? 'took ' + taken.join(', ') : 'took no ground-truth box'));
    }
    for (const f of facts) d.appendChild(element('p', {}, f));
    d.appendChild(element('h2', {}, o.observations.length + ' views'));
    const list = element('div', { class: 'views' });
    for (const id of o.observations) list.appendChild(frameButton(id));
    d.appendChild(list);
    d.hidden = false;
    render();
  }
  function showFrame(id) {
    const f = framesById.get(id);
    selection = { kind: 'frame', id: id };
    highlight(null);
    const d = $('details');
    d.replaceChildren();
    d.appendChild(element('h2', {}, 'frame ' + id));
    if (!f) {
      d.appendChild(element('p', { class: 'missing' }, 'This frame is not in the sequence given to odam.'));
    } else if (!f.image) {
      d.appendChild(element('p', { class: 'missing' }, 'No picture: the frame is inside a .sens file and has no overlay.'));
    } else {
      const img = element('img', { src: f.image, alt: 'frame ' + id });
      img.addEventListener('error', () => img.replaceWith(element('p', { class: 'missing' }, 'picture not found: ' + f.image)));
      d.appendChild(img);
      const quad = frustumQuads.find((q) => q.userData.frame.id === id);
      chosenFrustum.geometry.setFromPoints(quad ? outline(quad) : []);
    }
    const seen = data.objects.filter((o) => o.observations.includes(id));
    d.appendChild(element('h2', {}, seen.length ? 'objects seen' : 'no object seen'));
    const list = element('div', { class: 'views' });
    for (const o of seen) {
      const b = element('button', { type: 'button', 'data-object': o.id }, o.class + ' ' + o.id);
      b.addEventListener('click', () => showObject(o));
      list.appendChild(b);
    }
    d.appendChild(list);
    d.hidden = false;
    render();
  }
  function outline(quad) {
    const p = quad.geometry.attributes.position;
    const rim = [0, 1, 2, 5].map((i) => new THREE.Vector3().fromBufferAttribute(p, i));
    const points = [];
    for (let k = 0; k < 4; ++k) points.push(rim[k], rim[(k + 1) % 4]);
    return points;
  }

  const raycaster = new THREE.Raycaster();
  let pressed = null;
  renderer.domElement.addEventListener('pointerdown', (e) => { pressed = { x: e.clientX, y: e.clientY }; });
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (!pressed || Math.hypot(e.clientX - pressed.x, e.clientY - pressed.y) > 4) return;
    const r = renderer.domElement.getBoundingClientRect();
    raycaster.setFromCamera(new THREE.Vector2((e.clientX - r.left) / r.width * 2 - 1, -(e.clientY - r.top) / r.height * 2 + 1), camera);
    const hit = raycaster.intersectObjects(pickable.filter((m) => m.visible && (m.userData.kind !== 'frame' || frustums.visible)))[0];
    if (!hit) return;
    if (hit.object.userData.kind === 'object') showObject(hit.object.userData.object);
    else showFrame(hit.object.userData.frame.id);
  });

  // --- drawing on demand ---
  let pending = false;
  function render() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      renderer.render(scene, camera);
    });
  }
  function resize() {
    const w = window.innerWidth, h = window.innerHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    render();
  }
  window.addEventListener('resize', resize);
  controls.addEventListener('change', render);
  resize();
  applyVisibility();
  setView('perspective');

  // Where a drawn thing is on screen now, in CSS pixels (null when behind the camera).
  function screenPosition(kind, id) {
    const target = kind === 'object' ? objectMeshes.get(id) : frustumQuads.find((q) => q.userData.frame.id === id);
    if (!target) return null;
    target.geometry.computeBoundingBox();
    const p = target.geometry.boundingBox.getCenter(new THREE.Vector3()).project(camera);
    if (p.z > 1) return null;
    const r = renderer.domElement.getBoundingClientRect();
    return { x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height };
  }

  requestAnimationFrame(() => requestAnimationFrame(() => {
    let drawnObjects = 0;
    scene.traverseVisible((o) => { if (o.userData.kind === 'object') ++drawnObjects; });
    const matched = {};
    for (const t of thresholds) matched[t] = data.ground_truth.filter((g) => g.matched_by[t] !== null).length;
    window.odamViewerState = Object.freeze({
      ready: true,
      webgl: true,
      three: THREE.REVISION,
      objects: drawnObjects,
      objectIds: Object.freeze(data.objects.map((o) => o.id)),
      classes: Object.freeze([...classVisible.keys()]),
      groundTruth: gtLines.length,
      matched: Object.freeze(matched),
      pathPoints: path.length,
      frustums: frustumQuads.length,
      frustumIds: Object.freeze(frustumQuads.map((q) => q.userData.frame.id)),
      evaluationTables: $('evaluation-tables').querySelectorAll('table').length,
      get view() { return view; },
      get selection() { return selection && Object.freeze(Object.assign({}, selection)); },
      screenPosition: screenPosition,
    });
  }));
})();
