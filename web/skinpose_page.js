// The page `skinpose serve` shows at /: pick a source and a reference, see source | reference |
// result in 3D. Every mesh goes through the server: /rig for the two inputs (so they show their
// predicted rig), /transfer for the result, or /transfer-animation for an animated reference,
// whose result plays here (play, pause, scrub) and downloads as one animated GLB.
// document.body.dataset.state tells a test where it is; dataset.animationKeys and
// dataset.animationSeconds what the result's animation holds.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

const statusLine = document.getElementById('status');
const transferButton = document.getElementById('transfer');
const downloadLink = document.getElementById('download');
const showJoints = document.getElementById('show-joints');
const showSkeleton = document.getElementById('show-skeleton');
const referenceAnimated = document.getElementById('reference-animated');
const playback = document.getElementById('playback');
const playButton = document.getElementById('play');
const scrub = document.getElementById('scrub');
const clock = document.getElementById('clock');

// How far to trust a single result, on the result panel: the fit's part-wise distance to the
// reference where a fit explained it (X-Skinpose-Fit-Distance, meters), else a warning that
// the result is the networks' alone. Hidden for animations and errors.
const confidence = document.getElementById('confidence');
function showConfidence(distance) {
  const fitted = distance !== '' && distance !== 'none' && Number.isFinite(Number(distance));
  confidence.hidden = distance === '';
  confidence.className = fitted ? 'fitted' : 'unexplained';
  confidence.textContent = fitted ? `fits the reference within ${(100 * Number(distance)).toFixed(1)} cm` : 'no reading explains the reference: look before using';
  document.body.dataset.confidence = distance === '' ? '' : fitted ? 'fitted' : 'unexplained';
}

function setState(state, message) {
  document.body.dataset.state = state;
  statusLine.textContent = message;
  statusLine.classList.toggle('error', state === 'error');
}

// Distinct, stable colours: joint i's hue steps by the golden angle, so neighbours differ.
function jointColour(joint) {
  return new THREE.Color().setHSL((joint * 0.618034) % 1, 0.6, 0.55);
}
const plainColour = new THREE.Color(0.78, 0.76, 0.72);

// One 3D view: its own renderer, camera and orbit controls.
class Panel {
  constructor(element) {
    this.element = element;
    this.hint = element.querySelector('.hint');
    // preserveDrawingBuffer keeps the last frame readable for screenshots.
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(0xf2f2f2);
    element.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x555555, 2.2));
    const light = new THREE.DirectionalLight(0xffffff, 1.6);
    light.position.set(1, 2, 3);
    this.scene.add(light);
    this.camera = new THREE.PerspectiveCamera(35, 1, 0.01, 100);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.content = null;
    new ResizeObserver(() => this.resize()).observe(element);
    this.resize();
  }

  resize() {
    const { clientWidth: width, clientHeight: height } = this.element;
    if (width === 0 || height === 0) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  showMessage(text) {
    this.hint.textContent = text;
    this.hint.hidden = false;
  }

  // Shows a loaded glTF scene, framed from the front (glTF: +Y up, the body faces +Z).
  show(gltf) {
    if (this.content) this.scene.remove(this.content.root, this.content.skeleton);
    this.mixer = null;
    const meshes = [];
    gltf.scene.traverse((node) => { if (node.isMesh) meshes.push(node); });
    for (const mesh of meshes) {
      if (!mesh.geometry.getAttribute('normal')) mesh.geometry.computeVertexNormals();
      mesh.material = new THREE.MeshStandardMaterial({ roughness: 0.75, metalness: 0, side: THREE.DoubleSide });
      colourByDominantJoint(mesh);
    }
    const skeleton = new THREE.SkeletonHelper(gltf.scene);
    skeleton.material.depthTest = false;
    skeleton.material.linewidth = 2;
    this.content = { root: gltf.scene, skeleton, meshes };
    this.scene.add(gltf.scene, skeleton);
    this.applyDisplay();
    const box = new THREE.Box3().setFromObject(gltf.scene, true);
    const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
    const extent = Math.max(size.y, size.x / this.camera.aspect, 1e-3);
    const distance = (extent / 2 / Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2))) * 1.08 + size.z / 2;
    this.camera.position.set(centre.x, centre.y, centre.z + distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 10;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
    this.hint.hidden = true;
    this.render();
  }

  // Plays the scene's first animation from its start; returns the clip.
  animate(gltf) {
    const clip = gltf.animations[0];
    this.mixer = new THREE.AnimationMixer(gltf.scene);
    this.action = this.mixer.clipAction(clip);
    this.action.play();
    this.clip = clip;
    this.mixer.setTime(0);
    this.render();
    return clip;
  }

  // Moves the animation to `seconds` and draws it.
  seek(seconds) {
    if (!this.mixer) return;
    this.mixer.setTime(seconds);
    this.render();
  }

  applyDisplay() {
    if (!this.content) return;
    for (const mesh of this.content.meshes) {
      mesh.material.vertexColors = showJoints.checked && mesh.geometry.getAttribute('color') !== undefined;
      mesh.material.color.copy(mesh.material.vertexColors ? new THREE.Color(1, 1, 1) : plainColour);
      mesh.material.needsUpdate = true;
    }
    this.content.skeleton.visible = showSkeleton.checked;
    this.render();
  }
}

