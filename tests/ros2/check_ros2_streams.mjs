// The judge of the daemon's ROS 2 topics: decodes every ROS 2 sample that
// ros2_capture saw with ROS 2's own serialisation as Foxglove implements it
// (@foxglove/rosmsg2-serialization), from the standard message definitions of
// @foxglove/rosmsg-msgs-common (Jazzy, and Humble to show where they differ)
// and, for lauv_msgs, from the .msg files of ros2/lauv_msgs parsed by
// @foxglove/rosmsg; decodes the native samples with Foxglove's OMG IDL reader;
// and checks that each ROS 2 message says what the native sample of the same
// stream and sim time says, after the frame conversion written here again,
// independently (REP 103: world ENU, body FLU).
//
//   node check_ros2_streams.mjs NPM_DIR LAUV_MSGS_DIR CAPTURE.jsonl VEHICLE [NOISE.json]
// NOISE.json: the device file's error terms (white_sigma, bias, bias_sigma
// per measured quantity); with it every covariance matrix is checked whole,
// built here from them as the mean square error at turn-on.
// Prints one JSON object: {streams: {ros_topic: {...}}, clock: {...}}.
// Exit 0 when it could judge (what it found is in the JSON), 2 on bad usage.
import { createRequire } from "node:module";
import { readFileSync, readdirSync } from "node:fs";
import path from "node:path";

const [npmDir, msgDir, capture, vehicle, noiseFile] = process.argv.slice(2);
if (!npmDir || !msgDir || !capture || !vehicle) {
  console.error("usage: node check_ros2_streams.mjs NPM_DIR LAUV_MSGS_DIR CAPTURE.jsonl VEHICLE");
  process.exit(2);
}
const load = createRequire(path.join(path.resolve(npmDir), "package.json"));
const { MessageReader } = load("@foxglove/rosmsg2-serialization");
const common = load("@foxglove/rosmsg-msgs-common");
const { parse } = load("@foxglove/rosmsg");
const omgidlParser = load("@foxglove/omgidl-parser");
const omgidlSerialization = load("@foxglove/omgidl-serialization");

// lauv_msgs from its .msg files, named as a ROS 2 workspace names them.
const lauvMsgs = {};
for (const f of readdirSync(msgDir).filter((f) => f.endsWith(".msg"))) {
  const [root] = parse(readFileSync(path.join(msgDir, f), "utf8"), { ros2: true, skipTypeFixup: true });
  lauvMsgs[`lauv_msgs/${f.replace(/\.msg$/, "")}`] = { ...root, name: `lauv_msgs/${f.replace(/\.msg$/, "")}` };
}
const readerFor = (distro, name) => {
  const all = { ...common[distro], ...lauvMsgs };
  const root = all[name];
  if (!root) throw new Error(`${distro} has no ${name}`);
  return new MessageReader([root, ...Object.values(all).filter((d) => d !== root)]);
};
// "sensor_msgs::msg::dds_::Imu_" -> "sensor_msgs/Imu"
const rosName = (ddsType) => ddsType.replace(/::msg::dds_::(\w+)_$/, "/$1");

const lines = readFileSync(capture, "utf8").split("\n").filter((l) => l.length > 0).map((l) => JSON.parse(l));
const nativeDefs = omgidlParser.parseIDL(lines[0].native_schema);
const nativeReaders = {};
const bytesOf = (hex) => Uint8Array.from(hex.match(/../g).map((h) => parseInt(h, 16)));

// --- the frame conversion, again --------------------------------------------
const qmul = (a, b) => ({
  w: a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  x: a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
  y: a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
  z: a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
});
const qEuler = ([r, p, y]) => {  // ZYX: Rz(y) Ry(p) Rx(r)
  const [cr, sr, cp, sp, cy, sy] = [Math.cos(r / 2), Math.sin(r / 2), Math.cos(p / 2),
    Math.sin(p / 2), Math.cos(y / 2), Math.sin(y / 2)];
  return { w: cr * cp * cy + sr * sp * sy, x: sr * cp * cy - cr * sp * sy,
           y: cr * sp * cy + sr * cp * sy, z: cr * cp * sy - sr * sp * cy };
};
const qEnuNed = { w: 0, x: Math.SQRT1_2, y: Math.SQRT1_2, z: 0 };  // 180° about (1,1,0)/√2
const qFrdFlu = { w: 0, x: 1, y: 0, z: 0 };                        // 180° about x
const orientation = (att) => qmul(qmul(qEnuNed, qEuler(att)), qFrdFlu);
const flu = ([x, y, z]) => ({ x, y: -y, z: -z });
const enu = ([n, e, d]) => ({ x: e, y: n, z: -d });

