// Test oracle: parse BVH files with three.js's BVHLoader in plain Node (no DOM).
//
// Usage: node check_bvh.mjs [--spec JSON] FILE...
//   JSON = {"joints": ["LeftFoot", ...] | "*", "times": [0, 0.1, ...]}
//
// Prints one JSON line per file, in argument order:
//   {"path", "ok": true, "bones", "bone_names", "duration", "tracks", "track_names",
//    "warnings": [...], "positions": {joint: [[x, y, z] per time]}}
// or {"path", "ok": false, "error", "warnings"} when the loader throws.
// console.warn/console.error output of the loader is captured into "warnings".

import { readFileSync } from 'node:fs';
import { AnimationMixer, LoopOnce, Vector3 } from 'three';
import { BVHLoader } from 'three/addons/loaders/BVHLoader.js';

function parseArgs(argv) {
	let spec = { joints: [], times: [] };
	const files = [];
	for (let i = 0; i < argv.length; i++) {
		if (argv[i] === '--spec') {
			spec = { ...spec, ...JSON.parse(argv[++i]) };
		} else {
			files.push(argv[i]);
		}
	}
	return { spec, files };
}

// Run fn while collecting everything the loader prints as a warning or error.
function captureConsole(fn) {
	const messages = [];
	const saved = { warn: console.warn, error: console.error };
	const collect = (...args) => messages.push(args.map(String).join(' '));
	console.warn = collect;
	console.error = collect;
	try {
		return { value: fn(), messages };
	} finally {
		console.warn = saved.warn;
		console.error = saved.error;
	}
}

// World positions of the named bones at each time, as the clip plays once.
function samplePositions(skeleton, clip, jointNames, times) {
	const root = skeleton.bones[0];
	const mixer = new AnimationMixer(root);
	const action = mixer.clipAction(clip);
	action.setLoop(LoopOnce, 1);
	action.clampWhenFinished = true; // the last frame stays at t == duration
	action.play();
	const names = jointNames === '*'
		? skeleton.bones.filter((b) => b.name !== 'ENDSITE').map((b) => b.name)
		: jointNames;
	const result = {};
	for (const name of names) result[name] = [];
	const point = new Vector3();
	for (const t of times) {
		mixer.setTime(t);
		root.updateMatrixWorld(true);
		for (const name of names) {
			const bone = skeleton.bones.find((b) => b.name === name);
			result[name].push(bone ? bone.getWorldPosition(point).toArray() : null);
		}
	}
	return result;
}

function checkFile(path, spec) {
	const text = readFileSync(path, 'utf8');
	const { value, messages } = captureConsole(() => {
		try {
			return { parsed: new BVHLoader().parse(text) };
		} catch (error) {
			return { error: `${error.name}: ${error.message}` };
		}
	});
	if (value.error) return { path, ok: false, error: value.error, warnings: messages };
	const { skeleton, clip } = value.parsed;
	const out = {
		path,
		ok: true,
		bones: skeleton.bones.length,
		bone_names: skeleton.bones.map((b) => b.name),
		duration: clip.duration,
		tracks: clip.tracks.length,
		track_names: clip.tracks.map((t) => t.name),
		warnings: messages,
		positions: {},
	};
	const wanted = spec.joints === '*' || (spec.joints && spec.joints.length);
	if (wanted && spec.times.length) {
		const sampled = captureConsole(() => samplePositions(skeleton, clip, spec.joints, spec.times));
		out.positions = sampled.value;
		out.warnings.push(...sampled.messages);
	}
	return out;
}

const { spec, files } = parseArgs(process.argv.slice(2));
for (const path of files) {
	let result;
	try {
		result = checkFile(path, spec);
	} catch (error) {
		result = { path, ok: false, error: `${error.name}: ${error.message}`, warnings: [] };
	}
	process.stdout.write(JSON.stringify(result) + '\n');
}