// A vertex colour per vertex: the colour of the joint with the largest skinning weight.
function colourByDominantJoint(mesh) {
  const joints = mesh.geometry.getAttribute('skinIndex'), weights = mesh.geometry.getAttribute('skinWeight');
  if (!joints || !weights) return;
  const colours = new Float32Array(joints.count * 3);
  for (let vertex = 0; vertex < joints.count; ++vertex) {
    let best = 0;
    for (let slot = 1; slot < weights.itemSize; ++slot) {
      if (weights.getComponent(vertex, slot) > weights.getComponent(vertex, best)) best = slot;
    }
    jointColour(joints.getComponent(vertex, best)).toArray(colours, vertex * 3);
  }
  mesh.geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
}

const panels = {
  source: new Panel(document.getElementById('source-panel')),
  reference: new Panel(document.getElementById('reference-panel')),
  result: new Panel(document.getElementById('result-panel')),
};
const chosen = { source: null, reference: null };
const loader = new GLTFLoader();

// POSTs a multipart form; returns the answer's bytes, or throws the server's one-line error.
// The last answer's X-Skinpose-Reading (how the server read the meshes) goes in lastReading.
let lastReading = '', lastFrames = '', lastPlainSkinning = '', lastFitDistance = '';
async function post(endpoint, fields) {
  const form = new FormData();
  for (const [name, value] of Object.entries(fields)) {
    if (value instanceof File) form.append(name, value, value.name);
    else form.append(name, value);
  }
  const response = await fetch(endpoint, { method: 'POST', body: form });
  if (!response.ok) {
    let message = `HTTP ${response.status}`;
    try { message = (await response.json()).error; } catch { /* not JSON: keep the status */ }
    throw new Error(message);
  }
  lastReading = decodeURIComponent(response.headers.get('X-Skinpose-Reading') || '');
  lastFitDistance = response.headers.get('X-Skinpose-Fit-Distance') || '';
  lastFrames = response.headers.get('X-Skinpose-Frames') || '';
  lastPlainSkinning = response.headers.get('X-Skinpose-Plain-Skinning') || '';
  return response.arrayBuffer();
}

const parseGlb = (bytes) => loader.parseAsync(bytes, '');

// The result's animation: plays in real time until paused; the slider scrubs it.
const animationState = { playing: false, seconds: 0, last: 0 };
function showTime() {
  const clip = panels.result.clip;
  if (!clip) return;
  clock.textContent = `${animationState.seconds.toFixed(2)} s of ${clip.duration.toFixed(2)} s`;
  scrub.value = String(Math.round((1000 * animationState.seconds) / Math.max(clip.duration, 1e-6)));
}
function tick(now) {
  if (!animationState.playing || !panels.result.clip) return;
  const clip = panels.result.clip;
  animationState.seconds = (animationState.seconds + (now - animationState.last) / 1000) % Math.max(clip.duration, 1e-6);
  animationState.last = now;
  panels.result.seek(animationState.seconds);
  showTime();
  requestAnimationFrame(tick);
}
function setPlaying(playing) {
  animationState.playing = playing;
  playButton.textContent = playing ? 'Pause' : 'Play';
  if (playing) {
    animationState.last = performance.now();
    requestAnimationFrame(tick);
  }
}
playButton.addEventListener('click', () => setPlaying(!animationState.playing));
scrub.addEventListener('input', () => {
  setPlaying(false);
  animationState.seconds = (Number(scrub.value) / 1000) * (panels.result.clip ? panels.result.clip.duration : 0);
  panels.result.seek(animationState.seconds);
  showTime();
});
function stopAnimation() {
  setPlaying(false);
  playback.hidden = true;
  panels.result.clip = null;
  delete document.body.dataset.animationKeys;
  delete document.body.dataset.animationSeconds;
}

// A glTF reference with an animation is posed frame by frame unless the user says otherwise.
async function hasAnimation(file) {
  if (!/\.(glb|gltf)$/i.test(file.name)) return false;
  try {
    return (await loader.parseAsync(await file.arrayBuffer(), '')).animations.length > 0;
  } catch {
    return false;  // the server will say what is wrong with it
  }
}

function updateTransferButton() {
  transferButton.disabled = !(chosen.source && chosen.reference) || document.body.dataset.state === 'busy';
}