// --- covariances from the device file ---------------------------------------
const noise = noiseFile ? JSON.parse(readFileSync(noiseFile, "utf8")) : null;
const ms = (n) => n.white_sigma ** 2 + n.bias ** 2 + n.bias_sigma ** 2;
const diag = (values) => {  // the whole n x n matrix, row-major, zeros off the diagonal
  const n = values.length, m = new Array(n * n).fill(0);
  values.forEach((v, i) => { m[i * n + i] = v; });
  return { ...m };
};
const cov = (f) => (noise ? f(noise) : {});

// --- comparison ---------------------------------------------------------------
const near = (a, b, tol) => (a === b) || Math.abs(a - b) <= tol;
function diff(expected, actual, where = "") {
  if (typeof expected === "number" || typeof expected === "bigint") {
    const a = typeof actual === "bigint" ? Number(actual) : actual;
    const e = typeof expected === "bigint" ? Number(expected) : expected;
    return near(e, a, 1e-12) ? null : `${where}: expected ${e}, got ${a}`;
  }
  if (typeof expected === "string" || typeof expected === "boolean")
    return expected === actual ? null : `${where}: expected ${expected}, got ${actual}`;
  if (expected && expected.quaternion) {  // q and -q are one rotation
    const q = expected.quaternion, a = actual;
    const dot = q.w * a.w + q.x * a.x + q.y * a.y + q.z * a.z;
    return near(Math.abs(dot), 1, 1e-12) && near(a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z, 1, 1e-12) &&
      a.w >= 0 ? null : `${where}: expected ±${JSON.stringify(q)}, got ${JSON.stringify(a)}`;
  }
  for (const k of Object.keys(expected)) {
    const d = diff(expected[k], actual?.[k], `${where}.${k}`);
    if (d) return d;
  }
  return null;
}
const stampNs = (h) => BigInt(h.stamp.sec) * 1000000000n + BigInt(h.stamp.nanosec);
const base = `${vehicle}/base_link`;
const header = (n, frame) => ({ frame_id: frame, stamp: { sec: Number(BigInt(n.header.sim_time_ns) / 1000000000n),
                                                         nanosec: Number(BigInt(n.header.sim_time_ns) % 1000000000n) } });
const quat = (att) => ({ quaternion: orientation(att) });

