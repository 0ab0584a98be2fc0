// Reading a replan arm trace (format "replan-arm-trace", version 1, written by
// src/replan/viewer/trace_json.cpp) and sampling it at any time between frames. No three.js here: plain arrays, so it is easy to test.

function fail(field, problem) {
  throw new Error('trace: field \'' + field + '\': ' + problem);
}

function numberArray(value, field, length) {
  if (!Array.isArray(value)) fail(field, 'expected an array');
  if (length !== undefined && value.length !== length)
    fail(field, value.length + ' numbers, expected ' + length);
  for (let i = 0; i < value.length; ++i)
    if (typeof value[i] !== 'number' || !Number.isFinite(value[i])) fail(field + '[' + i + ']', 'not a finite number');
  return value;
}

function positive(value, field) {
  if (typeof value !== 'number' || !(value > 0)) fail(field, 'missing or not a positive number');
}

function checkShape(o, field) {
  if (o === null || typeof o !== 'object') fail(field, 'expected an object');
  if (o.shape === 'box') numberArray(o.half_extents, field + '.half_extents', 3);
  else if (o.shape === 'sphere') positive(o.radius, field + '.radius');
  else if (o.shape === 'cylinder') {
    positive(o.radius, field + '.radius');
    positive(o.half_height, field + '.half_height');
  } else fail(field + '.shape', 'unknown shape \'' + o.shape + '\' (box, sphere, cylinder)');
}

// Validates the parts the viewer draws; throws an Error naming the field. The C++ side
// (src/replan/viewer/trace_check.cpp) makes the same checks before it writes a page.
export function checkTrace(trace) {
  if (trace === null || typeof trace !== 'object') fail('(top level)', 'expected an object');
  if (trace.format !== 'replan-arm-trace') fail('format', 'expected "replan-arm-trace"');
  const robot = trace.robot;
  if (robot === null || typeof robot !== 'object') fail('robot', 'expected an object');
  const radii = numberArray(robot.sphere_radii, 'robot.sphere_radii');
  const n = radii.length;
  if (robot.sphere_links !== undefined) numberArray(robot.sphere_links, 'robot.sphere_links', n);
  const statics = trace.static_obstacles || [];
  statics.forEach((o, i) => {
    const f = 'static_obstacles[' + i + ']';
    checkShape(o, f);
    numberArray(o.centre, f + '.centre', 3);
    numberArray(o.rotation, f + '.rotation', 9);
  });
  const moving = trace.obstacles || [];
  moving.forEach((o, i) => checkShape(o, 'obstacles[' + i + ']'));
  if (!Array.isArray(trace.frames) || trace.frames.length === 0) fail('frames', 'expected a non-empty array');
  let last = -Infinity;
  trace.frames.forEach((fr, k) => {
    const f = 'frames[' + k + ']';
    if (typeof fr.t !== 'number' || !(fr.t >= last)) fail(f + '.t', 'missing or not ascending');
    last = fr.t;
    numberArray(fr.spheres, f + '.spheres', 3 * n);
    const obs = fr.obstacles || [];
    if (obs.length !== moving.length) fail(f + '.obstacles', obs.length + ' poses, expected ' + moving.length);
    obs.forEach((p, j) => numberArray(p, f + '.obstacles[' + j + ']', 12));
    if (fr.plan_ee !== undefined) {
      if (!Array.isArray(fr.plan_ee)) fail(f + '.plan_ee', 'expected an array');
      fr.plan_ee.forEach((p, j) => numberArray(p, f + '.plan_ee[' + j + ']', 3));
    }
    if (fr.cloud !== undefined) {
      numberArray(fr.cloud, f + '.cloud');
      if (fr.cloud.length % 3 !== 0) fail(f + '.cloud', 'length is not a multiple of 3');
    }
  });
  return trace;
}

// The frame at or before t and the blend weight towards the next one.
export function locate(frames, t) {
  const n = frames.length;
  if (n === 1 || t <= frames[0].t) return { index: 0, alpha: 0 };
  if (t >= frames[n - 1].t) return { index: n - 1, alpha: 0 };
  let lo = 0;
  let hi = n - 1;  // frames[lo].t <= t < frames[hi].t
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (frames[mid].t <= t) lo = mid;
    else hi = mid;
  }
  const span = frames[hi].t - frames[lo].t;
  return { index: lo, alpha: span > 0 ? (t - frames[lo].t) / span : 0 };
}

// out[i] = a[i] + alpha (b[i] - a[i]); a, b, out of equal length.
export function lerpInto(out, a, b, alpha) {
  for (let i = 0; i < out.length; ++i) out[i] = a[i] + alpha * (b[i] - a[i]);
  return out;
}

export function timeRange(trace) {
  const f = trace.frames;
  return [f[0].t, f[f.length - 1].t];
}