// A new source or reference: show it with its predicted rig.
async function choose(side, file, animated) {
  chosen[side] = file;
  if (side === 'reference') referenceAnimated.checked = animated ?? (await hasAnimation(file));
  updateTransferButton();
  setState('busy', `Rigging ${file.name}…`);
  panels[side].showMessage(`Rigging ${file.name}…`);
  const started = performance.now();
  try {
    panels[side].show(await parseGlb(await post('rig', { mesh: file })));
    setState('ready', `${side} ${file.name}: rigged in ${Math.round(performance.now() - started)} ms`);
  } catch (error) {
    chosen[side] = null;
    panels[side].showMessage(`${file.name}: ${error.message}`);
    setState('error', `${file.name}: ${error.message}`);
  }
  updateTransferButton();
}

async function transfer() {
  const animated = referenceAnimated.checked;
  showConfidence('');  // a new result: nothing to say yet
  setState('busy', animated ? 'Posing the source like every frame of the reference…' : 'Posing the source like the reference…');
  updateTransferButton();
  stopAnimation();
  panels.result.showMessage('Transferring…');
  const started = performance.now();
  try {
    const bytes = animated ? await post('transfer-animation', { source: chosen.source, reference: chosen.reference, fps: '30' })
                           : await post('transfer', { source: chosen.source, reference: chosen.reference, format: 'glb' });
    const gltf = await parseGlb(bytes.slice(0));
    panels.result.show(gltf);
    if (downloadLink.href) URL.revokeObjectURL(downloadLink.href);
    downloadLink.href = URL.createObjectURL(new Blob([bytes], { type: 'model/gltf-binary' }));
    downloadLink.download = `${chosen.source.name.replace(/\.[^.]*$/, '')}_${animated ? 'animated' : 'posed'}.glb`;
    downloadLink.textContent = animated ? 'Download animation (GLB)' : 'Download result (GLB)';
    downloadLink.hidden = false;
    const took = Math.round(performance.now() - started);
    if (animated) {
      if (!gltf.animations.length) throw new Error('the server answered without an animation');
      const clip = panels.result.animate(gltf);
      document.body.dataset.animationKeys = String(Math.max(...clip.tracks.map((track) => track.times.length)));
      document.body.dataset.animationSeconds = clip.duration.toFixed(3);
      playback.hidden = false;
      animationState.seconds = 0;
      showTime();
      setPlaying(true);
      setState('done', `Result: ${chosen.source.name} animated like ${chosen.reference.name}, ${lastFrames} frames in ${took} ms; plain skinning ${lastPlainSkinning}`);
    } else {
      const reading = lastReading ? ` (${lastReading})` : '';
      showConfidence(lastFitDistance);
      setState('done', `Result: ${chosen.source.name} in the pose of ${chosen.reference.name}, ${took} ms${reading}`);
    }
  } catch (error) {
    panels.result.showMessage(error.message);
    setState('error', `Transfer: ${error.message}`);
  }
  updateTransferButton();
}

// The examples (examples/examples.json, laid by scripts/web_examples.sh: the bundled ones, and
// generated ones where MakeHuman's data is); without them the pickers are files only.
async function loadExamples() {
  let examples;
  try {
    const response = await fetch('examples/examples.json');
    if (!response.ok) throw new Error();
    examples = await response.json();
  } catch {
    for (const side of ['source', 'reference']) document.getElementById(`${side}-example`).hidden = true;
    return;
  }
  for (const side of ['source', 'reference']) {
    const select = document.getElementById(`${side}-example`);
    const animated = new Set();
    for (const example of examples[`${side}s`] || []) {
      select.add(new Option(example.name, example.file));
      if (example.animated) animated.add(example.file);
    }
    select.addEventListener('change', async () => {
      if (!select.value) return;
      const response = await fetch(`examples/${select.value}`);
      choose(side, new File([await response.blob()], select.value.split('/').pop()), animated.has(select.value));
    });
  }
}

for (const side of ['source', 'reference']) {
  const input = document.getElementById(`${side}-file`);
  input.addEventListener('change', () => { if (input.files.length) choose(side, input.files[0]); });
  const element = panels[side].element;
  element.addEventListener('dragover', (event) => { event.preventDefault(); element.classList.add('dropping'); });
  element.addEventListener('dragleave', () => element.classList.remove('dropping'));
  element.addEventListener('drop', (event) => {
    event.preventDefault();
    element.classList.remove('dropping');
    if (event.dataTransfer.files.length) choose(side, event.dataTransfer.files[0]);
  });
}
transferButton.addEventListener('click', transfer);
showJoints.addEventListener('change', () => Object.values(panels).forEach((panel) => panel.applyDisplay()));
showSkeleton.addEventListener('change', () => Object.values(panels).forEach((panel) => panel.applyDisplay()));

setState('idle', 'Pick a source and a reference: an example, a file, or drop one on its panel.');
loadExamples();
