// replan arm-trace viewer: replays a trace ("replan-arm-trace", written by
// src/replan/viewer/trace_json.cpp) in 3D.
// The robot is drawn from its collision spheres (coloured per link), the static obstacles (the
// table) and the moving obstacles at their per-frame poses, the current plan of the end effector
// as a line, optionally the filtered cloud. Positions and obstacle poses are interpolated between
// frames. Base frame, z up, metres.
//
// The page (page.html) embeds the trace as <script type="application/json" id="replan-trace">.
// After the first render it sets window.__replanViewerReady = true and the attribute
// data-replan-viewer-ready="true" on <html>, which headless tests read from the dumped DOM.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { checkTrace, locate, lerpInto, timeRange } from './trace.js';

const COLOURS = {
  background: 0x1e2430,
  robotA: 0xff8c1a,      // orange: even links (the headless test counts these pixels)
  robotB: 0xf2f2f2,      // white: odd links
  hand: 0x5a5f66,        // hand and fingers
  table: 0x9a9a9a,
  moving: 0x3b82f6,
  plan: 0x3ddc84,
  cloud: 0xe040fb,
};

function linkColour(link, name) {
  if (name && /hand|finger|tcp/i.test(name)) return COLOURS.hand;
  return link % 2 === 0 ? COLOURS.robotA : COLOURS.robotB;
}

function shapeGeometry(o) {
  if (o.shape === 'box') {
    const [hx, hy, hz] = o.half_extents;
    return new THREE.BoxGeometry(2 * hx, 2 * hy, 2 * hz);
  }
  if (o.shape === 'sphere') return new THREE.SphereGeometry(o.radius, 32, 16);
  // Trace cylinders have their axis along local z; three.js's along y.
  return new THREE.CylinderGeometry(o.radius, o.radius, 2 * o.half_height, 32).rotateX(Math.PI / 2);
}

// Sets `object`'s pose from a centre and a row-major 3x3 rotation.
const poseMatrix = new THREE.Matrix4();
function setPose(object, c, r, offset = 0) {
  poseMatrix.set(r[offset], r[offset + 1], r[offset + 2], 0,
                 r[offset + 3], r[offset + 4], r[offset + 5], 0,
                 r[offset + 6], r[offset + 7], r[offset + 8], 0, 0, 0, 0, 1);
  object.quaternion.setFromRotationMatrix(poseMatrix);
  object.position.set(c[0], c[1], c[2]);
}

// The run's summary (arm_summary_json): the lines a reader looks for first. Non-finite numbers
// are written as null by the trace writer; those are left out.
function formatSummary(s) {
  if (!s || typeof s !== 'object') return '';
  const finite = (v) => typeof v === 'number' && Number.isFinite(v);
  const num = (v, unit, scale = 1) => (v * scale).toPrecision(3).replace(/\.0+$|(\.\d*?)0+$/, '$1') + unit;
  const parts = [];
  const add = (key, label, unit = '', scale = 1) => {
    if (finite(s[key])) parts.push(label + ' ' + num(s[key], unit, scale));
  };
  if (typeof s.reached_goal === 'boolean') parts.push('reached goal: ' + (s.reached_goal ? 'yes' : 'no'));
  if (finite(s.collisions)) parts.push('collisions ' + s.collisions);
  add('time_to_goal', 'time to goal', ' s');
  add('stopped_time', 'stopped', ' s');
  add('path_length', 'path length', ' rad');
  add('planning_time_p99', 'planning p99', ' ms', 1000);
  add('cycle_time_p99', 'cycle p99', ' ms', 1000);
  if (finite(s.failed_plans)) parts.push('failed plans ' + s.failed_plans);
  // The audit starts min_clearance at 1e300: only a measured clearance is shown.
  if (finite(s.min_clearance) && Math.abs(s.min_clearance) < 1e6) add('min_clearance', 'min clearance', ' mm', 1000);
  if (typeof s.first_collision === 'string' && s.first_collision)
    parts.push('first collision: ' + s.first_collision +
               (finite(s.first_collision_time) && s.first_collision_time >= 0 ? ' at ' + num(s.first_collision_time, ' s') : ''));
  return parts.join('  ');
}

