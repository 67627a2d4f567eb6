// The report's 3D viewer script (see viewer.h), inlined into report.html after three.js.
namespace manitour::report {

extern const char* const kViewerJs;
const char* const kViewerJs = R"JS(
(function () {
  'use strict';
  // firstFrameMs: performance.now() (ms since navigation started) when the first frame was
  // drawn (the surfaces); completeFrameMs: when the first frame with the lines and labels too was;
  // frames: frames drawn so far; drawCalls, triangles: of the last frame.
  const V = window.manitourViewer = {ready: false, webgl: false, taskMarkers: 0, duration: 0,
                                     frameTimes: [], time: 0, frames: 0, firstFrameMs: null,
                                     completeFrameMs: null, drawCalls: 0, triangles: 0, programs: 0};
  const data = JSON.parse(document.getElementById('viewer-data').textContent);
  const holder = document.getElementById('viewer');
  const ui = document.getElementById('viewer-ui');
  const info = document.getElementById('viewer-info');
  function fail(text) {
    const m = document.getElementById('viewer-message');
    m.textContent = text;
    m.style.display = 'block';
    holder.style.display = 'none';
    ui.style.display = 'none';
    document.getElementById('viewer-help').style.display = 'none';
    V.ready = true;
  }
  if (typeof THREE === 'undefined') {
    fail('The 3D view needs three.js (Debian package libjs-three), which was not installed when ' +
         'this report was written. The rest of the report is complete.');
    return;
  }
  // A software renderer (SwiftShader, llvmpipe: headless browsers, machines without a GPU) pays
  // for multisampling on the CPU, four samples a pixel: no antialiasing there.
  function softwareRenderer() {
    try {
      const probe = document.createElement('canvas').getContext('webgl');
      if (!probe) return false;
      const info = probe.getExtension('WEBGL_debug_renderer_info');
      const name = String(probe.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : probe.RENDERER));
      const lose = probe.getExtension('WEBGL_lose_context');
      if (lose) lose.loseContext();
      return /swiftshader|llvmpipe|softpipe|software/i.test(name);
    } catch (e) { return false; }
  }
  V.antialias = !softwareRenderer();
  const canvas = document.createElement('canvas');
  let gl = null;
  // An opaque canvas (the scene has a background colour): the compositor copies it instead of
  // blending it over the page, which in a software compositor is 30 → 40 frames/s.
  const attributes = {antialias: V.antialias, alpha: false};
  try { gl = canvas.getContext('webgl', attributes) || canvas.getContext('experimental-webgl', attributes); }
  catch (e) { gl = null; }
  if (!gl) {
    fail('This browser cannot show the 3D view: WebGL is not available. The rest of the report ' +
         'is complete.');
    return;
  }
  V.webgl = true;
  THREE.Object3D.DefaultUp.set(0, 0, 1);
  const renderer = new THREE.WebGLRenderer({canvas: canvas, context: gl, antialias: V.antialias, alpha: false});
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  holder.appendChild(canvas);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xeef2f6);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(3, -4, 6);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.02, 200);

  function quat(q) { return new THREE.Quaternion(q[1], q[2], q[3], q[0]); }
  function color(rgba) { return new THREE.Color(rgba[0], rgba[1], rgba[2]); }
  const meshGeometries = data.meshes.map(function (m) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(m.v), 3));
    g.setIndex(m.t);
    g.computeVertexNormals();
    return g;
  });
  // Faceted copies for the part and obstacles: normals per triangle without a flat-shading
  // material (which would be one more shader program to compile before the first frame).
  const flatGeometries = meshGeometries.map(function (g) {
    const f = g.toNonIndexed();
    f.computeVertexNormals();
    return f;
  });
  // Every surface is drawn with one Lambert program (double-sided) and every line with one
  // vertex-coloured line program: each program costs SwiftShader ~0.2 s to compile.
  function lambert(params) {
    return new THREE.MeshLambertMaterial(Object.assign({side: THREE.DoubleSide}, params));
  }
  const lineMaterial = new THREE.LineBasicMaterial({vertexColors: THREE.VertexColors});
  // SwiftShader pays about half a millisecond a draw call: the meshes of one rigid thing (a robot
  // body with the bodies fixed on it, the obstacles, the arrows, the stop discs) are baked into one
  // vertex-coloured mesh in the frame of `root`, drawn with one Lambert program.
  const bakeMatrix = new THREE.Matrix4(), bakeInverse = new THREE.Matrix4(), bakeNormal = new THREE.Matrix3();
  const bakeVector = new THREE.Vector3();
  function newColoured() { return {positions: [], normals: [], colors: [], index: null}; }
  // Appends the vertices of flat position and normal arrays `p`, `n` moved by `matrix`, coloured `c`.
  function appendMoved(out, p, n, matrix, c) {
    bakeNormal.getNormalMatrix(matrix);
    for (let k = 0; k < p.length; k += 3) {
      bakeVector.set(p[k], p[k + 1], p[k + 2]).applyMatrix4(matrix);
      out.positions.push(bakeVector.x, bakeVector.y, bakeVector.z);
      bakeVector.set(n[k], n[k + 1], n[k + 2]).applyMatrix3(bakeNormal).normalize();
      out.normals.push(bakeVector.x, bakeVector.y, bakeVector.z);
      out.colors.push(c.r, c.g, c.b);
    }
  }
  function colouredMesh(out, params) {
    const g = new THREE.BufferGeometry();
    if (out.index) g.setIndex(out.index);
    g.setAttribute('position', new THREE.Float32BufferAttribute(out.positions, 3));
    g.setAttribute('normal', new THREE.Float32BufferAttribute(out.normals, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(out.colors, 3));
    return new THREE.Mesh(g, lambert(Object.assign({vertexColors: THREE.VertexColors}, params || {})));
  }
  function bake(root, params) {
    root.updateMatrixWorld(true);
    if (bakeInverse.invert) bakeInverse.copy(root.matrixWorld).invert(); else bakeInverse.getInverse(root.matrixWorld);
    const out = newColoured();
    root.traverse(function (o) {
      if (!o.isMesh) return;
      const g = o.geometry.index ? o.geometry.toNonIndexed() : o.geometry;
      if (!g.getAttribute('normal')) g.computeVertexNormals();
      bakeMatrix.multiplyMatrices(bakeInverse, o.matrixWorld);
      appendMoved(out, g.getAttribute('position').array, g.getAttribute('normal').array, bakeMatrix,
                  o.material.color);
    });
    return out.positions.length === 0 ? null : colouredMesh(out, params);
  }
  function line(points, hex) {
    const g = new THREE.BufferGeometry().setFromPoints(points), c = new THREE.Color(hex), rgb = [];
    for (let i = 0; i < points.length; ++i) rgb.push(c.r, c.g, c.b);
    g.setAttribute('color', new THREE.Float32BufferAttribute(rgb, 3));
    return new THREE.Line(g, lineMaterial);
  }
  function shapeObject(s, material, flat) {
    const r = s.size[0], h = s.size[1];
    let obj;
    if (s.type === 'box') {
      obj = new THREE.Mesh(new THREE.BoxBufferGeometry(2 * s.size[0], 2 * s.size[1], 2 * s.size[2]), material);
    } else if (s.type === 'sphere') {
      obj = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 16, 12), material);
    } else if (s.type === 'cylinder' || s.type === 'capsule') {
      const c = new THREE.CylinderBufferGeometry(r, r, 2 * h, 20);
      c.rotateX(Math.PI / 2);
      obj = new THREE.Mesh(c, material);
      if (s.type === 'capsule') {
        const group = new THREE.Group();
        group.add(obj);
        for (const z of [-h, h]) {
          const ball = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 16, 12), material);
          ball.position.z = z;
          group.add(ball);
        }
        obj = group;
      }
    } else {
      obj = new THREE.Mesh((flat ? flatGeometries : meshGeometries)[s.mesh], material);
    }
    obj.position.set(s.pos[0], s.pos[1], s.pos[2]);
    obj.quaternion.copy(quat(s.quat));
    return obj;
  }
  // Static scene: part and obstacles.
  const bounds = new THREE.Box3();
  const partGroup = new THREE.Group(), obstacleGroup = new THREE.Group();
  for (const s of data.statics) {
    const obj = shapeObject(s, lambert({color: s.part ? new THREE.Color(0.72, 0.77, 0.84) : color(s.rgba)}), true);
    (s.part ? partGroup : obstacleGroup).add(obj);
    bounds.expandByObject(obj);
  }
  const partMesh = bake(partGroup, {transparent: true, opacity: 0.85});
  if (partMesh) { partMesh.name = 'part'; scene.add(partMesh); }
  const obstacleMesh = bake(obstacleGroup);
  if (obstacleMesh) { obstacleMesh.name = 'obstacles'; scene.add(obstacleMesh); }
  // Tasks: arrows along the approach axis, ending at the task, all in one mesh (one draw call: the
  // airfoil's 336 arrows as separate meshes cost 672 draw calls a frame); userData.faceTask maps
  // each triangle to its task for picking. Drawn by hand with few triangles, indexed (SwiftShader
  // sets up every triangle on the CPU: three.js's cylinder and cone were 36 triangles an arrow,
  // three quarters of the airfoil's; they still cost it 8 frames/s of 36): an open three-sided
  // shaft (its ends are inside the head and the part), a four-sided pyramid with its base; 12
  // triangles. +y is along the axis, the tip at the origin.
  const arrowPositions = [], arrowNormals = [], arrowIndex = [];
  function arrowVertex(x, y, z, nx, ny, nz) {
    arrowPositions.push(x, y, z);
    const l = Math.hypot(nx, ny, nz);
    arrowNormals.push(nx / l, ny / l, nz / l);
    return arrowPositions.length / 3 - 1;
  }
  const shaftR = 0.006, shaftY0 = -0.1, shaftY1 = -0.03, headR = 0.016, headH = 0.03;
  for (let k = 0; k < 3; ++k) {
    const a0 = k * 2 * Math.PI / 3, a1 = a0 + 2 * Math.PI / 3;
    const v = [a0, a1].map(function (a) {
      const x = shaftR * Math.cos(a), z = shaftR * Math.sin(a);
      return [arrowVertex(x, shaftY0, z, x, 0, z), arrowVertex(x, shaftY1, z, x, 0, z)];
    });
    arrowIndex.push(v[0][0], v[1][1], v[1][0], v[0][0], v[0][1], v[1][1]);
  }
  const apex = arrowVertex(0, 0, 0, 0, 1, 0), ring = [], cap = [];
  for (let k = 0; k < 4; ++k) {
    const a = k * Math.PI / 2, x = headR * Math.cos(a), z = headR * Math.sin(a);
    ring.push(arrowVertex(x, -headH, z, x * headH / headR, headR, z * headH / headR));
    cap.push(arrowVertex(x, -headH, z, 0, -1, 0));
  }
  for (let k = 0; k < 4; ++k) arrowIndex.push(apex, ring[(k + 1) % 4], ring[k]);
  arrowIndex.push(cap[0], cap[1], cap[2], cap[0], cap[2], cap[3]);
  const arrows = newColoured(), faceTask = [];
  arrows.index = [];
  const arrowMatrix = new THREE.Matrix4();
  const drawnTasks = new Set();
  data.tasks.forEach(function (t, i) {
    const c = new THREE.Color(t.color);
    const q = new THREE.Quaternion().setFromUnitVectors(
        new THREE.Vector3(0, 1, 0), new THREE.Vector3(t.axis[0], t.axis[1], t.axis[2]).normalize());
    arrowMatrix.compose(new THREE.Vector3(t.p[0], t.p[1], t.p[2]), q, new THREE.Vector3(1, 1, 1));
    const first = arrows.positions.length / 3;
    for (const k of arrowIndex) arrows.index.push(first + k);
    appendMoved(arrows, arrowPositions, arrowNormals, arrowMatrix, c);
    for (let f = 0; f < arrowIndex.length / 3; ++f) faceTask.push(i);
    drawnTasks.add(i);
    bounds.expandByPoint(new THREE.Vector3(t.p[0], t.p[1], t.p[2]));
  });
  const targets = [];
  if (faceTask.length > 0) {
    const mesh = colouredMesh(arrows);
    mesh.userData.faceTask = faceTask;
    scene.add(mesh);
    targets.push(mesh);
  }
  V.taskMarkers = drawnTasks.size;
  // Base stops: discs with their number; the base's path; the tool's path.
  function label(text, fill) {
    const c = document.createElement('canvas');
    c.width = c.height = 64;
    const g = c.getContext('2d');
    g.fillStyle = fill; g.beginPath(); g.arc(32, 32, 28, 0, 2 * Math.PI); g.fill();
    g.fillStyle = '#fff'; g.font = 'bold 34px sans-serif'; g.textAlign = 'center'; g.textBaseline = 'middle';
    g.fillText(text, 32, 34);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({map: new THREE.CanvasTexture(c), depthTest: false}));
    sprite.scale.set(0.18, 0.18, 1);
    return sprite;
  }
  const basePath = [], discs = new THREE.Group();
  if (data.start) basePath.push(new THREE.Vector3(data.start[0], data.start[1], 0.03));
  data.stops.forEach(function (s, i) {
    const disc = new THREE.Mesh(new THREE.CylinderBufferGeometry(0.27, 0.27, 0.008, 32),
                                lambert({color: new THREE.Color(s.color)}));
    disc.rotation.x = Math.PI / 2;
    // Overlapping discs do not fight for depth: each a little higher, none writing depth.
    disc.position.set(s.pose[0], s.pose[1], 0.004 + 0.001 * i);
    discs.add(disc);
    const l = label(String(i + 1), s.color);
    l.position.set(s.pose[0], s.pose[1], 0.12);
    scene.add(l);
    basePath.push(new THREE.Vector3(s.pose[0], s.pose[1], 0.03));
    bounds.expandByPoint(new THREE.Vector3(s.pose[0] - 0.3, s.pose[1] - 0.3, 0));
    bounds.expandByPoint(new THREE.Vector3(s.pose[0] + 0.3, s.pose[1] + 0.3, 0));
  });
  const discMesh = bake(discs, {transparent: true, opacity: 0.45, depthWrite: false});
  if (discMesh) scene.add(discMesh);
  if (data.start) basePath.push(basePath[0].clone());
  if (basePath.length > 1) {
    scene.add(line(basePath, 0x333333));
  }
  if (data.tool_path.length > 1) {
    scene.add(line(data.tool_path.map(function (p) { return new THREE.Vector3(p[0], p[1], p[2]); }),
                   0x888888));
  }
  // The robot: one group per body, its geoms inside.
  const bodies = data.robot.bodies.map(function () { const g = new THREE.Group(); scene.add(g); return g; });
  for (const s of data.robot.geoms) {
    bodies[s.body].add(shapeObject(s, lambert({color: color(s.rgba)})));
  }
  // Bodies fixed on a moving body are drawn on it; the poses of the moving ones are sampled.
  for (const f of data.robot.fixed) {
    const g = bodies[f.body];
    scene.remove(g);
    bodies[f.to].add(g);
    g.position.set(f.pos[0], f.pos[1], f.pos[2]);
    g.quaternion.copy(quat(f.quat));
  }
  // Each body left in the scene (the moving ones and those fixed on the world) is one mesh.
  const robotRoots = bodies.filter(function (g) { return g.parent === scene; });
  for (const g of robotRoots) {
    const mesh = bake(g);
    for (let k = g.children.length - 1; k >= 0; --k) g.remove(g.children[k]);
    if (mesh) g.add(mesh);
  }
  // Sampled poses of anim.moving: int16 little-endian, mm and quaternion × 32767.
  const anim = data.anim, nb = anim.bodies, nt = anim.t.length, moving = anim.moving;
  let poses = new Float32Array(0);
  if (nt > 0 && nb > 0) {
    const bin = atob(anim.poses), n = bin.length / 2;
    poses = new Float32Array(n);
    for (let i = 0; i < n; ++i) {
      let v = bin.charCodeAt(2 * i) | (bin.charCodeAt(2 * i + 1) << 8);
      if (v >= 32768) v -= 65536;
      poses[i] = i % 7 < 3 ? v / 1000 : v / 32767;
    }
  }
  V.duration = nt > 0 ? anim.t[nt - 1] : 0;
  const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  function sampleIndex(t) {
    let lo = 0, hi = nt - 1;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (anim.t[mid] <= t) lo = mid; else hi = mid; }
    return lo;
  }
  const now = document.getElementById('viewer-now');
  const slider = document.getElementById('viewer-time');
  slider.max = String(V.duration || 1);
  function legAt(t) {
    if (nt > 0) return anim.leg[sampleIndex(t)];
    for (let i = data.legs.length - 1; i >= 0; --i) if (data.legs[i].start_s <= t) return i;
    return -1;
  }
  V.setTime = function (t) {
    t = Math.max(0, Math.min(t, V.duration));
    V.time = t;
    if (nt > 0 && nb > 0) {
      const k = sampleIndex(t), k1 = Math.min(k + 1, nt - 1);
      const span = anim.t[k1] - anim.t[k], w = span > 0 ? Math.min(Math.max((t - anim.t[k]) / span, 0), 1) : 0;
      for (let b = 0; b < nb; ++b) {
        const a = 7 * (k * nb + b), c = 7 * (k1 * nb + b), g = bodies[moving[b]];
        g.position.set(poses[a] + w * (poses[c] - poses[a]), poses[a + 1] + w * (poses[c + 1] - poses[a + 1]),
                       poses[a + 2] + w * (poses[c + 2] - poses[a + 2]));
        qa.set(poses[a + 4], poses[a + 5], poses[a + 6], poses[a + 3]);
        qb.set(poses[c + 4], poses[c + 5], poses[c + 6], poses[c + 3]);
        THREE.Quaternion.slerp(qa, qb, g.quaternion, w);
      }
    }
    const leg = legAt(t);
    const l = data.legs[leg];
    now.textContent = 't = ' + t.toFixed(1) + ' s of ' + V.duration.toFixed(1) + ' s' +
        (l ? ' · leg ' + (leg + 1) + ' of ' + data.legs.length + ': ' + l.kind + ' move' +
             (l.task ? ' → task ' + l.task : '') : '');
    slider.value = String(t);
    V.leg = leg;
  };
  // Camera: orbit about the scene's centre.
  const centre = bounds.isEmpty() ? new THREE.Vector3(0, 0, 0.5) : bounds.getCenter(new THREE.Vector3());
  const radius = bounds.isEmpty() ? 2 : bounds.getSize(new THREE.Vector3()).length() / 2;
  const orbit = {az: -2.2, el: 0.55, dist: Math.max(2.2 * radius, 2)};
  function placeCamera() {
    camera.position.set(centre.x + orbit.dist * Math.cos(orbit.el) * Math.cos(orbit.az),
                        centre.y + orbit.dist * Math.cos(orbit.el) * Math.sin(orbit.az),
                        centre.z + orbit.dist * Math.sin(orbit.el));
    camera.lookAt(centre);
  }
  placeCamera();
  const grid = new THREE.GridHelper(Math.ceil(2 * radius + 2), Math.ceil(2 * radius + 2), 0x99a4b0, 0xc8d0d8);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(Math.round(centre.x), Math.round(centre.y), 0);
  scene.add(grid);
  let drag = null;
  canvas.addEventListener('contextmenu', function (e) { e.preventDefault(); });
  canvas.addEventListener('pointerdown', function (e) { drag = {x: e.clientX, y: e.clientY, x0: e.clientX, y0: e.clientY, pan: e.button === 2 || e.shiftKey}; });
  window.addEventListener('pointerup', function (e) {
    if (drag && Math.abs(e.clientX - drag.x0) + Math.abs(e.clientY - drag.y0) < 4) pick(e);
    drag = null;
  });
  window.addEventListener('pointermove', function (e) {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
    drag.x = e.clientX; drag.y = e.clientY;
    if (drag.pan) {
      const right = new THREE.Vector3().setFromMatrixColumn(camera.matrix, 0), up = new THREE.Vector3(0, 0, 1);
      centre.addScaledVector(right, -dx * orbit.dist / 800).addScaledVector(up, dy * orbit.dist / 800);
    } else {
      orbit.az -= dx * 0.008;
      orbit.el = Math.max(-0.1, Math.min(1.5, orbit.el + dy * 0.008));
    }
    placeCamera();
  });
  canvas.addEventListener('wheel', function (e) {
    e.preventDefault();
    orbit.dist = Math.max(0.3, Math.min(60, orbit.dist * Math.exp(e.deltaY * 0.001)));
    placeCamera();
  }, {passive: false});
  // Picking a task.
  const raycaster = new THREE.Raycaster(), pointer = new THREE.Vector2();
  function esc(s) { return String(s).replace(/[&<>"]/g, function (c) { return {'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c]; }); }
  function showTask(i) {
    const t = data.tasks[i];
    let h = '<b>task ' + esc(t.name) + '</b> ';
    if (t.stop < 0) {
      h += '<span style="color:#b00">unreached</span><br>' + esc(t.reason || '');
    } else {
      h += '(base stop ' + (t.stop + 1) + ')';
      const l = data.legs[t.leg];
      if (l) {
        h += '<table><tr><th>leg</th><td>' + (t.leg + 1) + ': ' + esc(l.kind) + ' move</td></tr>' +
             '<tr><th>predicted</th><td>' + l.predicted_s.toFixed(2) + ' s</td></tr>';
        if (data.measured) {
          h += '<tr><th>measured</th><td>' + l.measured_s.toFixed(2) + ' s</td></tr>' +
               '<tr><th>tool position error</th><td>' + l.pose_error_mm.toFixed(3) + ' mm</td></tr>' +
               '<tr><th>tool angle error</th><td>' + l.pose_error_deg.toFixed(3) + '°</td></tr>' +
               '<tr><th>reached</th><td>' + (l.reached ? 'yes' : '<b style="color:#b00">no</b>') + '</td></tr>';
        }
        h += '</table>';
      }
      if (t.q) {
        h += '<details><summary>configuration</summary><table>';
        t.q.forEach(function (v, k) { h += '<tr><th>' + esc(data.joint_names[k] || k) + '</th><td>' + v.toFixed(4) + '</td></tr>'; });
        h += '</table></details>';
      }
      if (l) h += '<button id="viewer-goto">show this leg</button>';
    }
    info.innerHTML = h;
    info.style.display = 'block';
    info.dataset.task = t.name;
    const go = document.getElementById('viewer-goto');
    if (go) go.onclick = function () { V.setTime(data.legs[t.leg].start_s); };
  }
  function pick(e) {
    const r = canvas.getBoundingClientRect();
    pointer.set((e.clientX - r.left) / r.width * 2 - 1, -(e.clientY - r.top) / r.height * 2 + 1);
    raycaster.setFromCamera(pointer, camera);
    const hit = raycaster.intersectObjects(targets, false)[0];
    if (hit) showTask(hit.object.userData.faceTask[hit.faceIndex]); else info.style.display = 'none';
  }
  V.taskScreenPosition = function (i) {
    const t = data.tasks[i], r = canvas.getBoundingClientRect();
    const p = new THREE.Vector3(t.p[0] - 0.05 * t.axis[0], t.p[1] - 0.05 * t.axis[1], t.p[2] - 0.05 * t.axis[2]).project(camera);
    return {x: r.left + (p.x + 1) / 2 * r.width, y: r.top + (1 - p.y) / 2 * r.height};
  };
  // The robot's bounding box on the canvas (CSS pixels from its top left), or null.
  V.robotScreenBox = function () {
    const box = new THREE.Box3();
    for (const b of robotRoots) box.expandByObject(b);
    if (box.isEmpty()) return null;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let i = 0; i < 8; ++i) {
      const p = new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                  i & 4 ? box.max.z : box.min.z).project(camera);
      const x = (p.x + 1) / 2 * w, y = (1 - p.y) / 2 * h;
      x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
    }
    return {x0: x0, y0: y0, x1: x1, y1: y1};
  };
  // Controls and the loop.
  let playing = false, last = null;
  const play = document.getElementById('viewer-play'), speed = document.getElementById('viewer-speed');
  play.onclick = function () {
    playing = !playing;
    if (playing && V.time >= V.duration) V.setTime(0);
    play.textContent = playing ? 'Pause' : 'Play';
  };
  slider.oninput = function () { V.setTime(parseFloat(slider.value)); };
  function resize() {
    const w = holder.clientWidth || 800, h = holder.clientHeight || 560;
    renderer.setSize(w, h, true);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();
  V.setTime(0);
  // The first frame draws the surfaces (one shader program); the lines and labels, whose two
  // programs SwiftShader takes ~0.5 s to compile, come with the next frame: the part, the robot
  // and the tasks show that much sooner on a machine without a GPU.
  const later = [];
  scene.traverse(function (o) {
    if ((o.isLine || o.isSprite) && o.visible) later.push(o);
  });
  for (const o of later) o.visible = false;
  function frame(ms) {
    V.frameTimes.push(ms);
    if (V.frameTimes.length > 600) V.frameTimes.shift();
    if (playing && last !== null) {
      V.setTime(V.time + (ms - last) / 1000 * parseFloat(speed.value));
      if (V.time >= V.duration) { playing = false; play.textContent = 'Play'; }
    }
    last = ms;
    renderer.render(scene, camera);
    ++V.frames;
    V.drawCalls = renderer.info.render.calls;
    V.triangles = renderer.info.render.triangles;
    V.programs = renderer.info.programs ? renderer.info.programs.length : 0;
    if (V.firstFrameMs === null) {
      V.firstFrameMs = performance.now();
      for (const o of later) o.visible = true;
    } else if (V.completeFrameMs === null) {
      V.completeFrameMs = performance.now();
    }
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
  V.ready = true;
})();
)JS";

}  // namespace manitour::report
