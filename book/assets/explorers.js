/* The book's explorers: sliders whose numbers are computed in the page, with no kernel and no network.
 *
 * Each explorer is a <div class="robolib-explorer" data-kind="..."> written by
 * robolib.widgets.web.WebExplorer, holding its data as JSON (a DH table, joint
 * limits, gains, an image's pixels).  This module reads the JSON and builds
 * native, labelled <input type="range"> sliders, an SVG or canvas drawing and a
 * live readout.  Its mathematics is a port of robolib's, function by function,
 * named after the Python it follows:
 *
 *   Ch 2  robolib.transforms: euler_zyx, euler_zyz, to_fixed_xyz, to_euler_zyz, to_angle_axis
 *   Ch 3  robolib.kinematics: the modified DH chain of Craig eq. 3.6 (fk, link_frames), plotting.arm_skeleton
 *   Ch 4  robolib.inverse: ik_planar3 (eq. 4.14-4.28), ik_puma560 (eq. 4.64-4.83)
 *   Ch 5  robolib.velocity: jacobian, manipulability, velocity_ellipse, force_ellipse
 *   Ch 6  robolib.dynamics: newton_euler (eq. 6.45-6.53), mass_matrix, forward_dynamics (eq. 6.115) and simulate
 *         (RK4, or the Euler scheme of eq. 6.117, as robolib.integrate steps them)
 *   Ch 7  robolib.trajectory: cubic_via (heuristic and continuous via velocities, eq. 7.11), lspb_via (eq. 7.24-7.26)
 *         and the evaluation of a piecewise Trajectory
 *   Ch 9  robolib.control: closed_loop, characteristic_roots, classify, free_response
 *   Ch 11 robolib.force: force_closed_loop, force_steady_state_error, critical_force_gains, force_step_response
 *   Vision robolib.vision: histogram, threshold, the frequency-domain filters (an FFT of any size)
 *
 * tests/browser/test_explorers.py moves the sliders and checks every printed
 * number against robolib; bench/bench_explorers.py times an update.
 *
 * window.robolibExplorers is the hook for those tests: .all lists the
 * explorers in page order; each has .set({name: value}) (moves its sliders and
 * redraws), .read() (the readout, key -> printed text) and .state.
 */