function main() {
  const source = document.getElementById('replan-trace');
  if (!source) throw new Error('the page has no embedded trace (#replan-trace)');
  const trace = checkTrace(JSON.parse(source.textContent));
  const frames = trace.frames;
  const radii = trace.robot.sphere_radii;
  const links = trace.robot.sphere_links || radii.map(() => 0);
  const linkNames = trace.robot.link_names || [];
  const moving = trace.obstacles || [];
  const n = radii.length;
  const [tStart, tEnd] = timeRange(trace);

  // Renderer, scene, camera (z up), lights.
  const container = document.getElementById('viewer-canvas');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(COLOURS.background);
  const camera = new THREE.PerspectiveCamera(45, window.innerWidth / window.innerHeight, 0.01, 100);
  camera.up.set(0, 0, 1);
  const sky = new THREE.HemisphereLight(0xffffff, 0x444444, 1.6);
  sky.position.set(0, 0, 1);  // sky above in a z-up world
  scene.add(sky);
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(2, -1.5, 3);
  scene.add(sun);
  const grid = new THREE.GridHelper(2, 20, 0x56607a, 0x343b4c);
  grid.rotateX(Math.PI / 2);  // into the xy plane
  scene.add(grid);
  scene.add(new THREE.AxesHelper(0.2));

  // The robot: one instanced sphere mesh, instance i = sphere i.
  const robot = new THREE.InstancedMesh(new THREE.SphereGeometry(1, 20, 14),
    new THREE.MeshStandardMaterial({ roughness: 0.55, metalness: 0.05 }), Math.max(n, 1));
  robot.count = n;
  robot.frustumCulled = false;  // the instances move every frame
  const colour = new THREE.Color();
  for (let i = 0; i < n; ++i) robot.setColorAt(i, colour.setHex(linkColour(links[i], linkNames[links[i]])));
  scene.add(robot);

  for (const o of trace.static_obstacles || []) {
    const mesh = new THREE.Mesh(shapeGeometry(o),
      new THREE.MeshStandardMaterial({ color: COLOURS.table, roughness: 0.9 }));
    setPose(mesh, o.centre, o.rotation);
    scene.add(mesh);
  }
  const movingMeshes = moving.map((o) => {
    const mesh = new THREE.Mesh(shapeGeometry(o), new THREE.MeshStandardMaterial({
      color: COLOURS.moving, roughness: 0.6, transparent: true, opacity: 0.75 }));
    scene.add(mesh);
    return mesh;
  });

  const planLine = new THREE.Line(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: COLOURS.plan }));
  planLine.frustumCulled = false;
  const planGoal = new THREE.Mesh(new THREE.SphereGeometry(0.015, 12, 8), new THREE.MeshBasicMaterial({ color: COLOURS.plan }));
  scene.add(planLine, planGoal);
  const cloud = new THREE.Points(new THREE.BufferGeometry(),
    new THREE.PointsMaterial({ color: COLOURS.cloud, size: 0.012 }));
  cloud.frustumCulled = false;
  scene.add(cloud);

  // Camera: looking at the robot's first-frame bounding box from the front right, above.
  const box = new THREE.Box3();
  const p = new THREE.Vector3();
  for (let i = 0; i < n; ++i) {
    p.fromArray(frames[0].spheres, 3 * i);
    box.expandByPoint(p.clone().addScalar(radii[i])).expandByPoint(p.clone().subScalar(radii[i]));
  }
  if (box.isEmpty()) box.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
  const target = box.getCenter(new THREE.Vector3());
  const radius = Math.max(0.3, box.getSize(new THREE.Vector3()).length() / 2);
  const distance = Math.max(1.0, 1.5 * radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)));
  camera.position.copy(target).add(new THREE.Vector3(1.0, -1.3, 0.75).normalize().multiplyScalar(distance));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(target);
  controls.enableDamping = true;
  controls.update();

  // Sampling the trace at time t.
  const spheres = new Float64Array(3 * n);
  const m = new THREE.Matrix4();
  const unitScale = new THREE.Vector3();
  const pos = new THREE.Vector3();
  const qa = new THREE.Quaternion();
  const qb = new THREE.Quaternion();
  const posed = new THREE.Object3D();
  let shownFrame = -1;
  function showFrameData(k) {  // plan and cloud: those of the frame at or before t
    if (k === shownFrame) return;
    shownFrame = k;
    const plan = frames[k].plan_ee || [];
    planLine.geometry.setFromPoints(plan.map((q) => new THREE.Vector3(q[0], q[1], q[2])));
    planGoal.visible = plan.length > 0;
    if (plan.length > 0) planGoal.position.fromArray(plan[plan.length - 1]);
    const pts = frames[k].cloud || [];
    cloud.geometry.setAttribute('position', new THREE.Float32BufferAttribute(pts, 3));
  }
  function sample(t) {
    const { index, alpha } = locate(frames, t);
    const a = frames[index];
    const b = frames[Math.min(index + 1, frames.length - 1)];
    lerpInto(spheres, a.spheres, b.spheres, alpha);
    for (let i = 0; i < n; ++i) {
      pos.set(spheres[3 * i], spheres[3 * i + 1], spheres[3 * i + 2]);
      m.compose(pos, qa.identity(), unitScale.setScalar(radii[i]));
      robot.setMatrixAt(i, m);
    }
    robot.instanceMatrix.needsUpdate = true;
    movingMeshes.forEach((mesh, j) => {
      const pa = a.obstacles[j];
      const pb = b.obstacles[j];
      setPose(posed, pa, pa, 3);
      qa.copy(posed.quaternion);
      setPose(posed, pb, pb, 3);
      qb.copy(posed.quaternion);
      mesh.quaternion.slerpQuaternions(qa, qb, alpha);
      mesh.position.set(pa[0] + alpha * (pb[0] - pa[0]), pa[1] + alpha * (pb[1] - pa[1]),
                        pa[2] + alpha * (pb[2] - pa[2]));
    });
    showFrameData(index);
    return index;
  }

  // Controls: play/pause, time slider, speed, loop, layer toggles.
  const ui = (id) => document.getElementById(id);
  const playButton = ui('viewer-play');
  const slider = ui('viewer-time');
  const speed = ui('viewer-speed');
  const loop = ui('viewer-loop');
  const cloudToggle = ui('viewer-cloud');
  const planToggle = ui('viewer-plan');
  const status = ui('viewer-status');
  const hasCloud = frames.some((f) => f.cloud && f.cloud.length > 0);
  cloudToggle.disabled = !hasCloud;
  cloudToggle.checked = hasCloud;
  slider.min = String(tStart);
  slider.max = String(tEnd);
  const header = [trace.scenario, trace.planner, trace.seed !== undefined ? 'seed ' + trace.seed : undefined]
    .filter((x) => x !== undefined).join(' | ');
  ui('viewer-title').textContent = 'replan arm trace' + (header ? ': ' + header : '');
  ui('viewer-legend').innerHTML =
    '<span style="color:#ff8c1a">&#9679;</span>/<span style="color:#f2f2f2">&#9679;</span> robot spheres (per link) ' +
    '<span style="color:#3b82f6">&#9632;</span> moving obstacle <span style="color:#9a9a9a">&#9632;</span> static ' +
    '<span style="color:#3ddc84">&#8212;</span> planned end-effector path <span style="color:#e040fb">&#8226;</span> cloud';
  const summaryText = formatSummary(trace.summary);

  let t = tStart;
  let playing = tEnd > tStart;
  let last = performance.now();
  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? 'Pause' : 'Play';
    last = performance.now();
  }
  setPlaying(playing);
  playButton.addEventListener('click', () => {
    if (!playing && t >= tEnd) t = tStart;
    setPlaying(!playing);
  });
  slider.addEventListener('input', () => { t = Number(slider.value); setPlaying(false); });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement) return;
    if (e.code === 'Space') { e.preventDefault(); playButton.click(); }
    const k = locate(frames, t).index;
    if (e.code === 'ArrowRight') { t = frames[Math.min(k + 1, frames.length - 1)].t; setPlaying(false); }
    if (e.code === 'ArrowLeft') { t = frames[Math.max(k - (t > frames[k].t ? 0 : 1), 0)].t; setPlaying(false); }
  });
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  function draw() {
    const k = sample(t);
    cloud.visible = cloudToggle.checked;
    planLine.visible = planToggle.checked;
    planGoal.visible = planToggle.checked && (frames[k].plan_ee || []).length > 0;
    slider.value = String(t);
    const planPoints = (frames[k].plan_ee || []).length;
    const state = frames[k].status || '?';
    status.dataset.state = state;  // page.html colours holding and reached
    status.textContent = 't = ' + (t - tStart).toFixed(3) + ' s / ' + (tEnd - tStart).toFixed(3) + ' s   frame ' +
      (k + 1) + '/' + frames.length + '   status ' + state + '   plan ' + planPoints +
      ' points' + (summaryText ? '\n' + summaryText : '');
    controls.update();
    renderer.render(scene, camera);
  }
  function tick(now) {
    if (playing) {
      t += ((now - last) / 1000) * Number(speed.value);
      if (t >= tEnd) {
        if (loop.checked) t = tStart + ((t - tStart) % Math.max(tEnd - tStart, 1e-9));
        else { t = tEnd; setPlaying(false); }
      }
    }
    last = now;
    draw();
    requestAnimationFrame(tick);
  }
  draw();
  window.__replanViewerReady = true;
  document.documentElement.dataset.replanViewerReady = 'true';
  requestAnimationFrame(tick);
}

try {
  main();
} catch (e) {
  console.error('replan viewer: ' + (e && e.stack ? e.stack : e));
  const status = document.getElementById('viewer-status');
  if (status) status.textContent = 'cannot show this trace: ' + (e && e.message ? e.message : e);
}