// Per ROS 2 topic: its native topic and what a native sample says it must carry.
const streams = {
  [`rt/${vehicle}/imu`]: [`${vehicle}/imu`, (n) => ({ header: header(n, base), orientation: quat(n.attitude),
    angular_velocity: flu(n.angular_velocity), linear_acceleration: flu(n.specific_force),
    ...cov((d) => ({
      orientation_covariance: diag([ms(d.imu.roll_pitch), ms(d.imu.roll_pitch), ms(d.imu.yaw)]),
      angular_velocity_covariance: diag([1, 1, 1].map(() => ms(d.imu.gyro))),
      linear_acceleration_covariance: diag([1, 1, 1].map(() => ms(d.imu.accelerometer))) })) })],
  [`rt/${vehicle}/pressure`]: [`${vehicle}/depth`, (n) => ({ header: header(n, base), fluid_pressure: n.pressure,
    ...cov((d) => ({ variance: ms(d.depth.pressure) })) })],
  [`rt/${vehicle}/gps/fix`]: [`${vehicle}/gps`, (n) => ({ header: header(n, base),
    status: { status: n.valid ? 0 : -1, service: 1 }, latitude: n.latitude, longitude: n.longitude,
    altitude: n.altitude, position_covariance_type: n.valid ? 2 : 0,
    ...cov((d) => ({ position_covariance: n.valid
      ? diag([ms(d.gps.horizontal), ms(d.gps.horizontal), ms(d.gps.vertical)]) : diag([0, 0, 0]) })) })],
  [`rt/${vehicle}/lbl`]: [`${vehicle}/lbl`, (n) => ({ header: header(n, base), valid: n.valid,
    beacon_id: n.beacon_id, range: n.range, travel_time: n.travel_time })],
  // Only samples with bottom lock have a ROS 2 twist (counted below).
  [`rt/${vehicle}/dvl/twist`]: [`${vehicle}/dvl`, (n) => ({ header: header(n, base), twist: {
    twist: { linear: flu(n.velocity), angular: { x: 0, y: 0, z: 0 } },
    ...cov((d) => ({ covariance: diag([...[1, 1, 1].map(() => ms(d.dvl.velocity)), 1e6, 1e6, 1e6]) })) } })],
  // The device reads its range setting when nothing returns: REP 117's +inf.
  [`rt/${vehicle}/echo_sounder`]: [`${vehicle}/echo_sounder`, (n) => ({ header: header(n, base), radiation_type: 0,
    ...cov((d) => ({ min_range: Math.fround(d.echo_sounder.min_range_m), max_range: Math.fround(d.echo_sounder.max_range_m),
                     field_of_view: Math.fround(d.echo_sounder.beam_width_deg * Math.PI / 180),
                     range: !n.valid ? NaN : n.range >= d.echo_sounder.max_range_m ? Infinity : Math.fround(n.range),
                     variance: Math.fround(ms(d.echo_sounder.range)) })) })],
  [`rt/${vehicle}/ctd`]: [`${vehicle}/ctd`, (n) => ({ header: header(n, base), conductivity: n.conductivity,
    temperature: n.temperature, pressure: n.pressure, salinity: n.salinity, sound_speed: n.sound_speed })],
  [`rt/${vehicle}/thruster/state`]: [`${vehicle}/thruster/state`, (n) => ({ header: header(n, base),
    mode: n.mode, command: n.command, rpm: n.rpm, accepted: n.accepted, rejected: n.rejected })],
  [`rt/${vehicle}/fins/state`]: [`${vehicle}/fins/state`, (n) => ({ header: header(n, base),
    mode: n.mode, command: [...n.command], angle: [...n.angle], accepted: n.accepted, rejected: n.rejected })],
  [`rt/${vehicle}/odometry/truth`]: [`${vehicle}/truth`, (n) => ({ header: header(n, "world"),
    child_frame_id: base,
    pose: { pose: { position: enu(n.position), orientation: quat(n.attitude) }, covariance: diag(new Array(6).fill(0)) },
    twist: { twist: { linear: flu(n.velocity.slice(0, 3)), angular: flu(n.velocity.slice(3, 6)) },
             covariance: diag(new Array(6).fill(0)) } })],
  "rt/tf": [`${vehicle}/truth`, (n) => ({ transforms: { length: 1, 0: { header: header(n, "world"),
    child_frame_id: base, transform: { translation: enu(n.position), rotation: quat(n.attitude) } } } })],
};

// Native samples by topic and sim time (LBL: and beacon), and each topic's last sim time.
const native = {};
const nativeEnd = {};
const keyOf = (topic, ns, m) => (topic.endsWith("/lbl") ? `${ns}:${m.beacon_id}` : `${ns}`);
for (const l of lines.slice(1).filter((l) => !l.topic.startsWith("rt/"))) {
  nativeReaders[l.type] ??= new omgidlSerialization.MessageReader(l.type, nativeDefs);
  const m = nativeReaders[l.type].readMessage(bytesOf(l.hex));
  (native[l.topic] ??= new Map()).set(keyOf(l.topic, BigInt(m.header.sim_time_ns), m), m);
  const t = BigInt(m.header.sim_time_ns);
  if (nativeEnd[l.topic] === undefined || t > nativeEnd[l.topic]) nativeEnd[l.topic] = t;
}