(function () {
  "use strict";

  var SVGNS = "http://www.w3.org/2000/svg";
  var D2R = Math.PI / 180;
  var TAU = 2 * Math.PI;
  // matplotlib's tab10, which the book's other pictures use, and a line style for each so colour is not the only cue
  var COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#bcbd22"];
  var DASHES = ["", "7 4", "2 3", "9 3 2 3", "13 4", "4 2 1 2", "1 3", "10 2 2 2 2 2"];
  var AXIS_COLORS = ["#d62728", "#2ca02c", "#1f77b4"]; // x, y, z: red, green, blue
  var AXIS_DASHES = ["", "6 3", "1.5 3"]; // and solid, dashed, dotted (robolib.plotting.AXIS_STYLES)

  // ------------------------------------------------------------------ small numerics

  /** Python's float %: the result has the sign of the divisor. */
  function pymod(x, y) {
    var r = x % y;
    if (r !== 0 && (r < 0) !== (y < 0)) r += y;
    return r;
  }
  /** robolib.transforms.wrap_angle: an angle into (-pi, pi] (a rounded -pi is turned into pi). */
  function wrap(a) {
    var w = Math.PI - pymod(Math.PI - a, TAU);
    return w <= -Math.PI ? Math.PI : w;
  }
  function mul3(A, B) {
    var C = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    for (var i = 0; i < 3; i++)
      for (var j = 0; j < 3; j++) C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j];
    return C;
  }
  function mul4(A, B) {
    var C = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]];
    for (var i = 0; i < 4; i++)
      for (var j = 0; j < 4; j++)
        C[i][j] = A[i][0] * B[0][j] + A[i][1] * B[1][j] + A[i][2] * B[2][j] + A[i][3] * B[3][j];
    return C;
  }
  /** The inverse of a homogeneous transform (Craig eq. 2.45). */
  function inv4(T) {
    var R = [[T[0][0], T[1][0], T[2][0]], [T[0][1], T[1][1], T[2][1]], [T[0][2], T[1][2], T[2][2]]];
    var p = [T[0][3], T[1][3], T[2][3]];
    var out = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]];
    for (var i = 0; i < 3; i++) {
      out[i][0] = R[i][0];
      out[i][1] = R[i][1];
      out[i][2] = R[i][2];
      out[i][3] = -(R[i][0] * p[0] + R[i][1] * p[1] + R[i][2] * p[2]);
    }
    return out;
  }
  /** A number with `digits` decimals, never "-0.00". */
  function fmt(x, digits) {
    if (!isFinite(x)) return x > 0 ? "∞" : x < 0 ? "-∞" : "NaN";
    var s = x.toFixed(digits);
    return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
  }
  function fmtSigned(x, digits) {
    var s = fmt(x, digits);
    return s.charAt(0) === "-" ? "−" + s.slice(1) : "+" + s;
  }
  /** Ticks at 1, 2 or 5 times a power of ten. */
  function niceTicks(lo, hi, count) {
    var raw = (hi - lo) / Math.max(count, 1);
    var mag = Math.pow(10, Math.floor(Math.log10(raw)));
    var step = [1, 2, 5, 10].map(function (m) { return m * mag; }).filter(function (s) { return s >= raw; })[0];
    var out = [];
    for (var v = Math.ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < step * 1e-9 ? 0 : v);
    return out;
  }
  function tickLabel(v) {
    var s = String(Number(v.toPrecision(6)));
    return s.charAt(0) === "-" ? "−" + s.slice(1) : s;
  }

  // ------------------------------------------------------------------ Chapter 2: robolib.transforms

  function rotx(t) { var c = Math.cos(t), s = Math.sin(t); return [[1, 0, 0], [0, c, -s], [0, s, c]]; }
  function roty(t) { var c = Math.cos(t), s = Math.sin(t); return [[c, 0, s], [0, 1, 0], [-s, 0, c]]; }
  function rotz(t) { var c = Math.cos(t), s = Math.sin(t); return [[c, -s, 0], [s, c, 0], [0, 0, 1]]; }
  /** euler_zyx(alpha, beta, gamma) = fixed_xyz(gamma, beta, alpha) = Rz(alpha) Ry(beta) Rx(gamma) (eq. 2.64, 2.71). */
  function eulerZYX(a, b, g) { return mul3(mul3(rotz(a), roty(b)), rotx(g)); }
  /** euler_zyz(alpha, beta, gamma) = Rz(alpha) Ry(beta) Rz(gamma) (eq. 2.72). */
  function eulerZYZ(a, b, g) { return mul3(mul3(rotz(a), roty(b)), rotz(g)); }
  var GIMBAL_TOL = 1e-12;
  /** to_fixed_xyz (eq. 2.66-2.67): {gamma, beta, alpha, lock}; at gimbal lock alpha = 0.  gamma comes from the
   *  upper right block, which gives gamma -+ alpha to full precision at every beta (see robolib). */
  function toFixedXYZ(R) {
    var cb = Math.hypot(R[0][0], R[1][0]);
    var beta = Math.atan2(-R[2][0], cb), lock = cb < GIMBAL_TOL;
    var alpha = lock ? 0 : Math.atan2(R[1][0], R[0][0]);
    var gamma = beta >= 0 ? alpha + Math.atan2(R[0][1] - R[1][2], R[0][2] + R[1][1])
                          : Math.atan2(-(R[0][1] + R[1][2]), R[1][1] - R[0][2]) - alpha;
    return { gamma: wrap(gamma), beta: beta, alpha: alpha, lock: lock };
  }
  /** to_euler_zyz (eq. 2.74-2.75): {alpha, beta, gamma, lock}; at gimbal lock alpha = 0.  gamma comes from the
   *  upper 2 x 2 block, which gives alpha +- gamma to full precision at every beta (see robolib). */
  function toEulerZYZ(R) {
    var sb = Math.hypot(R[2][0], R[2][1]);
    var beta = Math.atan2(sb, R[2][2]), lock = sb < GIMBAL_TOL;
    var alpha = lock ? 0 : Math.atan2(R[1][2], R[0][2]);
    var gamma = R[2][2] >= 0 ? Math.atan2(R[1][0] - R[0][1], R[0][0] + R[1][1]) - alpha
                             : alpha - Math.atan2(-(R[0][1] + R[1][0]), R[1][1] - R[0][0]);
    return { alpha: alpha, beta: beta, gamma: wrap(gamma), lock: lock };
  }
  /** to_angle_axis (eq. 2.81-2.82, correct near 0 and pi): {k, theta}. */
  function toAngleAxis(R) {
    var w = [R[2][1] - R[1][2], R[0][2] - R[2][0], R[1][0] - R[0][1]];
    var sinT = Math.hypot(w[0], w[1], w[2]) / 2;
    var cosT = (R[0][0] + R[1][1] + R[2][2] - 1) / 2;
    var theta = Math.atan2(sinT, cosT);
    if (sinT < 1e-12 && cosT > 0) return { k: [0, 0, 1], theta: 0 };
    if (cosT > -0.5) return { k: [w[0] / (2 * sinT), w[1] / (2 * sinT), w[2] / (2 * sinT)], theta: theta };
    var B = [0, 1, 2].map(function (i) {
      return [0, 1, 2].map(function (j) { return (R[i][j] + R[j][i]) / 2 - (i === j ? cosT : 0); });
    });
    var col = 0;
    for (var i = 1; i < 3; i++) if (B[i][i] > B[col][col]) col = i;
    var r = Math.sqrt(B[col][col]);
    var k = [B[0][col] / r, B[1][col] / r, B[2][col] / r];
    if (k[0] * w[0] + k[1] * w[1] + k[2] * w[2] < 0) k = [-k[0], -k[1], -k[2]];
    var n = Math.hypot(k[0], k[1], k[2]);
    return { k: [k[0] / n, k[1] / n, k[2] / n], theta: theta };
  }

  // ------------------------------------------------------------------ Chapter 3: robolib.kinematics

  /** The arm as SerialArm caches it: cos and sin of each twist, exact at multiples of 90 degrees. */
  function prepareArm(spec) {
    var qlim = spec.qlim ? spec.qlim.map(function (l) { // JSON has no infinity: null is "no limit"
      return [l[0] === null ? -Infinity : l[0], l[1] === null ? Infinity : l[1]];
    }) : null;
    var arm = { dh: spec.dh, joints: spec.joints, tool: spec.tool || null, qlim: qlim, n: spec.dh.length };
    arm.ca = [];
    arm.sa = [];
    spec.dh.forEach(function (row) {
      var alpha = row[0], c = Math.cos(alpha), s = Math.sin(alpha);
      var quarter = alpha / (Math.PI / 2);
      if (Math.abs(quarter - Math.round(quarter)) < 1e-12) {
        var k = pymod(Math.round(quarter), 4);
        c = [1, 0, -1, 0][k];
        s = [0, 1, 0, -1][k];
      }
      arm.ca.push(c);
      arm.sa.push(s);
    });
    return arm;
  }
  /** link_frames: every 0_i T (then 0_T T with a tool), link by link as two screws (Craig eq. 3.6). */
  function linkFrames(arm, q) {
    var xx = 1, xy = 0, xz = 0, yx = 0, yy = 1, yz = 0, zx = 0, zy = 0, zz = 1, px = 0, py = 0, pz = 0;
    var frames = [];
    for (var i = 0; i < arm.n; i++) {
      var ca = arm.ca[i], sa = arm.sa[i], a = arm.dh[i][1];
      if (a !== 0) { px += a * xx; py += a * xy; pz += a * xz; }
      if (sa !== 0 || ca !== 1) {
        var nyx = ca * yx + sa * zx, nyy = ca * yy + sa * zy, nyz = ca * yz + sa * zz;
        var nzx = ca * zx - sa * yx, nzy = ca * zy - sa * yy, nzz = ca * zz - sa * yz;
        yx = nyx; yy = nyy; yz = nyz; zx = nzx; zy = nzy; zz = nzz;
      }
      var theta, d;
      if (arm.joints.charAt(i) === "R") { theta = q[i] + arm.dh[i][3]; d = arm.dh[i][2]; }
      else { theta = arm.dh[i][3]; d = q[i] + arm.dh[i][2]; }
      var ct = Math.cos(theta), st = Math.sin(theta);
      var nxx = ct * xx + st * yx, nxy = ct * xy + st * yy, nxz = ct * xz + st * yz;
      var mxx = ct * yx - st * xx, mxy = ct * yy - st * xy, mxz = ct * yz - st * xz;
      xx = nxx; xy = nxy; xz = nxz; yx = mxx; yy = mxy; yz = mxz;
      if (d !== 0) { px += d * zx; py += d * zy; pz += d * zz; }
      frames.push([[xx, yx, zx, px], [xy, yy, zy, py], [xz, yz, zz, pz], [0, 0, 0, 1]]);
    }
    if (arm.tool) frames.push(mul4(frames[arm.n - 1], arm.tool));
    return frames;
  }
  function fk(arm, q) {
    var f = linkFrames(arm, q);
    return f[f.length - 1];
  }
  /** plotting.arm_skeleton: along each a_{i-1} (the common normal) and then d_i, base to tool. */
  function skeleton(arm, frames) {
    var pts = [[0, 0, 0]];
    var prev = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]];
    for (var i = 0; i < arm.n; i++) {
      var a = arm.dh[i][1];
      if (a !== 0) pts.push([prev[0][3] + a * prev[0][0], prev[1][3] + a * prev[1][0], prev[2][3] + a * prev[2][0]]);
      pts.push([frames[i][0][3], frames[i][1][3], frames[i][2][3]]);
      prev = frames[i];
    }
    if (arm.tool) { var t = frames[arm.n]; pts.push([t[0][3], t[1][3], t[2][3]]); }
    return pts;
  }

  // ------------------------------------------------------------------ Chapter 4: robolib.inverse

  var REACH_TOL = 1e-12;
  /** ik_planar3 (Craig eq. 4.14-4.28): every (theta1, theta2, theta3) that puts {3} at (x, y, phi). */
  function ikPlanar3(x, y, phi, L1, L2) {
    var r2 = x * x + y * y;
    var c2 = (r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2);
    if (Math.abs(c2) > 1 + REACH_TOL * 4) return [];
    c2 = Math.min(1, Math.max(-1, c2));
    var boundary = Math.abs(Math.abs(c2) - 1) <= REACH_TOL * 4;
    var signs = boundary ? [1] : [1, -1];
    return signs.map(function (sign) {
      var s2 = sign * Math.sqrt(Math.max(0, 1 - c2 * c2));
      var th2 = Math.atan2(s2, c2);
      var k1 = L1 + L2 * c2, k2 = L2 * s2;
      var th1 = Math.abs(k1) < 1e-15 && Math.abs(k2) < 1e-15 ? 0 : Math.atan2(y, x) - Math.atan2(k2, k1);
      var th3 = phi - th1 - th2;
      return [wrap(th1), wrap(th2), wrap(th3)];
    });
  }
  var WRIST_SINGULAR_TOL = 1e-12;
  /** The eight closed-form candidates of ik_puma560 (eq. 4.64-4.83) for 0_6 T, or [] out of reach. */
  function pumaCandidates(T, a2, a3, d3, d4, theta4Singular) {
    var px = T[0][3], py = T[1][3], pz = T[2][3];
    var r11 = T[0][0], r21 = T[1][0], r31 = T[2][0], r13 = T[0][2], r23 = T[1][2], r33 = T[2][2];
    var scale = Math.pow(Math.abs(a2) + Math.abs(a3) + Math.abs(d3) + Math.abs(d4), 2);
    var rho2 = px * px + py * py - d3 * d3; // eq. 4.64
    var rho = Math.sqrt(Math.max(rho2, 0));
    var base = Math.atan2(py, px);
    var th1s = [base - Math.atan2(d3, rho), base - Math.atan2(d3, -rho)];
    var K = (px * px + py * py + pz * pz - a2 * a2 - a3 * a3 - d3 * d3 - d4 * d4) / (2 * a2); // eq. 4.67
    var sigma = a3 * a3 + d4 * d4 - K * K;
    var root = Math.sqrt(Math.max(sigma, 0));
    var ph = Math.atan2(a3, d4);
    var th3s = [ph - Math.atan2(K, root), ph - Math.atan2(K, -root)]; // eq. 4.68
    if (!(rho2 >= -REACH_TOL * scale && sigma >= -REACH_TOL * scale)) return [];
    var out = [];
    th1s.forEach(function (th1) {
      th3s.forEach(function (th3) {
        var c1 = Math.cos(th1), s1 = Math.sin(th1), c3 = Math.cos(th3), s3 = Math.sin(th3);
        var u = c1 * px + s1 * py;
        var th23 = Math.atan2((-a3 - a2 * c3) * pz - u * (d4 - a2 * s3), (a2 * s3 - d4) * pz + (a3 + a2 * c3) * u); // 4.73
        var th2 = th23 - th3; // 4.74
        var c23 = Math.cos(th23), s23 = Math.sin(th23);
        var num4 = -r13 * s1 + r23 * c1; // 4.76
        var den4 = -r13 * c1 * c23 - r23 * s1 * c23 + r33 * s23;
        var th4 = Math.hypot(num4, den4) < WRIST_SINGULAR_TOL ? theta4Singular : Math.atan2(num4, den4);
        var c4 = Math.cos(th4), s4 = Math.sin(th4);
        var s5 = -(r13 * (c1 * c23 * c4 + s1 * s4) + r23 * (s1 * c23 * c4 - c1 * s4) - r33 * (s23 * c4)); // 4.79
        var c5 = r13 * (-c1 * s23) + r23 * (-s1 * s23) + r33 * (-c23); // 4.80
        var th5 = Math.atan2(s5, c5);
        var s6 = -r11 * (c1 * c23 * s4 - s1 * c4) - r21 * (s1 * c23 * s4 + c1 * c4) + r31 * (s23 * s4); // 4.82
        var c6 = r11 * ((c1 * c23 * c4 + s1 * s4) * c5 - c1 * s23 * s5) +
          r21 * ((s1 * c23 * c4 - c1 * s4) * c5 - s1 * s23 * s5) - r31 * (s23 * c4 * c5 + c23 * s5);
        var th6 = Math.atan2(s6, c6);
        var armPart = [wrap(th1), wrap(th2), wrap(th3)];
        out.push(armPart.concat([wrap(th4), wrap(th5), wrap(th6)]));
        out.push(armPart.concat([wrap(th4 + Math.PI), wrap(-th5), wrap(th6 + Math.PI)])); // 4.83: the flipped wrist
      });
    });
    return out;
  }
  /** robolib.kinematics.LIMIT_TOL: how far past a limit a joint value still counts as within it. */
  var LIMIT_TOL = 1e-9;
  /** robolib.kinematics.wrap_to_limits_values: shifted by 2 pi into the limits, or null. */
  function wrapToLimits(q, limits) {
    var out = [];
    for (var i = 0; i < q.length; i++) {
      var x = q[i], lo = limits[i][0] - LIMIT_TOL, hi = limits[i][1] + LIMIT_TOL;
      if (!(lo <= x && x <= hi)) {
        var mid = isFinite(lo) && isFinite(hi) ? 0.5 * (lo + hi) : 0;
        x = x - TAU * Math.round((x - mid) / TAU);
        if (!(lo <= x && x <= hi)) return null;
      }
      out.push(x);
    }
    return out;
  }
  /** ik_puma560: the distinct solutions for the goal T (0_6 T, or 0_T T with a tool), within the limits. */
  function ikPuma560(arm, p, T) {
    var t06 = arm.tool ? mul4(T, inv4(arm.tool)) : T;
    var sols = pumaCandidates(t06, p.a2, p.a3, p.d3, p.d4, 0);
    // Each candidate must reproduce the pose; robolib polishes the few that miss by more than 1e-12 near
    // the workspace boundary.  Here a candidate that misses by more than 1e-6 is dropped.
    sols = sols.filter(function (q) {
      var F = fk(arm, q), err = 0;
      for (var i = 0; i < 3; i++) for (var j = 0; j < 4; j++) err = Math.max(err, Math.abs(F[i][j] - T[i][j]));
      return err < 1e-6;
    });
    var kept = [];
    sols.forEach(function (q) {
      var repeat = kept.some(function (k) {
        return q.every(function (x, i) { return Math.abs(wrap(x - k[i])) < 1e-6; });
      });
      if (!repeat) kept.push(q);
    });
    if (!arm.qlim) return kept;
    return kept.map(function (q) { return wrapToLimits(q, arm.qlim); }).filter(function (q) { return q !== null; });
  }

  // ------------------------------------------------------------------ Chapter 5: robolib.velocity

  /** The base-frame Jacobian's linear rows, 3 x n: z_i x (p_tool - p_i) for revolute joints, z_i for prismatic. */
  function linearJacobian(arm, frames) {
    var tip = frames[frames.length - 1];
    var J = [[], [], []];
    for (var i = 0; i < arm.n; i++) {
      var F = frames[i], z = [F[0][2], F[1][2], F[2][2]];
      if (arm.joints.charAt(i) === "R") {
        var r = [tip[0][3] - F[0][3], tip[1][3] - F[1][3], tip[2][3] - F[2][3]];
        J[0].push(z[1] * r[2] - z[2] * r[1]);
        J[1].push(z[2] * r[0] - z[0] * r[2]);
        J[2].push(z[0] * r[1] - z[1] * r[0]);
      } else {
        J[0].push(z[0]); J[1].push(z[1]); J[2].push(z[2]);
      }
    }
    return J;
  }
  /** Singular values and left singular vectors of a 2 x n matrix: {s: [s1, s2], U: [[u11, u12], [u21, u22]]}. */
  function svd2(J0, J1) {
    var a = 0, b = 0, c = 0, i;
    for (i = 0; i < J0.length; i++) { a += J0[i] * J0[i]; b += J0[i] * J1[i]; c += J1[i] * J1[i]; }
    var mean = (a + c) / 2, half = Math.hypot((a - c) / 2, b);
    var l1 = mean + half, s1 = Math.sqrt(l1), s2;
    if (J0.length === 2) s2 = s1 > 0 ? Math.abs(J0[0] * J1[1] - J0[1] * J1[0]) / s1 : 0; // |det J| = s1 s2
    else s2 = l1 > 0 ? Math.sqrt(Math.max(a * c - b * b, 0) / l1) : 0;
    var ang = 0.5 * Math.atan2(2 * b, a - c);
    return { s: [s1, s2], U: [[Math.cos(ang), -Math.sin(ang)], [Math.sin(ang), Math.cos(ang)]] };
  }

  // ------------------------------------------------------------------ Chapter 6: robolib.dynamics

  /** What the scalar recursion needs (robolib.dynamics._ArmData), from web.arm_dynamics_data's JSON. */
  function prepareDynamics(spec) {
    var c = { n: spec.dh.length, ca: [], sa: [], a: [], d: [], th: [], rev: [], m: spec.mass, pc: spec.com, I: spec.inertia };
    spec.dh.forEach(function (row, i) {
      c.ca.push(Math.cos(row[0]));
      c.sa.push(Math.sin(row[0]));
      c.a.push(row[1]);
      c.d.push(row[2]);
      c.th.push(row[3]);
      c.rev.push(spec.joints.charAt(i) === "R");
    });
    return c;
  }
  /** dynamics._link_terms: each link's (cos theta, sin theta, cos alpha, sin alpha) and i-1_P_i (eq. 3.6). */
  function linkTerms(c, q) {
    var rot = [], pos = [];
    for (var i = 0; i < c.n; i++) {
      var ca = c.ca[i], sa = c.sa[i], th, d;
      if (c.rev[i]) { th = c.th[i] + q[i]; d = c.d[i]; } else { th = c.th[i]; d = c.d[i] + q[i]; }
      rot.push([Math.cos(th), Math.sin(th), ca, sa]);
      pos.push([c.a[i], -sa * d, ca * d]);
    }
    return [rot, pos];
  }
  /** dynamics._inward_scalar without a load at the tip: f_i, n_i from link N down to `stop` (eq. 6.51-6.53). */
  function inwardScalar(c, rot, pos, Fs, Ns, stop) {
    var n = c.n, fx = 0, fy = 0, fz = 0, mx = 0, my = 0, mz = 0, px = 0, py = 0, pz = 0, out = [];
    for (var k = 0; k < n; k++) out.push(0);
    for (var i = n - 1; i >= stop; i--) {
      if (i < n - 1) {
        var r = rot[i + 1], ct = r[0], st = r[1], ca = r[2], sa = r[3];
        px = pos[i + 1][0]; py = pos[i + 1][1]; pz = pos[i + 1][2];
        var t = st * fx + ct * fy;
        var nfx = ct * fx - st * fy, nfy = ca * t - sa * fz, nfz = sa * t + ca * fz;
        fx = nfx; fy = nfy; fz = nfz;
        t = st * mx + ct * my;
        var nmx = ct * mx - st * my, nmy = ca * t - sa * mz, nmz = sa * t + ca * mz;
        mx = nmx; my = nmy; mz = nmz;
      }
      var F = Fs[i], pc = c.pc[i], N = Ns[i];
      var Fx = F[0], Fy = F[1], Fz = F[2], qx = pc[0], qy = pc[1], qz = pc[2];
      var ax = N[0] + mx + qy * Fz - qz * Fy + py * fz - pz * fy;
      var ay = N[1] + my + qz * Fx - qx * Fz + pz * fx - px * fz;
      var az = N[2] + mz + qx * Fy - qy * Fx + px * fy - py * fx;
      mx = ax; my = ay; mz = az;
      fx = fx + Fx; fy = fy + Fy; fz = fz + Fz;
      out[i] = c.rev[i] ? mz : fz;
    }
    return out;
  }
  /** dynamics._rnea_scalar: Newton-Euler for one state (Craig eq. 6.45-6.53), gravity g as a base acceleration -g. */
  function newtonEuler(c, q, qd, qdd, g, kin) {
    var rot = kin[0], pos = kin[1], n = c.n;
    var wx = 0, wy = 0, wz = 0, ex = 0, ey = 0, ez = 0, ax = -g[0], ay = -g[1], az = -g[2];
    var Fs = [], Ns = [];
    for (var i = 0; i < n; i++) {
      var r = rot[i], ct = r[0], st = r[1], ca = r[2], sa = r[3], px = pos[i][0], py = pos[i][1], pz = pos[i][2];
      var cx = wy * pz - wz * py, cy = wz * px - wx * pz, cz = wx * py - wy * px; // (6.47) before rotating
      var ux = ey * pz - ez * py + wy * cz - wz * cy + ax;
      var uy = ez * px - ex * pz + wz * cx - wx * cz + ay;
      var uz = ex * py - ey * px + wx * cy - wy * cx + az;
      var s = ca * wy + sa * wz, nx = ct * wx + st * s, ny = -st * wx + ct * s, nz = ca * wz - sa * wy;
      wx = nx; wy = ny; wz = nz;
      s = ca * ey + sa * ez; nx = ct * ex + st * s; ny = -st * ex + ct * s; nz = ca * ez - sa * ey;
      ex = nx; ey = ny; ez = nz;
      s = ca * uy + sa * uz; ax = ct * ux + st * s; ay = -st * ux + ct * s; az = ca * uz - sa * uy;
      if (c.rev[i]) { // (6.45), (6.46)
        nx = ex + wy * qd[i]; ny = ey - wx * qd[i];
        ex = nx; ey = ny;
        ez += qdd[i];
        wz += qd[i];
      } else { // (6.35)
        nx = ax + 2.0 * wy * qd[i]; ny = ay - 2.0 * wx * qd[i];
        ax = nx; ay = ny;
        az += qdd[i];
      }
      var pc = c.pc[i], qx = pc[0], qy = pc[1], qz = pc[2], mi = c.m[i]; // (6.48)-(6.50)
      cx = wy * qz - wz * qy; cy = wz * qx - wx * qz; cz = wx * qy - wy * qx;
      Fs.push([mi * (ey * qz - ez * qy + wy * cz - wz * cy + ax), mi * (ez * qx - ex * qz + wz * cx - wx * cz + ay),
        mi * (ex * qy - ey * qx + wx * cy - wy * cx + az)]);
      var I = c.I[i];
      var hx = I[0] * wx + I[1] * wy + I[2] * wz, hy = I[3] * wx + I[4] * wy + I[5] * wz, hz = I[6] * wx + I[7] * wy + I[8] * wz;
      Ns.push([I[0] * ex + I[1] * ey + I[2] * ez + wy * hz - wz * hy, I[3] * ex + I[4] * ey + I[5] * ez + wz * hx - wx * hz,
        I[6] * ex + I[7] * ey + I[8] * ez + wx * hy - wy * hx]);
    }
    return inwardScalar(c, rot, pos, Fs, Ns, 0);
  }
  /** dynamics._mass_matrix_scalar: M(q) column by column, Walker and Orin's unit-vector method at rest. */
  function massMatrix(c, kin) {
    var rot = kin[0], pos = kin[1], n = c.n, M = [], i, j;
    for (i = 0; i < n; i++) { M.push([]); for (j = 0; j < n; j++) M[i].push(0); }
    for (j = 0; j < n; j++) {
      var ex = 0, ey = 0, ez = 0, ax = 0, ay = 0, az = 0;
      if (c.rev[j]) ez = 1; else az = 1;
      var Fs = [], Ns = [];
      for (i = 0; i < j; i++) { Fs.push(null); Ns.push(null); }
      for (i = j; i < n; i++) {
        if (i > j) {
          var r = rot[i], ct = r[0], st = r[1], ca = r[2], sa = r[3], px = pos[i][0], py = pos[i][1], pz = pos[i][2];
          var ux = ey * pz - ez * py + ax, uy = ez * px - ex * pz + ay, uz = ex * py - ey * px + az;
          var s = ca * ey + sa * ez, nx = ct * ex + st * s, ny = -st * ex + ct * s, nz = ca * ez - sa * ey;
          ex = nx; ey = ny; ez = nz;
          s = ca * uy + sa * uz; ax = ct * ux + st * s; ay = -st * ux + ct * s; az = ca * uz - sa * uy;
        }
        var pc = c.pc[i], qx = pc[0], qy = pc[1], qz = pc[2], mi = c.m[i], I = c.I[i];
        Fs.push([mi * (ey * qz - ez * qy + ax), mi * (ez * qx - ex * qz + ay), mi * (ex * qy - ey * qx + az)]);
        Ns.push([I[0] * ex + I[1] * ey + I[2] * ez, I[3] * ex + I[4] * ey + I[5] * ez, I[6] * ex + I[7] * ey + I[8] * ez]);
      }
      var col = inwardScalar(c, rot, pos, Fs, Ns, j);
      for (i = j; i < n; i++) { M[i][j] = col[i]; M[j][i] = col[i]; }
    }
    return M;
  }
  /** dynamics._solve_spd: M x = b for a small symmetric positive-definite M, by Cholesky; null if not PD. */
  function solveSPD(M, b) {
    var n = b.length, i, j, k, s;
    if (n === 1) return M[0][0] > 0 ? [b[0] / M[0][0]] : null;
    if (n === 2) {
      var a = M[0][0], o = M[0][1], d = M[1][1], det = a * d - o * o;
      if (a <= 0 || det <= 0) return null;
      return [(d * b[0] - o * b[1]) / det, (a * b[1] - o * b[0]) / det];
    }
    var L = [];
    for (i = 0; i < n; i++) { L.push([]); for (j = 0; j < n; j++) L[i].push(0); }
    for (i = 0; i < n; i++) {
      for (j = 0; j <= i; j++) {
        s = M[i][j];
        for (k = 0; k < j; k++) s -= L[i][k] * L[j][k];
        if (i === j) { if (s <= 0) return null; L[i][i] = Math.sqrt(s); } else L[i][j] = s / L[j][j];
      }
    }
    var y = [], x = [];
    for (i = 0; i < n; i++) { s = b[i]; for (k = 0; k < i; k++) s -= L[i][k] * y[k]; y.push(s / L[i][i]); x.push(0); }
    for (i = n - 1; i >= 0; i--) { s = y[i]; for (k = i + 1; k < n; k++) s -= L[k][i] * x[k]; x[i] = s / L[i][i]; }
    return x;
  }
  /** dynamics.forward_dynamics on one state (Craig eq. 6.115): qdd = M^-1 (tau - V - G). */
  function forwardDynamics(c, q, qd, tau, g) {
    var kin = linkTerms(c, q), zero = [];
    for (var i = 0; i < c.n; i++) zero.push(0);
    var bias = newtonEuler(c, q, qd, zero, g, kin), M = massMatrix(c, kin);
    var x = solveSPD(M, tau.map(function (t, k) { return t - bias[k]; }));
    if (x === null) throw new Error("the mass matrix is singular");
    return x;
  }
  /** dynamics.simulate with constant torques: `steps` steps of dt from (q0, qd0) with RK4 or the Euler scheme of
   *  eq. 6.117 (integrate.rk4_step, euler_step); returns {q: [...], qd: [...]} on the grid 0, dt, ..., steps dt. */
  function simulateArm(c, tau, q0, qd0, dt, steps, method, g) {
    var n = c.n, y = q0.concat(qd0), Q = [q0.slice()], QD = [qd0.slice()], i, k;
    function deriv(state) {
      var a = forwardDynamics(c, state.slice(0, n), state.slice(n), tau, g);
      return state.slice(n).concat(a);
    }
    function shifted(s, h, d) { return s.map(function (v, j) { return v + h * d[j]; }); }
    for (i = 0; i < steps; i++) {
      if (method === "euler") {
        var a = deriv(y).slice(n), nq = [], nqd = [];
        for (k = 0; k < n; k++) { nq.push(y[k] + y[n + k] * dt + 0.5 * a[k] * dt * dt); nqd.push(y[n + k] + a[k] * dt); }
        y = nq.concat(nqd);
      } else {
        var k1 = deriv(y), k2 = deriv(shifted(y, 0.5 * dt, k1)), k3 = deriv(shifted(y, 0.5 * dt, k2)), k4 = deriv(shifted(y, dt, k3));
        y = y.map(function (v, j) { return v + dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]); });
      }
      Q.push(y.slice(0, n));
      QD.push(y.slice(n));
    }
    return { q: Q, qd: QD };
  }

  // ------------------------------------------------------------------ Chapter 7: robolib.trajectory

  /** trajectory._cubic_coeffs: the cubic with end positions and velocities (Craig eq. 7.11), a0 .. a3. */
  function cubicCoeffs(q0, qf, tf, qd0, qdf) {
    var d = qf - q0;
    return [q0, qd0, 3 * d / (tf * tf) - (2 * qd0 + qdf) / tf, -2 * d / Math.pow(tf, 3) + (qd0 + qdf) / (tf * tf)];
  }
  /** trajectory._heuristic_velocities: Craig's rule, the mean of the neighbouring slopes, or 0 where the slope
   *  changes sign (or is flat); at rest at the ends. */
  function heuristicVelocities(P, T) {
    var k = P.length, slopes = [], v = [0], i;
    for (i = 0; i < k - 1; i++) slopes.push((P[i + 1] - P[i]) / (T[i + 1] - T[i]));
    for (i = 1; i < k - 1; i++) v.push(slopes[i - 1] * slopes[i] > 0 ? 0.5 * (slopes[i - 1] + slopes[i]) : 0);
    v.push(0);
    return v;
  }
  /** trajectory._continuous_velocities: the via velocities of the clamped cubic spline (one tridiagonal system,
   *  solved as trajectory._solve_tridiagonal does), at rest at the ends. */
  function continuousVelocities(P, T) {
    var k = P.length, v = [], i;
    for (i = 0; i < k; i++) v.push(0);
    if (k < 3) return v;
    var inv = [], d = [];
    for (i = 0; i < k - 1; i++) { inv.push(1.0 / (T[i + 1] - T[i])); d.push(P[i + 1] - P[i]); }
    var m = k - 2, lower = inv.slice(0, m), upper = inv.slice(1), diag = [], rhs = [];
    for (i = 0; i < m; i++) {
      diag.push(2.0 * (inv[i] + inv[i + 1]));
      rhs.push(3.0 * (d[i] * (inv[i] * inv[i]) + d[i + 1] * (inv[i + 1] * inv[i + 1])));
    }
    var c = [upper[0] / diag[0]], dd = [rhs[0] / diag[0]];
    for (i = 1; i < m; i++) {
      var denom = diag[i] - lower[i] * c[i - 1];
      c.push(i < m - 1 ? upper[i] / denom : 0.0);
      dd.push((rhs[i] - lower[i] * dd[i - 1]) / denom);
    }
    var x = new Array(m);
    x[m - 1] = dd[m - 1];
    for (i = m - 2; i >= 0; i--) x[i] = dd[i] - c[i] * x[i + 1];
    for (i = 0; i < m; i++) v[i + 1] = x[i];
    return v;
  }
  /** trajectory.cubic_via for one joint: {breaks, pieces (a0 .. a3 in the local time), velocities}. */
  function cubicVia(P, T, velocities) {
    var V = velocities === "continuous" ? continuousVelocities(P, T) : heuristicVelocities(P, T), pieces = [];
    for (var i = 0; i < P.length - 1; i++) pieces.push(cubicCoeffs(P[i], P[i + 1], T[i + 1] - T[i], V[i], V[i + 1]));
    return { breaks: T.slice(), pieces: pieces, velocities: V };
  }
  /** trajectory.lspb_via for one joint with one blend acceleration `acc` (Craig eq. 7.24-7.26, with the first and
   *  last segments as Craig makes them): {breaks, pieces, blendTimes, velocities, linearTimes}, or {error} where
   *  robolib refuses (an acceleration too small: an end blend that cannot reach its line, or overlapping blends). */
  function lspbVia(P, T, acc) {
    var k = P.length, i, td = [], v = [], tb = [], as = [];
    for (i = 0; i < k - 1; i++) { td.push(T[i + 1] - T[i]); v.push((P[i + 1] - P[i]) / td[i]); }
    for (i = 0; i < k; i++) { tb.push(0); as.push(0); }
    var ends = [["first", 0, 1, td[0]], ["last", k - 1, k - 2, td[k - 2]]];
    for (var e = 0; e < 2; e++) {
      var a = ends[e][1], b = ends[e][2], dt = ends[e][3], dist = Math.abs(P[b] - P[a]);
      var arg = dt * dt - 2.0 * dist / acc;
      if (arg < 0) return { error: "the " + ends[e][0] + " blend cannot reach its line", least: 2.0 * dist / (dt * dt) };
      tb[a] = dt - Math.sqrt(arg);
      var seg = e === 0 ? 0 : k - 2;
      v[seg] = (P[b] - P[a]) / (dt - tb[a] / 2) * (e === 0 ? 1 : -1);
      as[a] = Math.sign(P[b] - P[a]) * acc;
    }
    for (i = 1; i < k - 1; i++) {
      var dv = v[i] - v[i - 1];
      as[i] = Math.sign(dv) * acc;
      tb[i] = Math.abs(dv) / acc;
    }
    var linear = [], worst = 0, tdMax = Math.max.apply(null, td);
    for (i = 0; i < k - 1; i++) linear.push(td[i] - tb[i] / 2 - tb[i + 1] / 2);
    linear[0] -= tb[0] / 2;
    linear[k - 2] -= tb[k - 1] / 2;
    for (i = 0; i < k - 1; i++) if (linear[i] < linear[worst]) worst = i;
    if (linear[worst] < -1e-12 * tdMax) return { error: "the blends of segment " + worst + " → " + (worst + 1) + " would overlap" };
    var breaks = [T[0], T[0] + tb[0]];
    for (i = 1; i < k - 1; i++) breaks.push(T[i] - tb[i] / 2, T[i] + tb[i] / 2);
    breaks.push(T[k - 1] - tb[k - 1], T[k - 1]);
    function onLine(s, t) { var at = s === 0 ? T[1] : T[s], aq = s === 0 ? P[1] : P[s]; return aq + v[s] * (t - at); }
    var pieces = [[P[0], 0, as[0] / 2]];
    for (var s2 = 0; s2 < k - 1; s2++) {
      pieces.push([onLine(s2, breaks[2 * s2 + 1]), v[s2], 0]);
      pieces.push([onLine(s2, breaks[2 * s2 + 2]), v[s2], as[s2 + 1] / 2]);
    }
    return { breaks: breaks, pieces: pieces, blendTimes: tb, velocities: v, linearTimes: linear.map(function (x) { return Math.max(x, 0); }) };
  }
  function horner(c, tau) {
    var out = 0;
    for (var j = c.length - 1; j >= 0; j--) out = out * tau + c[j];
    return out;
  }
  /** Trajectory.__call__ for one joint: [q, qd, qdd] at t; at a break the later piece (the limit from the right),
   *  and outside [t0, tf] the end velocity with zero acceleration. */
  function evalPath(path, t) {
    var b = path.breaks, last = b.length - 1, tc = Math.min(Math.max(t, b[0]), b[last]), idx = 0;
    for (var i = 1; i < last; i++) if (b[i] <= tc) idx++;
    var c = path.pieces[idx], tau = tc - b[idx], d1 = [], d2 = [];
    for (var j = 1; j < c.length; j++) d1.push(c[j] * j);
    for (j = 1; j < d1.length; j++) d2.push(d1[j] * j);
    var q = horner(c, tau), qd = horner(d1, tau), qdd = horner(d2, tau);
    if (t < b[0] || t > b[last]) return [q + qd * (t - tc), qd, 0];
    return [q, qd, qdd];
  }
  /** The largest |qd| and |qdd| of a piecewise path, exactly: at the ends of each piece, and where a cubic's
   *  velocity turns. */
  function pathPeaks(path) {
    var v = 0, a = 0;
    path.pieces.forEach(function (c, i) {
      var L = path.breaks[i + 1] - path.breaks[i];
      if (!(L > 0)) return;
      var c2 = c[2] || 0, c3 = c[3] || 0, taus = [0, L];
      if (c3 !== 0) { var vert = -c2 / (3 * c3); if (vert > 0 && vert < L) taus.push(vert); }
      taus.forEach(function (tau) {
        v = Math.max(v, Math.abs(c[1] + 2 * c2 * tau + 3 * c3 * tau * tau));
        a = Math.max(a, Math.abs(2 * c2 + 6 * c3 * tau));
      });
    });
    return { speed: v, acc: a };
  }

  // ------------------------------------------------------------------ Chapter 9: robolib.control

  var DAMPING_TOL = 1e-9;
  /** characteristic_roots of m s^2 + b s + k: [{re, im}, {re, im}], the larger real part (or +im) first. */
  function charRoots(m, b, k) {
    var disc = b * b - 4 * m * k;
    if (Math.abs(disc) <= DAMPING_TOL * (b * b + 4 * m * Math.abs(k))) disc = 0;
    if (disc >= 0) {
      var r = Math.sqrt(disc);
      return [{ re: (-b + r) / (2 * m), im: 0 }, { re: (-b - r) / (2 * m), im: 0 }];
    }
    var q = Math.sqrt(-disc);
    return [{ re: -b / (2 * m), im: q / (2 * m) }, { re: -b / (2 * m), im: -q / (2 * m) }];
  }
  function classify(m, b, k) {
    if (b < 0 || k < 0) return "unstable";
    if (k === 0) return "marginally stable";
    if (b === 0) return "undamped";
    var disc = b * b - 4 * m * k;
    if (Math.abs(disc) <= DAMPING_TOL * (b * b + 4 * m * k)) return "critically damped";
    return disc > 0 ? "overdamped" : "underdamped";
  }
  /** free_response: x(t) of m x'' + b x' + k x = 0 from x(0) = x0, x'(0) = v0, in closed form. */
  function freeResponse(m, b, k, x0, v0, ts) {
    var s = charRoots(m, b, k), s1 = s[0], s2 = s[1];
    if (s1.re === s2.re && s1.im === s2.im) {
      var r = s1.re, c1 = x0, c2 = v0 - r * x0;
      return ts.map(function (t) { return (c1 + c2 * t) * Math.exp(r * t); });
    }
    if (s1.im === 0) {
      var a = s1.re, bb = s2.re, d1 = (v0 - bb * x0) / (a - bb), d2 = (a * x0 - v0) / (a - bb);
      return ts.map(function (t) { return d1 * Math.exp(a * t) + d2 * Math.exp(bb * t); });
    }
    var lam = s1.re, mu = s1.im, e1 = x0, e2 = (v0 - lam * x0) / mu;
    return ts.map(function (t) { return Math.exp(lam * t) * (e1 * Math.cos(mu * t) + e2 * Math.sin(mu * t)); });
  }

  // ------------------------------------------------------------------ Chapter 11: robolib.force

  /** force.force_closed_loop: e'' + b' e' + k' e = (k_e / m) r, with b' = kvf and k' = kpf + k_e / m, or kpf alone
   *  when beta = f_e ("measured"); {b, k}. */
  function forceClosedLoop(m, ke, kpf, kvf, feedforward) {
    return { b: kvf, k: feedforward === "measured" ? kpf : kpf + ke / m };
  }
  /** force.force_steady_state_error: e_f at rest under a constant f_d and f_dist; NaN where k' <= 0 (no rest state). */
  function forceSteadyStateError(m, ke, kpf, fd, fdist, feedforward) {
    var kc = feedforward === "measured" ? kpf : kpf + ke / m;
    if (!(kc > 0)) return NaN;
    return ke / m * (fdist + (feedforward === "none" ? fd : 0)) / kc;
  }
  /** force.force_step_response from light contact at rest (x0 = 0, xd0 = 0): f_e(t) = f_d - (e_ss + the free
   *  response of s^2 + b' s + k' from e(0) - e_ss), with control.free_response. */
  function forceStepResponse(m, ke, kpf, kvf, fd, ts, feedforward) {
    var cl = forceClosedLoop(m, ke, kpf, kvf, feedforward);
    var ess = forceSteadyStateError(m, ke, kpf, fd, 0, feedforward);
    var e = freeResponse(1, cl.b, cl.k, fd - ke * 0 - ess, -ke * 0, ts);
    return e.map(function (x) { return fd - (ess + x); });
  }
  /** force.critical_force_gains: the kvf = 2 sqrt(k') that makes the loop critically damped; NaN where k' <= 0. */
  function criticalForceGain(m, ke, kpf, feedforward) {
    var kc = feedforward === "measured" ? kpf : kpf + ke / m;
    return kc > 0 ? 2.0 * Math.sqrt(kc) : NaN;
  }

  // ------------------------------------------------------------------ vision: robolib.vision

  function decodeBase64(text) {
    var bin = atob(text), out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }
  /** histogram: the number of pixels at each gray level 0..255. */
  function histogram(pixels) {
    var h = new Array(256).fill(0);
    for (var i = 0; i < pixels.length; i++) h[pixels[i]]++;
    return h;
  }
  /** The Fourier transform of n complex numbers (re, im arrays, in place), any n: mixed-radix Cooley-Tukey.
   *  Decimation in time, radices 4, 2, 3, 5 written out and any other prime by its own small DFT; the
   *  twiddles come from one table of n cosines and sines, and nothing is allocated per call. */
  function makeFFT(n) {
    var factors = [], m = n, p;
    while (m % 4 === 0) { factors.push(4); m /= 4; }
    for (p = 2; m > 1; p++) {
      while (m % p === 0) { factors.push(p); m /= p; }
      if (p * p > m && m > 1) { factors.push(m); m = 1; }
    }
    var cos = new Float64Array(n), sin = new Float64Array(n), k;
    for (k = 0; k < n; k++) { cos[k] = Math.cos(TAU * k / n); sin[k] = Math.sin(TAU * k / n); }
    var bre = new Float64Array(n), bim = new Float64Array(n), sr = new Float64Array(64), si = new Float64Array(64);
    var S3 = Math.sin(TAU / 3), C5a = Math.cos(TAU / 5), C5b = Math.cos(2 * TAU / 5), S5a = Math.sin(TAU / 5),
      S5b = Math.sin(2 * TAU / 5);
    // The r-point DFT of sr, si (already turned by their twiddles) into ore, oim at o0, o0 + sub, ...
    function butterfly(r, o0, sub, ore, oim, sg) {
      if (r === 2) {
        ore[o0] = sr[0] + sr[1]; oim[o0] = si[0] + si[1];
        ore[o0 + sub] = sr[0] - sr[1]; oim[o0 + sub] = si[0] - si[1];
      } else if (r === 4) {
        var ar0 = sr[0] + sr[2], ai0 = si[0] + si[2], ar1 = sr[0] - sr[2], ai1 = si[0] - si[2];
        var ar2 = sr[1] + sr[3], ai2 = si[1] + si[3], ar3 = sr[1] - sr[3], ai3 = si[1] - si[3];
        ore[o0] = ar0 + ar2; oim[o0] = ai0 + ai2;
        ore[o0 + 2 * sub] = ar0 - ar2; oim[o0 + 2 * sub] = ai0 - ai2;
        ore[o0 + sub] = ar1 - sg * ai3; oim[o0 + sub] = ai1 + sg * ar3; // the odd outputs turn by i sg
        ore[o0 + 3 * sub] = ar1 + sg * ai3; oim[o0 + 3 * sub] = ai1 - sg * ar3;
      } else if (r === 3) {
        var tr = sr[1] + sr[2], ti = si[1] + si[2], dr = sg * S3 * (sr[1] - sr[2]), di = sg * S3 * (si[1] - si[2]);
        ore[o0] = sr[0] + tr; oim[o0] = si[0] + ti;
        var mr = sr[0] - 0.5 * tr, mi = si[0] - 0.5 * ti;
        ore[o0 + sub] = mr - di; oim[o0 + sub] = mi + dr;
        ore[o0 + 2 * sub] = mr + di; oim[o0 + 2 * sub] = mi - dr;
      } else if (r === 5) {
        var t1r = sr[1] + sr[4], t1i = si[1] + si[4], t2r = sr[2] + sr[3], t2i = si[2] + si[3];
        var u1r = sr[1] - sr[4], u1i = si[1] - si[4], u2r = sr[2] - sr[3], u2i = si[2] - si[3];
        ore[o0] = sr[0] + t1r + t2r; oim[o0] = si[0] + t1i + t2i;
        var a1r = sr[0] + C5a * t1r + C5b * t2r, a1i = si[0] + C5a * t1i + C5b * t2i;
        var a2r = sr[0] + C5b * t1r + C5a * t2r, a2i = si[0] + C5b * t1i + C5a * t2i;
        var b1r = sg * (S5a * u1r + S5b * u2r), b1i = sg * (S5a * u1i + S5b * u2i);
        var b2r = sg * (S5b * u1r - S5a * u2r), b2i = sg * (S5b * u1i - S5a * u2i);
        ore[o0 + sub] = a1r - b1i; oim[o0 + sub] = a1i + b1r;
        ore[o0 + 4 * sub] = a1r + b1i; oim[o0 + 4 * sub] = a1i - b1r;
        ore[o0 + 2 * sub] = a2r - b2i; oim[o0 + 2 * sub] = a2i + b2r;
        ore[o0 + 3 * sub] = a2r + b2i; oim[o0 + 3 * sub] = a2i - b2r;
      } else { // any other prime: its own r-point DFT, W_r^(q t) = W_n^(q t n / r)
        var step = n / r;
        for (var t = 0; t < r; t++) {
          var accr = 0, acci = 0;
          for (var q = 0; q < r; q++) {
            var w2 = ((q * t) % r) * step, c2 = cos[w2], s2 = sg * sin[w2];
            accr += sr[q] * c2 - si[q] * s2;
            acci += sr[q] * s2 + si[q] * c2;
          }
          ore[o0 + t * sub] = accr;
          oim[o0 + t * sub] = acci;
        }
      }
    }
    // out[k] = sum_j in[j] exp(sg 2 pi i j k / n): sg = -1 forward, +1 inverse (unscaled)
    function rec(re, im, off, stride, len, fi, ore, oim, ooff, sg) {
      var r = factors[fi], sub = len / r, q, j;
      if (sub === 1) { // the last factor: read the inputs themselves, no twiddles
        for (q = 0; q < r; q++) { sr[q] = re[off + q * stride]; si[q] = im[off + q * stride]; }
        butterfly(r, ooff, 1, ore, oim, sg);
        return;
      }
      for (q = 0; q < r; q++) rec(re, im, off + q * stride, stride * r, sub, fi + 1, ore, oim, ooff + q * sub, sg);
      var tw = n / len;
      for (j = 0; j < sub; j++) {
        sr[0] = ore[ooff + j];
        si[0] = oim[ooff + j];
        for (q = 1; q < r; q++) { // each input turned by its twiddle W_len^(q j)
          var idx = ooff + q * sub + j, w = q * j * tw, c = cos[w], s = sg * sin[w], ar = ore[idx], ai = oim[idx];
          sr[q] = ar * c - ai * s;
          si[q] = ar * s + ai * c;
        }
        butterfly(r, ooff + j, sub, ore, oim, sg);
      }
    }
    if (factors.some(function (f) { return f > 64; })) { // a large prime: the scratch must hold it
      var big = Math.max.apply(null, factors);
      sr = new Float64Array(big);
      si = new Float64Array(big);
    }
    return function (re, im, inverse) {
      if (n === 1) return;
      rec(re, im, 0, 1, n, 0, bre, bim, 0, inverse ? 1 : -1);
      re.set(bre);
      im.set(bim);
    };
  }
  /** The 2-D transform of an h x w complex image (row-major re, im), forward or inverse (scaled by 1/(h w)). */
  function fft2(re, im, h, w, inverse, plans) {
    var fw = plans.w, fh = plans.h, y, x;
    for (y = 0; y < h; y++) fw(re.subarray(y * w, y * w + w), im.subarray(y * w, y * w + w), inverse);
    var cr = plans.cr || (plans.cr = new Float64Array(h)), ci = plans.ci || (plans.ci = new Float64Array(h));
    for (x = 0; x < w; x++) {
      for (y = 0; y < h; y++) { cr[y] = re[y * w + x]; ci[y] = im[y * w + x]; }
      fh(cr, ci, inverse);
      for (y = 0; y < h; y++) { re[y * w + x] = cr[y]; im[y * w + x] = ci[y]; }
    }
    if (inverse) { var sc = 1 / (h * w); for (var i = 0; i < re.length; i++) { re[i] *= sc; im[i] *= sc; } }
  }
  /** The real image whose 2-D transform is F times a mask g with g(-u, -v) = g(u, v) (a filter of radius):
   *  numpy's irfft2 of the product.  Only the columns v = 0..w/2 are transformed (the rest follow by symmetry,
   *  P[y][w - v] = conj P[y][v]), and the rows two at a time: both are real, so one transform of row a + i row b
   *  gives a in its real part and b in its imaginary part. */
  function filterReal(Fre, Fim, g, h, w, plans, out) {
    var half = Math.floor(w / 2), y, x, k;
    var Pre = plans.Pre || (plans.Pre = new Float64Array(h * w)), Pim = plans.Pim || (plans.Pim = new Float64Array(h * w));
    var cr = plans.cr || (plans.cr = new Float64Array(h)), ci = plans.ci || (plans.ci = new Float64Array(h));
    for (x = 0; x <= half; x++) {
      for (y = 0; y < h; y++) { k = y * w + x; cr[y] = Fre[k] * g[k]; ci[y] = Fim[k] * g[k]; }
      plans.h(cr, ci, true);
      for (y = 0; y < h; y++) { k = y * w + x; Pre[k] = cr[y]; Pim[k] = ci[y]; }
    }
    for (y = 0; y < h; y++) for (x = half + 1; x < w; x++) { Pre[y * w + x] = Pre[y * w + w - x]; Pim[y * w + x] = -Pim[y * w + w - x]; }
    var rr = plans.rr || (plans.rr = new Float64Array(w)), ri = plans.ri || (plans.ri = new Float64Array(w)), sc = 1 / (h * w);
    for (y = 0; y < h; y += 2) {
      var two = y + 1 < h;
      for (x = 0; x < w; x++) {
        var a = y * w + x, b = a + w;
        rr[x] = Pre[a] - (two ? Pim[b] : 0); // row a + i row b
        ri[x] = Pim[a] + (two ? Pre[b] : 0);
      }
      plans.w(rr, ri, true);
      for (x = 0; x < w; x++) { out[y * w + x] = rr[x] * sc; if (two) out[(y + 1) * w + x] = ri[x] * sc; }
    }
    return out;
  }

  /** robolib.vision._radius: distance from zero frequency as a fraction of Nyquist (fftfreq layout). */
  function radius(h, w) {
    var r = new Float64Array(h * w);
    for (var y = 0; y < h; y++) {
      var fy = (y < Math.ceil(h / 2) ? y : y - h) / h; // np.fft.fftfreq
      for (var x = 0; x < w; x++) {
        var fx = (x < Math.ceil(w / 2) ? x : x - w) / w;
        r[y * w + x] = Math.hypot(fy, fx) / 0.5;
      }
    }
    return r;
  }
  // ------------------------------------------------------------------ DOM helpers

  function el(tag, attrs, kids) {
    var e = document.createElement(tag);
    setAttrs(e, attrs);
    (kids || []).forEach(function (k) { e.appendChild(typeof k === "string" ? document.createTextNode(k) : k); });
    return e;
  }
  function sv(tag, attrs, parent) {
    var e = document.createElementNS(SVGNS, tag);
    setAttrs(e, attrs);
    if (parent) parent.appendChild(e);
    return e;
  }
  function setAttrs(e, attrs) {
    for (var k in attrs || {}) {
      if (k === "text") e.textContent = attrs[k];
      else if (attrs[k] !== null && attrs[k] !== undefined) e.setAttribute(k, attrs[k]);
    }
    return e;
  }
  function pointsAttr(pts) {
    return pts.map(function (p) { return p[0].toFixed(2) + "," + p[1].toFixed(2); }).join(" ");
  }
  function setText(node, text) {
    if (node.textContent !== text) node.textContent = text;
  }

  /** A labelled native range input with its value beside it. */
  function makeSlider(spec, uid, onInput) {
    var id = uid + "-" + spec.name;
    var input = el("input", {
      type: "range", id: id, min: spec.min, max: spec.max, step: spec.step, value: spec.value,
      "data-name": spec.name,
    });
    var out = el("output", { for: id, "aria-hidden": "true" });
    var row = el("div", { class: "rx-slider" }, [el("label", { for: id, text: spec.label }), input, out]);
    // A logarithmic slider (scale "log10") holds the exponent and shows the number; a slider over a table
    // (scale "table", robolib.widgets.web.table_slider) holds the index and shows, and gives, the table's value.
    function value() {
      var v = parseFloat(input.value);
      return spec.scale === "table" ? spec.values[Math.min(spec.values.length - 1, Math.max(0, Math.round(v)))] : v;
    }
    function show() {
      var v = value(), text = fmt(spec.scale === "log10" ? Math.pow(10, v) : v, spec.digits);
      out.textContent = text;
      input.setAttribute("aria-valuetext", text + (spec.unit ? " " + spec.unit : ""));
    }
    input.addEventListener("input", function () { show(); onInput(); });
    show();
    return { row: row, input: input, spec: spec, value: value, show: show };
  }

  var clipCount = 0;
  /** A 2-D plot in an SVG: axes with ticks and labels, and helpers that map data to pixels. */
  function Plot2D(parent, o) {
    var W = o.W || 440, H = o.H || 400, m = { l: 58, r: 12, t: o.title ? 28 : 12, b: 46 };
    var svg = sv("svg", { viewBox: "0 0 " + W + " " + H, role: "img", "aria-label": o.label, class: "rx-svg" }, parent);
    svg.style.flex = W + " 1 " + Math.round(0.62 * W) + "px"; // side by side (in .rx-pair) at one common scale
    sv("rect", { x: 0, y: 0, width: W, height: H, fill: "#fff" }, svg);
    var pw = W - m.l - m.r, ph = H - m.t - m.b, x0 = o.xlim[0], x1 = o.xlim[1], y0 = o.ylim[0], y1 = o.ylim[1];
    if (o.equal) { // the same scale on both axes: widen the shorter range about its centre
      var sx = pw / (x1 - x0), sy = ph / (y1 - y0), s = Math.min(sx, sy), cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
      x0 = cx - pw / s / 2; x1 = cx + pw / s / 2; y0 = cy - ph / s / 2; y1 = cy + ph / s / 2;
    }
    var P = {
      svg: svg,
      X: function (x) { return m.l + (x - x0) / (x1 - x0) * pw; },
      Y: function (y) { return m.t + (y1 - y) / (y1 - y0) * ph; },
      pts: function (list) { return pointsAttr(list.map(function (p) { return [P.X(p[0]), P.Y(p[1])]; })); },
      scale: pw / (x1 - x0),
    };
    var grid = sv("g", { stroke: "#d9d9d9", "stroke-width": 1 }, svg);
    var labels = sv("g", { fill: "#222", "font-size": 15, "font-family": "sans-serif" }, svg);
    var ygrid = sv("g", {}, grid), ylabels = sv("g", {}, labels);
    niceTicks(x0, x1, o.xticks || 5).forEach(function (v) {
      sv("line", { x1: P.X(v), x2: P.X(v), y1: m.t, y2: m.t + ph }, grid);
      sv("text", { x: P.X(v), y: m.t + ph + 18, "text-anchor": "middle", text: tickLabel(v) }, labels);
    });
    function yTicks() {
      ygrid.textContent = "";
      ylabels.textContent = "";
      niceTicks(y0, y1, o.yticks || 5).forEach(function (v) {
        sv("line", { x1: m.l, x2: m.l + pw, y1: P.Y(v), y2: P.Y(v) }, ygrid);
        sv("text", { x: m.l - 5, y: P.Y(v) + 4, "text-anchor": "end", text: tickLabel(v) }, ylabels);
      });
    }
    yTicks();
    /** A new range for the y axis (not for an `equal` plot), with its ticks; callers redraw their curves after it. */
    P.setY = function (lo, hi) {
      if (lo === y0 && hi === y1) return false;
      y0 = lo;
      y1 = hi;
      yTicks();
      return true;
    };
    P.ylim = function () { return [y0, y1]; };
    sv("rect", { x: m.l, y: m.t, width: pw, height: ph, fill: "none", stroke: "#444" }, svg);
    sv("text", { x: m.l + pw / 2, y: H - 6, "text-anchor": "middle", text: o.xlabel }, labels);
    sv("text", { x: 14, y: m.t + ph / 2, "text-anchor": "middle", transform: "rotate(-90 14 " + (m.t + ph / 2) + ")",
      text: o.ylabel }, labels);
    if (o.title) sv("text", { x: m.l + pw / 2, y: 17, "text-anchor": "middle", text: o.title, "font-weight": 600 }, labels);
    var clip = "rx-clip-" + (++clipCount);
    var defs = sv("defs", {}, svg), cp = sv("clipPath", { id: clip }, defs);
    sv("rect", { x: m.l, y: m.t, width: pw, height: ph }, cp);
    P.layer = sv("g", { "clip-path": "url(#" + clip + ")" }, svg);
    return P;
  }

  /** An orthographic 3-D view in an SVG, turned by dragging and zoomed by pinching (or Ctrl + wheel) or its sliders. */
  function View3D(parent, o, uid, onChange) {
    var W = o.W || 460, H = o.H || 420;
    var svg = sv("svg", { viewBox: "0 0 " + W + " " + H, role: "img", "aria-label": o.label, class: "rx-svg rx-3d" }, parent);
    sv("rect", { x: 0, y: 0, width: W, height: H, fill: "#fff" }, svg);
    var V = { svg: svg, azim: o.azim, elev: o.elev, zoom: 1, layer: sv("g", {}, svg) };
    var center = o.center || [0, 0, 0], base = Math.min(W, H) / (2.2 * o.radius);
    var r, u;
    function basis() {
      var a = V.azim * D2R, e = V.elev * D2R;
      r = [-Math.sin(a), Math.cos(a), 0];
      u = [-Math.sin(e) * Math.cos(a), -Math.sin(e) * Math.sin(a), Math.cos(e)];
    }
    basis();
    V.project = function (p) {
      var d = [p[0] - center[0], p[1] - center[1], p[2] - center[2]], s = base * V.zoom;
      return [W / 2 + s * (d[0] * r[0] + d[1] * r[1]), H / 2 - s * (d[0] * u[0] + d[1] * u[1] + d[2] * u[2])];
    };
    V.pts = function (list) { return pointsAttr(list.map(V.project)); };
    // the view's own sliders, in a fold-out: the keyboard's way to turn and zoom
    var specs = [
      { name: "view-azim", label: "turn (deg)", min: -180, max: 180, step: 1, value: V.azim, digits: 0, unit: "degrees" },
      { name: "view-elev", label: "tilt (deg)", min: -90, max: 90, step: 1, value: V.elev, digits: 0, unit: "degrees" },
      { name: "view-zoom", label: "zoom", min: 0.5, max: 3, step: 0.05, value: 1, digits: 2, unit: "times" },
    ];
    var sliders = specs.map(function (s) { return makeSlider(s, uid, fromSliders); });
    V.controls = el("details", { class: "rx-view" }, [el("summary", { text: "Turn and zoom the view (or drag the picture)" })]
      .concat(sliders.map(function (s) { return s.row; })));
    function fromSliders() {
      V.azim = sliders[0].value(); V.elev = sliders[1].value(); V.zoom = sliders[2].value();
      basis();
      onChange();
    }
    function toSliders() {
      var vals = [V.azim, V.elev, V.zoom];
      sliders.forEach(function (s, i) { s.input.value = vals[i]; s.show(); });
    }
    var pointers = {}, pinch = null;
    svg.addEventListener("pointerdown", function (ev) {
      pointers[ev.pointerId] = [ev.clientX, ev.clientY];
      svg.setPointerCapture(ev.pointerId);
      var ids = Object.keys(pointers);
      if (ids.length === 2) {
        var a = pointers[ids[0]], b = pointers[ids[1]];
        pinch = { d: Math.hypot(a[0] - b[0], a[1] - b[1]), zoom: V.zoom };
      }
      ev.preventDefault();
    });
    svg.addEventListener("pointermove", function (ev) {
      if (!pointers[ev.pointerId]) return;
      var last = pointers[ev.pointerId], ids = Object.keys(pointers);
      pointers[ev.pointerId] = [ev.clientX, ev.clientY];
      if (ids.length >= 2 && pinch) {
        var a = pointers[ids[0]], b = pointers[ids[1]];
        V.zoom = Math.min(3, Math.max(0.5, pinch.zoom * Math.hypot(a[0] - b[0], a[1] - b[1]) / Math.max(pinch.d, 1)));
      } else {
        var k = 360 / Math.max(svg.getBoundingClientRect().width, 200);
        V.azim = pymod(V.azim - (ev.clientX - last[0]) * k + 180, 360) - 180;
        V.elev = Math.min(90, Math.max(-90, V.elev + (ev.clientY - last[1]) * k));
      }
      basis();
      toSliders();
      onChange();
    });
    function up(ev) { delete pointers[ev.pointerId]; if (Object.keys(pointers).length < 2) pinch = null; }
    svg.addEventListener("pointerup", up);
    svg.addEventListener("pointercancel", up);
    svg.addEventListener("wheel", function (ev) {
      if (!ev.ctrlKey) return; // a plain wheel scrolls the page; Ctrl + wheel (and a touchpad pinch) zooms
      ev.preventDefault();
      V.zoom = Math.min(3, Math.max(0.5, V.zoom * Math.exp(-ev.deltaY * 0.002)));
      toSliders();
      onChange();
    }, { passive: false });
    return V;
  }

  /** Lines of the three axes of a frame T (4 x 4) with length L: x solid red, y dashed green, z dotted blue. */
  function Triad(parent, width, opacity) {
    return [0, 1, 2].map(function (k) {
      return sv("polyline", { fill: "none", stroke: AXIS_COLORS[k], "stroke-width": width, "stroke-dasharray": AXIS_DASHES[k] || null,
        "stroke-linecap": "round", opacity: opacity }, parent);
    });
  }
  function triadPoints(T, L, k) {
    var o = [T[0][3], T[1][3], T[2][3]];
    return [o, [o[0] + L * T[0][k], o[1] + L * T[1][k], o[2] + L * T[2][k]]];
  }

  /** The floor, the base's pedestal and the base frame's axes (x0, y0, z0) of a 3-D arm view; L is the pedestal's height. */
  function Ground(V, L, frameLength) {
    var floor = sv("g", { stroke: "#e0e0e0", "stroke-width": 1 }, V.layer);
    var pedestal = sv("polyline", { fill: "none", stroke: "#8c8c8c", "stroke-width": 9 }, V.layer);
    var axes = Triad(V.layer, 1.5, 0.6), labels = ["x", "y", "z"].map(function (n, k) {
      var t = sv("text", { fill: AXIS_COLORS[k], "font-size": 13, "font-family": "sans-serif", opacity: 0.8 }, V.layer);
      t.appendChild(document.createTextNode(n));
      sv("tspan", { "font-size": 10, dy: 4, text: "0" }, t);
      return t;
    });
    var segs = [];
    for (var g = -2; g <= 2; g++) {
      segs.push([[g * L / 2, -L, -L], [g * L / 2, L, -L]]);
      segs.push([[-L, g * L / 2, -L], [L, g * L / 2, -L]]);
    }
    var lines = segs.map(function () { return sv("polyline", {}, floor); });
    var I = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
    return {
      draw: function () {
        pedestal.setAttribute("points", V.pts([[0, 0, -L], [0, 0, 0]]));
        segs.forEach(function (seg, i) { lines[i].setAttribute("points", V.pts(seg)); });
        axes.forEach(function (ln, k) {
          var ends = triadPoints(I, 1.6 * frameLength, k);
          ln.setAttribute("points", V.pts(ends));
          var tp = V.project(ends[1].map(function (c) { return 1.12 * c; }));
          setAttrs(labels[k], { x: tp[0].toFixed(1), y: tp[1].toFixed(1) });
        });
      },
    };
  }

  /** One arm drawing (links, joints), in 2-D (x-y) or 3-D. */
  function ArmShape(parent, color, dash, width, n) {
    var g = sv("g", {}, parent);
    var line = sv("polyline", { fill: "none", stroke: color, "stroke-width": width, "stroke-linecap": "round",
      "stroke-linejoin": "round", "stroke-dasharray": dash || null }, g);
    var joints = [];
    for (var i = 0; i < n; i++) joints.push(sv("circle", { r: 4.5, fill: "#fff", stroke: color, "stroke-width": 1.8 }, g));
    return {
      g: g,
      draw: function (pts2d) {
        line.setAttribute("points", pointsAttr(pts2d));
        joints.forEach(function (c, i) {
          var p = pts2d[Math.min(i, pts2d.length - 1)];
          c.setAttribute("cx", p[0].toFixed(2));
          c.setAttribute("cy", p[1].toFixed(2));
        });
      },
      show: function (on) { g.style.display = on ? "" : "none"; },
    };
  }

  // ------------------------------------------------------------------ the explorer frame every kind shares

  function Explorer(root, data) {
    var self = this;
    this.root = root;
    this.id = root.id;
    this.kind = root.getAttribute("data-kind");
    this.data = data;
    this.sliders = {};
    this.readouts = {};
    this.state = {};
    root.classList.add("rx-ready");
    // A grid (explorers.css): the drawing beside the sliders and the readout; on a phone the sliders come first,
    // then the drawing they move, then the numbers.
    this.body = el("div", { class: "rx-body" });
    this.controls = el("div", { class: "rx-controls" });
    this.figure = el("div", { class: "rx-figure" });
    this.readout = el("div", { class: "rx-readout" });
    this.live = el("p", { class: "rx-sr", "aria-live": "polite" });
    this.body.appendChild(this.controls);
    this.body.appendChild(this.figure);
    this.body.appendChild(this.readout);
    root.insertBefore(this.body, root.querySelector(".robolib-explorer-fallback"));
    root.appendChild(this.live);
    this._announce = null;
    // A slider fires many input events per frame while it is dragged: redraw once, at the next frame.
    this._frame = null;
    this.onInput = function () {
      if (self._frame === null) self._frame = requestAnimationFrame(function () { self._frame = null; self.update(); });
    };
  }
  /** Run a redraw that is waiting for the next frame now (the tests read the readout right after a move). */
  Explorer.prototype.flush = function () {
    if (this._frame !== null) { cancelAnimationFrame(this._frame); this._frame = null; this.update(); }
  };
  Explorer.prototype.addSliders = function (specs, parent) {
    var self = this;
    specs.forEach(function (s) {
      var sl = makeSlider(s, self.id, self.onInput);
      self.sliders[s.name] = sl;
      (parent || self.controls).appendChild(sl.row);
    });
  };
  Explorer.prototype.values = function () {
    var out = {};
    for (var k in this.sliders) out[k] = this.sliders[k].value();
    return out;
  };
  /** A readout slot: <span data-key=key>, placed in `parent`. */
  Explorer.prototype.slot = function (key, parent) {
    var s = el("span", { "data-key": key, class: "rx-num" });
    this.readouts[key] = s;
    if (parent) parent.appendChild(s);
    return s;
  };
  Explorer.prototype.put = function (key, text) {
    if (this.readouts[key]) setText(this.readouts[key], text);
  };
  Explorer.prototype.read = function () {
    this.flush();
    var out = {};
    for (var k in this.readouts) out[k] = this.readouts[k].textContent;
    return out;
  };
  /** Move sliders (and a select, by name) to the given values and redraw, as a reader's drag would. */
  Explorer.prototype.set = function (values) {
    for (var k in values) {
      if (this.sliders[k]) { this.sliders[k].input.value = values[k]; this.sliders[k].show(); }
      else if (this.selects && this.selects[k]) this.selects[k].value = values[k];
      else throw new Error("explorer " + this.id + " has no control " + k);
    }
    this.update();
    return this.read();
  };
  /** Tell screen readers the gist, once the reader has stopped moving for a moment. */
  Explorer.prototype.announce = function (text) {
    var live = this.live, root = this.root;
    clearTimeout(this._announce);
    this._announce = setTimeout(function () { setText(live, text); scrollers(root); }, 700);
  };
  Explorer.prototype.matrix = function (parent, name, caption, rows, cols) {
    var table = el("table", { class: "rx-matrix" });
    var cap = el("caption", {});
    cap.innerHTML = caption;
    table.appendChild(cap);
    var tb = el("tbody");
    for (var i = 0; i < rows; i++) {
      var tr = el("tr");
      for (var j = 0; j < cols; j++) tr.appendChild(el("td", {}, [this.slot(name + i + j)]));
      tb.appendChild(tr);
    }
    table.appendChild(tb);
    return scroller(parent, table, "matrix " + cap.textContent);
  };
  Explorer.prototype.putMatrix = function (name, M, rows, cols, digits) {
    for (var i = 0; i < rows; i++) for (var j = 0; j < cols; j++) this.put(name + i + j, fmt(M[i][j], digits));
  };
  /** Put a table into `parent` inside a sideways scroller (explorers.css), which scrollers() makes focusable. */
  function scroller(parent, table, name) {
    var box = el("div", { class: "rx-scroll", "data-name": name });
    box.appendChild(table);
    parent.appendChild(box);
    return table;
  }
  /** A scroller whose table does not fit is a region the keyboard can reach and scroll (WCAG 2.1.1). */
  function scrollers(root) {
    root.querySelectorAll(".rx-scroll").forEach(function (box) {
      if (box.scrollWidth > box.clientWidth + 1) {
        setAttrs(box, { tabindex: 0, role: "region", "aria-label": box.getAttribute("data-name") + " (scrolls sideways)" });
      } else {
        ["tabindex", "role", "aria-label"].forEach(function (a) { box.removeAttribute(a); });
      }
    });
  }
  function line(parent, parts) { // a <p> of text and readout slots
    var p = el("p", { class: "rx-line" });
    parts.forEach(function (x) { p.appendChild(typeof x === "string" ? document.createTextNode(x) : x); });
    parent.appendChild(p);
    return p;
  }

  var KINDS = {};

  // ------------------------------------------------------------------ Ch 3: forward kinematics

  KINDS.fk = function (ex, d) {
    var arm = prepareArm(d.arm), view = d.view, digits = d.digits;
    ex.addSliders(d.sliders);
    var draw, V, P;
    if (view.planar) {
      var lim = 1.1 * view.reach;
      P = Plot2D(ex.figure, { xlim: [-lim, lim], ylim: [-lim, lim], equal: true, xlabel: "x (m)", ylabel: "y (m)", label: d.label });
      var circle = [];
      for (var i = 0; i <= 120; i++) circle.push([view.reach * Math.cos(TAU * i / 120), view.reach * Math.sin(TAU * i / 120)]);
      sv("polyline", { points: P.pts(circle), fill: "none", stroke: "#c8c8c8", "stroke-width": 1.2 }, P.layer);
      draw = { proj: function (p) { return [P.X(p[0]), P.Y(p[1])]; }, layer: P.layer };
    } else {
      V = View3D(ex.figure, { azim: view.azim, elev: view.elev, radius: 0.95 * view.reach, center: [0, 0, 0],
        label: d.label }, ex.id,
        function () { ex.onInput(); });
      ex.figure.appendChild(V.controls);
      var ground = Ground(V, 0.75 * view.reach, view.frameLength);
      draw = { proj: V.project, layer: V.layer };
    }
    var trace = sv("polyline", { fill: "none", stroke: "#9467bd", "stroke-width": 1.8, "stroke-dasharray": "1.5 3" }, draw.layer);
    var shape = ArmShape(draw.layer, "#404040", "", view.planar ? 6 : 7, 2 * arm.n + 2);
    var triad = Triad(draw.layer, 2.5, 1);
    var frameName = arm.tool ? "T" : String(arm.n);
    var mtab = ex.matrix(ex.readout, "T", "<sup>0</sup><sub>" + frameName + "</sub>T", 4, 4);
    mtab.setAttribute("aria-label", "The transform of frame " + frameName + " in the base frame, 0 " + frameName + " T");
    line(ex.readout, ["tool at x = ", ex.slot("x"), " m, y = ", ex.slot("y"), " m, z = ", ex.slot("z"), " m"]);
    if (view.planar) line(ex.readout, ["φ = ", ex.slot("phi"), "° (the angle of x", el("sub", { text: frameName }), " from x", el("sub", { text: "0" }), ")"]);
    var history = [];
    ex.update = function () {
      var v = ex.values(), q = d.sliders.map(function (s, i) { return arm.joints.charAt(i) === "R" ? v[s.name] * D2R : v[s.name]; });
      var frames = linkFrames(arm, q), T = frames[frames.length - 1];
      ex.state = { q: q, T: T };
      var pts = skeleton(arm, frames);
      shape.draw(pts.map(draw.proj));
      [0, 1, 2].forEach(function (k) {
        if (view.planar && k === 2) return;
        triad[k].setAttribute("points", pointsAttr(triadPoints(T, view.frameLength, k).map(draw.proj)));
      });
      var tip = [T[0][3], T[1][3], T[2][3]];
      var lastTip = history[history.length - 1];
      if (!lastTip || lastTip[0] !== tip[0] || lastTip[1] !== tip[1] || lastTip[2] !== tip[2]) history.push(tip);
      if (history.length > d.trace) history.shift();
      trace.setAttribute("points", pointsAttr(history.map(draw.proj)));
      if (V) ground.draw();
      ex.putMatrix("T", T, 4, 4, digits);
      ex.put("x", fmt(T[0][3], digits));
      ex.put("y", fmt(T[1][3], digits));
      ex.put("z", fmt(T[2][3], digits));
      var phi = Math.atan2(T[1][0], T[0][0]) / D2R;
      if (view.planar) ex.put("phi", fmt(phi, 1));
      ex.announce("Tool at x " + fmt(T[0][3], 3) + ", y " + fmt(T[1][3], 3) + (view.planar ? "" : ", z " + fmt(T[2][3], 3)) + " metres.");
    };
  };

  // ------------------------------------------------------------------ Ch 4: inverse kinematics

  function solutionTable(ex, parent, names, count) {
    var table = el("table", { class: "rx-solutions" });
    var head = el("tr", {}, [el("th", { scope: "col", text: "solution" })].concat(names.map(function (n) {
      var th = el("th", { scope: "col" });
      th.innerHTML = n;
      return th;
    })));
    var thead = el("thead", {}, [head]), tb = el("tbody");
    table.appendChild(thead);
    table.appendChild(tb);
    scroller(parent, table, "solutions");
    var rows = [];
    for (var k = 0; k < count; k++) {
      var sw = sv("svg", { width: 30, height: 10, "aria-hidden": "true", class: "rx-swatch" });
      sv("line", { x1: 1, y1: 5, x2: 29, y2: 5, stroke: COLORS[k], "stroke-width": 3, "stroke-dasharray": DASHES[k] || null }, sw);
      var tr = el("tr", {}, [el("th", { scope: "row" }, [sw, " " + (k + 1)])]);
      names.forEach(function (n, j) { tr.appendChild(el("td", {}, [ex.slot("s" + k + "." + j)])); });
      tb.appendChild(tr);
      rows.push(tr);
    }
    return rows;
  }
  function showSolutions(ex, rows, sols, digits) {
    rows.forEach(function (tr, k) {
      tr.style.display = k < sols.length ? "" : "none";
      for (var j = 0; j < tr.cells.length - 1; j++) ex.put("s" + k + "." + j, k < sols.length ? fmt(sols[k][j] / D2R, digits) : "");
    });
  }

  KINDS.ik_planar = function (ex, d) {
    var arm = prepareArm(d.arm), L1 = d.L1, L2 = d.L2, lim = 1.1 * d.reach;
    ex.addSliders(d.sliders);
    var P = Plot2D(ex.figure, { xlim: [-lim, lim], ylim: [-lim, lim], equal: true, xlabel: "x (m)", ylabel: "y (m)", label: d.label });
    var ring = function (r) {
      var s = "";
      for (var i = 0; i <= 120; i++) s += (i ? "L" : "M") + P.X(r * Math.cos(TAU * i / 120)).toFixed(2) + " " + P.Y(r * Math.sin(TAU * i / 120)).toFixed(2);
      return s + "Z";
    };
    sv("path", { d: ring(L1 + L2) + ring(Math.abs(L1 - L2)), fill: "#2ca02c", "fill-opacity": 0.1, "fill-rule": "evenodd",
      stroke: "#2ca02c", "stroke-opacity": 0.4 }, P.layer);
    var shapes = [0, 1].map(function (k) { return ArmShape(P.layer, COLORS[k], DASHES[k], 5, 2 * arm.n + 2); });
    var goal = Triad(P.layer, 2.5, 1);
    var star = sv("circle", { r: 5, fill: "#111" }, P.layer);
    var status = line(ex.readout, [ex.slot("status")]);
    status.classList.add("rx-status");
    var rows = solutionTable(ex, ex.readout, ["θ<sub>1</sub> (°)", "θ<sub>2</sub> (°)", "θ<sub>3</sub> (°)"], 2);
    line(ex.readout, ["The goal is frame {3}, the wrist, before the tool; the shaded ring is where the wrist can be."]);
    ex.update = function () {
      var v = ex.values(), x = v.x, y = v.y, phi = v.phi * D2R;
      var sols = ikPlanar3(x, y, phi, L1, L2);
      ex.state = { goal: [x, y, phi], solutions: sols };
      shapes.forEach(function (s, k) {
        s.show(k < sols.length);
        if (k < sols.length) s.draw(skeleton(arm, linkFrames(arm, sols[k])).map(function (p) { return [P.X(p[0]), P.Y(p[1])]; }));
      });
      var size = 0.25 * (L1 + L2), G = [[Math.cos(phi), -Math.sin(phi), 0, x], [Math.sin(phi), Math.cos(phi), 0, y], [0, 0, 1, 0]];
      [0, 1].forEach(function (k) { goal[k].setAttribute("points", P.pts(triadPoints(G, size, k))); });
      star.setAttribute("cx", P.X(x).toFixed(2));
      star.setAttribute("cy", P.Y(y).toFixed(2));
      var n = sols.length;
      ex.put("status", n === 0 ? "Out of reach: no solution." : n + (n > 1 ? " solutions" : " solution (on the boundary of the workspace)"));
      showSolutions(ex, rows, sols, 2);
      ex.announce(n === 0 ? "Out of reach." : n + " solutions.");
    };
  };

  KINDS.ik_puma = function (ex, d) {
    var arm = prepareArm(d.arm);
    ex.addSliders(d.sliders);
    var V = View3D(ex.figure, { azim: d.view.azim, elev: d.view.elev, radius: 0.95 * d.view.reach, label: d.label }, ex.id,
      function () { ex.onInput(); });
    ex.figure.appendChild(V.controls);
    var ground = Ground(V, 0.75 * d.view.reach, 0.1);
    var shapes = COLORS.map(function (c, k) { return ArmShape(V.layer, c, DASHES[k], 3.5, 2 * arm.n + 2); });
    ex.body.classList.add("rx-wide-readout"); // eight rows of six angles: the whole width, under the drawing
    var goal = Triad(V.layer, 3, 1);
    var status = line(ex.readout, [ex.slot("status")]);
    status.classList.add("rx-status");
    var rows = solutionTable(ex, ex.readout, [1, 2, 3, 4, 5, 6].map(function (i) { return "θ<sub>" + i + "</sub>"; }), 8);
    line(ex.readout, ["Angles in degrees; the goal is frame {6} with its Z-Y-Z Euler angles α, β, γ."]);
    ex.update = function () {
      var v = ex.values();
      var R = eulerZYZ(v.alpha * D2R, v.beta * D2R, v.gamma * D2R);
      var T = [[R[0][0], R[0][1], R[0][2], v.x], [R[1][0], R[1][1], R[1][2], v.y], [R[2][0], R[2][1], R[2][2], v.z], [0, 0, 0, 1]];
      var sols = ikPuma560(arm, d.puma, T);
      ex.state = { T: T, solutions: sols };
      shapes.forEach(function (s, k) {
        s.show(k < sols.length);
        if (k < sols.length) s.draw(skeleton(arm, linkFrames(arm, sols[k])).map(V.project));
      });
      [0, 1, 2].forEach(function (k) { goal[k].setAttribute("points", V.pts(triadPoints(T, 0.12, k))); });
      ground.draw();
      var n = sols.length;
      ex.put("status", n === 0 ? "Out of reach, or beyond the joint limits: no solution." :
        n + (n > 1 ? " solutions" : " solution") + " within the joint limits.");
      showSolutions(ex, rows, sols, 2);
      ex.announce(n === 0 ? "Out of reach." : n + " solutions within the joint limits.");
    };
  };

  // ------------------------------------------------------------------ Ch 2: rotations

  KINDS.rotation = function (ex, d) {
    ex.addSliders(d.sliders);
    var sel = el("select", { id: ex.id + "-convention" });
    d.conventions.forEach(function (c) { sel.appendChild(el("option", { value: c[0], text: c[1] })); });
    sel.value = d.convention;
    sel.addEventListener("change", function () { ex.onInput(); });
    ex.selects = { convention: sel };
    ex.controls.insertBefore(el("div", { class: "rx-select" }, [el("label", { for: sel.id, text: "The sliders are " }), sel]),
      ex.controls.firstChild);
    ex.body.classList.add("rx-wide-readout"); // the readings and the matrix side by side, under the drawing
    ex.readout.classList.add("rx-row");
    var V = View3D(ex.figure, { azim: 35, elev: 22, radius: 1.25, label: d.label }, ex.id, function () { ex.onInput(); });
    ex.figure.appendChild(V.controls);
    var A = Triad(V.layer, 1.5, 0.4), B = Triad(V.layer, 3.5, 1);
    var names = ["X", "Y", "Z"], labA = [], labB = [];
    for (var k = 0; k < 3; k++) {
      labA.push(sv("text", { fill: AXIS_COLORS[k], "font-size": 13, opacity: 0.75, "font-family": "sans-serif", text: names[k] + "A" }, V.layer));
      labB.push(sv("text", { fill: AXIS_COLORS[k], "font-size": 16, "font-weight": 600, "font-family": "sans-serif",
        text: names[k].toLowerCase() + "B" }, V.layer));
    }
    var rows = [
      ["X-Y-Z fixed", "fixed", ["gamma", "beta", "alpha"]],
      ["Z-Y-X Euler", "zyx", ["alpha", "beta", "gamma"]],
      ["Z-Y-Z Euler", "zyz", ["alpha", "beta", "gamma"]],
    ];
    var greek = { alpha: "α", beta: "β", gamma: "γ" };
    var table = el("table", { class: "rx-readings" });
    table.appendChild(el("caption", { text: "The same orientation read back in every convention (degrees)" }));
    rows.forEach(function (r) {
      var tr = el("tr", {}, [el("th", { scope: "row", text: r[0] })]);
      r[2].forEach(function (n) { tr.appendChild(el("td", {}, [greek[n] + " = ", ex.slot(r[1] + "." + n)])); });
      table.appendChild(tr);
    });
    var aa = el("tr", {}, [el("th", { scope: "row", text: "angle-axis" }), el("td", {}, ["θ = ", ex.slot("aa.theta")]),
      el("td", { colspan: 2 }, ["k = (", ex.slot("aa.k0"), ", ", ex.slot("aa.k1"), ", ", ex.slot("aa.k2"), ")"])]);
    table.appendChild(aa);
    scroller(ex.readout, table, "readings");
    line(ex.readout, [ex.slot("lock")]).classList.add("rx-status");
    var mt = ex.matrix(ex.readout, "R", "<sup>A</sup><sub>B</sub>R", 3, 3);
    mt.setAttribute("aria-label", "The rotation matrix A B R");
    ex.update = function () {
      var v = ex.values(), a = v.alpha * D2R, b = v.beta * D2R, g = v.gamma * D2R;
      var R = sel.value === "zyz" ? eulerZYZ(a, b, g) : eulerZYX(a, b, g);
      var fx = toFixedXYZ(R), zz = toEulerZYZ(R), ax = toAngleAxis(R);
      ex.state = { R: R, fixed: fx, zyz: zz, angleAxis: ax };
      var put = function (key, rad) { ex.put(key, fmt(rad / D2R, 1)); };
      put("fixed.gamma", fx.gamma); put("fixed.beta", fx.beta); put("fixed.alpha", fx.alpha);
      put("zyx.alpha", fx.alpha); put("zyx.beta", fx.beta); put("zyx.gamma", fx.gamma);
      put("zyz.alpha", zz.alpha); put("zyz.beta", zz.beta); put("zyz.gamma", zz.gamma);
      put("aa.theta", ax.theta);
      for (var k = 0; k < 3; k++) ex.put("aa.k" + k, fmt(Math.abs(ax.k[k]) < 5e-4 ? 0 : ax.k[k], 3));
      var notes = [];
      if (fx.lock) notes.push("Gimbal lock of the X-Y-Z and Z-Y-X angles (β = ±90°): only " +
        (fx.beta > 0 ? "α − γ" : "α + γ") + " is determined, and α is read as 0.");
      if (zz.lock) notes.push("Gimbal lock of the Z-Y-Z angles (β = " + (zz.beta > 1 ? "180" : "0") + "°): only " +
        (zz.beta > 1 ? "γ − α" : "α + γ") + " is determined, and α is read as 0.");
      ex.put("lock", notes.join(" "));
      ex.putMatrix("R", R, 3, 3, 4);
      var T = [[R[0][0], R[0][1], R[0][2], 0], [R[1][0], R[1][1], R[1][2], 0], [R[2][0], R[2][1], R[2][2], 0]];
      var I = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]];
      for (k = 0; k < 3; k++) {
        A[k].setAttribute("points", V.pts(triadPoints(I, 1, k)));
        B[k].setAttribute("points", V.pts(triadPoints(T, 1, k)));
        var pa = V.project([1.1 * I[0][k], 1.1 * I[1][k], 1.1 * I[2][k]]), pb = V.project([1.14 * R[0][k], 1.14 * R[1][k], 1.14 * R[2][k]]);
        setAttrs(labA[k], { x: pa[0].toFixed(1), y: pa[1].toFixed(1) });
        setAttrs(labB[k], { x: pb[0].toFixed(1), y: pb[1].toFixed(1) });
      }
      ex.announce("Z-Y-X Euler " + [fx.alpha, fx.beta, fx.gamma].map(function (x) { return fmt(x / D2R, 1); }).join(", ") +
        " degrees; angle-axis " + fmt(ax.theta / D2R, 1) + " degrees." + (notes.length ? " Gimbal lock." : ""));
    };
  };

  // ------------------------------------------------------------------ Ch 5: manipulability and force ellipses

  KINDS.ellipse = function (ex, d) {
    var arm = prepareArm(d.arm), lim = 1.45 * d.reach, cap = 1.4 * d.reach;
    ex.addSliders(d.sliders);
    var P = Plot2D(ex.figure, { xlim: [-lim, lim], ylim: [-lim, lim], equal: true, xlabel: "x (m)", ylabel: "y (m)", label: d.label });
    var circle = [];
    for (var i = 0; i <= 120; i++) circle.push([d.reach * Math.cos(TAU * i / 120), d.reach * Math.sin(TAU * i / 120)]);
    sv("polyline", { points: P.pts(circle), fill: "none", stroke: "#c8c8c8", "stroke-width": 1.2 }, P.layer);
    var shape = ArmShape(P.layer, "#404040", "", 6, 2 * arm.n + 2);
    var VC = "#1f77b4", FC = "#ff7f0e"; // robolib.widgets.dynamics.VELOCITY_COLOR, FORCE_COLOR
    var vl = sv("polyline", { fill: "none", stroke: VC, "stroke-width": 2.5 }, P.layer);
    var fl = sv("polyline", { fill: "none", stroke: FC, "stroke-width": 2.5, "stroke-dasharray": "7 4" }, P.layer);
    var va = sv("path", { fill: "none", stroke: VC, "stroke-width": 1.2, opacity: 0.7 }, P.layer);
    var fa = sv("path", { fill: "none", stroke: FC, "stroke-width": 1.2, opacity: 0.7 }, P.layer);
    var legend = el("p", { class: "rx-legend" }, [
      el("span", {}, [el("span", { class: "rx-key rx-key-v" }), " velocity ellipse: J θ̇ for |θ̇| = 1 (m/s), solid"]),
      el("span", {}, [el("span", { class: "rx-key rx-key-f" }), " force ellipse: F with |Jᵀ F| = 1 (N), dashed"])]);
    ex.figure.appendChild(legend);
    line(ex.readout, ["manipulability w = ", ex.slot("w"), " m²"]);
    line(ex.readout, ["σ", el("sub", { text: "max" }), " = ", ex.slot("smax"), ", σ", el("sub", { text: "min" }), " = ",
      ex.slot("smin"), " m/rad (σ", el("sub", { text: "min" }), " is how far J is from the nearest singular matrix)"]);
    line(ex.readout, ["velocity radii ", ex.slot("v1"), ", ", ex.slot("v2"), " m/s; force radii ", ex.slot("f1"), ", ",
      ex.slot("f2"), " N"]);
    if (arm.n === 2) line(ex.readout, ["θ", el("sub", { text: "2" }), " is ", ex.slot("dist"),
      "° from the nearest singular pose (θ", el("sub", { text: "2" }), " = 0° or ±180°, the arm stretched or folded)"]);
    line(ex.readout, [ex.slot("note")]).classList.add("rx-status");
    function ellipse(tip, s, U, scale) {
      var pts = [];
      var r0 = Math.min(s[0] * scale, cap), r1 = Math.min(s[1] * scale, cap);
      for (var i = 0; i <= 120; i++) {
        var c = Math.cos(TAU * i / 120), sn = Math.sin(TAU * i / 120);
        pts.push([tip[0] + U[0][0] * r0 * c + U[0][1] * r1 * sn, tip[1] + U[1][0] * r0 * c + U[1][1] * r1 * sn]);
      }
      return pts;
    }
    function axesPath(tip, s, U, scale) {
      var out = "";
      for (var k = 0; k < 2; k++) {
        var r = Math.min(s[k] * scale, cap);
        out += "M" + P.X(tip[0] + r * U[0][k]).toFixed(2) + " " + P.Y(tip[1] + r * U[1][k]).toFixed(2) +
          "L" + P.X(tip[0] - r * U[0][k]).toFixed(2) + " " + P.Y(tip[1] - r * U[1][k]).toFixed(2);
      }
      return out;
    }
    ex.update = function () {
      var v = ex.values(), q = d.sliders.map(function (s) { return v[s.name] * D2R; });
      var frames = linkFrames(arm, q), T = frames[frames.length - 1], tip = [T[0][3], T[1][3]];
      var J = linearJacobian(arm, frames), sv2 = svd2(J[0], J[1]);
      var s = sv2.s, w = s[0] * s[1];
      var fr = s.map(function (x) { return x > 1e-12 * Math.max(1, s[0]) ? 1 / x : Infinity; });
      ex.state = { q: q, J: [J[0], J[1]], sigma: s, w: w, force: fr };
      shape.draw(skeleton(arm, frames).map(function (p) { return [P.X(p[0]), P.Y(p[1])]; }));
      vl.setAttribute("points", P.pts(ellipse(tip, s, sv2.U, d.vScale)));
      fl.setAttribute("points", P.pts(ellipse(tip, [fr[0], fr[1]], sv2.U, d.fScale)));
      va.setAttribute("d", axesPath(tip, s, sv2.U, d.vScale));
      fa.setAttribute("d", axesPath(tip, fr, sv2.U, d.fScale));
      ex.put("w", fmt(w, 4));
      ex.put("smax", fmt(s[0], 4));
      ex.put("smin", fmt(s[1], 4));
      ex.put("v1", fmt(s[0], 4));
      ex.put("v2", fmt(s[1], 4));
      ex.put("f1", fmt(fr[0], 4));
      ex.put("f2", fmt(fr[1], 4));
      if (arm.n === 2) ex.put("dist", fmt(Math.abs(pymod(v[d.sliders[1].name] + 90, 180) - 90), 1));
      ex.put("note", !isFinite(fr[1]) ? "Singular: no tip velocity along the arm, and an unbounded force." :
        fr[1] * d.fScale > cap ? "Near a singularity: the force ellipse runs off the picture." : "");
      ex.announce("Manipulability " + fmt(w, 3) + "; smallest singular value " + fmt(s[1], 3) + ".");
    };
  };

  // ------------------------------------------------------------------ shared by the time plots below

  var PALETTE = ["#0072B2", "#D55E00", "#009E73", "#CC79A7"]; // robolib.plotting.PALETTE, as the book's figures
  var STYLES = ["", "8 4", "9 3 2 3", "2 3"]; // and figures.trajectory.STYLES: solid, dashed, dash-dot, dotted
  function swatch(color, dash, width) {
    var s = sv("svg", { width: 30, height: 10, "aria-hidden": "true", class: "rx-swatch" });
    sv("line", { x1: 1, y1: 5, x2: 29, y2: 5, stroke: color, "stroke-width": width || 3, "stroke-dasharray": dash || null }, s);
    return s;
  }
  /** Fit a plot's y range to [lo, hi] with a margin, keeping the current range while the data fills enough of
   *  it (so the axes do not jitter as a slider moves); true when the range changed. */
  function fitY(P, lo, hi, minSpan) {
    var span = Math.max(hi - lo, minSpan), cur = P.ylim(), curSpan = cur[1] - cur[0];
    if (lo >= cur[0] && hi <= cur[1] && span >= 0.45 * curSpan && curSpan > 0) return false;
    var pad = 0.1 * span, mid = (hi + lo) / 2;
    return P.setY(Math.min(lo - pad, mid - span / 2 - pad), Math.max(hi + pad, mid + span / 2 + pad));
  }
  function vline(P, x, attrs) {
    var l = sv("line", Object.assign({ stroke: "#888", "stroke-width": 1 }, attrs || {}), P.layer);
    return {
      el: l,
      at: function (xv) { var lim = P.ylim(); setAttrs(l, { x1: P.X(xv), x2: P.X(xv), y1: P.Y(lim[0]), y2: P.Y(lim[1]) }); },
    };
  }
  function hline(P) {
    var l = sv("line", { stroke: "#888", "stroke-width": 1 }, P.layer);
    return { at: function (yv, x0, x1) { setAttrs(l, { x1: P.X(x0), x2: P.X(x1), y1: P.Y(yv), y2: P.Y(yv) }); } };
  }
  function dot(P, color, r) {
    var c = sv("circle", { r: r || 4.5, fill: "#fff", stroke: color, "stroke-width": 2 }, P.layer);
    return {
      at: function (x, y) {
        if (!isFinite(y)) { c.style.display = "none"; return; }
        c.style.display = "";
        setAttrs(c, { cx: P.X(x).toFixed(2), cy: P.Y(y).toFixed(2) });
      },
    };
  }

  // ------------------------------------------------------------------ Ch 6: a torque-driven arm

  KINDS.torque = function (ex, d) {
    var arm = prepareArm(d.arm), dyn = prepareDynamics(d.arm), n = arm.n, lim = 1.15 * d.reach;
    ex.addSliders(d.sliders);
    ex.body.classList.add("rx-wide");
    var pair = el("div", { class: "rx-pair" });
    ex.figure.appendChild(pair);
    var A = Plot2D(pair, { W: 400, H: 400, xlim: [-lim, lim], ylim: [-lim, lim], equal: true, xlabel: "x (m)", ylabel: "y (m)",
      label: d.labelArm });
    var Q = Plot2D(pair, { W: 460, H: 400, xlim: [0, d.dt * d.steps], ylim: [-90, 90], xlabel: "time t (s)",
      ylabel: "joint angle (deg)", label: d.labelAngles });
    // gravity's direction, as an arrow in the corner
    var gn = Math.hypot(d.gravity[0], d.gravity[1]) || 1, gx = d.gravity[0] / gn, gy = d.gravity[1] / gn;
    var gc = [0.82 * lim, -0.55 * lim], gl = 0.25 * lim;
    sv("line", { x1: A.X(gc[0] - gx * gl / 2), y1: A.Y(gc[1] - gy * gl / 2), x2: A.X(gc[0] + gx * gl / 2),
      y2: A.Y(gc[1] + gy * gl / 2), stroke: "#666", "stroke-width": 1.5, "marker-end": "url(#" + ex.id + "-arrow)" }, A.layer);
    var defs = sv("defs", {}, A.svg), mk = sv("marker", { id: ex.id + "-arrow", viewBox: "0 0 10 10", refX: 8, refY: 5,
      markerWidth: 7, markerHeight: 7, orient: "auto-start-reverse" }, defs);
    sv("path", { d: "M0 0L10 5L0 10z", fill: "#666" }, mk);
    sv("text", { x: A.X(gc[0]) - 10, y: A.Y(gc[1]) + 5, "text-anchor": "end", fill: "#555", "font-size": 15,
      "font-style": "italic", text: "g" }, A.layer);
    var strobe = sv("g", { fill: "none", "stroke-linecap": "round", "stroke-linejoin": "round" }, A.layer);
    var poses = [];
    for (var k = 0; k * d.every <= d.steps; k++) poses.push(sv("polyline", { "stroke-width": 2 }, strobe));
    var path = sv("polyline", { fill: "none", stroke: "#9467bd", "stroke-width": 1.6, "stroke-dasharray": "1.5 3" }, A.layer);
    var shape = ArmShape(A.layer, "#222", "", 6, 2 * n + 2);
    var zero = hline(Q), cursor = vline(Q, 0, { "stroke-dasharray": "4 3", stroke: "#555" });
    var curves = [], marks = [];
    for (var i = 0; i < n; i++) {
      curves.push(sv("polyline", { fill: "none", stroke: PALETTE[i % 4], "stroke-width": 2.4, "stroke-dasharray": STYLES[i % 4] || null }, Q.layer));
      marks.push(dot(Q, PALETTE[i % 4]));
    }
    var legend = el("p", { class: "rx-legend" });
    for (i = 0; i < n; i++) legend.appendChild(el("span", {}, [swatch(PALETTE[i % 4], STYLES[i % 4]), " θ" + (i + 1)]));
    legend.appendChild(el("span", {}, [swatch("#9467bd", "1.5 3", 2), " the tip's path; grey: the arm every " +
      fmt(d.dt * d.every, 2) + " s, lighter is earlier; dark: the arm at the time t of its slider"]));
    ex.figure.appendChild(legend);
    line(ex.readout, ["holding torques G(θ₀) = (" + d.G.map(function (g) { return fmt(g, 2); }).join(", ") +
      ") N m: with them the arm stays at rest"]);
    var tab = el("table", { class: "rx-solutions" });
    tab.appendChild(el("caption", { text: "The arm at time t" }));
    var head = el("tr", {}, [el("th", { scope: "col", text: "joint" }), el("th", { scope: "col", text: "θ (deg)" }),
      el("th", { scope: "col", text: "θ̇ (deg/s)" })]);
    tab.appendChild(el("thead", {}, [head]));
    var tb = el("tbody");
    for (i = 0; i < n; i++) {
      tb.appendChild(el("tr", {}, [el("th", { scope: "row" }, [swatch(PALETTE[i % 4], STYLES[i % 4]), " " + (i + 1)]),
        el("td", {}, [ex.slot("q" + (i + 1))]), el("td", {}, [ex.slot("qd" + (i + 1))])]));
    }
    tab.appendChild(tb);
    scroller(ex.readout, tab, "the arm at time t");
    line(ex.readout, ["at t = ", ex.slot("t"), " s the tip is at x = ", ex.slot("x"), " m, y = ", ex.slot("y"), " m"]);
    line(ex.readout, ["at the end, t = " + fmt(d.dt * d.steps, 2) + " s: θ = (", ex.slot("qend"), ") deg"]);
    line(ex.readout, ["RK4 steps of Δt = " + fmt(d.dt * 1000, 0) + " ms from rest at θ₀ = (" +
      d.q0.map(function (q) { return fmt(q / D2R, 1); }).join(", ") + ") deg, as robolib.dynamics.simulate does"]);
    var cache = { key: null, sim: null };
    ex.update = function () {
      var v = ex.values(), tau = [];
      for (var j = 0; j < n; j++) tau.push(v["tau" + (j + 1)]);
      var key = tau.join(","), sim;
      if (cache.key === key) sim = cache.sim;
      else {
        var zeros = d.q0.map(function () { return 0; });
        sim = simulateArm(dyn, tau, d.q0.slice(), zeros, d.dt, d.steps, d.method, d.gravity);
        cache.key = key; cache.sim = sim;
      }
      var step = Math.min(d.steps, Math.max(0, Math.round(v.t / d.dt))), ts = [];
      for (j = 0; j <= d.steps; j++) ts.push(j * d.dt);
      ex.state = { tau: tau, t: ts, q: sim.q, qd: sim.qd, step: step };
      // the strobe, the tip's path and the arm at the cursor
      poses.forEach(function (pl, m) {
        var s = Math.min(m * d.every, d.steps), shade = Math.round(255 * (0.85 - 0.4 * m / Math.max(poses.length - 1, 1)));
        var pts = skeleton(arm, linkFrames(arm, sim.q[s])).map(function (p) { return [A.X(p[0]), A.Y(p[1])]; });
        setAttrs(pl, { points: pointsAttr(pts), stroke: "rgb(" + shade + "," + shade + "," + shade + ")" });
      });
      var tips = [];
      for (j = 0; j <= d.steps; j += 2) { var F = fk(arm, sim.q[j]); tips.push([F[0][3], F[1][3]]); }
      path.setAttribute("points", A.pts(tips));
      var frames = linkFrames(arm, sim.q[step]), T = frames[frames.length - 1];
      shape.draw(skeleton(arm, frames).map(function (p) { return [A.X(p[0]), A.Y(p[1])]; }));
      // the angles against time
      var lo = Infinity, hi = -Infinity, deg = [];
      for (j = 0; j < n; j++) {
        deg.push(sim.q.map(function (q) { return q[j] / D2R; }));
        deg[j].forEach(function (x) { lo = Math.min(lo, x); hi = Math.max(hi, x); });
      }
      var pad = Math.max(10, 0.08 * (hi - lo));
      Q.setY(lo - pad, hi + pad);
      zero.at(0, 0, d.dt * d.steps);
      cursor.at(step * d.dt);
      for (j = 0; j < n; j++) {
        curves[j].setAttribute("points", Q.pts(ts.map(function (t, m) { return [t, deg[j][m]]; })));
        marks[j].at(step * d.dt, deg[j][step]);
        ex.put("q" + (j + 1), fmt(deg[j][step], 2));
        ex.put("qd" + (j + 1), fmt(sim.qd[step][j] / D2R, 2));
      }
      ex.put("t", fmt(step * d.dt, 2));
      ex.put("x", fmt(T[0][3], 3));
      ex.put("y", fmt(T[1][3], 3));
      ex.put("qend", deg.map(function (x) { return fmt(x[d.steps], 2); }).join(", "));
      ex.announce("Torques " + tau.map(function (x) { return fmt(x, 2); }).join(" and ") + " newton metres: after " +
        fmt(d.dt * d.steps, 1) + " s the joint angles are " + deg.map(function (x) { return fmt(x[d.steps], 1); }).join(" and ") +
        " degrees.");
    };
  };

  // ------------------------------------------------------------------ Ch 7: via points

  KINDS.via = function (ex, d) {
    var k = d.points.length, T0 = d.times[0], Tf = d.times[k - 1];
    ex.addSliders(d.sliders);
    ex.body.classList.add("rx-wide-readout");
    var ts = [];
    for (var i = 0; i < d.samples; i++) ts.push(T0 + (Tf - T0) * i / (d.samples - 1));
    var titles = ["position", "velocity", "acceleration"], units = ["q (deg)", "q̇ (deg/s)", "q̈ (deg/s²)"];
    var labels = [d.labelQ, d.labelV, d.labelA];
    var plots = titles.map(function (title, j) {
      return Plot2D(ex.figure, { W: 440, H: 175, xlim: [T0, Tf], ylim: [-1, 1], xlabel: j === 2 ? "time t (s)" : "",
        ylabel: units[j], title: title, label: labels[j], yticks: 4 });
    });
    var zeros = plots.map(hline), cursors = plots.map(function (P) { return vline(P, 0, { stroke: "#555", "stroke-dasharray": "4 3" }); });
    var viaLines = plots.map(function (P) {
      return d.times.map(function () { return vline(P, 0, { stroke: "#bbb", "stroke-dasharray": "1.5 3" }); });
    });
    var schemes = d.schemes.map(function (s) { return s[0]; });
    var curves = plots.map(function (P) {
      return schemes.map(function (s, j) {
        return sv("polyline", { fill: "none", stroke: PALETTE[j], "stroke-width": 2.4, "stroke-dasharray": STYLES[j] || null }, P.layer);
      });
    });
    var viaDots = d.points.map(function () { return dot(plots[0], "#111", 5); });
    var legend = el("p", { class: "rx-legend" });
    d.schemes.forEach(function (s, j) { legend.appendChild(el("span", {}, [swatch(PALETTE[j], STYLES[j]), " " + s[1]])); });
    legend.appendChild(el("span", {}, ["○ the via points; dotted: their times; dashed: the time t of its slider"]));
    ex.figure.appendChild(legend);
    // the readout: each scheme at time t, and its peaks
    var tab = el("table", { class: "rx-solutions" });
    tab.appendChild(el("caption", {}, ["At t = ", ex.slot("t"), " s, and the peaks over the whole path"]));
    var cols = ["q (deg)", "q̇ (deg/s)", "q̈ (deg/s²)", "peak |q̇| (deg/s)", "peak |q̈| (deg/s²)"];
    tab.appendChild(el("thead", {}, [el("tr", {}, [el("th", { scope: "col", text: "scheme" })].concat(cols.map(function (c) {
      var cut = c.indexOf(" ("); // the unit on a line of its own, so that the table fits the book's column
      return el("th", { scope: "col" }, [c.slice(0, cut), el("br"), c.slice(cut + 1)]);
    })))]));
    var tb = el("tbody");
    d.schemes.forEach(function (s, j) {
      tb.appendChild(el("tr", {}, [el("th", { scope: "row" }, [swatch(PALETTE[j], STYLES[j]), " " + (s[2] || s[1])])].concat(
        ["q", "qd", "qdd", "vmax", "amax"].map(function (key) { return el("td", {}, [ex.slot(key + "." + s[0])]); }))));
    });
    tab.appendChild(tb);
    scroller(ex.readout, tab, "the schemes at time t");
    var inner = [];
    for (i = 1; i < k - 1; i++) inner.push(i);
    function list(prefix) {
      var parts = [];
      inner.forEach(function (i, j) { if (j) parts.push(", "); parts.push(ex.slot(prefix + i)); });
      return parts;
    }
    line(ex.readout, ["velocities at the via points " + inner.join(", ") + " (deg/s): heuristic "].concat(list("vh"),
      ["; continuous acceleration "], list("vc")));
    var blendParts = ["LSPB blend times (s): "];
    d.points.forEach(function (_, i) { if (i) blendParts.push(", "); blendParts.push(ex.slot("tb" + i)); });
    line(ex.readout, blendParts);
    line(ex.readout, [ex.slot("lspb")]).classList.add("rx-status");
    ex.update = function () {
      var v = ex.values(), P = d.points.slice(), T = d.times.slice();
      for (var i = 1; i < k - 1; i++) if (v["via" + i] !== undefined) P[i] = v["via" + i];
      if (d.timed !== null && d.timed !== undefined) T[d.timed] = v["time" + d.timed];
      var paths = { heuristic: cubicVia(P, T, "heuristic"), continuous: cubicVia(P, T, "continuous"), lspb: lspbVia(P, T, v.acc) };
      var t = Math.min(Math.max(v.t, T0), Tf);
      var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity], drawn = {};
      P.forEach(function (p) { lo[0] = Math.min(lo[0], p); hi[0] = Math.max(hi[0], p); });
      schemes.forEach(function (s) {
        if (paths[s].error) return;
        drawn[s] = dense(paths[s]);
        for (var j = 0; j < 3; j++) drawn[s].y[j].forEach(function (y) { lo[j] = Math.min(lo[j], y); hi[j] = Math.max(hi[j], y); });
      });
      [10, 10, 20].forEach(function (minSpan, j) { fitY(plots[j], lo[j], hi[j], minSpan); });
      var state = { points: P, times: T, acc: v.acc, t: t, paths: {}, ts: ts };
      plots.forEach(function (Pl, j) {
        zeros[j].at(0, T0, Tf);
        cursors[j].at(t);
        T.forEach(function (tv, m) { viaLines[j][m].at(tv); });
      });
      P.forEach(function (p, m) { viaDots[m].at(T[m], p); });
      schemes.forEach(function (s, j) {
        var path = paths[s];
        state.paths[s] = path;
        for (var c = 0; c < 3; c++) {
          curves[c][j].setAttribute("points", drawn[s] ? plots[c].pts(drawn[s].t.map(function (tt, m) { return [tt, drawn[s].y[c][m]]; })) : "");
        }
        if (path.error) {
          ["q", "qd", "qdd", "vmax", "amax"].forEach(function (key) { ex.put(key + "." + s, "—"); });
          return;
        }
        var r = evalPath(path, t), pk = pathPeaks(path);
        path.peaks = pk;
        ex.put("q." + s, fmt(r[0], 2));
        ex.put("qd." + s, fmt(r[1], 2));
        ex.put("qdd." + s, fmt(r[2], 2));
        ex.put("vmax." + s, fmt(pk.speed, 2));
        ex.put("amax." + s, fmt(pk.acc, 2));
      });
      ex.state = state;
      ex.put("t", fmt(t, 2));
      inner.forEach(function (i) {
        ex.put("vh" + i, fmt(paths.heuristic.velocities[i], 2));
        ex.put("vc" + i, fmt(paths.continuous.velocities[i], 2));
      });
      var L = paths.lspb;
      d.points.forEach(function (_, i) { ex.put("tb" + i, L.error ? "—" : fmt(L.blendTimes[i], 3)); });
      ex.put("lspb", L.error ? "LSPB: " + fmt(v.acc, 0) + " deg/s² is too small for these points: " + L.error +
        (L.least ? " (it needs at least " + fmt(L.least, 1) + " deg/s²)" : "") + "." : "");
      ex.announce(schemes.map(function (s, j) {
        return paths[s].error ? "LSPB impossible at this acceleration" : d.schemes[j][1] + ": peak speed " + fmt(paths[s].peaks.speed, 1) + " degrees per second";
      }).join("; ") + ".");
    };
    /** q, qd and qdd at the sample times and at both sides of every break (where a heuristic path's acceleration
     *  jumps), in time order. */
    function dense(path) {
      var b = path.breaks, times = ts.slice(), out = { t: [], y: [[], [], []] };
      for (var i = 1; i < b.length - 1; i++) times.push(b[i] - 1e-9 * (Tf - T0), b[i]);
      times.sort(function (x, y) { return x - y; });
      times.forEach(function (tt) {
        if (tt < T0 || tt > Tf) return;
        var r = evalPath(path, tt);
        out.t.push(tt);
        for (var j = 0; j < 3; j++) out.y[j].push(r[j]);
      });
      return out;
    }
  };

  // ------------------------------------------------------------------ Ch 9: PD gains

  KINDS.pd = function (ex, d) {
    ex.addSliders(d.sliders);
    var bmax = d.b + d.kvMax, kmax = d.k + d.kpMax;
    var reMin = -bmax / d.m * 1.05 - 0.5, imMax = Math.sqrt(kmax / d.m) * 1.1 + 0.5;
    var wrapS = el("div", { class: "rx-pair" });
    ex.figure.appendChild(wrapS);
    ex.body.classList.add("rx-wide");
    var S = Plot2D(wrapS, { W: 320, H: 320, xlim: [reMin, 0.08 * Math.abs(reMin)], ylim: [-imMax, imMax], xticks: 4,
      xlabel: "real part (1/s)", ylabel: "imaginary part (rad/s)", title: "closed-loop roots", label: d.labelRoots });
    var X = Plot2D(wrapS, { W: 440, H: 320, xlim: [0, d.duration], ylim: [-1.05 * Math.abs(d.x0), 1.15 * Math.abs(d.x0)],
      xlabel: "time (s)", ylabel: "position x (m)", title: "x(t), released from x = " + d.x0 + " m at rest", label: d.labelResponse });
    sv("rect", { x: S.X(0), y: S.Y(imMax), width: Math.max(0, S.X(10 * Math.abs(reMin)) - S.X(0)), height: S.Y(-imMax) - S.Y(imMax),
      fill: "#d62728", "fill-opacity": 0.07 }, S.layer);
    sv("line", { x1: S.X(reMin), x2: S.X(1e3), y1: S.Y(0), y2: S.Y(0), stroke: "#888" }, S.layer);
    sv("line", { x1: S.X(0), x2: S.X(0), y1: S.Y(imMax), y2: S.Y(-imMax), stroke: "#888" }, S.layer);
    sv("line", { x1: X.X(0), x2: X.X(d.duration), y1: X.Y(0), y2: X.Y(0), stroke: "#888" }, X.layer);
    var marks = [0, 1].map(function () { return sv("path", { stroke: "#333", "stroke-width": 3.5, fill: "none" }, S.layer); });
    var envHi = sv("polyline", { fill: "none", stroke: "#777", "stroke-width": 1.5, "stroke-dasharray": "2 3" }, X.layer);
    var envLo = sv("polyline", { fill: "none", stroke: "#777", "stroke-width": 1.5, "stroke-dasharray": "2 3" }, X.layer);
    var curve = sv("polyline", { fill: "none", stroke: "#333", "stroke-width": 2.8 }, X.layer);
    var CLASS = { underdamped: "#E69F00", "critically damped": "#009E73", overdamped: "#0072B2", undamped: "#D55E00",
      "marginally stable": "#D55E00", unstable: "#D55E00" };
    var ts = [];
    for (var i = 0; i < d.samples; i++) ts.push(d.duration * i / (d.samples - 1));
    line(ex.readout, ["closed loop: m = " + d.m + " kg, b′ = b + k", el("sub", { text: "v" }), " = ", ex.slot("bp"),
      " N s/m, k′ = k + k", el("sub", { text: "p" }), " = ", ex.slot("kp"), " N/m"]);
    line(ex.readout, ["roots s", el("sub", { text: "1" }), " = ", ex.slot("s1"), ", s", el("sub", { text: "2" }), " = ",
      ex.slot("s2"), " (1/s)"]);
    line(ex.readout, ["ζ = ", ex.slot("zeta"), ", ω", el("sub", { text: "n" }), " = ", ex.slot("wn"), " rad/s: ", ex.slot("kind")])
      .classList.add("rx-status");
    line(ex.readout, ["x(0.5 s) = ", ex.slot("x0.5"), " m, x(1 s) = ", ex.slot("x1"), " m, x(2 s) = ", ex.slot("x2"), " m"]);
    function complexText(s) {
      return s.im === 0 ? fmt(s.re, 4) : fmt(s.re, 4) + (s.im < 0 ? " − " : " + ") + fmt(Math.abs(s.im), 4) + "i";
    }
    ex.update = function () {
      var v = ex.values(), bp = d.b + v.kv, kp = d.k + v.kp;
      var kind = classify(d.m, bp, kp), roots = charRoots(d.m, bp, kp);
      var x = freeResponse(d.m, bp, kp, d.x0, 0, ts);
      var probe = freeResponse(d.m, bp, kp, d.x0, 0, [0.5, 1, 2]);
      var color = CLASS[kind] || "#333";
      ex.state = { bp: bp, kp: kp, kind: kind, roots: roots, t: ts, x: x, probe: probe };
      roots.forEach(function (s, k) {
        var cx = S.X(s.re), cy = S.Y(s.im), r = 7;
        marks[k].setAttribute("d", "M" + (cx - r) + " " + (cy - r) + "L" + (cx + r) + " " + (cy + r) + "M" + (cx - r) + " " + (cy + r) + "L" + (cx + r) + " " + (cy - r));
        marks[k].setAttribute("stroke", color);
      });
      curve.setAttribute("points", X.pts(ts.map(function (t, i) { return [t, x[i]]; })));
      curve.setAttribute("stroke", color);
      if (kind === "underdamped") {
        var zeta = bp / (2 * Math.sqrt(d.m * kp));
        var env = ts.map(function (t) { return Math.abs(d.x0) * Math.exp(roots[0].re * t) / Math.sqrt(1 - zeta * zeta); });
        envHi.setAttribute("points", X.pts(ts.map(function (t, i) { return [t, env[i]]; })));
        envLo.setAttribute("points", X.pts(ts.map(function (t, i) { return [t, -env[i]]; })));
      } else {
        envHi.setAttribute("points", "");
        envLo.setAttribute("points", "");
      }
      ex.put("bp", fmt(bp, 2));
      ex.put("kp", fmt(kp, 2));
      ex.put("s1", complexText(roots[0]));
      ex.put("s2", complexText(roots[1]));
      ex.put("zeta", kp > 0 ? fmt(bp / (2 * Math.sqrt(d.m * kp)), 4) : "—");
      ex.put("wn", kp > 0 ? fmt(Math.sqrt(kp / d.m), 4) : "—");
      ex.put("kind", kind);
      ex.put("x0.5", fmt(probe[0], 4));
      ex.put("x1", fmt(probe[1], 4));
      ex.put("x2", fmt(probe[2], 4));
      ex.announce(kind + "; roots " + complexText(roots[0]) + " and " + complexText(roots[1]) + ".");
    };
  };

  // ------------------------------------------------------------------ Ch 11: force control of a mass on a spring

  KINDS.force = function (ex, d) {
    ex.addSliders(d.sliders);
    var sel = el("select", { id: ex.id + "-feedforward" });
    d.options.forEach(function (o) { sel.appendChild(el("option", { value: o[0], text: o[1] })); });
    sel.value = d.feedforward;
    sel.addEventListener("change", function () { ex.onInput(); });
    ex.selects = { feedforward: sel };
    ex.controls.appendChild(el("div", { class: "rx-select" }, [el("label", { for: sel.id, text: "feedforward (β) " }), sel]));
    ex.body.classList.add("rx-wide");
    var pair = el("div", { class: "rx-pair" });
    ex.figure.appendChild(pair);
    var reMin = -1.05 * d.kvfMax, imMax = 1.1 * Math.sqrt(d.kpfMax + d.keMax / d.m);
    var S = Plot2D(pair, { W: 320, H: 320, xlim: [reMin, 0.08 * Math.abs(reMin)], ylim: [-imMax, imMax], xticks: 4,
      xlabel: "real part (1/s)", ylabel: "imaginary part (rad/s)", title: "closed-loop roots", label: d.labelRoots });
    var F = Plot2D(pair, { W: 440, H: 320, xlim: [0, d.duration], ylim: [-0.05 * d.fd, 2.05 * d.fd], xlabel: "time (s)",
      ylabel: "contact force f_e (N)", title: "f_e(t) after f_d = " + d.fd + " N is commanded", label: d.labelResponse });
    sv("line", { x1: S.X(reMin), x2: S.X(1e4), y1: S.Y(0), y2: S.Y(0), stroke: "#888" }, S.layer);
    sv("line", { x1: S.X(0), x2: S.X(0), y1: S.Y(imMax), y2: S.Y(-imMax), stroke: "#888" }, S.layer);
    sv("line", { x1: F.X(0), x2: F.X(d.duration), y1: F.Y(d.fd), y2: F.Y(d.fd), stroke: "#444", "stroke-width": 1.5,
      "stroke-dasharray": "2 3" }, F.layer);
    var rest = sv("line", { stroke: "#8c8c8c", "stroke-width": 1.5, "stroke-dasharray": "7 4" }, F.layer);
    var marks = [0, 1].map(function () { return sv("path", { stroke: "#333", "stroke-width": 3.5, fill: "none" }, S.layer); });
    var curve = sv("polyline", { fill: "none", stroke: "#333", "stroke-width": 2.8 }, F.layer);
    var legend = el("p", { class: "rx-legend" }, [
      el("span", {}, [swatch("#444", "2 3", 2), " the desired force f_d"]),
      el("span", {}, [swatch("#8c8c8c", "7 4", 2), " where the force comes to rest, f_d − e_ss"]),
      el("span", {}, ["The roots and the curve are coloured by the damping: orange underdamped, green critically damped, " +
        "blue overdamped, red undamped."])]);
    ex.figure.appendChild(legend);
    var CLASS = { underdamped: "#E69F00", "critically damped": "#009E73", overdamped: "#0072B2", undamped: "#D55E00" };
    var ts = [];
    for (var i = 0; i < d.samples; i++) ts.push(d.duration * i / (d.samples - 1));
    line(ex.readout, ["the loop e_f″ + b′ e_f′ + k′ e_f = 0 with b′ = k", el("sub", { text: "vf" }), " = ", ex.slot("bp"),
      " 1/s and k′ = ", ex.slot("kp"), " 1/s²"]);
    line(ex.readout, ["roots s", el("sub", { text: "1" }), " = ", ex.slot("s1"), ", s", el("sub", { text: "2" }), " = ",
      ex.slot("s2"), " (1/s)"]);
    line(ex.readout, ["ζ = ", ex.slot("zeta"), ", ω", el("sub", { text: "n" }), " = ", ex.slot("wn"), " rad/s: ", ex.slot("kind")])
      .classList.add("rx-status");
    line(ex.readout, ["at rest f_e = ", ex.slot("rest"), " N (steady-state error e_ss = ", ex.slot("ess"), " N)"]);
    var probeParts = [];
    d.probes.forEach(function (p, j) { probeParts.push((j ? ", " : "") + "f_e(" + p + " s) = ", ex.slot("f" + j)); });
    line(ex.readout, probeParts.concat([" N; the largest f_e drawn is ", ex.slot("peak"), " N"]));
    line(ex.readout, ["critically damped at this k", el("sub", { text: "e" }), " with k", el("sub", { text: "vf" }),
      " = 2√k′ = ", ex.slot("critical"), " 1/s"]);
    function complexText(s) {
      return s.im === 0 ? fmt(s.re, 3) : fmt(s.re, 3) + (s.im < 0 ? " − " : " + ") + fmt(Math.abs(s.im), 3) + "i";
    }
    ex.update = function () {
      var v = ex.values(), ff = sel.value, cl = forceClosedLoop(d.m, v.ke, v.kpf, v.kvf, ff);
      ex.state = { ke: v.ke, kpf: v.kpf, kvf: v.kvf, feedforward: ff, b: cl.b, k: cl.k, t: ts };
      ex.put("bp", fmt(cl.b, 2));
      ex.put("kp", fmt(cl.k, 2));
      var crit = criticalForceGain(d.m, v.ke, v.kpf, ff);
      ex.put("critical", isFinite(crit) ? fmt(crit, 2) : "— (k′ = 0)");
      if (!(cl.k > 0)) { // beta = f_e with kpf = 0: nothing pulls the force towards f_d
        var r2 = [{ re: 0, im: 0 }, { re: -cl.b, im: 0 }];
        r2.forEach(function (s, j) { drawMark(marks[j], s, "#D55E00"); });
        ["s1", "s2"].forEach(function (key, j) { ex.put(key, complexText(r2[j])); });
        ["zeta", "wn", "rest", "ess", "peak"].concat(d.probes.map(function (_, j) { return "f" + j; }))
          .forEach(function (key) { ex.put(key, "—"); });
        ex.put("kind", "k′ = 0: no rest state");
        curve.setAttribute("points", "");
        setAttrs(rest, { x1: 0, x2: 0, y1: 0, y2: 0 });
        ex.state.kind = "no rest state";
        ex.announce("k prime is zero: no rest state.");
        return;
      }
      var kind = classify(1, cl.b, cl.k), roots = charRoots(1, cl.b, cl.k), color = CLASS[kind] || "#333";
      var fe = forceStepResponse(d.m, v.ke, v.kpf, v.kvf, d.fd, ts, ff);
      var probe = forceStepResponse(d.m, v.ke, v.kpf, v.kvf, d.fd, d.probes, ff);
      var ess = forceSteadyStateError(d.m, v.ke, v.kpf, d.fd, 0, ff);
      Object.assign(ex.state, { kind: kind, roots: roots, fe: fe, probe: probe, ess: ess });
      roots.forEach(function (s, j) { drawMark(marks[j], s, color); });
      curve.setAttribute("points", F.pts(ts.map(function (t, j) { return [t, fe[j]]; })));
      curve.setAttribute("stroke", color);
      setAttrs(rest, { x1: F.X(0), x2: F.X(d.duration), y1: F.Y(d.fd - ess), y2: F.Y(d.fd - ess) });
      ex.put("s1", complexText(roots[0]));
      ex.put("s2", complexText(roots[1]));
      ex.put("zeta", fmt(cl.b / (2 * Math.sqrt(cl.k)), 4));
      ex.put("wn", fmt(Math.sqrt(cl.k), 3));
      ex.put("kind", kind);
      ex.put("rest", fmt(d.fd - ess, 3));
      ex.put("ess", fmt(ess, 3));
      probe.forEach(function (f, j) { ex.put("f" + j, fmt(f, 3)); });
      ex.put("peak", fmt(Math.max.apply(null, fe), 3));
      ex.announce(kind + ": the force settles at " + fmt(d.fd - ess, 2) + " newtons; the largest is " + fmt(Math.max.apply(null, fe), 2) + ".");
    };
    function drawMark(mark, s, color) {
      var cx = S.X(s.re), cy = S.Y(s.im), r = 7;
      mark.setAttribute("d", "M" + (cx - r) + " " + (cy - r) + "L" + (cx + r) + " " + (cy + r) + "M" + (cx - r) + " " + (cy + r) + "L" + (cx + r) + " " + (cy - r));
      mark.setAttribute("stroke", color);
    }
  };

  // ------------------------------------------------------------------ vision: threshold

  function grayCanvas(parent, w, h, label) {
    var c = el("canvas", { width: w, height: h, role: "img", "aria-label": label, class: "rx-canvas" });
    parent.appendChild(c);
    return c;
  }

  KINDS.threshold = function (ex, d) {
    var W = d.width, H = d.height, px = decodeBase64(d.pixels), hist = histogram(px), total = W * H;
    ex.addSliders(d.sliders);
    ex.body.classList.add("rx-wide");
    var pair = el("div", { class: "rx-pair" });
    ex.figure.appendChild(pair);
    var img = grayCanvas(pair, W, H, d.labelImage), ctx = img.getContext("2d"), image = ctx.createImageData(W, H);
    var HW = 512, HH = 250, top = 10, plotH = 190;
    var hc = grayCanvas(pair, HW, HH, d.labelHistogram), hctx = hc.getContext("2d");
    var counts = hist.slice().filter(function (c) { return c > 0; }).sort(function (a, b) { return a - b; });
    var cap = Math.max(counts.length ? counts[Math.min(counts.length - 1, Math.floor(0.99 * (counts.length - 1)))] : 1, 1) * 1.05;
    ex.state.hist = hist;
    line(ex.readout, ["threshold t = ", ex.slot("t"), ": ", ex.slot("on"), " of " + total + " pixels are above it (",
      ex.slot("percent"), " %) and turn white."]);
    line(ex.readout, ["Otsu's threshold for this image: t = " + d.otsu + " (dotted)."]);
    ex.update = function () {
      var t = Math.round(ex.values().t), on = 0, i;
      for (i = t + 1; i < 256; i++) on += hist[i];
      var data = image.data;
      for (i = 0; i < px.length; i++) {
        var vv = px[i] > t ? 255 : 0, j = 4 * i;
        data[j] = data[j + 1] = data[j + 2] = vv;
        data[j + 3] = 255;
      }
      ctx.putImageData(image, 0, 0);
      hctx.fillStyle = "#fff";
      hctx.fillRect(0, 0, HW, HH);
      for (i = 0; i < 256; i++) {
        var hgt = Math.min(hist[i] / cap, 1) * plotH;
        hctx.fillStyle = i <= t ? "#28599a" : "#f0a028";
        hctx.fillRect(2 * i, top + plotH - hgt, 2, hgt);
      }
      hctx.fillStyle = "#000";
      hctx.fillRect(0, top + plotH, HW, 1);
      hctx.font = "16px sans-serif";
      hctx.textAlign = "center";
      [0, 64, 128, 192, 255].forEach(function (lv) {
        hctx.fillRect(Math.min(2 * lv, HW - 1), top + plotH, 1, 5);
        hctx.fillText(String(lv), Math.min(Math.max(2 * lv, 12), HW - 16), top + plotH + 22);
      });
      hctx.fillText("gray level", HW / 2, HH - 6);
      hctx.fillStyle = "#d62728";
      hctx.fillRect(2 * (t + 1) - 1, top, 2.5, plotH);
      hctx.setLineDash([2, 3]);
      hctx.strokeStyle = "#333";
      hctx.beginPath();
      hctx.moveTo(2 * (d.otsu + 1), top);
      hctx.lineTo(2 * (d.otsu + 1), top + plotH);
      hctx.stroke();
      hctx.setLineDash([]);
      ex.state.t = t;
      ex.state.on = on;
      ex.put("t", String(t));
      ex.put("on", String(on));
      ex.put("percent", fmt(100 * on / total, 1));
      ex.announce("Threshold " + t + ": " + fmt(100 * on / total, 1) + " percent of the pixels are white.");
    };
  };

  // ------------------------------------------------------------------ vision: filter cutoff

  KINDS.filter = function (ex, d) {
    var W = d.width, H = d.height, N = W * H, px = decodeBase64(d.pixels);
    ex.addSliders(d.sliders);
    var sel = el("select", { id: ex.id + "-shape" });
    d.shapes.forEach(function (s) { sel.appendChild(el("option", { value: s, text: s })); });
    sel.value = d.shape;
    sel.addEventListener("change", function () { ex.onInput(); });
    ex.selects = { shape: sel };
    ex.controls.appendChild(el("div", { class: "rx-select" }, [el("label", { for: sel.id, text: "filter " }), sel]));
    ex.body.classList.add("rx-wide");
    var trio = el("div", { class: "rx-trio" });
    ex.figure.appendChild(trio);
    var names = [d.labelLow, d.labelHigh, d.labelSpectrum], cans = [], ctxs = [], imgs = [];
    ["low-pass", "high-pass (gray = 0)", "spectrum kept by the low-pass"].forEach(function (cap, i) {
      var fig = el("figure", { class: "rx-panel" });
      var c = grayCanvas(fig, W, H, names[i]);
      fig.appendChild(el("figcaption", { text: cap }));
      trio.appendChild(fig);
      cans.push(c);
      ctxs.push(c.getContext("2d"));
      imgs.push(ctxs[i].createImageData(W, H));
    });
    var plans = { w: makeFFT(W), h: makeFFT(H) };
    var Fre = new Float64Array(N), Fim = new Float64Array(N), gray = new Float64Array(N), i;
    for (i = 0; i < N; i++) { gray[i] = px[i]; Fre[i] = px[i]; }
    fft2(Fre, Fim, H, W, false, plans);
    var r = radius(H, W), spec = new Float64Array(N), smin = Infinity, smax = -Infinity;
    for (i = 0; i < N; i++) { spec[i] = Math.log1p(Math.hypot(Fre[i], Fim[i])); smin = Math.min(smin, spec[i]); smax = Math.max(smax, spec[i]); }
    var lp = new Float64Array(N), g = new Float64Array(N), r2 = new Float64Array(N);
    for (i = 0; i < N; i++) r2[i] = r[i] * r[i];
    var fy = new Float64Array(H), fx = new Float64Array(W), ey = new Float64Array(H), exx = new Float64Array(W);
    for (i = 0; i < H; i++) fy[i] = (i < Math.ceil(H / 2) ? i : i - H) / H;
    for (i = 0; i < W; i++) fx[i] = (i < Math.ceil(W / 2) ? i : i - W) / W;
    var sh = Math.floor(H / 2), sw = Math.floor(W / 2), shift = new Int32Array(N); // fftshift: where each shown pixel comes from
    for (var yy = 0; yy < H; yy++) for (var xx = 0; xx < W; xx++) shift[yy * W + xx] = ((yy + H - sh) % H) * W + ((xx + W - sw) % W);
    /** The low-pass mask of robolib.vision._mask at every frequency; the Gaussian as a product of its two factors. */
    function mask(c, shape) {
      var k, c2 = c * c;
      if (shape === "gaussian") { // exp(-r^2 / 2 c^2) with r^2 = 4 (fy^2 + fx^2)
        for (k = 0; k < H; k++) ey[k] = Math.exp(-2 * fy[k] * fy[k] / c2);
        for (k = 0; k < W; k++) exx[k] = Math.exp(-2 * fx[k] * fx[k] / c2);
        for (var y = 0; y < H; y++) for (var x = 0; x < W; x++) g[y * W + x] = ey[y] * exx[x];
      } else if (shape === "ideal") {
        for (k = 0; k < N; k++) g[k] = r[k] <= c ? 1 : 0;
      } else {
        for (k = 0; k < N; k++) { var q = Math.pow(r2[k] / c2, d.order); g[k] = 1 / (1 + q); }
      }
      return g;
    }
    line(ex.readout, ["cutoff = ", ex.slot("cutoff"), " of the Nyquist frequency (0.5 cycles per pixel)"]);
    line(ex.readout, ["low-pass: mean ", ex.slot("lpmean"), ", rms change from the image ", ex.slot("hprms"), " gray levels"]);
    line(ex.readout, ["at the centre pixel: image ", ex.slot("c0"), ", low-pass ", ex.slot("clp"), ", high-pass ", ex.slot("chp")]);
    var centre = Math.floor(H / 2) * W + Math.floor(W / 2), span = (smax - smin) || 1;
    ex.update = function () {
      var c = Math.pow(10, ex.values().cutoff), shape = sel.value, k;
      mask(c, shape);
      filterReal(Fre, Fim, g, H, W, plans, lp);
      var sum = 0, sq = 0;
      var a = imgs[0].data, b = imgs[1].data, s = imgs[2].data;
      for (k = 0; k < N; k++) {
        var v = lp[k], hp = gray[k] - v, j = 4 * k;
        sum += v;
        sq += hp * hp;
        a[j] = a[j + 1] = a[j + 2] = v; // the canvas clamps to 0..255 and rounds
        b[j] = b[j + 1] = b[j + 2] = 128 + 2 * hp;
        var src = shift[k]; // the spectrum, centred, dimmed where the low-pass filter removes it
        s[j] = s[j + 1] = s[j + 2] = 255 * (spec[src] - smin) / span * (0.3 + 0.7 * g[src]);
        a[j + 3] = b[j + 3] = s[j + 3] = 255;
      }
      for (k = 0; k < 3; k++) ctxs[k].putImageData(imgs[k], 0, 0);
      ex.state = { cutoff: c, shape: shape, lowpass: lp };
      ex.put("cutoff", fmt(c, 3));
      ex.put("lpmean", fmt(sum / N, 3));
      ex.put("hprms", fmt(Math.sqrt(sq / N), 3));
      ex.put("c0", fmt(gray[centre], 0));
      ex.put("clp", fmt(lp[centre], 3));
      ex.put("chp", fmt(gray[centre] - lp[centre], 3));
      ex.announce("Cutoff " + fmt(c, 3) + ": the low-pass image differs from the original by " + fmt(Math.sqrt(sq / N), 1) + " gray levels on average.");
    };
  };

  // ------------------------------------------------------------------ boot

  var registry = [];
  function boot() {
    document.querySelectorAll(".robolib-explorer").forEach(function (root) {
      if (root.classList.contains("rx-ready")) return;
      var kind = root.getAttribute("data-kind");
      if (!KINDS[kind]) { console.warn("robolib explorers: unknown kind " + kind); return; }
      var data = JSON.parse(root.querySelector(".robolib-explorer-data").textContent);
      var ex = new Explorer(root, data);
      KINDS[kind](ex, data);
      ex.update();
      scrollers(root);
      registry.push(ex);
    });
  }
  window.addEventListener("resize", function () { registry.forEach(function (ex) { scrollers(ex.root); }); });
  window.robolibExplorers = {
    all: registry,
    get: function (idOrIndex) {
      return typeof idOrIndex === "number" ? registry[idOrIndex] : registry.filter(function (e) { return e.id === idOrIndex; })[0];
    },
    /** Milliseconds per update (a slider moved, the computation and the redraw, with the layout it forces) over
     *  `n` moves of the explorer's sliders in turn: {mean, median, p95, worst}. */
    time: function (index, n) {
      var ex = registry[index], keys = Object.keys(ex.sliders).filter(function (k) { return k.indexOf("view-") !== 0; });
      var times = [];
      for (var i = 0; i < n; i++) {
        var s = ex.sliders[keys[i % keys.length]], sp = s.spec, t1 = performance.now();
        s.input.value = sp.min + (sp.max - sp.min) * ((i * 0.618034) % 1);
        s.show();
        ex.update();
        void ex.root.offsetHeight; // the layout the new drawing and readout need
        times.push(performance.now() - t1);
      }
      var sorted = times.slice().sort(function (a, b) { return a - b; });
      var mean = times.reduce(function (a, b) { return a + b; }, 0) / n;
      return { mean: mean, median: sorted[Math.floor(n / 2)], p95: sorted[Math.floor(0.95 * (n - 1))], worst: sorted[n - 1] };
    },
    math: {
      eulerZYX: eulerZYX, eulerZYZ: eulerZYZ, toFixedXYZ: toFixedXYZ, toEulerZYZ: toEulerZYZ, toAngleAxis: toAngleAxis,
      prepareArm: prepareArm, linkFrames: linkFrames, fk: fk, skeleton: skeleton, ikPlanar3: ikPlanar3, ikPuma560: ikPuma560,
      linearJacobian: linearJacobian, svd2: svd2, charRoots: charRoots, classify: classify, freeResponse: freeResponse,
      histogram: histogram, makeFFT: makeFFT, fft2: fft2, filterReal: filterReal,
      prepareDynamics: prepareDynamics, newtonEuler: function (c, q, qd, qdd, g) { return newtonEuler(c, q, qd, qdd, g, linkTerms(c, q)); },
      massMatrix: function (c, q) { return massMatrix(c, linkTerms(c, q)); }, forwardDynamics: forwardDynamics,
      simulateArm: simulateArm, cubicVia: cubicVia, lspbVia: lspbVia, evalPath: evalPath, pathPeaks: pathPeaks,
      forceClosedLoop: forceClosedLoop, forceSteadyStateError: forceSteadyStateError, forceStepResponse: forceStepResponse,
      criticalForceGain: criticalForceGain,
    },
  };
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", boot);
  else boot();
})();