const result = { streams: {}, clock: {} };
const readers = {};
for (const l of lines.slice(1).filter((l) => l.topic.startsWith("rt/"))) {
  const name = rosName(l.type);
  const s = (result.streams[l.topic] ??= { type: name, messages: 0, decoded: 0, errors: 0, first_error: "",
    trailing_jazzy: 0, trailing_humble: 0, trailing_humble_bytes: [], pairs: 0, mismatches: 0, first_mismatch: "",
    after_native_end: 0 });
  ++s.messages;
  let m;
  try {
    readers[name] ??= { jazzy: readerFor("ros2jazzy", name), humble: readerFor("ros2humble", name) };
    const bytes = bytesOf(l.hex);
    // Bytes past the message, beyond the padding to a multiple of 4 that the
    // encapsulation header's options announce (XTypes 1.3, 7.6.3.1.2).
    const padding = bytes[3] & 3;
    const trailing = (r) => bytes.length - padding - r.lastReadByteLength();
    m = readers[name].jazzy.readMessage(bytes);
    s.trailing_jazzy += trailing(readers[name].jazzy) !== 0 ? 1 : 0;
    readers[name].humble.readMessage(bytes);
    const humble = trailing(readers[name].humble);
    s.trailing_humble += humble !== 0 ? 1 : 0;
    if (humble !== 0 && !s.trailing_humble_bytes.includes(humble)) s.trailing_humble_bytes.push(humble);
    ++s.decoded;
  } catch (e) {
    ++s.errors;
    s.first_error ||= String(e.message);
    continue;
  }
  if (l.topic === "rt/clock") {
    (result.clock.ns ??= []).push(BigInt(m.clock.sec) * 1000000000n + BigInt(m.clock.nanosec));
    continue;
  }
  const [nativeTopic, expect] = streams[l.topic] ?? [];
  if (!expect) {
    s.first_mismatch ||= "no native stream known for this topic";
    ++s.mismatches;
    continue;
  }
  const ns = l.topic === "rt/tf" ? stampNs(m.transforms[0].header) : stampNs(m.header);
  // The capture stops when the native clock reaches its end, so a ROS 2
  // sample may be a tick past the last native one of its stream (as for the
  // clock below): not counted. A stream with no native sample at all is.
  if (nativeEnd[nativeTopic] !== undefined && ns > nativeEnd[nativeTopic]) {
    --s.messages;
    ++s.after_native_end;
    continue;
  }
  const n = native[nativeTopic]?.get(keyOf(nativeTopic, ns, m));
  if (!n) continue;  // its native twin was not seen (a best-effort reader)
  ++s.pairs;
  if (nativeTopic.endsWith("/dvl") && !n.bottom_lock) {
    ++s.mismatches;
    s.first_mismatch ||= `${l.topic}: a twist for a sample without bottom lock`;
    continue;
  }
  const d = diff(expect(n), m, l.topic);
  if (d) {
    ++s.mismatches;
    s.first_mismatch ||= d;
  }
}
// The ROS 2 clock: its steps, and whether every native clock time is among its times.
const clockNs = result.clock.ns ?? [];
delete result.clock.ns;
const steps = new Set();
for (let i = 1; i < clockNs.length; ++i) steps.add(String(clockNs[i] - clockNs[i - 1]));
const rosTimes = new Set(clockNs.map(String));
// Over the span both clocks were seen (the capture stops when the native one
// reaches its end, and one of the two may then be a tick ahead).
const nativeAll = [...(native["lauvsim/clock"]?.keys() ?? [])].map(BigInt);
const last = (a) => a.reduce((m, x) => (x > m ? x : m), -1n);
const end = [last(nativeAll), last(clockNs)].reduce((a, b) => (a < b ? a : b));
const nativeClock = nativeAll.filter((t) => t <= end).map(String);
result.clock = { messages: clockNs.length, steps_ns: [...steps].sort(),
  messages_to_common_end: clockNs.filter((t) => t <= end).length, native_clocks: nativeClock.length,
  native_clocks_in_ros_clock: nativeClock.filter((k) => rosTimes.has(k)).length };
console.log(JSON.stringify(result, null, 1));
